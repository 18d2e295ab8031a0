# CPU scale for tests and smoke runs.
dim: 64
depth: 2
heads: 4
default_shared_layers: 1
encoder: {dim: 64, layers: 1, heads: 4, state_tokens: 2}
repeats: 2
lr: 1.0e-3
min_lr: 1.0e-5
warmup_steps: 20
scale: tiny  # df_tiny and fm_tiny are this scale's two methods (the bench builds one from the other)
