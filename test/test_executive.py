"""The coverage mission executive's core (skypilot.executive) without ROS: a scripted world.

The fake world flies the vehicle one cell per simulated second along a covering walk once the
bridge's ``start`` was called; a fake clock makes every wait instant.
"""

from __future__ import annotations

import numpy as np
import pytest

from skypilot.errors import RefusedInputError
from skypilot.executive import CallResult, ExecutiveConfig, PlanAnswer, fly_mission
from skypilot.executive_goal import ErrorCode, MissionGoal
from skypilot.executive_progress import CoverageSnapshot, VehicleSnapshot, required_cells
from skypilot.executive_state import TRANSITIONS, ExecState, MissionMachine, TransitionError
from skypilot.grid import GridMap
from skypilot.instruction import parse_instruction
from skypilot.planners import make_planner

S = ExecState


def field() -> GridMap:
    obstacles = np.zeros((5, 6), dtype=bool)
    obstacles[2, 1:4] = True
    obstacles[0, 4] = obstacles[4, 0] = True
    return GridMap(obstacles=obstacles, resolution=2.0)


class FakeWorld:
    """Mapper + planner + bridge as the executive sees them, driven by a fake clock."""

    def __init__(self, grid: GridMap, walk: list, *, connected: bool = True, has_map: bool = True,
                 refuse: dict[str, str] | None = None, plan_message: str = "", cancel_at_cell: int | None = None,
                 lose_link_at_cell: int | None = None, spec_json: str = "", planner_refusal: str = "") -> None:
        self.grid, self.walk = grid, walk
        self.t = 0.0
        self.connected, self.has_map = connected, has_map
        self.refuse = refuse or {}
        self.plan_message, self.planner_refusal = plan_message, planner_refusal
        self.spec_json = spec_json
        self.cancel_at_cell, self.lose_link_at_cell = cancel_at_cell, lose_link_at_cell
        self.visits = np.zeros(grid.obstacles.shape, dtype=np.int32)
        self.step = 0  # index into walk of the vehicle's cell
        self.visits[walk[0][1], walk[0][0]] = 1
        self.armed = self.flying = self.holding = False
        self.mode = "AUTO.LOITER"
        self.commands: list[str] = []
        self.feedback: list[tuple[ExecState, float, int]] = []
        self.planner_values: dict = {}
        self.plans = 0
        self.land_at: float | None = None
        self.entries: list = []  # (trajectory_length, cell) of each map since the last cell_entries()
        self.stale_at_cell: int | None = None  # from this cell on, no VehicleState arrives
        self.dropped_steps: set[int] = set()  # walk steps whose maps never reach the executive
        self.plan_at: float | None = None  # a bridge that reports its plan: accepted from this time on
        self.in_force: str | None = None  # the planner's instruction (its mission spec's text)
        self.requests: list[tuple[str, bool]] = []  # (instruction, adopt) of each plan request
        self.bridge_at_cell: tuple[int, str, str] | None = None  # (step, bridge_state, reason) from then on
        self.prestart_state: tuple[str, str, float] | None = None  # (bridge_state, reason, s after the start)
        self.started_at = 1e9

    # the fake clock: the vehicle moves one cell per second while flying
    def now(self) -> float:
        return self.t

    def sleep(self, dt: float) -> None:
        before = int(self.t)
        self.t += dt
        if self.flying and int(self.t) > before and self.step + 1 < len(self.walk):
            self.step += 1
            x, y = self.walk[self.step]
            self.visits[y, x] += 1
            if self.step not in self.dropped_steps:
                self.entries.append((self.step + 1, (x, y)))
        if self.land_at is not None and self.t >= self.land_at:
            self.armed, self.land_at = False, None

    # MissionLink
    def coverage(self):
        if not self.has_map:
            return None
        return CoverageSnapshot(grid=self.grid, visits=self.visits.copy(), current_cell=self.walk[self.step],
                                duplicate_rate=0.0, trajectory_length=self.step + 1)

    def cell_entries(self):
        out, self.entries = self.entries, []
        return out

    def vehicle(self):
        lost = self.lose_link_at_cell is not None and self.step >= self.lose_link_at_cell
        stale = self.stale_at_cell is not None and self.step >= self.stale_at_cell
        plan_items = None if self.plan_at is None else (12 if self.t >= self.plan_at else 0)
        bridge, reason = "flying", ""
        if self.prestart_state is not None and self.t < self.started_at + self.prestart_state[2]:
            bridge, reason = self.prestart_state[:2]  # a state published before the start, read late
        if self.bridge_at_cell is not None and self.step >= self.bridge_at_cell[0]:
            _, bridge, reason = self.bridge_at_cell
        return VehicleSnapshot(connected=self.connected and not lost, armed=self.armed, mode=self.mode,
                               holding=self.holding, fresh=not stale, plan_items=plan_items,
                               bridge_state=bridge, reason=reason)

    def latest_plan_id(self) -> int:
        return self.plans

    def set_planner(self, values):
        self.planner_values = dict(values)
        return CallResult(not self.planner_refusal, self.planner_refusal)

    def instruction_in_force(self):
        return self.in_force

    def request_plan(self, instruction, adopt=True):
        self.requests.append((instruction, adopt))
        if adopt:
            self.in_force = instruction
        if self.plan_message:
            return PlanAnswer(False, self.plan_message)
        self.plans += 1
        spec = self.spec_json or parse_instruction(instruction or "cover everything", self.grid.width,
                                                   self.grid.height).to_json()
        return PlanAnswer(True, "ok", spec, self.plans)

    def vehicle_command(self, name, altitude_m=0.0):
        self.commands.append(name)
        if name == getattr(self, "explode_on", None):
            raise RuntimeError("service client broke")
        if name in self.refuse:
            return CallResult(False, self.refuse[name])
        if name == "start" and self.plan_at is not None and self.t < self.plan_at:
            return CallResult(False, "start refused: no accepted plan")  # as the bridge says it
        if name == "takeoff":
            self.armed, self.mode = True, "OFFBOARD"
        elif name == "start":
            self.flying, self.started_at = True, self.t
        elif name == "hold":
            self.flying, self.holding, self.mode = False, True, "AUTO.LOITER"
        elif name in ("land", "rtl"):
            self.flying, self.holding = False, False
            self.mode = "AUTO.LAND" if name == "land" else "AUTO.RTL"
            self.land_at = self.t + 2.0
        return CallResult(True, f"{name} ok")

    def publish_feedback(self, state, progress, plan_id, vehicle, elapsed_s):
        self.feedback.append((state, progress.coverage_rate if progress else 0.0, plan_id))

    def cancel_requested(self) -> bool:
        return self.cancel_at_cell is not None and self.step >= self.cancel_at_cell


