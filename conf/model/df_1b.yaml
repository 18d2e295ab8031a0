defaults:
  - _df
  - _1b
  - _self_
name: df_1b
