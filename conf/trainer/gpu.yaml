# @package _global_
# One GPU, bf16 mixed precision (sets the checkpoint interval too, so it is a global config).
defaults:
  - cpu@trainer
  - _self_
trainer:
  accelerator: gpu
  devices: 1
  precision: bf16-mixed
  max_steps: 80000          # the paper's LIBERO budget
  log_every_n_steps: 50
  val_check_interval: 2000
  limit_val_batches: 32
callbacks:
  checkpoint:
    every_n_train_steps: 1000
