model:
  name: lerobot_diffusion
  method: diffusion
  task_signal: onehot
  eval_nfe:
  - 10
  - 2
  lr: 0.0003
  min_lr: 0.0
  warmup_steps: 500
  betas:
  - 0.95
  - 0.999
  weight_decay: 1.0e-06
  lerobot:
    down_dims:
    - 64
    - 128
    - 256
    n_obs_steps: 1
    noise_scheduler_type: DDIM
    drop_n_last_frames: 0
order:
  name: d2c
comm:
  branch_comm: false
source:
  name: discrete_guided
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
    seed: 4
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
seed: 4
shared_layers: null
alpha: 0.3
train_source: gt
optim:
  optimizer:
    _target_: torch.optim.AdamW
    _partial_: true
    lr: 0.0003
    betas:
    - 0.95
    - 0.999
    eps: 1.0e-08
    weight_decay: 1.0e-06
  fused: auto
  min_lr: 0.0
  warmup_steps: 500
eval:
  episodes_per_task: 50
  nfe:
  - 10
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
  - mode_candidates
  include_rows:
  - model=df_small
  - model=fm_small
  include_suites:
  - twin
  - mt10
  - hard_mixed
  delta_vs:
    model=lerobot_diffusion: model=df_small@2
    model=lerobot_act: model=df_small@2
    model=fm_small: model=df_small@2
  title: 'Peers: LeRobot policies vs DF (success rate, mean over seeds, 95% CI; Δ
    vs DF@2)'
