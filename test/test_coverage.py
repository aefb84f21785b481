"""Coverage state, the paper's metrics, and the validator's feedback messages."""

from __future__ import annotations

import numpy as np
import pytest

from skypilot.coverage import CoverageState, evaluate_trajectory, plan_score, validate_plan
from skypilot.grid import GridMap

FIELD = GridMap.from_text(
    """
....
.#..
....
"""
)  # 11 free cells; (1, 1) is the obstacle


def test_state_visit_copy_visited():
    s = CoverageState.empty(FIELD)
    assert s.visits.shape == (3, 4) and not s.visited((0, 0))
    s.visit((0, 0))
    s.visit((0, 0))
    c = s.copy()
    c.visit((1, 0))
    assert s.visits[0, 0] == 2 and not s.visited((1, 0)) and c.visited((1, 0))
    s.visit((9, 9))  # off the map: ignored, not an exception in the mapper's loop
    assert s.visits.sum() == 2


def test_metrics_follow_the_paper_definitions():
    # 0,0 -> 1,0 -> 2,0 -> 1,0 -> 0,0 -> 0,1 : 4 distinct cells, 2 of them twice
    traj = [(0, 0), (1, 0), (2, 0), (1, 0), (0, 0), (0, 1)]
    m = evaluate_trajectory(FIELD, traj)
    assert m.visited_count == 4 and m.revisited_count == 2 and m.free_count == 11
    assert m.coverage_rate == pytest.approx(4 / 11)
    assert m.duplicate_rate == pytest.approx(2 / 4)  # cells visited more than once / visited
    assert m.revisit_rate == pytest.approx(2 / 6)  # surplus visits / visits
    assert m.path_length == 5 and m.length_per_free_cell == pytest.approx(5 / 11)
    assert m.success and m.csi == m.coverage_rate
    assert plan_score(m, 2.0, 1.0) == pytest.approx(2 * 4 / 11 - 0.5)


def test_collisions_and_jumps_fail_the_mission():
    hit = evaluate_trajectory(FIELD, [(0, 1), (1, 1), (2, 1)])
    assert hit.collisions == 1 and not hit.success and hit.csi == 0.0 and plan_score(hit) == 0.0
    jump = evaluate_trajectory(FIELD, [(0, 0), (2, 0)])
    assert jump.jumps == 1 and not jump.success
    off = evaluate_trajectory(FIELD, [(3, 2), (4, 2)])
    assert off.collisions == 1


def test_full_coverage_walk():
    traj = [(0, 0), (1, 0), (2, 0), (3, 0), (3, 1), (2, 1), (2, 2), (3, 2), (1, 2), (0, 2), (0, 1)]
    traj = traj[:7] + [(1, 2), (0, 2), (0, 1)]  # (3, 2) skipped
    m = evaluate_trajectory(FIELD, traj)
    assert m.coverage_rate == pytest.approx(10 / 11) and m.duplicate_rate == 0.0


def test_with_existing_coverage_the_current_cell_is_not_visited_again():
    cov = CoverageState.from_trajectory(FIELD, [(0, 0), (1, 0)])
    m = evaluate_trajectory(FIELD, [(1, 0), (2, 0)], coverage=cov)
    assert m.visited_count == 3 and m.revisited_count == 0


def test_validator_accepts_a_valid_plan():
    assert validate_plan(FIELD, (0, 0), [(1, 0), (2, 0), (2, 1)]) == []
    assert validate_plan(FIELD, (0, 0), []) == []


def test_validator_feedback_messages_are_the_papers_f():
    msgs = validate_plan(FIELD, (0, 0), [(0, 1), (0, 2), (1, 2)], no_fly={(1, 2)})
    assert msgs == ["path enters no-fly zone at (1, 2) (step 3)"]
    msgs = validate_plan(FIELD, (0, 0), [(1, 0), (2, 0), (2, 0), (2, 2)])
    assert "step 3 stays at (2, 0)" in msgs
    assert "step 4 jumps from (2, 0) to (2, 2)" in msgs
    msgs = validate_plan(FIELD, (0, 1), [(1, 1)])
    assert msgs == ["path hits an obstacle at (1, 1) (step 1)"]
    msgs = validate_plan(FIELD, (3, 2), [(4, 2)])
    assert msgs == ["step 1 leaves the map at (4, 2)"]
    assert validate_plan(FIELD, (1, 1), []) == ["start (1, 1) is on an obstacle"]
    assert validate_plan(FIELD, (0, 0), ["a"])[0].startswith("step 1 is not a cell")


def test_validator_caps_the_feedback():
    cells = [(0, 0)] * 40  # 40 'stays at'
    msgs = validate_plan(FIELD, (0, 0), cells)
    assert len(msgs) == 13 and msgs[-1] == "... and 28 more problems"


def test_coverage_rate_of_state():
    s = CoverageState(np.zeros((3, 4), dtype=np.int32))
    for c in [(0, 0), (1, 0), (1, 0)]:
        s.visit(c)
    assert s.coverage_rate(FIELD) == pytest.approx(2 / 11)
