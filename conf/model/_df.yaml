# Discrete Forcing defaults (SPEC §4), shared by every df_* preset.
method: df
repeats: 8             # R copies per sample, half per phase (release: 8)
w_vis: 0.0             # CE weight on visible tokens (paper 0, release 0.1)
lambda_1step: 0.5
lambda_disc: 0.1
p_1step: 1.0           # fraction of continuous copies with the one-step loss (paper: all, release: 0.6)
time_s: 0.999
num_bins: 255
mlp_ratio: 4.0
interleave: true
eval_nfe: [2]          # NFE settings the closed-loop evaluation runs
betas: [0.9, 0.95]       # AdamW (SPEC §4.6); optim.* reads them, so a preset can carry its own
weight_decay: 1.0e-8
