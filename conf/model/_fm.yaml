# Flow-matching baseline defaults (SPEC §6), shared by every fm_* preset.
method: fm
repeats: 8
time_s: 0.999
mlp_ratio: 4.0
interleave: true
eval_nfe: [10, 4, 2, 1]          # NFE settings the closed-loop evaluation runs
betas: [0.9, 0.95]       # AdamW (SPEC §4.6); optim.* reads them, so a preset can carry its own
weight_decay: 1.0e-8
