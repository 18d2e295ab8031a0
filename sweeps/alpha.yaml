# Paper Table 7 shape: source mix alpha (S = (1 - alpha)·eps + alpha·Q^-1(Z)), on twin (the suite where the conditional mean fails) and the reporting suite.
# alpha=0.3 is df_small's default, i.e. the main sweep's df_small on hard_mixed and field_twin's on twin: those runs stand for it
# here (checked to train identically; run `make table-main` first), so the sweep trains 0.5 and 0.7 only.
#   make table-alpha
defaults:
  - train
  - override task: hard_mixed   # the reporting suite (RESULTS.md): mt10 is saturated
  - _self_
table:
  include: [main, field_twin]   # DF's reference row: main's df_small (hard_mixed), field_twin's (twin)
  include_rows: {model=df_small: alpha=0.3}
  include_suites: [hard_mixed, twin]
  delta_vs: alpha=0.3       # the paper's default
  across:                   # the step the Δ columns do not show: does success fall on from 0.5 to 0.7?
    alpha=0.7@2: alpha=0.5@2
  paper_source: "Table 7, LIBERO-Long"
  paper:
    alpha=0.5: -2.0
    alpha=0.7: -4.2
  title: "Source mix alpha (success rate, mean over seeds, 95% CI)"
hydra:
  mode: MULTIRUN
  sweeper:
    params:
      seed: 0,1,2           # first: early runs already cover every row (a one-seed pilot)
      task: twin,hard_mixed # twin: where the conditional mean fails (issue 53); hard_mixed: the reporting suite
      alpha: 0.15,0.5,0.7   # and 0.3: the reference row (table.include_rows); 0.15 [dfx]: below the default
