defaults:
  - _fm
  - _5b
  - _self_
name: fm_5b
