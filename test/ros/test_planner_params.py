"""The planner node's parameter functions (skypilot_planner.planner_params), without DDS: what
the node's values become in the core (the session, its hard no-fly cells, the planner's
parameters, background planning)."""

from __future__ import annotations

import pytest
from skypilot_planner.planner_params import PARAMETERS, hard_no_fly, new_session, planner_params, plans_in_background

from skypilot.errors import RefusedInputError

pytestmark = pytest.mark.ros

DEFAULTS = {s.name: s.default for s in PARAMETERS}


def test_hard_no_fly_reads_pairs_and_the_none_pair_is_no_cell():
    assert hard_no_fly([-1, -1]) == frozenset()
    assert hard_no_fly([3, 4, 3, 5, -1, -1]) == {(3, 4), (3, 5)}
    with pytest.raises(RefusedInputError, match="no_fly_cells needs x, y pairs; got 3 numbers"):
        hard_no_fly([3, 4, 5])


def test_each_planner_gets_only_the_parameters_it_takes_and_the_off_ones_are_left_out():
    assert planner_params(DEFAULTS) == {"c1": 1.0, "c2": 0.0, "c3": 1.0}  # mission: dr_budget -1 and 0s are off
    values = {**DEFAULTS, "dr_budget": 0.015, "search_nodes": 5000, "search_threads": 2}
    assert planner_params(values) == {"c1": 1.0, "c2": 0.0, "c3": 1.0, "dr_budget": 0.015, "search_nodes": 5000,
                                      "search_threads": 2}
    assert planner_params({**values, "planner": "lawnmower"}) == {}


def test_background_planning_is_for_slow_planners_unless_said_and_a_bad_mode_is_refused():
    assert [plans_in_background("auto", p) for p in ("mission", "llm", "mcts")] == [False, True, True]
    assert plans_in_background("on", "mission") and not plans_in_background("off", "mcts")
    with pytest.raises(RefusedInputError, match="background_planning must be auto, on or off, not 'later'"):
        plans_in_background("later", "mission")


def test_the_session_from_the_values_carries_the_planner_the_no_fly_cells_and_the_rule_reader():
    errors: list[str] = []
    # the rule reader named (the default is rules_then_llm since 36a94df: it has a reader thread)
    values = {**DEFAULTS, "instruction_parser": "rules", "no_fly_cells": [6, 1], "edge_margin_m": 0.25}
    session = new_session(values, errors.append)
    assert (session.planner_name, session.hard_no_fly, session.edge_margin_m) == ("mission", {(6, 1)}, 0.25)
    assert session.instruction_reader is None and errors == []  # rules: read in the callbacks, no reader thread
    default = new_session({**DEFAULTS, "no_fly_cells": [6, 1]}, errors.append)
    assert default.instruction_reader is not None and default.instruction_reader.mode == "rules_then_llm"
    assert errors == []
