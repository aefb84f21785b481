"""The bridge node's flight parameters reach the core configuration: the mission nudge, the
mission leg guard and the offboard turn radius are ROS parameters of mavlink_bridge
(``bridge_params``), checked as the core checks them."""

from __future__ import annotations

import pytest
from skypilot_bridge.bridge_params import PARAMETERS, config_from_params

from skypilot.validation import ValidationError

DEFAULTS = {s.name: s.default for s in PARAMETERS}


def config(**values):
    params = {**DEFAULTS, **values}
    return config_from_params(params.__getitem__)


def test_the_mission_nudge_and_the_turn_radius_are_node_parameters():
    assert {"mission_nudge_s", "turn_radius_m", "mission_leg_margin_m"} <= set(DEFAULTS)
    cfg = config()
    assert (cfg.mission_nudge_s, cfg.turn_radius_m, cfg.mission_leg_margin_m) == (3.0, 0.8, 0.1)
    cfg = config(mission_nudge_s=5.0, turn_radius_m=0.5, mission_leg_margin_m=0.5)
    assert (cfg.mission_nudge_s, cfg.turn_radius_m, cfg.mission_leg_margin_m) == (5.0, 0.5, 0.5)
    assert config(mission_nudge_s=0.0, turn_radius_m=0.0).mission_nudge_s == 0.0  # both off


@pytest.mark.parametrize("name, value", [("mission_nudge_s", -1.0), ("turn_radius_m", 1.5),
                                         ("turn_radius_m", float("nan")),
                                         ("mission_leg_margin_m", 2.5)])
def test_a_bad_nudge_or_turn_radius_is_refused_naming_it(name, value):
    with pytest.raises(ValidationError, match=name):
        config(**{name: value})


def test_the_stop_bound_is_a_node_parameter_and_reaches_the_setpoint_walk():
    cfg = config()
    assert (cfg.offboard_stop_decel_m_s2, cfg.offboard_stop_clearance_m) == (0.8, 0.3)
    assert cfg.offboard_config().stop_decel_m_s2 == 0.8
    cfg = config(offboard_stop_decel_m_s2=1.2, offboard_stop_clearance_m=0.5)
    assert (cfg.offboard_config().stop_decel_m_s2, cfg.offboard_stop_clearance_m) == (1.2, 0.5)
    assert config(offboard_stop_decel_m_s2=0.0).offboard_config().stop_decel_m_s2 == 0.0  # off


@pytest.mark.parametrize("name, value", [("offboard_stop_decel_m_s2", -0.5),
                                         ("offboard_stop_clearance_m", 1.5),
                                         ("offboard_stop_clearance_m", float("nan"))])
def test_a_bad_stop_bound_is_refused_naming_it(name, value):
    with pytest.raises(ValidationError, match=name):
        config(**{name: value})


@pytest.mark.parametrize("name", ["offboard_edge_clearance_m", "offboard_edge_inset_m", "offboard_stop_reaction_s",
                                  "land_settle_s"])
@pytest.mark.parametrize("value", [float("nan"), float("inf"), float("-inf"), -0.1, 1e9])
def test_a_bad_edge_room_or_land_settle_value_is_refused_naming_it(name, value):
    assert name in DEFAULTS
    with pytest.raises(ValidationError, match=name):
        config(**{name: value})
