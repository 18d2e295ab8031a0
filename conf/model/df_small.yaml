defaults:
  - _df
  - _small
  - _self_
name: df_small
