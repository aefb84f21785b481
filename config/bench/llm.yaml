# skypilot bench llm: the paper's ablation (Fig. 6) in our terms, on the Table I maps
# (same episode seeds as `skypilot bench table1`). CLI flags override these.
episodes: 50                # per family and density
seed: 0
size: [10, 10]
families: [blocks, scattered]
densities: [sparse, medium, dense]
model: models/skypilot-tiny # the trained model (`make model`); the untrained row is the same shape, random weights
lora_model: null            # optional: a LoRA-tuned directory (merged weights) for the paper's LoRA row
untrained_seed: 0           # torch seed of the untrained model's weights
moves_per_cell: 3.0         # move limit per plan = this x the cells to cover (the llm planner's default)
revisit_penalty: 2.0        # the "trained, revisit penalty" row: logit penalty on moves into covered cells
threads: 1                  # torch threads while generating (see skypilot.llm.decode.torch_threads)
mcts_episodes: 5            # per family and density for the trained + MCTS row (8 rollouts ~ 10 generations a plan)
mcts_rollouts: 8
mcts_temperature: 0.7       # sampling of the model's proposals inside the search (Qwen3 non-thinking default)
reference_cache: bench/results/table1-seed0/reference_cache.json   # proved minimum walks (bench table1)
costs:                      # per-token costs of the decoder, on a fresh model of the issue's size
  maps: 20                  # 10 x 10 blocks / medium maps
  moves: 90                 # a whole 10 x 10 plan is about 90 moves
  shape: {hidden_size: 256, intermediate_size: 1024, num_hidden_layers: 4, num_attention_heads: 4,
          num_key_value_heads: 2, head_dim: 64, max_position_embeddings: 4096}
