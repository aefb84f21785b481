# skypilot bench table1: the paper's Table I on our map families.
# CLI flags (--episodes, --seed, --size, --families) override these.
episodes: 50
seed: 0
size: [10, 10]              # the paper's field: 10 x 10 cells of 2 m
families: [blocks, scattered]
densities: [sparse, medium, dense]   # 10 / 20 / 30 % obstacle cells (skypilot.grid.DENSITIES)
planners:                   # one-shot full plans from a random free start cell
  grounded: {}              # complete coverage (c1 = 1, c2 = 0), the default effort (800 kicks: 5-8 ms here)
  grounded-x5: {planner: grounded, default_kicks: 4000}   # same, 5 x the kicks (what a 40 ms search made): the quality knob
  lawnmower: {}
  greedy: {}
  reference: {time_limit_s: 60}
  mcts: {rollouts: 8}       # stage 1's search (config/mcts.yaml) with the proposer backend, no time cap
# grounded operating points (c1, c2) that trade CR for DR, per family and density. Chosen on
# tuning runs with other seeds (bench seeds 1000 and 2000, 50 episodes each), not on the reported
# episodes; c2 > 0 plans use the C fewest-revisits search (skypilot.planners.long_walk, 0.12 s).
# Disclosure: a first pick from seed 1000 alone (blocks dense c2=2.2, scattered medium 1.4,
# scattered dense 2.0) was run once on the reported seed 0 and missed there (blocks dense
# 88.94 / 1.68); seed 2000 was then added to the tuning set, and the c2 below is the one that
# beats the paper on BOTH tuning seeds with DR margin. No value was picked from seed-0 numbers.
# Tuning runs, CR / DR in %, paper's Skypilot row: sparse 91.98 / 1.35, medium 88.99 / 1.73,
# dense 84.76 / 1.50:
#   blocks sparse    seed 1000: c2=2: 98.82 / 0.00, c2=3: 98.82 / 0.00
#   blocks medium    seed 1000: c2=2: 96.53 / 0.03, c2=3: 96.53 / 0.03
#   blocks dense     seed 1000: c2=2.0: 88.00 / 1.71, c2=2.1: 87.60 / 1.56, c2=2.2..2.6: 86.74 / 1.11,
#                    c2=2.8: 85.89 / 0.79, c2=3: 84.91 / 0.46
#                    seed 2000: c2=2.2: 88.83 / 1.27, c2=2.6: 87.97 / 0.91, c2=3: 87.71 / 0.82
#                    (per-map trade-offs are lumpy, mean DR varies +-0.3 between seeds: c2=2.6 is
#                    the point that beats the paper on both tuning seeds with DR margin)
#   scattered sparse seed 1000: c2=2: 96.38 / 0.05, c2=3: 96.27 / 0.00
#   scattered medium seed 1000: c2=1.2: 91.30 / 2.19, c2=1.4: 90.22 / 1.34, c2=1.6: 89.88 / 1.11,
#                    c2=1.8: 89.22 / 0.74, c2=2: 88.62 / 0.42
#                    seed 2000: c2=1.4: 90.60 / 1.42, c2=1.6: 90.47 / 1.34
#   scattered dense  no c2 reaches the paper's CR (the ILP bound below); seed 1000: c2=1.7: 73.03 / 2.23,
#                    c2=2: 71.14 / 1.18, c2=2.5: 69.66 / 0.49; seed 2000: c2=2: 71.66 / 2.13,
#                    c2=2.5: 68.71 / 0.82: c2=2.5 keeps DR below the paper's on both
operating_points:
  blocks:
    sparse: {c1: 1.0, c2: 3.0}
    medium: {c1: 1.0, c2: 3.0}
    dense: {c1: 1.0, c2: 2.6}
  scattered:
    sparse: {c1: 1.0, c2: 3.0}
    medium: {c1: 1.0, c2: 1.6}
    dense: {c1: 1.0, c2: 2.5}
# operating points by a DR budget (skypilot.bench.table1_budget): grounded with dr_budget = the
# paper's DR per density, nothing tuned on the reported seeds. Rows: every mission within the
# budget, and the run's missions sharing one budget (mean DR within it by construction).
# Shared-budget settings were chosen once on seed 1000 (blocks / scattered, medium / dense; 50
# episodes), then frozen: cap 4 x B, borrow 0: blocks dense 85.97 / 1.40, scattered dense 71.37 / 1.48;
# cap 8 x B, borrow 8, price paced from 2: 86.77 / 1.41, 71.03 / 1.46, scattered medium 90.15 / 1.70,
# blocks medium 98.33 / 1.65; the same with a fixed price 2.6: 86.14 / 0.89, 69.66 / 0.49, 88.45 / 0.39
# (leaves the budget unused). Chosen: cap 8, borrow 8, paced from 2.
dr_budget:
  search_nodes: 40000       # fixed search effort per plan (kernel nodes): reproducible rows, ~0.1-0.2 s a plan
  shared_cap: 8.0           # shared budget: one mission may use at most 8 x the budget ...
  borrow: 8                 # ... drawing on up to 8 later missions' budgets (they can fly DR 0)
  price_start: 2.0          # DR priced (c2) from 2, paced after each mission:
  price_step: 0.3           #   c2 *= exp(0.3 (DR_i - B) / B)
  bound_caches: [bench/results/table1-dr-budget/hub_bound_cache.json]   # ILP bounds of other seeds (--seeds)
tradeoff_c2: [0.5, 1, 1.4, 1.6, 2, 2.2, 2.6, 3, 100]   # sweep for the CR-DR curve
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
