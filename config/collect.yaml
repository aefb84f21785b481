# skypilot collect: stage 1's training set (MCTS episodes -> JSONL). CLI flags override these.
seed: 0                     # collection seed: episode i of seed S is always the same episode
size: [10, 10]              # the paper's field
families: [blocks, scattered]
densities: [sparse, medium, dense]
plain_share: 0.2            # episodes with no instruction (plain complete coverage)
mid_mission_share: 0.5      # episodes that start mid-mission (cells visited, drone elsewhere)
mid_mission_flown: [0.1, 0.7]   # share of a first plan already flown in those episodes
mcts_config: config/mcts.yaml
mcts:                       # overrides of config/mcts.yaml for collection (effort per episode)
  rollouts: 8
backend: proposer           # proposer | openai | transformers (model backends: skypilot.llm.make_backend)
backend_options: {}         # e.g. {base_url: http://localhost:8000/v1, model: gpt-4o}
cache: true                 # model backends: on-disk answer cache under OUT/cache (reruns make no calls)
