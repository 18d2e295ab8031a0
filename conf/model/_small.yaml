# CPU preset of the default run. lr is ours (the paper's 1e-5 is for 80K GPU steps).
dim: 128
depth: 4
heads: 4
default_shared_layers: 1
encoder: {dim: 128, layers: 2, heads: 4, state_tokens: 2}
repeats: 2
lr: 5.0e-4
min_lr: 1.0e-5
warmup_steps: 100
scale: small  # df_small and fm_small are this scale's two methods (the bench builds one from the other)
