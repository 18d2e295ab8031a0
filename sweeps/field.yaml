# DF vs the few-step field (issue 33): every method at each NFE it has, on the reporting suite (and on the
# suite where the conditional mean fails, once one qualifies), paired Δ vs DF@2. DF and the baseline are
# the main sweep's hard_mixed runs (not retrained); the field trains here, with fm_small's recipe at the lr
# sweeps/field_tuning.yaml chose for each method (conf/model/<method>.yaml).
#   make table-field
defaults:
  - train
  - override task: hard_mixed   # the reporting suite: mt10 is saturated
  - _self_
table:
  include: [main]
  include_rows: [model=df_small, model=fm_small]
  include_suites: [hard_mixed]
  delta_vs: model=df_small@2
  standing: true   # the reading: where DF@2 stands against each method (dfx/report/standing.py)
  extra_eval: {rows: [model=df_small], nfe: [1], name: df_nfe_1}   # DF@1, the discrete pass alone: dfx.reevaluate extra_eval=true
  plot: nfe
  bench: results/bench/calls.json   # batch-1 call per row: python -m dfx.bench mode=calls out=results/bench
  title: "DF vs the few-step field (success rate, mean over seeds, 95% CI; Δ vs DF@2)"
hydra:
  mode: MULTIRUN
  sweeper:
    params:
      seed: 0,1,2
      model: regression,mip,shortcut,meanflow
