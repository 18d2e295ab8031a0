# Lightning's Trainer for this 2-core CPU machine, instantiated by dfx.training.run with Lightning's
# own argument names (the run adds its logger, callbacks, run directory and DDP/SLURM specifics).
_target_: lightning.pytorch.Trainer
accelerator: cpu
devices: 1
num_nodes: 1
strategy: auto            # ddp: orders that train one branch get find_unused_parameters (logged)
precision: 32-true
max_steps: 3000
gradient_clip_val: 1.0
log_every_n_steps: 25
val_check_interval: 500   # training steps between validations (counted in steps: no epoch check)
check_val_every_n_epoch: null
num_sanity_val_steps: 0
limit_val_batches: 16     # validation batches per check (val loss + sampled-action MSE)
enable_progress_bar: true # false: dfx's step progress is a log line every log_every_n_steps instead of a bar
enable_model_summary: false
