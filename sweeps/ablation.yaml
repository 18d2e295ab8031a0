# Paper Table 4 shape: ablations of DF, with the difference to DF.
#   make table-ablation
defaults:
  - train
  - _self_
table:
  rows: [variant]
  delta_vs: variant=df
  title: "Ablations (success rate, mean over seeds, 95% CI; delta vs DF)"
hydra:
  mode: MULTIRUN
  sweeper:
    params:
      variant: df,d2d,c2c,no_guided_source,no_one_step,branch_comm,predicted_source
      seed: 0,1,2
