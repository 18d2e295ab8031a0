defaults:
  - _fm
  - _2b6
  - _self_
name: fm_2b6
