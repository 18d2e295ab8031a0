# Paper Table 7 shape: source mix alpha (S = (1 - alpha)·eps + alpha·Q^-1(Z)).
#   make table-alpha
defaults:
  - train
  - _self_
table:
  delta_vs: alpha=0.3       # the paper's default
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
      alpha: 0.3,0.5,0.7
