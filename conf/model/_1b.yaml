# Paper scale (scaling study, SPEC §8): ~1.0B total: a ~0.75B Qwen2.5-VL-architecture VLM (Qwen3-0.6B-like text model, 32 layers, 24-layer ViT) + the action expert.
# The VLM is built from `encoder.vlm.config` with random weights unless `encoder.vlm.path` points at a
# local Hugging Face checkpoint (then its own config and processor are used), e.g.
#   model.encoder.vlm.path=/models/Qwen2.5-VL-3B-Instruct
dim: 512
depth: 22
heads: 8
default_shared_layers: 2
encoder:
  type: vlm
  dim: ${model.dim}               # context width the DiT reads (VLM hidden → LayerNorm + Linear)
  image_keys: [observation.image]
  min_pixels: 50176               # 224 × 224
  max_pixels: 50176
  freeze: false                   # the paper trains VLM and expert with the same lr
  vlm:
    path: null
    config:
      tie_word_embeddings: true   # Qwen ties the LM head to the embeddings
      text_config: {hidden_size: 1024, intermediate_size: 3072, num_hidden_layers: 32, num_attention_heads: 8, num_key_value_heads: 4, vocab_size: 151936, tie_word_embeddings: true}
      vision_config: {depth: 24, hidden_size: 768, intermediate_size: 3072, num_heads: 12, out_hidden_size: 1024}
repeats: 8
lr: 1.0e-5
min_lr: 1.0e-6
warmup_steps: 1000
scale: 1b  # df_1b and fm_1b are this scale's two methods (the bench builds one from the other)
