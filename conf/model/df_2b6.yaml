defaults:
  - _df
  - _2b6
  - _self_
name: df_2b6
