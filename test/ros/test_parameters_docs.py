"""One declaration per parameter: the package YAMLs, docs/parameters.md and the core dataclasses
agree with each node's PARAMETERS, and the checks that say so catch a planted disagreement."""

from __future__ import annotations

import math
import subprocess
import sys

import pytest
import yaml
from rcl_interfaces.msg import ParameterType
from skypilot.errors import RefusedInputError
from skypilot.localization import MatcherConfig
from skypilot.localization.motion import MotionPrior, PriorTrack
from skypilot.perception import OccupancyConfig, PromotionConfig
from skypilot.planners.mission import MissionPlanner
from skypilot.sim.radar import RadarModel
from skypilot.validation import DEFAULT_LIMITS
from skypilot_common import parameters as P
from skypilot_localization import radar_localizer_node, radar_sim_node
from skypilot_planner import coverage_mapper_node, planner_node, planner_params

pytestmark = pytest.mark.ros

NODES = [  # (package YAML, node section, module with PARAMETERS)
    ("skypilot_planner/config/planner.yaml", "planner", planner_node),
    ("skypilot_planner/config/planner.yaml", "coverage_mapper", coverage_mapper_node),
    ("skypilot_localization/config/radar_localizer.yaml", "radar_localizer", radar_localizer_node),
    ("skypilot_localization/config/radar_sim.yaml", "radar_sim", radar_sim_node),
]


def _section(repo, path, node):
    return yaml.safe_load((repo / path).read_text())[node]["ros__parameters"]


@pytest.mark.parametrize("path,node,module", NODES, ids=[n for _p, n, _m in NODES])
def test_every_declared_parameter_is_in_the_package_yaml_with_the_nodes_default(repo, path, node, module):
    assert P.yaml_disagreements(_section(repo, path, node), module.PARAMETERS, f"{path} {node}") == []


def test_the_yaml_check_catches_a_missing_key_another_default_a_wrong_type_and_a_stale_key(repo):
    section = dict(_section(repo, "skypilot_planner/config/planner.yaml", "planner"))
    del section["horizon"]
    section["c2"] = 0.5
    section["c1"] = 1  # an integer for a double: rclpy refuses the file
    section["old_knob"] = 3
    got = P.yaml_disagreements(section, planner_node.PARAMETERS, "planner.yaml")
    assert got == ["planner.yaml: horizon missing (default 0)",
                   "planner.yaml: c1 is 1, the node's default is 1.0",
                   "planner.yaml: c2 is 0.5, the node's default is 0.0",
                   "planner.yaml: old_knob is not a parameter of the node"]


def test_docs_tables_are_generated_from_the_specs_and_up_to_date(repo):
    text = (repo / "docs" / "parameters.md").read_text()
    assert P.render_docs(text) == text, "stale: run scripts/run.sh python -m skypilot_common.parameters docs/parameters.md"
    for _path, _node, module in NODES:  # each node has its table, and each parameter its row
        assert f"<!-- parameters: {module.__name__}:PARAMETERS -->" in text
        for spec in module.PARAMETERS:
            assert f"| `{spec.name}` | {spec.type_name} | `{P.format_value(spec.default)}` |" in text


def test_a_stale_docs_table_is_caught_and_the_command_rewrites_it(repo, tmp_path):
    text = (repo / "docs" / "parameters.md").read_text()
    stale = text.replace("| `c2` | double | `0.0` |", "| `c2` | double | `0.5` |")
    assert stale != text and P.render_docs(stale) == text
    doc = tmp_path / "parameters.md"
    doc.write_text(stale)
    check = subprocess.run([sys.executable, "-m", "skypilot_common.parameters", "--check", str(doc)],
                           capture_output=True, text=True, timeout=60)
    assert check.returncode == 1 and "is stale" in check.stderr
    assert P.main([str(doc)]) == 0 and doc.read_text() == text
    assert P.main(["--check", str(doc)]) == 0


def _defaults(module):
    return {s.name: s.default for s in module.PARAMETERS}


