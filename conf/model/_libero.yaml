# The paper's LIBERO action expert (SPEC §8): L = 24 per path (2 shared), d = 1024, H = 8.
# Its context is 2048 wide, as the VLM hidden states it reads; `make bench-gpu` times it with a
# random VLM-sized context. The encoder here is dfx's small one (1 layer, 2048 wide).
dim: 1024
depth: 24
heads: 16
default_shared_layers: 2
encoder: {dim: 2048, layers: 1, heads: 16, state_tokens: 2}
repeats: 8
lr: 1.0e-5
min_lr: 1.0e-6
warmup_steps: 1000
scale: libero  # df_libero and fm_libero are this scale's two methods (the bench builds one from the other)
