# Flow-matching baseline defaults (SPEC §6), shared by every fm_* preset.
method: fm
repeats: 8
time_s: 0.999
mlp_ratio: 4.0
interleave: true
eval_nfe: [10, 4, 2, 1]          # NFE settings the closed-loop evaluation runs