def covering_walk(grid: GridMap, no_fly=()) -> list:
    plan = make_planner("grounded").plan(grid, None, (0, 0), no_fly=frozenset(no_fly))
    return [(0, 0), *plan.cells]


def run(world: FakeWorld, **goal):
    config = ExecutiveConfig(map_wait_s=5.0, link_wait_s=5.0, land_wait_s=10.0, hold_wait_s=5.0)
    return fly_mission(MissionGoal.checked(goal.pop("instruction", "cover everything"), **goal), world,
                       config, now=world.now, sleep=world.sleep)


def states(outcome) -> list[ExecState]:
    return [outcome.history[0][0], *(to for _, to, _ in outcome.history)] if outcome.history else []


# --- goals --------------------------------------------------------------------------------------
@pytest.mark.parametrize("kwargs, message", [
    ({"on_cancel": "explode"}, "on_cancel must be 'land', 'rtl' or 'hold', got 'explode'"),
    ({"horizon": -2}, "horizon must be -1 (keep), 0 (whole coverage) or a cell count, got -2"),
    ({"dr_budget": 1.5}, "dr_budget must be a fraction in [0, 1] or negative (keep), got 1.5"),
    ({"altitude_m": float("nan")}, "altitude_m must be >= 0"),
    ({"timeout_s": -1.0}, "timeout_s must be >= 0"),
    ({"planner": "rm -rf"}, "planner must be a backend name"),
])
def test_a_bad_goal_field_is_named(kwargs, message):
    with pytest.raises(RefusedInputError, match=message.replace("(", r"\(").replace(")", r"\)")
                       .replace("[", r"\[").replace("]", r"\]")):
        MissionGoal.checked("cover everything", **kwargs)


