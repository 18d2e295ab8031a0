# Tiny VLM preset for tests and smoke runs: a randomly initialised Qwen2.5-VL of a few thousand
# parameters reading one 28×28 camera, in front of the df_tiny/fm_tiny action expert.
dim: 64
depth: 2
heads: 4
default_shared_layers: 1
encoder:
  type: vlm
  dim: ${model.dim}
  image_keys: [observation.image]
  min_pixels: 784                 # 28 × 28: one merged vision token per image
  max_pixels: 3136
  freeze: false
  vlm:
    path: null
    config:
      text_config: {hidden_size: 32, intermediate_size: 64, num_hidden_layers: 2, num_attention_heads: 4,
                    num_key_value_heads: 2, vocab_size: 512, rope_scaling: {type: mrope, mrope_section: [1, 1, 2]}}
      vision_config: {depth: 1, hidden_size: 32, intermediate_size: 64, num_heads: 2, out_hidden_size: 32,
                      patch_size: 14, spatial_merge_size: 2, temporal_patch_size: 2, fullatt_block_indexes: [0],
                      window_size: 56}
repeats: 2
lr: 1.0e-3
min_lr: 1.0e-5
warmup_steps: 20
scale: tiny_vlm  # df_tiny_vlm and fm_tiny_vlm are this scale's two methods (the bench builds one from the other)
