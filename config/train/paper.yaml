# The paper's stage 2 (Sec. III-C): full-parameter SFT of Qwen3-4B.
# AdamW lr 1e-5, cosine with 10 % warm-up, bf16, effective batch 2 by gradient accumulation,
# ZeRO-3 over 4 GPUs (here: FSDP full sharding under torchrun, or DeepSpeed with zero3.json).
# Global batch = micro_batch x grad_accum x world = 1 x 2 x 4 = 8 on 4 GPUs (the paper's "2" can
# only be per device). Epochs are not stated in the paper: 3 (LLaMA-Factory's default).
lr: 1.0e-5
weight_decay: 0.0
scheduler: cosine
warmup_ratio: 0.1
micro_batch: 1
grad_accum: 2
epochs: 3.0
precision: auto          # bf16 on a GPU that has it, fp32 elsewhere
gradient_checkpointing: true
shard: auto              # FSDP full sharding (ZeRO-3's equivalent) when world > 1
max_grad_norm: 1.0
save_every: 500
log_every: 10