def test_goal_defaults_and_planner_parameters():
    goal = MissionGoal.checked("  ", on_cancel="", timeout_s=0.0, default_timeout_s=42.0)
    assert goal.instruction == "cover the whole field" and goal.on_cancel.value == "land"
    assert goal.timeout_s == 42.0 and goal.planner_parameters() == {}
    goal = MissionGoal.checked("x", planner="lawnmower", horizon=0, dr_budget=0.015, on_cancel="RTL")
    assert goal.planner_parameters() == {"planner": "lawnmower", "horizon": 0, "dr_budget": 0.015}
    assert goal.on_cancel.value == "rtl"


def test_executive_config_refuses_a_non_positive_wait():
    with pytest.raises(RefusedInputError, match="land_wait_s must be > 0 s, got 0.0"):
        ExecutiveConfig(land_wait_s=0.0).validate()


# --- the state machine --------------------------------------------------------------------------
def test_transition_table_allows_the_mission_and_refuses_shortcuts():
    m = MissionMachine()
    for s in (S.TAKING_OFF, S.COVERING, S.LANDING, S.DONE):
        m.to(s, "test")
    assert m.finished and [h[1] for h in m.history] == [S.TAKING_OFF, S.COVERING, S.LANDING, S.DONE]
    heard: list[str] = []
    MissionMachine(listener=heard.append).to(S.TAKING_OFF, "plan 1")
    assert heard == ["state IDLE -> TAKING_OFF (plan 1)"]
    with pytest.raises(TransitionError, match="state IDLE -> COVERING is not allowed"):
        MissionMachine().to(S.COVERING, "skip the takeoff")
    with pytest.raises(TransitionError, match="state DONE -> TAKING_OFF"):
        m.to(S.TAKING_OFF, "again")
    assert S.CANCELING not in TRANSITIONS[S.LANDING]  # a landing is never interrupted by a cancel
    assert all(S.FAILED in TRANSITIONS[s] for s in S if s not in (S.DONE, S.FAILED))


# --- whole missions -----------------------------------------------------------------------------
def test_a_goal_runs_to_completion_with_monotone_feedback():
    grid = field()
    world = FakeWorld(grid, covering_walk(grid))
    out = run(world)
    assert out.error_code is ErrorCode.NONE and out.error_msg == ""
    assert states(out) == [S.IDLE, S.TAKING_OFF, S.COVERING, S.LANDING, S.DONE]
    assert world.commands == ["takeoff", "start", "land"]
    assert out.progress.coverage_rate == 1.0 and out.progress.cells_required == grid.free_count == 25
    assert out.flown_path == world.walk and set(out.flown_path) == set(grid.free_cells()) and out.path_gaps == 0
    assert out.collision_free and out.collisions_known and not world.armed
    crs = [cr for state, cr, _ in world.feedback if state is S.COVERING]
    assert len(crs) > 10 and crs == sorted(crs) and crs[0] < 0.2
    assert world.feedback[-1][0] is S.DONE and world.feedback[-1][2] == 1  # the plan id came through


def test_no_fly_cells_of_the_spec_are_not_required():
    grid = field()
    world = FakeWorld(grid, covering_walk(grid, no_fly=[(5, 4)]))
    out = run(world, instruction="cover everything, never enter (5, 4)")
    assert out.error_code is ErrorCode.NONE and out.progress.cells_required == 24
    assert (5, 4) not in out.flown_path


def test_required_cells_drop_walled_in_and_skipped_cells():
    grid = GridMap.from_text("..#.\n..#.\n..#.")  # the right column is walled off from (0, 0)
    assert required_cells(grid, (0, 0), None) == {(x, y) for x in range(2) for y in range(3)}
    spec = parse_instruction("never enter (1, 1)", 4, 3)
    assert (1, 1) not in required_cells(grid, (0, 0), spec)


def test_no_map_fails_with_no_map_and_commands_nothing():
    grid = field()
    world = FakeWorld(grid, covering_walk(grid), has_map=False)
    out = run(world)
    assert out.error_code is ErrorCode.NO_MAP and "no coverage_map" in out.error_msg
    assert world.commands == [] and states(out) == [S.IDLE, S.FAILED] and not out.collisions_known


