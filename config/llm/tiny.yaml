# Shape of the tiny Qwen3-architecture model (skypilot.llm.tiny): tests and `skypilot train --config tiny`.
# Qwen3-4B for comparison: hidden 2560, intermediate 9728, 36 layers, 32 / 8 heads, head_dim 128.
model:
  hidden_size: 64
  intermediate_size: 128
  num_hidden_layers: 2
  num_attention_heads: 4
  num_key_value_heads: 2
  head_dim: 16
  max_position_embeddings: 4096   # a 20 x 20 A1 prompt is about 1,000 domain tokens
  rope_theta: 1000000.0
  rms_norm_eps: 1.0e-6
  tie_word_embeddings: true
