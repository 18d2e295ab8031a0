defaults:
  - _df
  - _tiny
  - _self_
name: df_tiny
