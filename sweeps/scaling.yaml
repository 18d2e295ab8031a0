# Paper scaling figure: DF vs baseline at three scales (success vs total parameters, latency
# annotated), on twin and the reporting suite. df_small and fm_small on hard_mixed are the main sweep's runs (on twin, field_twin's DF and mode_candidates' FM)
# (table.include, checked to train identically: run `make table-main` first). CPU scales by default; on GPUs:
#   model=df_1b,fm_1b,df_2b6,fm_2b6,df_5b,fm_5b trainer=gpu  (and delta_vs/paper/include below for those names)
#   make table-scaling
defaults:
  - train
  - override task: hard_mixed   # the reporting suite (RESULTS.md): mt10 is saturated
  - _self_
table:
  include: [main, field_twin, mode_candidates]   # the small rows: main's (hard_mixed), field_twin's DF and mode_candidates' FM (twin)
  include_rows: [model=df_small, model=fm_small]
  include_suites: [hard_mixed, twin]
  plot: scaling
  title: "Scaling (success rate, mean over seeds, 95% CI)"
  delta_vs:                     # DF at each scale against the baseline of the same scale at 10 steps
    model=df_tiny: model=fm_tiny@10
    model=df_small: model=fm_small@10
    model=df_base: model=fm_base@10
  gap_across:                   # does DF@2's gap to the baseline at 10 steps narrow with scale? (a paired Δ of the Δ)
    tiny: [model=df_tiny@2, model=fm_tiny@10]
    small: [model=df_small@2, model=fm_small@10]
    base: [model=df_base@2, model=fm_base@10]
  paper_source: "scaling figure, RoboTwin 2.0: DF above the baseline at every scale"
  paper:
    model=df_tiny@2: "+"
    model=df_small@2: "+"
    model=df_base@2: "+"
hydra:
  mode: MULTIRUN
  sweeper:
    params:
      seed: 0,1,2           # first: early runs already cover every row (a one-seed pilot)
      task: twin,hard_mixed # twin: where the conditional mean fails (issue 53); hard_mixed: the reporting suite
      model: df_tiny,fm_tiny,df_base,fm_base   # and df_small, fm_small: the main sweep's (table.include)
