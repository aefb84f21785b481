"""The ablation's row names and the paper's dense-map ablation figures (``skypilot bench llm``)."""

PAPER_DENSE = {  # the paper's ablation (Sec. V-D, dense maps): CR, DR, CSI (%), latency (s)
    "Qwen3-4B+CoT (paper)": {"cr": 64.32},
    "Qwen3-4B-LoRA (paper)": {"cr": 71.30},
    "Qwen3-4B+MCTS (paper)": {"cr": 93.82, "dr": 0.31, "csi": 92.00, "latency_s": 20.26},
    "Skypilot (paper)": {"cr": 84.76, "dr": 1.50, "csi": 59.33, "latency_s": 4.37},
}
ROWS = ("untrained, no mask", "untrained", "trained, no mask", "trained", "trained, best of 8", "trained, revisit penalty",
        "llm planner",
        "trained + MCTS", "lora", "grounded", "greedy")
