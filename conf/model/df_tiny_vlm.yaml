defaults:
  - _df
  - _tiny_vlm
  - _self_
name: df_tiny_vlm
