"""The bridge's state machine: the transition table (allowed and refused transitions, the
logged "state A -> B (reason)"), and the bridge driven through it against the simulated PX4:
a link lost mid-flight, and a plan refused at the vehicle's cell -> hold -> a replan that flies."""

from __future__ import annotations

import logging
import math

import pytest

from skypilot.mavlink.bridge_state import (FLIES_NEXT_PLAN, HOLDS, TRANSITIONS, BridgeState,
                                           BridgeStateMachine, settle)
from skypilot.mavlink.bridge_types import HEALTH_ERROR, HEALTH_OK, HEALTH_WARN, VehicleStatus
from test_mavlink_support import lawnmower, start_bridge, ready_sim, wait_until

S = BridgeState
FAST_FLIGHT = dict(max_speed_m_s=100.0, max_climb_m_s=50.0)


def test_every_state_has_a_row_and_the_table_names_only_states():
    assert set(TRANSITIONS) == set(BridgeState)
    for targets in TRANSITIONS.values():
        assert targets <= set(BridgeState)
    # the two answers the old flags gave: a state holds, a state flies the next plan
    assert FLIES_NEXT_PLAN - HOLDS == {S.FLYING}
    assert S.IDLE not in HOLDS | FLIES_NEXT_PLAN and S.LINK_LOST not in HOLDS | FLIES_NEXT_PLAN
    assert [settle(h, w) for h in (False, True) for w in (False, True)] == \
        [S.IDLE, S.FLYING, S.HOLDING, S.AWAITING_PLAN]


@pytest.mark.parametrize("old, new", [
    (S.STARTING, S.IDLE), (S.IDLE, S.FLYING), (S.FLYING, S.AWAITING_PLAN),
    (S.AWAITING_PLAN, S.FLYING), (S.FLYING, S.REPLAN_HOLD), (S.REPLAN_HOLD, S.FLYING),
    (S.FLYING, S.BREACH), (S.BREACH, S.HOLDING), (S.FLYING, S.FAILSAFE), (S.FAILSAFE, S.FLYING),
    (S.HOLDING, S.LANDING), (S.FLYING, S.LINK_LOST), (S.LINK_LOST, S.HOLDING),
])
def test_allowed_transitions_change_state_and_log_it(old, new, caplog):
    m = BridgeStateMachine()
    m._state = old  # a test's shortcut to the row under test
    with caplog.at_level(logging.INFO, logger="skypilot.mavlink.bridge"):
        assert m.to(new, "because", link_up=True)
    assert m.state is new and m.reason == "because"
    assert f"state {old.value} -> {new.value} (because)" in caplog.text
    assert m.history[-1].old is old and m.history[-1].new is new


@pytest.mark.parametrize("old, new", [
    (S.STARTING, S.FLYING),       # nothing flies before the link was ever up
    (S.STARTING, S.BREACH),
    (S.IDLE, S.AWAITING_PLAN),    # only a plan that was flying can be complete
    (S.HOLDING, S.AWAITING_PLAN),
    (S.BREACH, S.FAILSAFE),       # PX4 leaving OFFBOARD for the breach's own hold
    (S.FAILSAFE, S.AWAITING_PLAN),
    (S.LINK_LOST, S.STARTING),
    (S.IDLE, S.STARTING),
])
def test_transitions_not_in_the_table_are_refused_and_the_state_stays(old, new, caplog):
    m = BridgeStateMachine()
    m._state = old
    with caplog.at_level(logging.WARNING, logger="skypilot.mavlink.bridge"):
        assert not m.to(new, "why not", link_up=True)
    assert m.state is old
    assert f"state {old.value} -> {new.value} refused: not an allowed transition" in caplog.text
    assert not m.history


def test_a_command_while_the_link_is_down_changes_where_it_resumes():
    m = BridgeStateMachine()
    assert m.to(S.IDLE, "link up") and m.to(S.FLYING, "start")
    assert m.to(S.LINK_LOST, "silence", resume=S.HOLDING)
    assert m.state is S.LINK_LOST and m.resume is S.HOLDING and m.holding and not m.flies_next_plan
    assert m.to(S.LANDING, "land")            # while down: the state to resume, not the state
    assert m.state is S.LINK_LOST and m.resume is S.LANDING
    assert not m.to(S.AWAITING_PLAN, "no")    # LANDING -> AWAITING_PLAN is not in the table
    assert m.resume is S.LANDING
    assert m.to(S.LANDING, "link restored", link_up=True)
    assert m.state is S.LANDING and m.resume is None


