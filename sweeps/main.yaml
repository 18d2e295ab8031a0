# Paper Tables 1/5 shape: DF (2 NFE) vs the flow-matching baseline at NFE 10/4/2/1, per suite.
#   make table-main       (= python -m dfx.train --config-dir sweeps --config-name main, then dfx.aggregate)
# Any scale: ... model=df_base,fm_base    More suites: ... task=mt10,hard_mixed,bimodal
defaults:
  - train
  - _self_
table:                      # rows: the runs' overrides minus seed and task (and NFE); columns: the suites
  plot: nfe                 # outputs/tables/main.png: success vs NFE per suite
  delta_vs: model=fm_small@10   # paired Δ per suite against the baseline at 10 steps
  paper_source: "Table 5, LIBERO average, vs StarVLA NFE 10"
  paper:
    model=df_small@2: +0.9      # 97.6 vs 96.7
    model=fm_small@4: -0.6      # 96.1
    model=fm_small@2: -1.6      # 95.1
  title: "DF vs flow-matching baseline (success rate, mean over seeds, 95% CI)"
hydra:
  mode: MULTIRUN
  sweeper:
    params:
      seed: 0,1,2,3,4       # listed first so that early runs already cover every row; 5 seeds: verdicts hinge here
      task: mt10,hard_mixed
      model: df_small,fm_small
