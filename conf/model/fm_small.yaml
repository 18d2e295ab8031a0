defaults:
  - _fm
  - _small
  - _self_
name: fm_small
