defaults:
  - _df
  - _5b
  - _self_
name: df_5b
