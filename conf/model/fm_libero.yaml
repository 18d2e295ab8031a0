defaults:
  - _fm
  - _libero
  - _self_
name: fm_libero
