"""Seeded stage-1 episodes: a map, a start, an instruction and a coverage state.

Episode ``i`` of collection seed ``S`` is always the same episode (on any machine, in any
worker, in any order), so a resumed or distributed collection makes exactly the samples a
single process would. Draws: map family and density (uniform over the configured ones), the
map (``skypilot.grid.generate_map``), an instruction (``skypilot.instruction.instruction_set``,
or none: plain complete coverage), and, in a share of episodes, a mid-mission state: a first
plan (grounded / mission, fixed search effort) flown for a random share of its length, so some
cells are visited and the drone stands where that flight stopped, which is what the planner
node replans from at every cell.
"""

from __future__ import annotations

import zlib
from dataclasses import dataclass
from typing import Any

import numpy as np

from skypilot.coverage import CoverageState
from skypilot.errors import RefusedInputError
from skypilot.grid import Cell, GridMap, generate_map
from skypilot.mission import DirectiveKind, MissionSpec


@dataclass(frozen=True)
class EpisodeConfig:
    seed: int = 0
    size: tuple[int, int] = (10, 10)
    families: tuple[str, ...] = ("blocks", "scattered")
    densities: tuple[str, ...] = ("sparse", "medium", "dense")
    plain_share: float = 0.2
    mid_mission_share: float = 0.5
    mid_mission_flown: tuple[float, float] = (0.1, 0.7)


@dataclass
class Episode:
    index: int
    id: str
    seed: int  # the episode's own seed (map, start, instruction and search all derive from it)
    family: str
    density: str
    grid: GridMap
    start: Cell
    coverage: CoverageState
    instruction: str | None
    spec: MissionSpec | None
    mid_mission: bool

    @property
    def kinds(self) -> list[str]:
        """Directive kinds of the instruction ('plain' when there is none; 'order' when the
        instruction orders its tasks)."""
        if self.spec is None:
            return ["plain"]
        kinds = sorted({d.kind.value for d in self.spec.directives})
        if any(d.order is not None for d in self.spec.directives):
            kinds.append("order")
        return kinds or ["cover"]

    def meta(self) -> dict[str, Any]:
        return {
            "family": self.family,
            "density": self.density,
            "size": [self.grid.width, self.grid.height],
            "start": list(self.start),
            "instruction": self.instruction,
            "kinds": self.kinds,
            "mid_mission": self.mid_mission,
            "visited_cells": int(((self.coverage.visits > 0) & ~self.grid.obstacles).sum()),
            "free_cells": self.grid.free_count,
        }


def episode_id(seed: int, index: int) -> str:
    return f"s{seed}-e{index:06d}"


def episode_seed(seed: int, index: int) -> int:
    return zlib.crc32(f"skypilot-collect/{seed}/{index}".encode()) & 0x7FFFFFFF


def make_episode(cfg: EpisodeConfig, index: int) -> Episode:
    """Episode ``index`` of ``cfg.seed`` (see the module docstring)."""
    from skypilot.instruction import InstructionError, instruction_set, parse_instruction
    from skypilot.mission import MissionSpecError

    if index < 0:
        raise RefusedInputError(f"episode index must be >= 0, got {index}")
    eseed = episode_seed(cfg.seed, index)
    rng = np.random.default_rng(eseed)
    w, h = int(cfg.size[0]), int(cfg.size[1])
    family = cfg.families[int(rng.integers(len(cfg.families)))]
    density = cfg.densities[int(rng.integers(len(cfg.densities)))]
    grid = generate_map(family, density, w, h, seed=eseed)
    text: str | None = None
    spec: MissionSpec | None = None
    if rng.random() >= cfg.plain_share:
        for attempt in range(20):
            cand = instruction_set(eseed + attempt, 1, w, h)[0]
            try:
                s = parse_instruction(cand, w, h)
                s.validate(grid.obstacles)
            except (InstructionError, MissionSpecError):
                continue  # e.g. a task region that is all obstacle on this map
            text, spec = cand, s
            break
    avoid = spec.avoid_cells() if spec is not None else frozenset()
    free = [c for c in grid.free_cells() if c not in avoid]
    start = free[int(rng.integers(len(free)))]
    coverage = CoverageState.empty(grid)
    coverage.visit(start)
    mid = bool(rng.random() < cfg.mid_mission_share)
    if mid:
        start, coverage = _fly_part(grid, start, spec, rng, cfg.mid_mission_flown)
    return Episode(index, episode_id(cfg.seed, index), eseed, family, density, grid, start, coverage, text, spec, mid)


def _fly_part(grid: GridMap, start: Cell, spec: MissionSpec | None, rng: np.random.Generator,
              share: tuple[float, float]) -> tuple[Cell, CoverageState]:
    """Fly a share of a first plan: the cells visited and where the drone stands then."""
    from skypilot.planners import GroundedPlanner, MissionPlanner

    seed = int(rng.integers(0, 2**31 - 1))
    if spec is not None:
        walk = MissionPlanner(kicks=20, restarts=2, time_budget_s=5.0, seed=seed, allow_unreachable=True).plan(grid, None, start, spec=spec).cells
    else:
        walk = GroundedPlanner(kicks=20, restarts=2, fast_restarts=2, time_budget_s=5.0, seed=seed, allow_unreachable=True).plan(grid, None, start).cells
    lo, hi = float(share[0]), float(share[1])
    k = max(1, min(len(walk) - 1, int(round(len(walk) * rng.uniform(lo, hi))))) if len(walk) > 1 else 0
    coverage = CoverageState.empty(grid)
    coverage.visit(start)
    pos = start
    for c in walk[:k]:
        coverage.visit(c)
        pos = (int(c[0]), int(c[1]))
    return pos, coverage


ALL_KINDS = tuple(k.value for k in DirectiveKind) + ("order", "plain")

__all__ = ["ALL_KINDS", "Episode", "EpisodeConfig", "episode_id", "episode_seed", "make_episode"]
