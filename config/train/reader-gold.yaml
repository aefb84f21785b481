# The instruction reader, second stage (issue 22): the synthetic-corpus adapter (config/train/reader.yaml)
# trained on, with the ~2,900 instructions independent writers wrote (dev.yaml, heldout.yaml ..
# heldout14.yaml through skypilot.bench.reader_gold) plus fresh synthetic samples.
# heldout15 / heldout16 are kept out as the validation sets. `make reader-model`.
lr: 3.0e-4
weight_decay: 0.0
scheduler: cosine
warmup_ratio: 0.03
min_lr_ratio: 0.1
micro_batch: 16
grad_accum: 1
group_by_length: true
epochs: 1.0
precision: fp32
gradient_checkpointing: false
shard: none
max_seq_len: 320
save_every: 10
log_every: 2
lora: true
lora_settings:
  r: 16
  alpha: 32
  dropout: 0.0
  layers_to_transform: [18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29]
  init_from: models/instruction-reader/adapter
