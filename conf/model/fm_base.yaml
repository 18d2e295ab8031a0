defaults:
  - _fm
  - _base
  - _self_
name: fm_base
