# `python -m dfx.bench model=df_small [ckpt=...] [out=DIR]`: DF@2 vs the baseline at NFE 10/4/2.
# `python -m dfx.bench mode=train model=df_small [trainer.precision=bf16-mixed]`: training step time,
#   dfx's Lightning loop next to a bare PyTorch loop (same policy, optimizer, batches).
# `python -m dfx.bench mode=passes model=df_small [batch_sizes=[1,50]]`: one DF discrete pass, one DF
#   continuous pass and one baseline step at each batch size.
# `python -m dfx.bench mode=calls [models=[...]] [out=results/bench]`: whole-chunk calls at batch 1 of each
#   model at each NFE it evaluates, interleaved (the few-step field's latency column, calls.json).
# `python -m dfx.bench mode=pixels [calls=30]`: a 64×64 frame against a simulator step; df_small against
#   df_small_pixels (training step, policy call, rollout). `mode=aloha_step`: dfx's ALOHA step against gym-aloha's.
#   `mode=libero_step`: a LIBERO step and reset through LeRobot's env (cameras) against dfx's without cameras.
defaults:
  - train
  - _self_
mode: latency         # latency (inference, batch 1) | train (training step throughput) | passes (one pass of each kind) | calls | pixels | aloha_step | libero_step
models: [df_small, fm_small, regression, mip, shortcut, meanflow]  # mode=calls: the presets timed
calls_nfe: {df_small: [2, 1, 3, 5], df_small_pixels: [2, 1]}  # mode=calls: a model's NFE settings where not its eval_nfe (DF@1, the tables' extra_eval; DF@3, DF@5: df_steps)
train_steps: 40       # mode=train: steps per timed block
train_rounds: 3       # mode=train: Lightning and bare blocks, alternating
train_skip: 5         # mode=train: warm-up steps dropped at the start of each block
ckpt: null            # DF checkpoint (null = random weights: latency does not depend on them)
baseline_ckpt: null   # baseline checkpoint (null = random weights)
nfe: [10, 4, 2]       # baseline NFE settings
pixel_train_steps: 12 # mode=pixels: timed training steps per model
pixel_batch: 64       # mode=pixels: their batch
pixel_episodes: 5     # mode=pixels: rollout episodes per model (one batch)
pixel_max_steps: 500  # mode=pixels: their step limit (reach-v3's)
calls: 100            # timed calls per row (after warm-up), interleaved across rows
warmup: 10
batch_sizes: [1, 50]  # mode=passes: a robot's batch and the evaluator's
device: auto          # auto = cuda if available, else cpu
compile: false        # add a +compile row (torch.compile)
bf16: false           # CUDA: add a +bf16 row (autocast)
cuda_graphs: false    # CUDA: add a +bf16+cuda_graphs row
context: encoder      # encoder = dfx's observation encoder; random = a VLM-sized random context
context_tokens: 300   # with context=random
context_dim: 2048     # with context=random (Qwen2.5-VL-3B hidden width)
profile: false        # print a per-operator profile of DF@2 and FM@2
out: null             # null = outputs/bench/<model>
