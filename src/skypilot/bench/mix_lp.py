"""The mixing programme behind the DR-budget bounds (``skypilot bench revisit-front``, ``skypilot bench dr-bound``):
the highest mean CR over a run's maps at mean DR <= a limit, each map taking a convex mix of its
options (one option per walk or bound: its CR and DR). An LP: a relaxation of choosing one option
per map, so its value bounds that choice from above."""

from __future__ import annotations

import numpy as np
from scipy.optimize import linprog


def mix_lp(options: list[tuple[int, float, float]], maps: int, limit: float) -> tuple[float, float, list[float]]:
    """``options``: (map index, CR, DR) for maps 0 .. ``maps`` - 1. Returns the mean CR, the dual price
    of the DR row (d mean CR / d limit) and each option's weight; RuntimeError if the programme fails
    (no mix within the limit)."""
    a_eq = np.zeros((maps, len(options)))
    for j, (i, _cr, _dr) in enumerate(options):
        a_eq[i, j] = 1.0
    lp = linprog(-np.array([o[1] for o in options]) / maps, A_ub=np.array([[o[2] / maps for o in options]]), b_ub=[limit],
                 A_eq=a_eq, b_eq=np.ones(maps), bounds=(0, None), method="highs")
    if lp.status != 0:
        raise RuntimeError(f"mix_lp: the programme failed ({lp.message})")
    return float(-lp.fun), float(-lp.ineqlin.marginals[0]), [float(w) for w in lp.x]
