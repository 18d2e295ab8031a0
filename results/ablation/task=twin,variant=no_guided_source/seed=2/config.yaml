model:
  dim: 128
  depth: 4
  heads: 4
  mlp_ratio: 4.0
  interleave: true
  repeats: 2
  time_s: 0.999
  num_bins: 255
  w_vis: 0.0
  lambda_1step: 0.5
  lambda_disc: 0.1
  p_1step: 1.0
  method: df
  eval_nfe:
  - 2
  betas:
  - 0.9
  - 0.95
  weight_decay: 1.0e-08
  default_shared_layers: 1
  encoder:
    dim: 128
    layers: 2
    heads: 4
    state_tokens: 2
  lr: 0.0005
  min_lr: 1.0e-05
  warmup_steps: 100
  scale: small
  name: df_small
order:
  name: d2c
comm:
  branch_comm: false
source:
  name: gaussian
task:
  env: metaworld
  expert: bimodal
  episodes_per_task: 100
  state_dim: 39
  agent_state_dim: 4
  action_dim: 4
  fps: 80
  max_episode_steps: 500
  name: twin
  tasks:
  - reach-twin-v3
  env_options:
    min_separation: 0.16
data:
  root: null
  repo_id: null
  image_key: null
  horizon: 8
  batch_size: 64
  val_fraction: 0.1
  num_workers: 0
callbacks:
  checkpoint:
    _target_: lightning.pytorch.callbacks.ModelCheckpoint
    dirpath: null
    save_last: true
    save_top_k: 0
    every_n_train_steps: 250
  progress:
    _target_: dfx.training.callbacks.StepProgressBar
    every_n_steps: 25
    enabled: true
  step_timer:
    _target_: dfx.training.callbacks.StepTimer
  rank_consistency:
    _target_: dfx.training.callbacks.RankConsistency
  rank_seed:
    _target_: dfx.training.callbacks.RankSeed
    seed: 2
  rng_state:
    _target_: dfx.training.callbacks.RngState
trainer:
  _target_: lightning.pytorch.Trainer
  accelerator: cpu
  devices: 1
  num_nodes: 1
  strategy: auto
  precision: 32-true
  max_steps: 3000
  gradient_clip_val: 1.0
  log_every_n_steps: 25
  val_check_interval: 500
  check_val_every_n_epoch: null
  num_sanity_val_steps: 0
  limit_val_batches: 16
  enable_progress_bar: true
  enable_model_summary: false
logger:
  _target_: lightning.pytorch.loggers.TensorBoardLogger
  save_dir: null
  name: tensorboard
  version: ''
  default_hp_metric: false
paths:
  project_dir: /work/streams
  data_dir: /work/streams/data
  output_dir: /work/streams/outputs
seed: 2
shared_layers: 1
alpha: 0.3
train_source: gt
optim:
  optimizer:
    _target_: torch.optim.AdamW
    _partial_: true
    lr: 0.0005
    betas:
    - 0.9
    - 0.95
    eps: 1.0e-08
    weight_decay: 1.0e-08
  fused: auto
  min_lr: 1.0e-05
  warmup_steps: 100
eval:
  episodes_per_task: 50
  nfe:
  - 2
  batch_size: 50
  latency: none
  latency_mode: sync
  control_hz: null
ckpt_path: last
table:
  include:
  - main
  - field_twin
  include_rows:
    model=df_small: variant=df
  include_suites:
  - hard_mixed
  - twin
  delta_vs: variant=df
  title: Ablations (success rate, mean over seeds, 95% CI; delta vs DF)
  paper_source: Table 4, LIBERO-Long
  paper:
    variant=d2d: -1.6
    variant=c2c: -3.4
    variant=no_guided_source: -2.6
    variant=no_one_step: -1.8
    variant=branch_comm: -4.8
    variant=predicted_source: 0.1
