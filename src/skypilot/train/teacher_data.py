"""A stage-1 training set straight from the planners, for machines and moments without the
MCTS collector: each sample is the A1 prompt of a seeded state and the plan the grounded
planner (plain coverage) or the mission planner (with an operator instruction) gives for it.

States are what the ``llm`` planner meets: fresh missions from a random start on
``generate_map`` maps of every family and density, and mid-mission states (the drone has flown
part of the grounded walk, those cells are visited, the plan is the replan from there), because
the planner node replans at every cell. The states are seeded; the plans come from time-budgeted
searches, so under another CPU load a plan may differ by a few moves. Lines have the form of
``skypilot collect``'s (``id``, ``seed``, ``messages``, ``metrics``, ``meta``). Map seeds start
at 10,000,000, far from the benchmark's (``seed * 100003 + episode``), so no benchmark map is
trained on.

    python -m skypilot.train.teacher_data --samples 12000 --out data/stage1/teacher.jsonl
"""

from __future__ import annotations

import argparse
import json
import os
import sys
import zlib
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from skypilot.coverage import CoverageState, evaluate_trajectory, validate_plan
from skypilot.errors import SkypilotError
from skypilot.grid import generate_map
from skypilot.instruction import instruction_set, parse_instruction
from skypilot.llm.backend import PlanningContext
from skypilot.llm.prompts import training_sample
from skypilot.planners import make_planner
from skypilot.progress import progress as tqdm

MAP_SEED_BASE = 10_000_000


@dataclass(frozen=True)
class Mix:
    """Shares of sample kinds (the rest are fresh plain-coverage missions)."""

    mid_mission: float = 0.3
    instruction: float = 0.15
    start_unvisited: float = 0.5  # fresh missions whose start cell is not yet marked visited
    families: tuple[str, ...] = ("blocks", "scattered")
    densities: tuple[str, ...] = ("sparse", "medium", "dense")
    size: tuple[int, int] = (10, 10)
    # share of smaller maps (each side drawn from small_sides): short prompts and short walks
    # from which a small model learns to track its cell before it meets 10 x 10 walks
    small_maps: float = 0.0
    small_sides: tuple[int, int] = (4, 9)


def make_sample(index: int, seed: int = 0, mix: Mix = Mix()) -> dict[str, Any]:
    """Sample ``index`` of the set with ``seed``: deterministic, independent of the others."""

    rng = np.random.default_rng([seed & 0xFFFFFFFF, index, zlib.crc32(b"teacher")])
    family = mix.families[int(rng.integers(len(mix.families)))]
    density = mix.densities[int(rng.integers(len(mix.densities)))]
    map_seed = MAP_SEED_BASE + seed * 1_000_003 + index
    width, height = mix.size
    if mix.small_maps > 0 and rng.random() < mix.small_maps:
        width, height = (int(rng.integers(mix.small_sides[0], mix.small_sides[1] + 1)) for _ in range(2))
    grid = generate_map(family, density, width, height, seed=map_seed)
    u = float(rng.random())
    kind = "mid_mission" if u < mix.mid_mission else "instruction" if u < mix.mid_mission + mix.instruction else "fresh"
    spec, text = None, None
    if kind == "instruction":
        text = instruction_set(map_seed, 1, grid.width, grid.height)[0]
        spec = parse_instruction(text, grid.width, grid.height)
    no_fly = frozenset(spec.avoid_cells()) if spec is not None else frozenset()
    free = [c for c in grid.free_cells() if c not in no_fly]  # the drone never starts in a no-fly cell
    start = free[int(rng.integers(len(free)))]
    coverage = CoverageState.empty(grid)
    if kind != "fresh" or rng.random() >= mix.start_unvisited:
        coverage.visit(start)
    if kind == "mid_mission" or (kind == "instruction" and rng.random() < 0.3):
        walk = make_planner("grounded").plan(grid, coverage, start, no_fly=no_fly).cells
        if len(walk) >= 3:
            k = int(rng.integers(1, len(walk) - 1))
            for c in walk[:k]:
                coverage.visit(c)
            start = walk[k - 1]
    planner = make_planner("mission" if spec is not None else "grounded")
    plan = planner.plan(grid, coverage, start, spec=spec, no_fly=no_fly)
    problems = validate_plan(grid, start, plan.cells, no_fly)
    flown = coverage.copy()
    flown.visit(start)  # the drone stands there: the metrics count it covered
    m = evaluate_trajectory(grid, [start, *plan.cells], flown)
    ctx = PlanningContext(grid, coverage, start, spec=spec, no_fly=no_fly)
    return {
        "id": f"teacher-{seed}-{index}",
        "seed": map_seed,
        "messages": training_sample(ctx, plan.cells),
        "metrics": {"cr": m.coverage_rate, "dr": m.duplicate_rate, "valid": not problems,
                    "moves": len(plan.cells)},
        "meta": {"family": family, "density": density, "size": [width, height], "kind": kind, "instruction": text,
                 "planner": plan.planner, "source": "teacher"},
    }


