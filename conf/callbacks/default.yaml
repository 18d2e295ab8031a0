# Lightning callbacks of a training run, instantiated in this order by dfx.training.run.
checkpoint:                 # <run dir>/checkpoints/last.ckpt: where a relaunch resumes
  _target_: lightning.pytorch.callbacks.ModelCheckpoint
  dirpath: null             # the run directory's checkpoints/ (dfx.training.run passes it)
  save_last: true
  save_top_k: 0
  every_n_train_steps: 250
progress:                   # a bar, or with trainer.enable_progress_bar=false a log line
  _target_: dfx.training.callbacks.StepProgressBar
  every_n_steps: ${trainer.log_every_n_steps}
  enabled: ${trainer.enable_progress_bar}
step_timer:                 # ms per step for metrics.json
  _target_: dfx.training.callbacks.StepTimer
rank_consistency:           # under DDP: do the ranks end with the same weights?
  _target_: dfx.training.callbacks.RankConsistency
rank_seed:                  # under DDP: rank r draws its noise from seed + r
  _target_: dfx.training.callbacks.RankSeed
  seed: ${seed}
rng_state:                  # RNG states in every checkpoint, so a resumed run draws what it would have
  _target_: dfx.training.callbacks.RngState
