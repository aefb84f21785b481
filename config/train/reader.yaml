# The instruction reader (issue 22): LoRA on the top 12 of SmolLM2-135M-Instruct's 30 layers,
# trained on this CPU from the compositional corpus (skypilot.instruction.reader_corpus) with short
# sequences (prompt = the instruction only, answer = the region language, ~50 tokens a sample).
# Backward stops at layer 18, so a step costs about 60 % of a full-model step. `make reader-model`.
lr: 3.0e-4
weight_decay: 0.0
scheduler: cosine
warmup_ratio: 0.05
min_lr_ratio: 0.1
micro_batch: 16
grad_accum: 1
group_by_length: true
epochs: 1.0
precision: fp32
gradient_checkpointing: false
shard: none
max_seq_len: 160
save_every: 20
log_every: 5
lora: true
lora_settings:
  r: 16
  alpha: 32
  dropout: 0.0
  layers_to_transform: [18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29]
