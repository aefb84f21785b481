"""The in-flight gate (skypilot.fleet.gate): plans released in segments so that what is flown
has no two drones in one cell at once, and the flown-conflict check (skypilot.fleet.flown).

The drones here are a small kinematic model: each flies the segment it was last sent, one
cell step per ``1 / speed`` seconds, crossing into the next cell half-way; the gate sees each
drone's cell as it changes, as the coordinator sees the vehicles' poses."""

from __future__ import annotations

import pytest

from skypilot.fleet import FleetError
from skypilot.fleet.flown import flown_conflicts
from skypilot.fleet.gate import PlanGate, point_steps

DT = 0.05


class Mover:
    """One drone: flies ``path`` (cells, from the one it is in) at ``speed`` cells/s."""

    def __init__(self, cell, speed=1.0):
        self.cell, self.speed, self.path, self.progress = cell, speed, [], 0.0

    def send(self, cells):
        self.path, self.progress = list(cells), 0.0

    def tick(self):
        if not self.path:
            return
        self.progress += self.speed * DT
        if self.progress >= 0.5 and self.cell != self.path[0]:
            self.cell = self.path[0]
        if self.progress >= 1.0:
            self.path.pop(0)
            self.progress = 0.0


def fly(plans, enforce=True, speeds=None, seconds=30.0):
    """Fly ``plans`` (name -> [start, *cells]) through a gate; the sampled tracks, the gate and
    the time each drone finished its plan."""
    names = list(plans)
    gate = PlanGate(names, speed_m_s=1.0, resolution_m=1.0, enforce=enforce, speeds=dict(speeds or {}))
    movers = {n: Mover(p[0], (speeds or {}).get(n, 1.0)) for n, p in plans.items()}
    for n, p in plans.items():
        gate.moved(n, p[0])
        gate.set_plan(n, p[0], p[1:])
    samples, done = [], {}
    t = 0.0
    while t < seconds and len(done) < len(names):
        for r in gate.releases():
            movers[r.name].send(r.cells)
        for n, m in movers.items():
            before = m.cell
            m.tick()
            if m.cell != before:
                gate.moved(n, m.cell)
            if n not in done and m.cell == plans[n][-1] and not m.path:
                done[n] = t
        t += DT
        samples.append((t, {n: m.cell for n, m in movers.items()}))
    return samples, gate, done


CROSS = {"uav1": [(0, 2), (1, 2), (2, 2), (3, 2), (4, 2)],
         "uav2": [(2, 0), (2, 1), (2, 2), (2, 3), (2, 4)]}


def test_crossing_walks_meet_in_flight_without_the_gate():
    samples, _, done = fly(CROSS, enforce=False)
    found = flown_conflicts(samples)
    assert [c.cell for c in found] == [(2, 2)]
    assert {found[0].a, found[0].b} == {"uav1", "uav2"}
    assert set(done) == {"uav1", "uav2"}


def test_the_gate_makes_one_drone_wait_in_its_cell_until_the_other_has_passed():
    samples, gate, done = fly(CROSS)
    assert flown_conflicts(samples) == []
    assert set(done) == {"uav1", "uav2"}  # both flew their whole plans
    waited = [n for n in CROSS if gate.drones[n].waits]
    assert len(waited) == 1  # one hold, flown by the drone the schedule puts second
    late, first = waited[0], next(n for n in CROSS if n not in waited)
    assert done[late] > done[first] + 0.9  # it waited for about a step
    # while the first drone was in the shared cell the other was outside it, one cell short
    during = [cells for _, cells in samples if cells[first] == (2, 2)]
    assert during and all(cells[late] != (2, 2) for cells in during)


def test_a_fast_drone_passes_first_and_nobody_is_held_up():
    speeds = {"uav1": 0.5, "uav2": 2.0}
    free, _, alone = fly(CROSS, enforce=False, speeds=speeds)
    samples, gate, done = fly(CROSS, speeds=speeds)
    assert flown_conflicts(samples) == [] and flown_conflicts(free) == []
    # the fast drone passes the crossing long before the slow one gets there: the slow one's
    # release stops short of it until then, and neither finishes later than ungated
    assert gate.drones["uav1"].waits == 1 and gate.drones["uav2"].waits == 0
    assert set(done) == set(alone) and all(done[n] <= alone[n] + 2 * DT for n in alone)


def test_a_drone_is_never_released_into_a_cell_another_holds():
    # uav2 hovers in (2, 2) (its plan ends there); uav1's plan passes it: uav1 stops short
    plans = {"uav1": [(0, 2), (1, 2), (2, 2), (3, 2)], "uav2": [(2, 2)]}
    samples, gate, done = fly(plans, seconds=10.0)
    assert flown_conflicts(samples) == []
    assert "uav1" not in done and gate.drones["uav1"].waiting_on == "uav2 holds cell (2, 2)"