def test_no_link_fails_with_no_link():
    grid = field()
    world = FakeWorld(grid, covering_walk(grid), connected=False)
    out = run(world)
    assert out.error_code is ErrorCode.NO_LINK and "reports no autopilot link" in out.error_msg
    assert world.commands == []


@pytest.mark.parametrize("message, code", [("instruction refused: no region named 'moon'", ErrorCode.INVALID_GOAL),
                                           ("no pose received yet (/skypilot/pose)", ErrorCode.NO_PLAN)])
def test_a_plan_refusal_is_named(message, code):
    grid = field()
    world = FakeWorld(grid, covering_walk(grid), plan_message=message)
    out = run(world)
    assert out.error_code is code and out.error_msg == message and world.commands == []


def test_a_refused_planner_option_is_an_invalid_goal():
    grid = field()
    world = FakeWorld(grid, covering_walk(grid), planner_refusal="horizon must be in [0, 1000000]")
    out = run(world, horizon=5)
    assert out.error_code is ErrorCode.INVALID_GOAL and "horizon must be in [0, 1000000]" in out.error_msg
    assert world.planner_values == {"horizon": 5} and world.commands == []


def test_takeoff_refused_and_start_refused():
    grid = field()
    world = FakeWorld(grid, covering_walk(grid), refuse={"takeoff": "takeoff refused: no HOME_POSITION yet"})
    out = run(world)
    assert out.error_code is ErrorCode.TAKEOFF_FAILED and "HOME_POSITION" in out.error_msg
    world = FakeWorld(grid, covering_walk(grid), refuse={"start": "no plan to fly"})
    out = run(world)
    assert out.error_code is ErrorCode.START_FAILED and world.commands == ["takeoff", "start", "land"]
    assert not world.armed and states(out)[-2:] == [S.LANDING, S.FAILED]


def test_timeout_lands_and_says_what_is_left():
    grid = field()
    world = FakeWorld(grid, covering_walk(grid))
    out = run(world, timeout_s=8.0)
    assert out.error_code is ErrorCode.TIMEOUT and world.commands[-1] == "land" and not world.armed
    assert "timeout after 8 s:" in out.error_msg and "cells uncovered" in out.error_msg
    assert 0.0 < out.progress.coverage_rate < 1.0


@pytest.mark.parametrize("on_cancel, commands, holding, message", [
    ("hold", ["takeoff", "start", "hold"], True, "canceled: held"),
    ("land", ["takeoff", "start", "hold", "land"], False, "canceled: held, then landed"),
    ("rtl", ["takeoff", "start", "hold", "rtl"], False, "canceled: held, then returned and landed"),
])
def test_cancel_mid_flight_holds_then_does_what_the_goal_says(on_cancel, commands, holding, message):
    grid = field()
    world = FakeWorld(grid, covering_walk(grid), cancel_at_cell=6)
    out = run(world, on_cancel=on_cancel)
    assert out.error_code is ErrorCode.CANCELED and out.error_msg == message
    assert world.commands == commands and world.holding is holding and world.armed is holding
    assert states(out) == [S.IDLE, S.TAKING_OFF, S.COVERING, S.CANCELING, S.DONE]
    assert 0.0 < out.progress.coverage_rate < 1.0 and len(out.flown_path) == 7


def test_cancel_before_takeoff_commands_nothing():
    grid = field()
    world = FakeWorld(grid, covering_walk(grid), cancel_at_cell=0)
    out = run(world)
    assert out.error_code is ErrorCode.CANCELED and out.error_msg == "canceled before takeoff"
    assert world.commands == []


def test_missed_maps_are_counted_as_path_gaps():
    grid = field()
    world = FakeWorld(grid, covering_walk(grid))
    world.dropped_steps = {3, 4}  # these cell entries' maps never reach the executive
    out = run(world)
    assert out.error_code is ErrorCode.NONE and out.path_gaps == 2
    assert out.flown_path == [c for i, c in enumerate(world.walk) if i not in (3, 4)]


