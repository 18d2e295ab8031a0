# Paper Table 6 shape: number of shared layers, on twin (the suite where the conditional mean fails) and the reporting suite. The paper sweeps
# 0,2,4,6,8,10,22 of L=24 (best: 2); the same fractions of df_small's L=4, rounded, are
# 0,0,1,1,1,2,4 → we sweep 0,1,2,4 (plus 3), with L_s=1 (1/4, like the paper's 4-6 of 24) as reference.
# L_s=1 is df_small's default, i.e. the main sweep's df_small on hard_mixed and field_twin's on twin: those runs stand for it
# here (checked to train identically; run `make table-main` first), so the sweep trains 0,2,3,4 only.
#   make table-shared_layers
defaults:
  - train
  - override task: hard_mixed   # the reporting suite (RESULTS.md): mt10 is saturated
  - _self_
table:
  include: [main, field_twin]   # DF's reference row: main's df_small (hard_mixed), field_twin's (twin)
  include_rows: {model=df_small: shared_layers=1}
  include_suites: [hard_mixed, twin]
  delta_vs: shared_layers=1 # df_small's default L_s
  across:                   # the steps the Δ columns do not show
    shared_layers=3@2: shared_layers=2@2
    shared_layers=4@2: shared_layers=3@2
  title: "Shared layers L_s of L=4 (success rate, mean over seeds, 95% CI)"
  paper_source: "Table 6, LIBERO-Long, vs 2 of 24"
  paper:                        # each of our L_s against the paper's row of the nearest fraction of L
    shared_layers=0: -7.0       # 0 of 24: 88.2 vs 95.2
    shared_layers=2: -5.2       # 2/4 = 0.50 ~ 10 of 24 (0.42): 90.0
    shared_layers=3: -6.2       # 3/4 = 0.75 ~ 22 of 24 (0.92): 89.0
    shared_layers=4: -6.2       # 4/4: nearest is 22 of 24
hydra:
  mode: MULTIRUN
  sweeper:
    params:
      seed: 0,1,2           # first: early runs already cover every row (a one-seed pilot)
      task: twin,hard_mixed # twin: where the conditional mean fails (issue 53); hard_mixed: the reporting suite
      shared_layers: 0,2,3,4  # and 1: the main sweep's df_small (table.include_rows)