def test_a_lost_drone_holds_nothing():
    plans = {"uav1": [(0, 2), (1, 2), (2, 2), (3, 2)], "uav2": [(2, 1), (2, 2)]}
    gate = PlanGate(list(plans), speed_m_s=1.0, resolution_m=1.0)
    for n, p in plans.items():
        gate.moved(n, p[0])
        gate.set_plan(n, p[0], p[1:])
    gate.moved("uav2", (2, 2))
    gate.releases()
    assert gate.drones["uav1"].released < 3
    gate.lose("uav2")
    assert [r.cells for r in gate.releases() if r.name == "uav1"] and gate.drones["uav1"].released == 3


def test_a_new_plan_that_cannot_start_keeps_the_old_segment_held():
    gate = PlanGate(["uav1", "uav2"], speed_m_s=1.0, resolution_m=1.0)
    gate.moved("uav1", (0, 0))
    gate.moved("uav2", (3, 3))
    gate.set_plan("uav1", (0, 0), [(1, 0), (2, 0)])
    assert [r.cells for r in gate.releases()] == [((1, 0), (2, 0))]
    gate.set_plan("uav2", (3, 3), [(3, 2), (3, 1), (3, 0), (2, 0)])
    # uav2 is not released into (2, 0): uav1 holds it (sent, not flown yet)
    out = {r.name: r.cells for r in gate.releases()}
    assert out == {"uav2": ((3, 2), (3, 1), (3, 0))}


def test_unknown_drone_is_refused_with_one_line():
    gate = PlanGate(["uav1"])
    with pytest.raises(FleetError, match="'uav9' is not in the fleet"):
        gate.moved("uav9", (0, 0))


def test_point_steps_follow_sweeps_and_refuse_points_off_the_walk():
    steps = [(0, 0), (1, 0), (1, 1)]
    assert point_steps(steps, [(0, 0), (1, 0), (1, 0), (1, 0), (1, 1)]) == [0, 1, 1, 1, 2]
    assert point_steps(steps, [(0, 0), (1, 1)]) is None
    assert point_steps(steps, [(0, 0), (1, 0)]) is None  # stops short of the last step


def test_swaps_count_as_flown_conflicts():
    samples = [(0.0, {"a": (0, 0), "b": (1, 0)}), (0.1, {"a": (1, 0), "b": (0, 0)}), (0.2, {"a": (2, 0), "b": (0, 1)})]
    found = flown_conflicts(samples)
    assert len(found) == 1 and found[0].t0 == 0.1


def test_the_old_segments_next_cell_stays_held_until_the_drone_moves():
    gate = PlanGate(["uav1", "uav2"], speed_m_s=1.0, resolution_m=1.0)
    gate.moved("uav1", (0, 0))
    gate.moved("uav2", (3, 1))
    gate.set_plan("uav1", (0, 0), [(1, 0), (2, 0)])
    gate.releases()
    gate.set_plan("uav1", (0, 0), [(0, 1)])  # a replan before it left (0, 0)
    gate.releases()
    gate.set_plan("uav2", (3, 1), [(2, 1), (1, 1), (1, 0)])
    assert {r.name: r.cells for r in gate.releases()} == {"uav2": ((2, 1), (1, 1))}
    gate.moved("uav1", (0, 1))  # it flies the new segment: (1, 0) is free
    assert {r.name: r.cells for r in gate.releases()} == {"uav2": ((2, 1), (1, 1), (1, 0))}


def test_a_replan_that_repeats_the_segment_in_flight_is_not_sent_again():
    gate = PlanGate(["uav1"], speed_m_s=1.0, resolution_m=1.0)
    gate.moved("uav1", (0, 0))
    gate.set_plan("uav1", (0, 0), [(1, 0), (2, 0), (3, 0)])
    assert len(gate.releases()) == 1
    gate.moved("uav1", (1, 0))
    gate.set_plan("uav1", (1, 0), [(2, 0), (3, 0)])  # the planner's answer to the same field
    assert gate.releases() == []
    gate.set_plan("uav1", (1, 0), [(1, 1)])  # a different plan goes out
    assert [r.cells for r in gate.releases()] == [((1, 1),)]


