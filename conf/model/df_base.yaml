defaults:
  - _df
  - _base
  - _self_
name: df_base
