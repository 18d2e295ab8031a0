# @package _global_
# Data parallel over `devices` GPUs per node (paper: 4 × H100, batch 16 per GPU). Every rank trains
# both DF branches (each rank's copies are split between the phases), so DDP needs no
# find_unused_parameters; orders d2d/c2c train one branch only and switch it on (logged).
# Locally Lightning starts one process per device (never with a local `-m` sweep: use launcher=slurm).
defaults:
  - gpu
  - _self_
trainer:
  devices: 4
  strategy: ddp
