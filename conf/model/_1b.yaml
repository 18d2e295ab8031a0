# Paper scale (scaling study, SPEC §8). Sizes are set below.
depth: 22
dim: 512
heads: 8
default_shared_layers: 2
encoder: {dim: 512, layers: 2, heads: 8, state_tokens: 2}
lr: 1.0e-5
min_lr: 1.0e-6
warmup_steps: 1000
