# One GPU, bf16 mixed precision.
defaults:
  - cpu
  - _self_
accelerator: gpu
devices: 1
precision: bf16-mixed
max_steps: 80000          # the paper's LIBERO budget
log_every_n_steps: 50
val_every_n_steps: 2000
checkpoint_every_n_steps: 1000
limit_val_batches: 32
