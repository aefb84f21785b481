"""Stage 1's data: seeded episodes, MCTS over LLM actions, the JSONL training set (``skypilot collect``)."""
