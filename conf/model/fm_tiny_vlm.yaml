defaults:
  - _fm
  - _tiny_vlm
  - _self_
name: fm_tiny_vlm