# --- hostile input: each refused in one line, the gate unchanged ----------------------------------
@pytest.mark.parametrize("kwargs, words", [
    ({"names": []}, "a fleet needs at least one drone"),
    ({"names": ["uav1", "uav1"]}, "drone names must be unique: 'uav1' appears more than once"),
    ({"speed_m_s": float("nan")}, "gate: speed_m_s must be a finite number > 0, got nan"),
    ({"speed_m_s": float("inf")}, "gate: speed_m_s must be a finite number > 0, got inf"),
    ({"speed_m_s": 0.0}, "gate: speed_m_s must be a finite number > 0, got 0.0"),
    ({"speed_m_s": -5.0}, "gate: speed_m_s must be a finite number > 0, got -5.0"),
    ({"resolution_m": 0.0}, "gate: resolution_m must be a finite number > 0"),
    ({"speeds": {"uav2": -1.0}}, "gate: speeds['uav2'] must be a finite number > 0, got -1.0"),
    ({"speeds": {"uav9": 1.0}}, "gate: speeds names 'uav9', not a drone of the fleet (uav1, uav2)"),
    ({"dwell_steps": float("nan")}, "gate: dwell_steps must be a finite number >= 0, got nan"),
    ({"margin": -0.25}, "gate: margin must be a finite number >= 0, got -0.25"),
])
def test_a_gate_with_a_bad_setting_is_refused_in_one_line(kwargs, words):
    # before: a speed of 0 divided by zero at the first release, NaN scheduled nothing safely
    args = {"names": ["uav1", "uav2"], **kwargs}
    with pytest.raises(FleetError) as exc:
        PlanGate(**args)
    assert str(exc.value) == words or str(exc.value).startswith(words)


@pytest.mark.parametrize("start, cells, words", [
    ((0, 0), [(1, 0), (3, 0)], "plan for uav1: step 2 (3, 0) is not next to step 1 (1, 0)"),
    ((0, 0), [(1, 1)], "plan for uav1: step 1 (1, 1) is not next to step 0 (0, 0)"),
    ((0, 0), [(0, 0)], "plan for uav1: step 1 (0, 0) is not next to step 0 (0, 0)"),
])
def test_a_plan_that_is_not_a_walk_is_refused_and_the_old_plan_stands(start, cells, words):
    gate = PlanGate(["uav1", "uav2"])
    gate.set_plan("uav1", (0, 0), [(0, 1), (0, 2)])
    gate.moved("uav1", (0, 0))
    with pytest.raises(FleetError, match=words.replace("(", r"\(").replace(")", r"\)")):
        gate.set_plan("uav1", start, cells)
    assert gate.drones["uav1"].steps == [(0, 0), (0, 1), (0, 2)]


def test_a_plan_off_the_field_is_named_by_check_walk():
    from skypilot.fleet.gate import check_walk

    with pytest.raises(FleetError, match=r"plan for uav2: step 1 \(-1, 0\) is off the 4 x 3 field"):
        check_walk("uav2", (0, 0), [(-1, 0)], (3, 4))
    with pytest.raises(FleetError, match=r"step 0 \(2147483647, 0\) is off the 4 x 3 field"):
        check_walk("uav2", (2**31 - 1, 0), [], (3, 4))
    check_walk("uav2", (0, 0), [(1, 0), (1, 1)], (3, 4))  # on the field, a walk: no error


def test_a_drone_not_in_the_fleet_is_named():
    gate = PlanGate(["uav1", "uav2"])
    for call in (lambda: gate.set_plan("uav3", (0, 0), [(1, 0)]), lambda: gate.moved("uav3", (0, 0)),
                 lambda: gate.lose("uav3")):
        with pytest.raises(FleetError, match=r"drone 'uav3' is not in the fleet \(uav1, uav2\)"):
            call()
    assert set(gate.drones) == {"uav1", "uav2"} and not gate.lost


def test_a_halted_drone_holds_only_its_cell_and_is_sent_nothing():
    gate = PlanGate(["uav1", "uav2"])
    gate.moved("uav1", (1, 0))
    gate.set_plan("uav1", (1, 0), [(1, 1), (1, 2)])
    gate.moved("uav2", (0, 1))
    gate.set_plan("uav2", (0, 1), [(1, 1), (2, 1)])
    gate.releases()
    gate.halt("uav1")  # its bridge ended the flight in (1, 0): (1, 1) ahead of it is free now
    gate.set_plan("uav2", (0, 1), [(0, 0), (1, 0), (2, 0)])
    [release] = gate.releases()
    assert release.name == "uav2" and release.cells == ((0, 0),)  # stopped short of uav1's cell
    assert gate.drones["uav2"].waiting_on == "uav1 holds cell (1, 0)"
    assert gate.drones["uav1"].held() == {(1, 0)} and gate.drones["uav1"].steps == []
