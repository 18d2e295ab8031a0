defaults:
  - _fm
  - _tiny
  - _self_
name: fm_tiny
