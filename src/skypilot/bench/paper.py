"""Numbers from the Skypilot paper (Table I and the ablation), mean and std over 50 episodes,
in percent; latency in seconds. Kept verbatim so the report can put them beside ours."""

from __future__ import annotations

DENSITY_ORDER = ("sparse", "medium", "dense")

# model -> density -> (CR mean, CR std, DR mean, DR std, CSI mean, CSI std)
TABLE1: dict[str, dict[str, tuple[float, float, float, float, float, float]]] = {
    "Gemma-7B-it": {"sparse": (60.84, 26.54, 4.77, 11.36, 51.10, 22.30), "medium": (55.11, 26.05, 6.63, 13.83, 39.68, 18.76), "dense": (54.23, 20.21, 3.47, 8.68, 29.28, 10.91)},
    "Phi-3-mini-4B": {"sparse": (71.68, 22.74, 7.16, 11.03, 35.84, 11.37), "medium": (62.82, 18.89, 6.07, 10.37, 25.13, 7.56), "dense": (61.81, 25.44, 7.97, 10.96, 28.43, 11.70)},
    "Mistral-7B-Instr.": {"sparse": (64.33, 21.56, 5.90, 13.75, 37.31, 12.51), "medium": (61.13, 21.88, 6.17, 15.12, 24.45, 8.75), "dense": (56.81, 22.68, 4.14, 7.26, 23.86, 9.53)},
    "Llama-3-8B-Instr.": {"sparse": (75.88, 19.47, 8.07, 14.04, 31.87, 8.18), "medium": (71.75, 17.07, 9.55, 12.85, 38.75, 9.22), "dense": (69.68, 18.30, 8.52, 16.32, 27.87, 7.32)},
    "Qwen3-Emb-8B": {"sparse": (82.06, 21.81, 1.85, 4.83, 57.44, 15.27), "medium": (79.02, 21.36, 1.72, 4.98, 61.63, 16.66), "dense": (75.83, 24.88, 1.69, 5.57, 53.08, 17.42)},
    "Qwen3-Emb-4B": {"sparse": (74.19, 26.37, 4.40, 10.51, 46.00, 16.35), "medium": (73.72, 24.73, 4.13, 8.81, 54.55, 18.30), "dense": (71.30, 24.73, 2.17, 6.30, 38.50, 13.35)},
    "GPT-4o": {"sparse": (84.44, 17.82, 4.38, 12.72, 50.66, 10.69), "medium": (84.07, 17.48, 1.77, 6.39, 35.31, 7.34), "dense": (79.50, 14.71, 6.04, 13.05, 20.67, 3.82)},
    "Skypilot (paper)": {"sparse": (91.98, 13.51, 1.35, 6.05, 84.62, 12.43), "medium": (88.99, 14.36, 1.73, 8.01, 71.19, 11.49), "dense": (84.76, 19.70, 1.50, 5.88, 59.33, 13.79)},
}
SKYPILOT = "Skypilot (paper)"
SKYPILOT_LATENCY_S = 4.37  # fine-tuned Qwen3-4B, per plan
# ablation (dense only): Qwen3-4B + MCTS
MCTS_DENSE = {"cr": 93.82, "dr": 0.31, "csi": 92.00, "latency_s": 20.26}
