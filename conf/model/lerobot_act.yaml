# LeRobot's ACT (lerobot.policies.act.ACTPolicy) as a dfx peer: trained on dfx's chunks by dfx's
# trainer, evaluated by dfx's evaluator (dfx/policies/lerobot_peer.py).
# Changed from LeRobot's defaults, and why:
#   dim_model 512 -> 128, dim_feedforward 3200 -> 1024, n_heads 8 -> 4   the CPU budget (~52M -> 3.0M, df_small's size)
#   chunk_size 100 / n_action_steps 100 -> H=8  dfx's chunk length, replanned every 8 actions
#   lr 1e-5 -> 1e-4                         tuned on mt10 (sweeps/peer_tuning.yaml, one seed, 3,000 steps):
#                                           1e-5 68.8, 1e-4 91.0, 3e-4 89.8, 1e-3 73.8 (RESULTS.md)
# Kept: its optimizer (constant lr, weight decay 1e-4), VAE (latent 32, KL weight 10), 4 encoder
# layers, 1 decoder layer, dropout 0.1. ACT predicts the chunk in one pass: NFE 1.
name: lerobot_act
method: act
task_signal: onehot       # onehot: the task's one-hot appended to environment_state (dfx's adaptation) | none
eval_nfe: [1]
lr: 1.0e-4                # LeRobot's default: 1e-5 (see above)
min_lr: ${.lr}            # = lr: constant, as LeRobot's ACT preset (no scheduler)
warmup_steps: 0
betas: [0.9, 0.999]
weight_decay: 1.0e-4
lerobot:                  # ACTConfig fields (LeRobot's names)
  dim_model: 128
  n_heads: 4
  dim_feedforward: 1024
