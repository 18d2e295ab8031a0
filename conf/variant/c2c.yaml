# @package _global_
# Generation order Continuous → Continuous.
defaults:
  - override /order: c2c
