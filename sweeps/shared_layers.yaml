# Paper Table 6 shape: number of shared layers. The paper sweeps 0,2,4,6,8,10,22 of L=24; the
# same fractions of df_small's L=4, rounded, are 0,0,1,1,1,2,4 → we sweep 0,1,2,4 (plus 3).
#   make table-shared_layers
defaults:
  - train
  - _self_
table:
  rows: [shared_layers]
  delta_vs: shared_layers=1 # df_small's default L_s
  title: "Shared layers L_s of L=4 (success rate, mean over seeds, 95% CI)"
hydra:
  mode: MULTIRUN
  sweeper:
    params:
      shared_layers: 0,1,2,3,4
      seed: 0,1,2
