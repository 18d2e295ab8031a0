# Lightning Trainer settings for this 2-core CPU machine.
accelerator: cpu
devices: 1
num_nodes: 1
strategy: auto
precision: 32-true
max_steps: 3000
gradient_clip_val: 1.0
log_every_n_steps: 25
val_every_n_steps: 500
checkpoint_every_n_steps: 250
enable_progress_bar: true
limit_val_batches: 16     # validation batches per check (val loss + sampled-action MSE)
