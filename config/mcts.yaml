# Stage 1's Monte Carlo tree search (paper Sec. III-B, Algorithm 1); skypilot.planners.mcts.
# Every constant of the search lives here; `skypilot plan --planner mcts`, `skypilot collect`
# and `skypilot bench table1` (mcts rows) read this file.
search:
  rollouts: 8               # N_r: rollouts per search (quality tests and collect use this, not time)
  max_depth: 3              # a node at this depth is terminal (root = depth 0, A1 answers = depth 1)
  root_children: 3          # A1 proposals (children of the root x); each is made on a root visit
  children_per_node: 2      # progressive widening: a node gets a new child while it has fewer
  max_nodes: 64             # hard cap on tree size (backend calls for A1-A3)
  time_budget_s: null       # wall-clock cap per search; null = none (collect / tests: fixed effort)
  dedupe: true              # an answer repeating a trajectory in the tree: its score, no A4 call, terminal
uct:
  w: 1.0                    # omega: exploration weight in Q(s) + w sqrt((ln N(parent) + 1) / (N(s) + eps))
  eps: 1.0e-3               # keeps an unvisited child's bonus finite (and largest)
backprop:
  alpha: 0.5                # a in Q^(s) = (1 - a) Q(s) + a max_children Q^(s')
  base: reward              # Q(s) on the right: the node's own reward (reward) or its last estimate (estimate)
reward:                     # Q(s) = c1 CR - c2 DR + c3 E(s, I) for valid s, else 0
  c1: 1.0
  c2: 2.0
  c3: 1.0
actions:                    # action probabilities at a valid non-root node (A1 only at the root,
  A2: 0.15                  # A2 always at a node that breaks a hard constraint or did not parse)
  A3: 0.85
evaluate:
  compliance_from: model    # E from the A4 answer's SCORE (the paper) or computed (skypilot.compliance)
  evaluate_invalid: false   # invalid nodes score 0 anyway: no A4 call for them
  a4: backend               # who answers A4: backend (a model call, the paper) or local (computed E and
                            # stopping rule, no call: about 45 % fewer calls per episode with a model)
generation:                 # decoding settings sent with every call (the seed is per node)
  max_new_tokens: 512
  temperature: 0.7
  top_p: 0.8
  top_k: 20
proposer:                   # skypilot.planners.proposer operators (ignored by model backends)
  a1_operators: {grounded: 0.4, mission: 0.3, lawnmower: 0.15, greedy: 0.15}
  a1_kicks: [0, 2, 10, 50]
  a1_restarts: [1, 2, 4]
  a1_error_rate: 0.2        # A1 answers with one model-like mistake (no-fly ignored, corner cut)
  a2_regenerate_share: 0.3
  a3_tries: 8
