# LeRobot's Diffusion Policy (lerobot.policies.diffusion.DiffusionPolicy) as a dfx peer: trained on
# dfx's chunks by dfx's trainer, evaluated by dfx's evaluator (dfx/policies/lerobot_peer.py).
# Changed from LeRobot's defaults, and why:
#   down_dims 512/1024/2048 -> 64/128/256  the CPU budget (LeRobot's UNet: ~260M parameters; this: ~4.6M)
#   n_obs_steps 2 -> 1                     dfx's chunks carry the current observation (as for DF)
#   horizon 64 / n_action_steps 32 -> H=8  dfx's chunk length (data.horizon), replanned every 8 actions
#   noise_scheduler DDPM -> DDIM           so that its NFE axis (eval_nfe) can be 10 and fewer steps
#   drop_n_last_frames 7 -> 0              dfx's chunk sampler pads episode ends like every other model
#   lr 1e-4 -> 3e-4                        tuned on mt10 (sweeps/peer_tuning.yaml, one seed, 3,000 steps, DDIM 10):
#                                          1e-5 14.8, 1e-4 66.6, 3e-4 75.8, 1e-3 72.0 (RESULTS.md)
# Kept: its optimizer (Adam betas 0.95/0.999, weight decay 1e-6), cosine schedule with 500
# warm-up steps (dfx's warm-up + cosine to min_lr = 0), 100 training timesteps, epsilon prediction.
name: lerobot_diffusion
method: diffusion
task_signal: onehot       # onehot: the task's one-hot appended to environment_state (dfx's adaptation) | none
eval_nfe: [10, 2]         # DDIM denoising steps evaluated
lr: 3.0e-4                # LeRobot's default: 1e-4 (see above)
min_lr: 0.0
warmup_steps: 500
betas: [0.95, 0.999]
weight_decay: 1.0e-6
lerobot:                  # DiffusionConfig fields (LeRobot's names)
  down_dims: [64, 128, 256]
  n_obs_steps: 1
  noise_scheduler_type: DDIM
  drop_n_last_frames: 0
