# @package _global_
# Generation order Discrete → Discrete.
defaults:
  - override /order: d2d
