"""Stage 2 of the paper: supervised fine-tuning of a causal LM on the stage-1 samples.

Modules: ``config`` (settings, the paper's defaults), ``data`` (JSONL -> tokens, loss mask on
the answer), ``batches`` (the seeded step plan), ``model`` (load / build / LoRA), ``memory``
(per-device estimate and fit check), ``distributed`` (torchrun + FSDP2), ``loop`` (the
training loop, checkpoints, resume), ``log`` (CSV / JSON / PNG) and ``teacher_data`` (a
stage-1 set from the planners). Nothing here imports torch at package import time.
"""
