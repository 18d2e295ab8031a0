# Paper Table 4 shape: ablations of DF, with the difference to DF, on twin (the suite where the conditional mean fails) and the reporting suite.
# DF itself is df_small's default, i.e. the main sweep's df_small on hard_mixed and field_twin's on twin: those runs stand for
# it here (checked to train identically; run `make table-main` first), so the sweep trains the six
# ablations only.
#   make table-ablation
defaults:
  - train
  - override task: hard_mixed   # the reporting suite (RESULTS.md): mt10 is saturated
  - _self_
table:
  include: [main, field_twin]   # DF's reference row: main's df_small (hard_mixed), field_twin's (twin)
  include_rows: {model=df_small: variant=df}
  include_suites: [hard_mixed, twin]
  delta_vs: variant=df
  title: "Ablations (success rate, mean over seeds, 95% CI; delta vs DF)"
  paper_source: "Table 4, LIBERO-Long"
  paper:                        # the paper's Δ vs DF, in points
    variant=d2d: -1.6
    variant=c2c: -3.4
    variant=no_guided_source: -2.6
    variant=no_one_step: -1.8
    variant=branch_comm: -4.8
    variant=predicted_source: +0.1
hydra:
  mode: MULTIRUN
  sweeper:
    params:
      seed: 0,1,2           # first: early runs already cover every row (a one-seed pilot)
      task: twin,hard_mixed # twin: where the conditional mean fails (issue 53); hard_mixed: the reporting suite
      variant: d2d,c2c,no_guided_source,no_one_step,branch_comm,predicted_source  # and df: main's df_small