def test_link_lost_in_flight_fails_with_link_lost():
    grid = field()
    world = FakeWorld(grid, covering_walk(grid), lose_link_at_cell=4)
    out = run(world)
    assert out.error_code is ErrorCode.LINK_LOST and "link dropped in flight" in out.error_msg
    assert world.commands == ["takeoff", "start"]  # the autopilot's failsafe owns the vehicle now


def test_vehicle_state_that_stops_is_no_link_before_takeoff_and_link_lost_in_flight():
    grid = field()
    world = FakeWorld(grid, covering_walk(grid))
    world.stale_at_cell = 0
    out = run(world)
    assert out.error_code is ErrorCode.NO_LINK
    assert out.error_msg == "vehicle_state stopped (mavlink_bridge not active?) within 5 s"
    world = FakeWorld(grid, covering_walk(grid))
    world.stale_at_cell = 3
    out = run(world)
    assert out.error_code is ErrorCode.LINK_LOST and out.error_msg.startswith("vehicle_state stopped in flight")


def test_an_unexpected_error_in_the_air_lands_and_fails_unknown():
    grid = field()
    world = FakeWorld(grid, covering_walk(grid))
    world.explode_on = "start"
    out = run(world)
    assert out.error_code is ErrorCode.UNKNOWN and out.error_msg == "RuntimeError: service client broke"
    assert world.commands == ["takeoff", "start", "land"] and not world.armed
    assert states(out)[-2:] == [S.LANDING, S.FAILED]


# --- the bridge's plan and the bridge's own end of a flight -------------------------------------
def test_start_waits_for_the_bridges_first_accepted_plan():
    # mission mode: the plan's upload to PX4 is still under way after take-off; a start at once
    # was refused "no accepted plan" (the launch graph's first goal failed START_FAILED so)
    grid = field()
    world = FakeWorld(grid, covering_walk(grid))
    world.plan_at = 3.0  # seconds after the goal: the take-off is instant in this world
    out = run(world)
    assert out.error_code is ErrorCode.NONE, out.error_msg
    assert world.commands.count("start") == 1 and world.commands[:2] == ["takeoff", "start"]
    assert out.progress.complete


def test_no_plan_accepted_in_time_is_start_failed_and_lands():
    grid = field()
    world = FakeWorld(grid, covering_walk(grid))
    world.plan_at = 1e9
    config = ExecutiveConfig(map_wait_s=5.0, link_wait_s=5.0, land_wait_s=10.0, hold_wait_s=5.0, plan_wait_s=4.0)
    out = fly_mission(MissionGoal.checked("cover everything"), world, config, now=world.now, sleep=world.sleep)
    assert out.error_code is ErrorCode.START_FAILED
    assert out.error_msg == "start refused: the bridge accepted no plan within 4 s"
    assert world.commands == ["takeoff", "land"] and not world.armed


@pytest.mark.parametrize("bridge, reason, commands", [
    ("landing", "flight stalled: no progress toward (17.00, 13.00, 0.86) m", ["takeoff", "start", "land"]),
    ("stalled", "flight stalled: no progress for 8 s", ["takeoff", "start", "land"]),
    ("breach", "geofence breach: 1.4 m outside the field; holding", ["takeoff", "start", "land"]),
    # ends another owns: nothing is commanded over them
    ("returning", "geofence breach: returning", ["takeoff", "start"]),
    ("failsafe", "PX4 left OFFBOARD for AUTO.LOITER", ["takeoff", "start"]),
    ("holding", "hold", ["takeoff", "start"]),
])
def test_a_flight_the_bridge_ended_fails_flight_ended_with_the_bridges_words(bridge, reason, commands):
    grid = field()
    world = FakeWorld(grid, covering_walk(grid))
    world.bridge_at_cell = (4, bridge, reason)
    out = run(world)
    assert out.error_code is ErrorCode.FLIGHT_ENDED
    assert out.error_msg == f"the bridge is {bridge}: {reason}"
    assert world.commands == commands and not out.progress.complete
    assert states(out)[-1] is S.FAILED


def test_a_disarm_in_flight_carries_the_bridges_reason():
    grid = field()
    world = FakeWorld(grid, covering_walk(grid))
    world.bridge_at_cell = (3, "idle", "Disarmed by landing")
    world.sleep = _disarm_at(world, 3)
    out = run(world)
    assert out.error_code is ErrorCode.FLIGHT_ENDED
    assert out.error_msg == "the vehicle disarmed in flight (mode AUTO.LOITER): Disarmed by landing"


