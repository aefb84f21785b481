"""The committed small model (models/skypilot-tiny, `make model`) has learned to cover: its own
constrained answer (one generation, nothing repaired or completed) covers Table I maps
completely, close to grounded's walk. Pinned on a few fixed episodes; the figures over 50
episodes per family and density are in bench/results/llm-seed0."""

from __future__ import annotations

from pathlib import Path

import pytest

pytest.importorskip("torch")

from skypilot.bench.llm import _raw  # noqa: E402
from skypilot.bench.episode import episode_map  # noqa: E402
from skypilot.planners import make_planner  # noqa: E402

MODEL = Path(__file__).resolve().parents[1] / "models" / "skypilot-tiny"


@pytest.fixture(scope="module")
def planner():
    if not (MODEL / "config.json").is_file():
        pytest.skip("models/skypilot-tiny is not there (make model)")
    return make_planner("llm", model=str(MODEL))


def test_the_committed_model_speaks_the_egocentric_format(planner):
    assert planner.lm.answer_format == "ego-diag" and planner.lm.parameters < 3_000_000


@pytest.mark.parametrize("family", ["blocks", "scattered"])
def test_its_own_answer_covers_dense_maps_near_groundeds_length(planner, family):
    grounded = make_planner("grounded", search_nodes=20_000)  # fixed effort: the same yardstick at any load
    ratios = []
    for e in range(3):
        grid, start = episode_map(family, "dense", e, 0, (10, 10))
        rec = _raw(planner, grid, start)
        assert rec["success"] and rec["cr"] == 1.0, f"episode {e}: the model's walk left cells ({rec['cr']:.2%})"
        ratios.append(rec["path_length"] / len(grounded.plan(grid, None, start).cells))
    # measured: blocks 1.18 / 1.36 / 1.17, scattered 1.30 / 1.32 / 1.31 (greedy is 1.17-1.24 x the
    # minimum on dense maps; the 50-episode means are in bench/results/llm-seed0)
    assert sum(ratios) / len(ratios) < 1.4 and max(ratios) < 1.5, ratios
