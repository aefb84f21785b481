# skypilot bench table1: the paper's Table I on our map families.
# CLI flags (--episodes, --seed, --size, --families) override these.
episodes: 50
seed: 0
size: [10, 10]              # the paper's field: 10 x 10 cells of 2 m
families: [blocks, scattered]
densities: [sparse, medium, dense]   # 10 / 20 / 30 % obstacle cells (skypilot.grid.DENSITIES)
planners:                   # one-shot full plans from a random free start cell
  grounded: {}              # complete coverage (c1 = 1, c2 = 0), default 8 ms search budget
  grounded-40ms: {planner: grounded, time_budget_s: 0.04}   # same, longer search: the quality knob
  lawnmower: {}
  greedy: {}
  reference: {time_limit_s: 60}
# grounded operating points (c1, c2) that trade CR for DR, one per density. Chosen on a tuning
# run with another seed (bench seed 1000), not on the reported episodes.
# Tuning run (bench seed 1000, 20 episodes; not the reported episodes), CR / DR in %:
#   sparse c2=3: blocks 96.3 / 0.61, scattered 93.7 / 0.00   -> beats the paper (91.98 / 1.35)
#   medium c2=3: blocks 94.5 / 1.45 -> beats 88.99 / 1.73; scattered tops out at 85.6 % CR
#   dense: no c2 beats 84.76 / 1.50 (best blocks point 79.3 / 1.57 at c2=2.5); the trade-off
#   table in table.md shows the whole curve.
operating_points:
  sparse: {c1: 1.0, c2: 3.0}
  medium: {c1: 1.0, c2: 3.0}
  dense: {c1: 1.0, c2: 2.5}
tradeoff_c2: [0.5, 1, 1.5, 2, 2.5, 3, 4, 6, 100]   # sweep for the CR-DR curve
receding_horizon:           # plan, fly one cell, replan: latency of warm replans
  episodes: 10
  horizon: 1
latency_growth:
  sizes: [10, 16, 24, 32, 48, 64]
  episodes: 3
  family: blocks
  density: medium
