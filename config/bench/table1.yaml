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
# grounded operating points (c1, c2) that trade CR for DR, per family and density. Chosen on a
# tuning run with another seed (bench seed 1000, 20-30 episodes), not on the reported episodes.
# Tuning run (seed 1000), CR / DR in %, paper's Skypilot row: sparse 91.98 / 1.35,
# medium 88.99 / 1.73, dense 84.76 / 1.50:
#   blocks sparse    c2=3: 99.1 / 0.1 (any c2 in 1..3 beats the paper)
#   blocks medium    c2=3: 97.2 / 0.44
#   blocks dense     50 episodes, quiet machine: c2=1.5: 87.7 / 2.65, c2=1.7: 85.8 / 1.40,
#                    c2=1.85: 85.7 / 1.37 (20-30 episodes on a loaded machine: c2=1.7 84.1 / 1.60)
#   scattered sparse c2=3: 95.3 / 0.00
#   scattered medium 30 episodes (loaded): c2=1.15: 89.8 / 2.29, c2=1.2: 89.2 / 1.41, c2=1.3: 88.4 / 0.99;
#                    50 episodes (quiet): c2=1.1: 89.9 / 2.34, c2=1.2: 88.5 / 1.13, c2=1.3: 88.1 / 0.92 (borderline)
#   scattered dense  no c2: the ILP bound (hub_bound below) proves the paper's CR at its DR
#                    impossible on these maps; c2=2.5 is the revisit-free end of the curve
operating_points:
  blocks:
    sparse: {c1: 1.0, c2: 3.0}
    medium: {c1: 1.0, c2: 3.0}
    dense: {c1: 1.0, c2: 1.85}
  scattered:
    sparse: {c1: 1.0, c2: 3.0}
    medium: {c1: 1.0, c2: 1.2}
    dense: {c1: 1.0, c2: 2.5}
tradeoff_c2: [0.5, 1, 1.2, 1.5, 1.7, 1.85, 2, 3, 100]   # sweep for the CR-DR curve
hub_bound:                  # ILP upper bound on CR at the paper's DR (skypilot.planners.hub_bound)
  cells: [[blocks, dense], [scattered, medium], [scattered, dense]]   # where no operating point beats the paper
  max_hubs: 2               # bounds for k = 0, 1, 2 distinct revisited cells per map
  time_limit_s: 5           # per ILP; on the limit the HiGHS dual bound (still an upper bound) is used
  strict_start: false       # the cached run used the looser relaxation (walk ends anywhere; still an upper bound)
  cache: bench/results/table1-seed0/hub_bound_cache.json   # per-map results (reruns reuse them)
  seed: 0                   # only for the reported bench seed (other seeds skip the section)
receding_horizon:           # plan, fly one cell, replan: latency of warm replans
  episodes: 10
  horizon: 1
latency_growth:
  sizes: [10, 16, 24, 32, 48, 64]
  episodes: 3
  family: blocks
  density: medium
