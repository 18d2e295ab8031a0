# Largest CPU scale (scaling sweeps).
dim: 256
depth: 6
heads: 8
default_shared_layers: 1
encoder: {dim: 128, layers: 2, heads: 4, state_tokens: 2}
repeats: 2
lr: 3.0e-4
min_lr: 1.0e-5
warmup_steps: 200
scale: base  # df_base and fm_base are this scale's two methods (the bench builds one from the other)
