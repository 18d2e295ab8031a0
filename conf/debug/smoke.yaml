# @package _global_
# A tiny smoke run: a few steps, one validation at the end, one evaluation episode per task, a log
# line instead of a progress bar. For tests and a first try of a new setup:
#   python -m dfx.train debug=smoke model=df_tiny task=reach-v3 task.episodes_per_task=2
trainer:
  max_steps: 3
  log_every_n_steps: 1
  val_check_interval: ${trainer.max_steps}
  limit_val_batches: 2
  enable_progress_bar: false
data:
  batch_size: 16
eval:
  episodes_per_task: 1
