# very_hard demonstrated by a mix of operators (expert=mixed, robomimic "mixed human" style): per
# episode one of three operators that differ in route and speed, so the data have real modes.
defaults:
  - very_hard
  - _self_
name: very_hard_mixed
expert: mixed
