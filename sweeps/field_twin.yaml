# DF vs the few-step field on twin (issue 33), the suite where the conditional mean fails
# (sweeps/mode_candidates.yaml qualifies it): every method at each NFE it has, paired Δ vs DF@2, at mt10's
# hyperparameters. The baseline and regression are mode_candidates' twin runs (not retrained); DF and the
# rest of the field train here, the field with fm_small's recipe at the lr sweeps/field_tuning.yaml chose
# for each method on mt10 (conf/model/<method>.yaml). `make table-field` runs this sweep, then sweeps/field.yaml (hard_mixed).
# Five seeds, as the guide asks where a verdict hinges: at three, DF@2's leads over FM@1 and regression (the
# paper's question) each excluded 0 but neither survived Holm over the table (RESULTS.md, 2026-12-20).
#   make table-field_twin
defaults:
  - train
  - override task: twin
  - _self_
table:
  include: [mode_candidates]
  include_rows: [model=fm_small, model=regression]
  include_suites: [twin]
  delta_vs: model=df_small@2
  standing: true   # the reading: where DF@2 stands against each method (dfx/report/standing.py)
  extra_eval: {rows: [model=df_small], nfe: [1], name: df_nfe_1}   # DF@1, the discrete pass alone: dfx.reevaluate extra_eval=true
  plot: nfe
  bench: results/bench/calls.json   # batch-1 call per row: python -m dfx.bench mode=calls out=results/bench
  title: "DF vs the few-step field on twin (success rate, mean over seeds, 95% CI; Δ vs DF@2)"
hydra:
  mode: MULTIRUN
  sweeper:
    params:
      seed: 0,1,2,3,4
      model: df_small,mip,shortcut,meanflow