def write_set(out: str | Path, samples: int, seed: int = 0, mix: Mix = Mix(), progress: bool = True) -> Path:
    """Write samples ``0 .. samples - 1`` to ``out`` (JSONL; a state the planners refuse is left
    out). Resumable: complete lines already there (a killed run) are kept and the set continues
    after the last one's index, so no sample is lost or duplicated."""

    path = Path(out)
    path.parent.mkdir(parents=True, exist_ok=True)
    done = 0
    if path.exists():
        good = []
        for line in path.read_text(encoding="utf-8").splitlines():
            try:
                json.loads(line)
            except json.JSONDecodeError:
                break  # a torn last line from a kill
            good.append(line)
        # continue after the last complete line's index (left-out states have no line)
        done = int(json.loads(good[-1])["id"].rsplit("-", 1)[1]) + 1 if good else 0
        path.write_text("".join(g + "\n" for g in good), encoding="utf-8")
    skipped = 0
    with path.open("a", encoding="utf-8") as fh, tqdm(total=samples, initial=min(done, samples), disable=not progress,
                                                       desc="teacher samples", unit="sample") as bar:
        for i in range(done, samples):
            try:
                s = make_sample(i, seed, mix)
            except SkypilotError as exc:  # a state the planners refuse (e.g. no-fly cuts the field)
                print(f"teacher_data: sample {i} left out: {exc}", file=sys.stderr)
                s = None
            if s is not None and (not s["metrics"]["valid"] or not s["messages"][-1]["content"]):
                skipped += 1  # a planner that returns nothing to do teaches nothing
                s = None
            if s is not None:
                fh.write(json.dumps(s, ensure_ascii=False) + "\n")
            bar.update(1)
        fh.flush()
        os.fsync(fh.fileno())
    if skipped:
        print(f"teacher_data: {skipped} states had no plan to learn (left out)", file=sys.stderr)
    return path


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog="python -m skypilot.train.teacher_data", description=__doc__.splitlines()[0])
    ap.add_argument("--samples", type=int, required=True)
    ap.add_argument("--out", required=True, help="JSONL file")
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--mid-mission", type=float, default=Mix.mid_mission)
    ap.add_argument("--instruction", type=float, default=Mix.instruction)
    ap.add_argument("--small-maps", type=float, default=Mix.small_maps, help="share of 4..9-cell-side maps")
    ap.add_argument("--no-progress", action="store_true")
    a = ap.parse_args(argv)
    if a.samples < 1 or not (0 <= a.mid_mission <= 1) or not (0 <= a.instruction <= 1 - a.mid_mission) or not (
            0 <= a.small_maps <= 1):
        print("teacher_data: error: --samples >= 1 and shares in [0, 1] summing to <= 1", file=sys.stderr)
        return 2
    mix = Mix(mid_mission=a.mid_mission, instruction=a.instruction, small_maps=a.small_maps)
    path = write_set(a.out, a.samples, a.seed, mix, progress=not a.no_progress)
    print(f"wrote {a.samples} samples to {path}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
