# From-scratch training of the small model in the explicit-state format (skypilot.llm.ego): the
# decoder injects what the drone sees after each move. Otherwise the settings of tiny.yaml.
# A randomly initialised 1.8 M-parameter model learns nothing at the paper's fine-tuning lr 1e-5 in
# an hour: from scratch it needs a pre-training-like lr with a short warm-up, bigger batches
# (better use of the cores) and no gradient checkpointing (nothing to save at this size).
lr: 2.0e-3
weight_decay: 0.01
betas: [0.9, 0.98]
scheduler: cosine
warmup_ratio: 0.03
min_lr_ratio: 0.05
micro_batch: 16
grad_accum: 1
group_by_length: true   # less padding: answers run from 1 to ~90 moves
epochs: 1.0
answer_format: ego-diag   # explicit state: observation tokens after every move (skypilot.llm.ego)
precision: fp32          # bf16 autocast on CPU is slower than fp32 here
gradient_checkpointing: false
shard: auto
max_grad_norm: 1.0
save_every: 100
log_every: 5
# Qwen3Config fields; vocab, special-token ids and context come from the domain tokenizer.
model_shape:
  hidden_size: 192
  intermediate_size: 576
  num_hidden_layers: 4
  num_attention_heads: 4
  num_key_value_heads: 2
  head_dim: 48
  max_position_embeddings: 2048
  rope_theta: 10000.0
  rms_norm_eps: 1.0e-6
  tie_word_embeddings: true
