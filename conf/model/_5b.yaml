# Paper scale (scaling study, SPEC §8): ~5.5B total: a ~4.7B Qwen2.5-VL-architecture VLM (Qwen3-4B-like text model, 38 layers, the Qwen2.5-VL ViT) + the action expert.
# The VLM is built from `encoder.vlm.config` with random weights unless `encoder.vlm.path` points at a
# local Hugging Face checkpoint (then its own config and processor are used), e.g.
#   model.encoder.vlm.path=/models/Qwen2.5-VL-3B-Instruct
dim: 1024
depth: 28
heads: 16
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
      text_config: {hidden_size: 2560, intermediate_size: 9728, num_hidden_layers: 38, num_attention_heads: 20, num_key_value_heads: 4, vocab_size: 151936, tie_word_embeddings: true}
      vision_config: {depth: 32, hidden_size: 1280, intermediate_size: 3420, num_heads: 16, out_hidden_size: 2560}
repeats: 8
lr: 1.0e-5
min_lr: 1.0e-6
warmup_steps: 1000
scale: 5b  # df_5b and fm_5b are this scale's two methods (the bench builds one from the other)
