defaults:
  - _df
  - _libero
  - _self_
name: df_libero