def test_health_comes_from_the_fields_not_the_text():
    up = dict(connected=True, status_text="all fine")
    assert VehicleStatus().health == (HEALTH_ERROR, "no link to the autopilot")
    assert VehicleStatus(**up).health == (HEALTH_OK, "all fine")
    # the old text matching would have turned these WARN; the fields say they are not
    assert VehicleStatus(connected=True, status_text="breach of nothing; failed to fail").health[0] == HEALTH_OK
    assert VehicleStatus(**up, geofence_breach=True).health == (HEALTH_WARN, "all fine")
    assert VehicleStatus(**up, failsafe=True).health[0] == HEALTH_WARN
    assert VehicleStatus(**up, fault=True).health[0] == HEALTH_WARN
    assert VehicleStatus(**up, replan_needed="plan starts at (0, 1)").health == \
        (HEALTH_WARN, "replan needed: plan starts at (0, 1)")
    assert VehicleStatus(**up, param_warnings=("NAV_DLL_ACT is 0",)).health == \
        (HEALTH_WARN, "NAV_DLL_ACT is 0")


def _states(bridge) -> list[BridgeState]:
    return [t.new for t in bridge.machine.history if t.new is not t.old]


def test_link_lost_mid_flight_holds_and_the_return_of_the_link_resumes_holding():
    sim = ready_sim(**FAST_FLIGHT)
    bridge = start_bridge(sim, "offboard", link=dict(link_timeout_s=1.0, reconnect_interval_s=0.3),
                          limits=dict(max_speed_m_s=8.0), offboard_rate_hz=50.0, param_check="off")
    try:
        assert bridge.status().state == "idle"
        assert bridge.submit_plan(lawnmower()).ok and bridge.start().ok
        assert bridge.status().state == "flying"
        assert wait_until(lambda: bridge.status().cells_reached >= 2, 15.0)
        sim.faults.link_cut = True
        assert wait_until(lambda: bridge.status().state == "link_lost", 3.0)
        st = bridge.status()
        assert st.link_lost and st.holding and not st.connected
        assert bridge.machine.resume is S.HOLDING  # offboard: nothing flies on its own after
        assert st.health == (HEALTH_ERROR, "no link to the autopilot")
        sim.faults.link_cut = False
        # the state turns first, the status text once PX4 has acknowledged the hold
        assert wait_until(lambda: bridge.status().state == "holding", 3.0), bridge.status().state
        assert wait_until(lambda: "link restored: holding" in bridge.status().status_text, 5.0), bridge.status().status_text
        st = bridge.status()
        assert not st.link_lost and st.holding and st.state == "holding"
        assert sim.snapshot()["mode"] == "AUTO.LOITER"
        assert _states(bridge) == [S.IDLE, S.FLYING, S.LINK_LOST, S.HOLDING]
        reached = st.cells_reached
        assert bridge.start().ok and bridge.status().state == "flying"
        assert wait_until(lambda: bridge.status().cells_reached > reached, 10.0)
    finally:
        bridge.close()
        sim.stop()


def test_plan_refused_at_the_cell_holds_then_the_replan_flies_and_completes():
    sim = ready_sim(**FAST_FLIGHT)
    bridge = start_bridge(sim, "offboard", limits=dict(max_speed_m_s=4.0), offboard_rate_hz=50.0,
                          acceptance_radius_m=0.1, param_check="off")
    try:
        assert bridge.submit_plan([(0, 0), (1, 0), (2, 0)]).ok and bridge.start().ok
        assert wait_until(lambda: bridge.status().state == "awaiting_plan", 15.0), bridge.status()
        st = bridge.status()
        assert "plan complete: 3 cells" in st.status_text and st.holding
        # a plan from a cell the vehicle left: refused; PX4 holds (the plan-complete hold)
        out = bridge.submit_plan([(0, 1), (0, 2)])
        assert not out.ok and "nothing flown; replan needed" in out.message, out.message
        st = bridge.status()
        assert st.state == "replan_hold" and st.holding and st.replan_needed.startswith("plan starts at (0, 1)")
        assert st.health[0] == HEALTH_WARN and st.health[1].startswith("replan needed: ")
        # the replan from (2, 0) flies as it arrives: no start() needed
        assert bridge.submit_plan([(2, 0), (2, 1)]).ok
        assert bridge.status().state == "flying" and bridge.status().replan_needed == ""
        assert wait_until(lambda: bridge.status().state == "awaiting_plan", 10.0)
        assert "plan complete: 2 cells" in bridge.status().status_text
        n, e, _ = sim.snapshot()["pos_ned"]
        assert math.hypot(e - 5.0, n - 3.0) < 0.3  # the centre of cell (2, 1)
        assert _states(bridge) == [S.IDLE, S.FLYING, S.AWAITING_PLAN, S.FLYING, S.REPLAN_HOLD,
                                   S.FLYING, S.AWAITING_PLAN]
        # the operator's hold ends it: nothing flies on its own any more
        assert bridge.hold().ok and bridge.status().state == "holding"
        assert bridge.submit_plan([(2, 1), (3, 1)]).ok
        assert bridge.status().state == "holding" and not bridge.status().plan_active
    finally:
        bridge.close()
        sim.stop()
