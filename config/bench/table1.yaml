# skypilot bench table1: the paper's Table I on our map families.
# CLI flags (--episodes, --seed, --size, --families) override these.
episodes: 50
seed: 0
size: [10, 10]              # the paper's field: 10 x 10 cells of 2 m
families: [blocks, scattered]
densities: [sparse, medium, dense]   # 10 / 20 / 30 % obstacle cells (skypilot.grid.DENSITIES)
planners:                   # one-shot full plans from a random free start cell
  grounded: {}              # complete coverage (c1 = 1, c2 = 0)
  lawnmower: {}
  greedy: {}
  reference: {time_limit_s: 60}
# grounded operating points (c1, c2) that trade CR for DR, one per density. Chosen on a tuning
# run with another seed (bench seed 1000), not on the reported episodes.
operating_points:
  sparse: {c1: 1.0, c2: 8.0}
  medium: {c1: 1.0, c2: 8.0}
  dense: {c1: 1.0, c2: 8.0}
tradeoff_c2: [0.5, 1, 2, 3, 4, 6, 8, 12, 16, 32, 100]   # sweep for the CR-DR curve
receding_horizon:           # plan, fly one cell, replan: latency of warm replans
  episodes: 10
  horizon: 1
latency_growth:
  sizes: [10, 16, 24, 32, 48, 64]
  episodes: 3
  family: blocks
  density: medium
