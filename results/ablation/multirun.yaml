hydra:
  run:
    dir: ${paths.output_dir}/runs/${dfx_run_name:${hydra.job.override_dirname}}/seed=${seed}
  sweep:
    dir: ${paths.output_dir}/sweeps/${hydra.job.config_name}
    subdir: ${dfx_run_name:${hydra.job.override_dirname}}/seed=${seed}
  launcher:
    _target_: hydra._internal.core_plugins.basic_launcher.BasicLauncher
  sweeper:
    _target_: hydra._internal.core_plugins.basic_sweeper.BasicSweeper
    max_batch_size: null
    params:
      seed: 0,1,2
      task: twin,hard_mixed
      variant: d2d,c2c,no_guided_source,no_one_step,branch_comm,predicted_source
  help:
    app_name: python -m dfx.train
    header: '${hydra.help.app_name} is powered by Hydra.

      '
    footer: 'Powered by Hydra (https://hydra.cc)

      Use --hydra-help to view Hydra specific help

      '
    template: '${hydra.help.header}

      == Configuration groups ==

      Compose your configuration from those groups (group=option)


      ${dfx_config_groups:}


      == Config ==

      Override anything in the config (foo.bar=value)


      $CONFIG


      ${hydra.help.footer}

      '
  hydra_help:
    template: 'Hydra (${hydra.runtime.version})

      See https://hydra.cc for more info.


      == Flags ==

      $FLAGS_HELP


      == Configuration groups ==

      Compose your configuration from those groups (For example, append hydra/job_logging=disabled
      to command line)


      $HYDRA_CONFIG_GROUPS


      Use ''--cfg hydra'' to Show the Hydra config.

      '
    hydra_help: ???
  hydra_logging:
    version: 1
    formatters:
      simple:
        format: '[%(asctime)s][HYDRA] %(message)s'
    handlers:
      console:
        class: logging.StreamHandler
        formatter: simple
        stream: ext://sys.stdout
    root:
      level: INFO
      handlers:
      - console
    loggers:
      logging_example:
        level: DEBUG
    disable_existing_loggers: false
  job_logging:
    version: 1
    formatters:
      simple:
        format: '[%(asctime)s][%(name)s][%(levelname)s] - %(message)s'
    handlers:
      console:
        class: logging.StreamHandler
        formatter: simple
        stream: ext://sys.stdout
      file:
        class: logging.FileHandler
        formatter: simple
        filename: ${hydra.runtime.output_dir}/${hydra.job.name}.log
        delay: true
    root:
      level: INFO
      handlers:
      - console
      - file
    disable_existing_loggers: false
  env: {}
  mode: MULTIRUN
  searchpath: []
  callbacks:
    plan:
      _target_: dfx.sweep.SweepPlan
  output_subdir: null
  overrides:
    hydra: []
    task:
    - seed=2
    - task=twin
    - variant=no_one_step
  job:
    name: train
    chdir: false
    override_dirname: task=twin,variant=no_one_step
    id: ???
    num: ???
    config_name: ablation
    env_set: {}
    env_copy: []
    config:
      override_dirname:
        kv_sep: '='
        item_sep: ','
        exclude_keys:
        - seed
        - ckpt_path
        - launcher
        - paths.output_dir
        - paths.data_dir
        - data.num_workers
        - trainer.enable_progress_bar
        - trainer.log_every_n_steps
        - callbacks.checkpoint.every_n_train_steps
        - trainer.val_check_interval
        - eval.episodes_per_task
        - eval.nfe
        - eval.batch_size
        - eval.latency
        - eval.latency_mode
        - eval.control_hz
  runtime:
    version: 1.3.8
    version_base: '1.3'
    cwd: /work/streams
    config_sources:
    - path: hydra.conf
      schema: pkg
      provider: hydra
    - path: /work/streams/conf
      schema: file
      provider: main
    - path: /work/streams/sweeps
      schema: file
      provider: command-line
    - path: ''
      schema: structured
      provider: schema
    output_dir: ???
    choices:
      debug: null
      variant: no_one_step
      launcher: null
      paths: default
      logger: tensorboard
      trainer: cpu
      callbacks: default
      data: lerobot
      task: twin
      source: discrete_guided
      comm: 'off'
      order: d2c
      model: df_small
      hydra/env: default
      hydra/callbacks: null
      hydra/job_logging: default
      hydra/hydra_logging: default
      hydra/hydra_help: default
      hydra/help: default
      hydra/sweeper: basic
      hydra/launcher: basic
      hydra/output: default
  verbose: false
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
  lambda_1step: 0.0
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
    every_n_steps: ${trainer.log_every_n_steps}
    enabled: ${trainer.enable_progress_bar}
  step_timer:
    _target_: dfx.training.callbacks.StepTimer
  rank_consistency:
    _target_: dfx.training.callbacks.RankConsistency
  rank_seed:
    _target_: dfx.training.callbacks.RankSeed
    seed: ${seed}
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
  project_dir: ${dfx_project_dir:}
  data_dir: ${.project_dir}/data
  output_dir: ${.project_dir}/outputs
seed: 2
shared_layers: ${oc.select:model.default_shared_layers,null}
alpha: 0.3
train_source: gt
optim:
  optimizer:
    _target_: torch.optim.AdamW
    _partial_: true
    lr: ${model.lr}
    betas: ${model.betas}
    eps: 1.0e-08
    weight_decay: ${model.weight_decay}
  fused: auto
  min_lr: ${model.min_lr}
  warmup_steps: ${model.warmup_steps}
eval:
  episodes_per_task: 50
  nfe: ${model.eval_nfe}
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
