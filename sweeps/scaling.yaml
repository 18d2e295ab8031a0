# Paper scaling figure: DF vs baseline at three scales (success vs total parameters, latency
# annotated). CPU scales by default; on GPUs: model=df_1b,fm_1b,df_2b6,fm_2b6,df_5b,fm_5b trainer=gpu.
#   make table-scaling
defaults:
  - train
  - _self_
table:
  rows: [model]
  plot: scaling
  title: "Scaling (success rate, mean over seeds, 95% CI)"
hydra:
  mode: MULTIRUN
  sweeper:
    params:
      model: df_tiny,fm_tiny,df_small,fm_small,df_base,fm_base
      seed: 0,1,2
