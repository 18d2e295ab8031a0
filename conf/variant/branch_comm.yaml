# @package _global_
# w/ branch communication.
defaults:
  - override /comm: "on"
