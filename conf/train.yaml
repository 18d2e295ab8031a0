# Primary config of `python -m dfx.train`. The top-level knobs read like the paper's tables:
#   python -m dfx.train model=df_5b shared_layers=2
#   python -m dfx.train -m alpha=0.3,0.5,0.7
defaults:
  - model: df_small          # method + scale in one name: df_* (Discrete Forcing) or fm_* (baseline)
  - order: d2c               # generation order: d2c (DF) | d2d | c2c
  - comm: "off"              # branch communication ablation: off | on
  - source: discrete_guided  # continuous source: discrete_guided | gaussian ("w/o discrete-guided source")
  - task: mt10               # benchmark suite (conf/task) or a single task name
  - data: lerobot
  - callbacks: default       # Lightning callbacks (conf/callbacks); before trainer, whose gpu presets set its interval
  - trainer: cpu
  - logger: tensorboard
  - paths: default
  - launcher: null           # slurm | local: hydra-submitit-launcher (runs each job in its own process)
  - _self_
  # after _self_: these set top-level keys of this file (train_source, eval.*), which _self_ would reset
  - variant: null            # a named ablation row (conf/variant), used by sweeps/ablation.yaml
  - debug: null              # smoke: a tiny run (conf/debug/smoke.yaml), as the tests use it

seed: 0
shared_layers: ${oc.select:model.default_shared_layers,null}  # L_s of model.depth layers per path (paper: 2 of 24)
alpha: 0.3                                      # source mix S = (1 - alpha)·eps + alpha·Q^-1(Z)
train_source: gt                                # gt | predicted (build S from the discrete branch's argmax)

optim:                      # SPEC §4.6: AdamW + warm-up + cosine; lr, betas, decay set by the model preset
  optimizer:                # instantiated by the run with the parameters (and fused, from optim.fused below)
    _target_: torch.optim.AdamW
    _partial_: true
    lr: ${model.lr}
    betas: ${model.betas}           # LeRobot peers carry their own
    eps: 1.0e-8
    weight_decay: ${model.weight_decay}
  fused: auto                 # AdamW as one kernel (auto: unless mixed precision); false = the update of runs before it
  min_lr: ${model.min_lr}     # the cosine's floor
  warmup_steps: ${model.warmup_steps}

eval:                       # closed-loop evaluation after training (skipped for tasks without an env)
  episodes_per_task: ${oc.select:task.eval_episodes_per_task,50}  # the paper's protocol: 50 rollouts per task, replanning every H = 8 actions (a suite with fewer initial states sets its own)
  nfe: ${model.eval_nfe}    # NFE settings to evaluate (DF: [2]; baseline: [10, 4, 2, 1])
  batch_size: 50            # environments stepped together, so the policy runs at batch > 1
  latency: none             # none | measured | <ms> | paper_action (paper) | paper_e2e | {ms_per_nfe, fixed_ms} | {method: {nfe: ms}}
  latency_mode: sync        # sync: hold still during a call | async: keep running the queued actions | lerobot_async: LeRobot's client (dfx/eval/closed_loop.py)
  control_hz: null          # the control rate latency is charged at (null: the task's own)

ckpt_path: last             # resume from <run dir>/checkpoints/last.ckpt when it exists; null = fresh

hydra:
  help:
    app_name: python -m dfx.train
    template: |
      ${hydra.help.header}
      == Configuration groups ==
      Compose your configuration from those groups (group=option)

      ${dfx_config_groups:}

      == Config ==
      Override anything in the config (foo.bar=value)

      $CONFIG

      ${hydra.help.footer}
  output_subdir: null        # dfx.train writes .hydra/ itself, once it holds the run's lock (dfx/cli/train.py)
  job_logging:
    handlers:
      file:
        delay: true            # train.log is opened at its first line, not when Hydra starts the job
  callbacks:
    plan:                   # before a -m sweep: validate every run, count finished ones, estimate time
      _target_: dfx.sweep.SweepPlan
  job:
    chdir: false
    config:
      override_dirname:
        # Run identity = overrides minus these; the seed becomes its own path level. Evaluation
        # settings (every eval.* key) are not identity: re-evaluating a run never means retraining it.
        exclude_keys: [seed, ckpt_path, launcher, paths.output_dir, paths.data_dir, data.num_workers,
                       trainer.enable_progress_bar, trainer.log_every_n_steps, callbacks.checkpoint.every_n_train_steps,
                       trainer.val_check_interval, eval.episodes_per_task, eval.nfe, eval.batch_size, eval.latency,
                       eval.latency_mode, eval.control_hz]
  run:
    dir: ${paths.output_dir}/runs/${dfx_run_name:${hydra.job.override_dirname}}/seed=${seed}
  sweep:
    dir: ${paths.output_dir}/sweeps/${hydra.job.config_name}
    subdir: ${dfx_run_name:${hydra.job.override_dirname}}/seed=${seed}
