# @package _global_
# Fully sharded data parallel (Lightning's FSDP strategy) for the paper-scale models.
defaults:
  - gpu
  - _self_
trainer:
  devices: 4
  strategy: fsdp