def test_a_hold_left_from_before_the_start_is_not_an_end():
    # the bridge's last VehicleState before the start said holding (a plan refused on the
    # ground): read after the start, it must not end the mission the start just began
    grid = field()
    world = FakeWorld(grid, covering_walk(grid))
    world.prestart_state = ("holding", "plan refused at cell (0, 0)", 1.5)
    out = run(world)
    assert out.error_code is ErrorCode.NONE and out.progress.complete


def _disarm_at(world: FakeWorld, step: int):
    sleep = world.sleep

    def disarming(dt: float) -> None:
        sleep(dt)
        if world.step >= step:
            world.armed, world.flying, world.mode = False, False, "AUTO.LOITER"
    return disarming


def test_an_instruction_already_in_force_is_asked_as_a_query_not_adopted_again():
    grid = field()
    world = FakeWorld(grid, covering_walk(grid))
    world.in_force = "cover everything"  # the operator said it on the instruction topic first
    assert run(world, instruction="cover everything").error_code is ErrorCode.NONE
    assert world.requests == [("cover everything", False)]
    world = FakeWorld(grid, covering_walk(grid))
    world.in_force = "cover the west half"
    assert run(world, instruction="cover everything").error_code is ErrorCode.NONE
    assert world.requests == [("cover everything", True)] and world.in_force == "cover everything"
    world = FakeWorld(grid, covering_walk(grid))  # "" keeps the planner's (default_instruction ""): a query
    out = fly_mission(MissionGoal.checked("", default_instruction=""), world,
                      ExecutiveConfig(map_wait_s=5.0, link_wait_s=5.0), now=world.now, sleep=world.sleep)
    assert out.error_code is ErrorCode.NONE and world.requests == [("", False)]


# --- vehicle_state's silence, counted on the watcher's own ticks (skypilot.silence) ------------
def _ticked(watch, start: float, end: float, period: float = 0.1) -> None:
    for k in range(1, round((end - start) / period) + 1):
        watch.tick(start + k * period)


def test_a_silent_source_is_judged_at_its_timeout_while_the_watcher_is_served():
    from skypilot.silence import SilenceWatch

    watch = SilenceWatch(2.0)
    assert watch.silent(0.0)  # nothing heard yet
    watch.heard(10.0)
    _ticked(watch, 10.0, 11.9)
    assert not watch.silent(11.95) and watch.silence_s(11.95) == pytest.approx(1.95)
    _ticked(watch, 11.9, 12.1)
    assert watch.silent(12.1)  # 2 s of served silence: the configured time, no grace


def test_the_watchers_own_stall_is_not_the_sources_silence():
    from skypilot.silence import MAX_GAP_S, SilenceWatch

    watch = SilenceWatch(2.0)
    watch.heard(10.0)
    _ticked(watch, 10.0, 10.1)
    # the process stalls 3 s; the poller wakes before the executor's first tick, then the tick,
    # then the message the stall held back
    assert not watch.silent(13.1) and watch.silence_s(13.1) == pytest.approx(0.1 + MAX_GAP_S)
    watch.tick(13.1)
    assert not watch.silent(13.1)
    watch.heard(13.12)
    assert watch.silence_s(13.2) == pytest.approx(0.08)
    # a source that then stops for good: 2 s of served silence after its last message
    _ticked(watch, 13.12, 15.02)
    assert not watch.silent(15.05)
    _ticked(watch, 15.02, 15.22)
    assert watch.silent(15.22)


def test_a_watcher_starved_for_good_still_judges_a_silent_source_within_the_grace():
    from skypilot.silence import GRACE_S, SilenceWatch

    watch = SilenceWatch(2.0)
    watch.heard(10.0)  # then no tick and no message: the executor never serves the node again
    assert not watch.silent(10.0 + 2.0 + GRACE_S - 0.01)
    assert watch.silent(10.0 + 2.0 + GRACE_S + 0.01)
    with pytest.raises(RefusedInputError, match="timeout_s must be > 0 s, got 0"):
        SilenceWatch(0.0)
