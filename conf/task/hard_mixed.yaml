# hard demonstrated by a mix of operators (expert=mixed, robomimic "mixed human" style): per
# episode one of three operators that differ in route and speed, so the data have real modes.
defaults:
  - hard
  - _self_
name: hard_mixed
expert: mixed
