"""Balancing the split by the walks' lengths: move border cells from the longest walk's part to a
neighbour's, replan both, keep the move when the longest of the two is shorter than before.

Cell counts are a poor proxy for walk length (a part full of dead ends or split by obstacles
needs far more moves than cells), so every step is judged by the planned walks themselves. The
number of cells moved is the time gap between the two walks over two, in the longest part's
cells a second; when a move does not pay, half as many are tried, then a quarter, then the
next neighbour. The loop ends when no neighbour of the longest walk can take work from it, or
after ``rounds`` accepted or refused steps (a count, so the result does not depend on the clock).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from skypilot.fleet.partition import border_cells, neighbours_of, part_mask
from skypilot.fleet.task import FleetTask
from skypilot.fleet.walk import DroneWalk, WalkEffort, plan_walk

TRIES = 3  # batch sizes tried per neighbour: k, k / 2, k / 4


@dataclass
class Split:
    """The current split (``owner`` regions) and each drone's walk over its part."""

    owner: np.ndarray
    walks: list[DroneWalk]
    steps_tried: int = 0
    steps_kept: int = 0

    @property
    def makespan_s(self) -> float:
        return max((w.seconds for w in self.walks), default=0.0)


def plan_split(task: FleetTask, owner: np.ndarray, effort: WalkEffort) -> Split:
    return Split(owner, [plan_walk(task, i, part_mask(task, owner, i), effort) for i in range(len(task.drones))])


def balance(task: FleetTask, split: Split, effort: WalkEffort, rounds: int) -> Split:
    """Improve ``split`` by at most ``rounds`` balancing steps (see the module docstring)."""
    while split.steps_tried < rounds:
        longest = max(range(len(split.walks)), key=lambda i: (split.walks[i].seconds, -i))
        if not _step(task, split, longest, effort, rounds):
            break
    return split


def _step(task: FleetTask, split: Split, L: int, effort: WalkEffort, rounds: int) -> bool:
    """One balancing step from part ``L``; True when a move was kept."""
    wl = split.walks[L]
    cells_l = int(part_mask(task, split.owner, L).sum())
    if cells_l == 0 or wl.seconds <= 0:
        return False
    rate = cells_l / wl.seconds  # cells of L's part a second of its walk
    for j in sorted(neighbours_of(split.owner, L), key=lambda j: split.walks[j].seconds):
        gap = wl.seconds - split.walks[j].seconds
        if gap <= 1e-9:
            continue
        k = max(1, math.ceil(0.5 * gap * rate))
        for _ in range(TRIES):
            if split.steps_tried >= rounds:
                return False
            split.steps_tried += 1
            moved = border_cells(task, split.owner, L, j, k)
            if moved:
                owner = split.owner.copy()
                xs, ys = zip(*moved)
                owner[list(ys), list(xs)] = j
                new_l = plan_walk(task, L, part_mask(task, owner, L), effort)
                new_j = plan_walk(task, j, part_mask(task, owner, j), effort)
                if max(new_l.seconds, new_j.seconds) < wl.seconds - 1e-9:
                    split.owner = owner
                    split.walks[L], split.walks[j] = new_l, new_j
                    split.steps_kept += 1
                    return True
            if k == 1:
                break
            k = max(1, k // 2)
    return False