def test_defaults_come_from_the_core_dataclasses():
    loc, mapper, sim, plan = (_defaults(m) for m in (radar_localizer_node, coverage_mapper_node, radar_sim_node,
                                                     planner_node))
    match, motion, occ, promo, radar = MatcherConfig(), MotionPrior(), OccupancyConfig(), PromotionConfig(), RadarModel()
    assert (loc["max_rmse_m"], loc["min_beams"], loc["unmapped_m"], loc["max_unmapped_ratio"]) == (
        match.max_rmse_m, match.min_beams, match.unmapped_m, match.max_unmapped_ratio)
    assert (loc["max_jump_m"], loc["max_speed_m_s"], loc["prior_history_s"]) == (
        motion.max_jump_m, motion.max_speed_m_s, PriorTrack().horizon_s)
    assert [mapper[k] for k in ("p_hit", "p_miss", "p_min", "p_max", "occupied_thresh", "free_thresh")] == [
        occ.p_hit, occ.p_miss, occ.p_min, occ.p_max, occ.occupied_thresh, occ.free_thresh]
    assert (mapper["occupancy_resolution_m"], mapper["min_occupied_pixels"], mapper["clear_free_fraction"]) == (
        occ.resolution_m, promo.min_occupied_pixels, promo.clear_free_fraction)
    assert (sim["beams"], sim["range_max"]) == (radar.beams, radar.range_max)
    mission = MissionPlanner()
    assert (plan["c1"], plan["c2"], plan["c3"]) == (mission.c1, mission.c2, mission.c3)
    for d in (loc, mapper, sim, plan):
        assert (d["max_cells_per_side"], d["max_cells"], d["max_memory_mb"]) == (
            DEFAULT_LIMITS.max_cells_per_side, DEFAULT_LIMITS.max_cells, DEFAULT_LIMITS.max_memory_mb)


def test_only_the_planners_in_flight_parameters_are_dynamic():
    dynamic = {s.name for s in planner_node.PARAMETERS if s.dynamic}
    assert dynamic == {"planner", "c1", "c2", "c3", "dr_budget", "search_nodes", "horizon",
                       "replan_on_cell_change", "replan_when_on_course", "llm_samples"}
    for module in (coverage_mapper_node, radar_localizer_node, radar_sim_node):
        assert not [s.name for s in module.PARAMETERS if s.dynamic]
    for module in (planner_node, coverage_mapper_node, radar_localizer_node, radar_sim_node):
        names = [s.name for s in module.PARAMETERS]
        assert len(names) == len(set(names)), f"{module.__name__} declares a name twice"
        assert all(s.description for s in module.PARAMETERS)
    from skypilot.instruction.reader_factory import READER_PARAMETERS

    assert set(planner_params.READER_HELP) == set(READER_PARAMETERS)  # each reader parameter has its own help


def test_spec_descriptor_range_and_checks():
    spec = P.ParamSpec("speed", 2.0, "cruise", lo=0.0, hi=20.0, lo_open=True, dynamic=True)
    d = spec.descriptor()
    assert d.type == ParameterType.PARAMETER_DOUBLE and not d.read_only and d.description == "cruise"
    assert (d.floating_point_range[0].from_value, d.floating_point_range[0].to_value) == (0.0, 20.0)
    assert d.additional_constraints == "greater than 0" and spec.requirement() == "(0, 20]"
    with pytest.raises(RefusedInputError, match=r"speed must be a finite number in \(0, 20\], got 0"):
        spec.check(0.0)
    with pytest.raises(RefusedInputError, match="speed must be a finite number"):
        spec.check(math.nan)
    ints = P.ParamSpec("n", 3, "count", lo=1, hi=10)
    assert ints.descriptor().read_only and ints.descriptor().integer_range[0].to_value == 10
    mode = P.ParamSpec("mode", "a", "m", choices=("a", "b", "c"))
    assert mode.descriptor().additional_constraints == "one of: a, b, c"
    with pytest.raises(RefusedInputError, match="mode must be a, b or c, not 'd'"):
        mode.check("d")
    with pytest.raises(RefusedInputError, match="n: default 9 refused: n must be an integer in"):  # a spec whose default it refuses is a bug
        P.ParamSpec("n", 9, "count", lo=1, hi=5)
    with pytest.raises(RefusedInputError, match="empty list"):
        P.ParamSpec("cells", [], "cells")
