defaults:
  - _fm
  - _1b
  - _self_
name: fm_1b
