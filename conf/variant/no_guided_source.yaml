# @package _global_
# w/o discrete-guided source: S = eps.
defaults:
  - override /source: gaussian
