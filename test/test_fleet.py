"""The fleet planner: N drones share one field. Every plan set covers every reachable cell with
walks the validator accepts and no two drones in one cell at once; the makespan is never below
its lower bound and falls with more drones; a lost drone's cells go to the others in one
replan; an avoid and a focus region hold for the whole fleet. Fixed search effort throughout."""

from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np
import pytest

from skypilot import cli
from skypilot.bench.config import FleetBenchConfig
from skypilot.bench.episode import episode_map
from skypilot.bench.fleet import fleet_starts, run_fleet_bench, table_md
from skypilot.coverage import CoverageState, reachable_coverage_rate, validate_plan
from skypilot.fleet import (
    Drone,
    DroneWalk,
    FleetError,
    FleetPlanner,
    FleetTask,
    deconflict,
    find_conflicts,
    fleet_compliance,
    makespan_bound,
    replan_without,
    strip_baseline,
)
from skypilot.fleet.coordinator import FleetCoordinator
from skypilot.fleet.mission import fly_fleet_mission, single_drone_time
from skypilot.grid import GridMap, load_map
from skypilot.instruction import parse_instruction
from skypilot.planners.grounded import GroundedPlanner

STEP = 0.4  # s: a 2 m cell at 5 m/s
SAMPLE = Path(__file__).resolve().parents[1] / "config" / "maps" / "sample_field.yaml"


def _fleet(n: int, family: str = "blocks", density: str = "medium", episode: int = 0) -> tuple[GridMap, list[Drone]]:
    grid, start = episode_map(family, density, episode, 0, (10, 10))
    starts = fleet_starts(grid, start, f"t1-{family}-{density}-0-{episode}")
    return grid, [Drone(f"uav{i + 1}", s) for i, s in enumerate(starts[:n])]


def _flown(plan) -> set:
    cells = set()
    for w in plan.walks:
        cells.add(w.drone.start)
        cells.update(w.cells)
    return cells


@pytest.mark.parametrize("family,density", [("blocks", "medium"), ("scattered", "dense")])
@pytest.mark.parametrize("n", [2, 3, 4])
def test_plan_set_covers_every_cell_validly_and_without_conflicts(family, density, n):
    grid, drones = _fleet(n, family, density)
    plan = FleetPlanner().plan(grid, None, drones)
    for w in plan.walks:
        assert validate_plan(grid, w.drone.start, w.cells) == []
    assert _flown(plan) >= set(grid.free_cells())
    assert plan.uncovered() == [] and plan.valid
    assert find_conflicts(plan.walks, plan.schedule.holds, grid.resolution, STEP, 0.25 * STEP) == []
    assert plan.schedule.left == [] and plan.schedule.resolved == len(plan.schedule.found)
    assert plan.makespan_s >= plan.bound.seconds - 1e-9


def test_more_drones_shorter_mission_and_beside_the_bound():
    grid, drones = _fleet(4)
    spans = [FleetPlanner().plan(grid, None, drones[:n]).makespan_moves for n in (1, 2, 3)]
    assert spans[0] > spans[1] > spans[2]
    single = FleetPlanner().plan(grid, None, drones[:1])
    assert single.makespan_moves >= len(grid.free_cells()) - 1  # one walk covers every cell
    assert single.over_bound < 0.1


def test_same_request_same_plan_set():
    grid, drones = _fleet(3)
    a, b = (FleetPlanner().plan(grid, None, drones) for _ in range(2))
    assert [w.cells for w in a.walks] == [w.cells for w in b.walks]
    assert a.schedule.holds == b.schedule.holds


def test_corridor_drones_at_both_ends_meet_the_bound():
    grid = GridMap(np.array([[False] * 9]))
    plan = FleetPlanner().plan(grid, None, [Drone("a", (0, 0)), Drone("b", (8, 0))])
    assert sorted(w.moves for w in plan.walks) == [3, 4]  # 7 cells to cover between them
    assert math.isclose(plan.bound.seconds, 4 * STEP, rel_tol=1e-6)
    assert plan.makespan_moves == 4 and plan.valid


def test_bound_counts_dead_ends_twice():
    # a comb: a 2-row spine (it has cycles: the core) and 5 teeth 3 cells deep (dead ends)
    obs = np.ones((5, 9), dtype=bool)
    obs[:2, :] = False
    for x in (0, 2, 4, 6, 8):
        obs[2:, x] = False
    grid = GridMap(obs)
    task = FleetTask.build(grid, None, None, [Drone("a", (4, 0))])
    b = makespan_bound(task)
    # 17 spine cells + 2 x 15 tooth edges - the deepest tooth's 3 (the walk may end there)
    assert b.min_moves_total == 17 + 2 * 15 - 3
    assert b.which == "dead ends"
    plan = FleetPlanner().plan(grid, None, [Drone("a", (4, 0))])
    assert plan.makespan_moves >= b.min_moves_total
    two = makespan_bound(FleetTask.build(grid, None, None, [Drone("a", (4, 0)), Drone("b", (4, 1))]))
    assert two.min_moves_total == 16 + 2 * 15 - 6  # two walks may end in the two deepest teeth


def _walk(name, start, cells, layer=None):
    d = Drone(name, start, layer=layer)
    pts = [(float(x), float(y)) for x, y in [start, *cells]]
    return DroneWalk(d, list(cells), pts, float(len(cells)), d.seconds(len(cells), 2.0))


def test_crossing_walks_conflict_and_a_hold_resolves_it():
    a = _walk("a", (0, 1), [(1, 1), (2, 1), (3, 1), (4, 1)])
    b = _walk("b", (2, 3), [(2, 2), (2, 1), (2, 0)])
    found = find_conflicts([a, b], [{}, {}], 2.0, STEP, 0.25 * STEP)
    assert found and found[0].cell == (2, 1)
    d = deconflict([a, b], 2.0, STEP, 0.25 * STEP)
    assert d.found and d.left == [] and d.hold_s > 0
    assert find_conflicts([a, b], d.holds, 2.0, STEP, 0.25 * STEP) == []
    assert max(d.seconds) > max(a.seconds, b.seconds) - 1e-9


def test_altitude_layers_keep_crossing_drones_apart():
    a = _walk("a", (0, 1), [(1, 1), (2, 1), (3, 1)], layer=1)
    b = _walk("b", (2, 3), [(2, 2), (2, 1), (2, 0)], layer=2)
    assert find_conflicts([a, b], [{}, {}], 2.0, STEP, 0.25 * STEP) == []
    assert deconflict([a, b], 2.0, STEP, 0.25 * STEP).hold_s == 0


def test_lost_drone_cells_go_to_the_others_in_one_replan():
    grid, drones = _fleet(3)
    plan = FleetPlanner().plan(grid, None, drones)
    flown = {w.drone.name: [w.drone.start, *w.cells[: len(w.cells) // 2]] for w in plan.walks}
    coverage = CoverageState.from_trajectory(grid, [c for path in flown.values() for c in path])
    lost = plan.walks[2].drone.name
    again = replan_without(plan, {n: p[-1] for n, p in flown.items()}, coverage, {lost})
    assert [w.drone.name for w in again.walks] == [d.name for d in drones if d.name != lost]
    assert again.valid
    mission = [c for path in flown.values() for c in path] + [c for w in again.walks for c in w.cells]
    assert reachable_coverage_rate(grid, mission, drones[0].start) == 1.0
    lost_left = set(plan.walks[2].cells[len(plan.walks[2].cells) // 2:]) - set(mission[: sum(map(len, flown.values()))])
    assert lost_left and lost_left <= {c for w in again.walks for c in w.cells}


def test_losing_every_drone_or_an_unknown_one_is_refused():
    grid, drones = _fleet(2)
    plan = FleetPlanner().plan(grid, None, drones)
    pos = {d.name: d.start for d in drones}
    with pytest.raises(FleetError, match="every drone"):
        replan_without(plan, pos, CoverageState.empty(grid), {"uav1", "uav2"})
    with pytest.raises(FleetError, match="'uav9' is not in the fleet"):
        replan_without(plan, pos, CoverageState.empty(grid), {"uav9"})


def test_avoid_and_focus_hold_for_every_drone():
    grid, drones = _fleet(3, "blocks", "sparse")
    spec = parse_instruction("avoid quadrant I and search quadrant III carefully", 10, 10)
    avoid = spec.avoid_cells()
    drones = [d for d in drones if d.start not in avoid] or drones
    plan = FleetPlanner().plan(grid, None, drones, spec)
    assert plan.valid and len(plan.walks) >= 2
    for w in plan.walks:
        assert not set(w.cells) & avoid
        assert validate_plan(grid, w.drone.start, w.cells, avoid) == []
    report = fleet_compliance(spec, plan)
    assert report.violations == ()
    assert report.by_kind()["avoid"] == 1.0 and report.by_kind()["focus"] == 1.0
    assert report.overall == 1.0
    focus = spec.required_cells(grid.free_cells()) & {c for d in spec.directives if d.kind.value == "focus" for c in d.cells}
    owners = {w.drone.name for w in plan.walks if set(w.cells) & focus}
    assert focus <= _flown(plan) and owners  # the focus cells are covered by the fleet together


def test_a_drone_entering_the_avoid_region_makes_fleet_e_zero():
    grid, drones = _fleet(2, "blocks", "sparse")
    spec = parse_instruction("avoid quadrant I", 10, 10)
    plan = FleetPlanner().plan(grid, None, drones)  # planned without the spec: someone flies quadrant I
    assert fleet_compliance(spec, plan).overall == 0.0


def test_fleet_beats_the_strip_baseline_here():
    grid, drones = _fleet(3, "scattered", "sparse")
    plan = FleetPlanner().plan(grid, None, drones)
    base = strip_baseline(FleetTask.build(grid, None, None, drones))
    assert base.valid
    assert plan.makespan_s < base.makespan_s


def test_bad_fleets_are_refused_in_one_line():
    grid, _ = _fleet(1)
    obstacle = next((x, y) for y in range(10) for x in range(10) if grid.obstacles[y, x])
    free = grid.free_cells()
    with pytest.raises(FleetError, match=r"drone b: start .* is not a free cell"):
        FleetPlanner().plan(grid, None, [Drone("a", free[0]), Drone("b", obstacle)])
    with pytest.raises(FleetError, match="'a' appears more than once"):
        FleetPlanner().plan(grid, None, [Drone("a", free[0]), Drone("a", free[1])])
    with pytest.raises(FleetError, match="at least one drone"):
        FleetPlanner().plan(grid, None, [])
    with pytest.raises(FleetError, match="speed_m_s must be a positive number"):
        Drone("a", free[0], speed_m_s=0)


def test_bench_fleet_tiny_run_writes_its_table(tmp_path, capsys):
    cfg = FleetBenchConfig(drones=(1, 2), table1_episodes=1, families=("blocks",), sizes=())
    doc = run_fleet_bench(cfg)
    assert len(doc["rows"]) == 3 * 2 and all(r["fleet"]["valid"] for r in doc["rows"])
    assert "| table1 blocks sparse | 2 |" in table_md(doc)
    rc = cli.main(["bench", "fleet", "--out", str(tmp_path / "f"), "--drones", "2", "--table1-episodes", "1", "--sizes", ""])
    assert rc == 0
    saved = json.loads((tmp_path / "f" / "results.json").read_text())
    assert saved["summary"] and (tmp_path / "f" / "command.txt").read_text().startswith("skypilot bench fleet")
    assert cli.main(["bench", "fleet", "--out", str(tmp_path / "g"), "--drones", "7"]) == 2
    assert "--drones" in capsys.readouterr().err


def _sample_fleet(n: int):
    grid = load_map(SAMPLE)
    return grid, [Drone(f"uav{i + 1}", (i, 0)) for i in range(n)]


def test_three_drones_fly_the_sample_field_in_about_a_third_of_the_time():
    grid, drones = _sample_fleet(3)
    mission = fly_fleet_mission(grid, drones)
    assert mission.reachable_cr == 1.0 and mission.collisions == 0
    assert mission.conflicts_left == 0
    ratio = mission.mission_s / single_drone_time(grid, drones[0])
    assert 0.3 < ratio < 0.4  # 0.348 at this effort: 12.1 s against 34.8 s


def test_a_drone_cut_off_mid_mission_the_others_cover_its_cells():
    grid, drones = _sample_fleet(3)
    whole = fly_fleet_mission(grid, drones)
    cut = 0.5 * whole.plans[0].schedule.seconds[1]
    mission = fly_fleet_mission(grid, drones, losses={"uav2": cut})
    assert mission.lost == ["uav2"] and len(mission.plans) == 2
    assert mission.reachable_cr == 1.0 and mission.collisions == 0 and mission.conflicts_left == 0
    planned = set(whole.plans[0].walks[1].cells)
    flown_by_lost = set(mission.flown["uav2"])
    left_over = planned - flown_by_lost
    assert left_over and left_over <= set(mission.flown["uav1"]) | set(mission.flown["uav3"])
    assert mission.mission_s > whole.mission_s


def test_coordinator_views_split_the_work_and_share_what_was_covered():
    grid, drones = _fleet(2)
    coord = FleetCoordinator(grid, drones)
    plan = coord.resplit()
    a, b = (set(plan.part(i)) for i in range(2))
    va, vb = coord.view("uav1"), coord.view("uav2")
    assert all(va[y, x] == 0 for x, y in a) and all(va[y, x] > 0 for x, y in b)
    assert all(vb[y, x] == 0 for x, y in b)
    # uav2 flies over a cell of uav1's part: it is covered in uav1's view at once
    def walk_of_uav1() -> list:
        return GroundedPlanner().plan(grid, CoverageState(coord.view("uav1").astype(np.int32)), drones[0].start).cells

    before = walk_of_uav1()
    c = before[-1]  # the last cell uav1 would cover
    flown = np.zeros(grid.obstacles.shape, dtype=np.int64)
    flown[c[1], c[0]] = 1
    assert coord.report("uav2", visits=flown) is False
    assert coord.view("uav1")[c[1], c[0]] > 0
    after = walk_of_uav1()
    assert set(after) >= a - {c} and len(after) < len(before)  # the walk no longer flies out to c


def test_coordinator_found_obstacle_and_lost_drone_resplit():
    grid, drones = _fleet(3)
    coord = FleetCoordinator(grid, drones)
    coord.resplit()
    free = [c for c in grid.free_cells() if c not in {d.start for d in drones}]
    rock = free[len(free) // 2]
    found = np.zeros(grid.obstacles.shape, dtype=bool)
    found[rock[1], rock[0]] = True
    assert coord.report("uav1", obstacles=found) is True
    plan = coord.resplit()
    assert all(rock not in w.cells for w in plan.walks) and plan.valid
    plan = coord.lose("uav3")
    assert plan.names == ["uav1", "uav2"] and plan.valid
    assert coord.view("uav3").min() >= 0 and (coord.view("uav3")[~coord.field().obstacles] > 0).all()
    with pytest.raises(FleetError, match="'uav7' is not in the fleet"):
        coord.report("uav7", cell=(0, 0))


def test_never_above_the_baseline_on_the_map_where_balancing_lost_a_move():
    # bench 64 x 64 blocks 15 %, seed 0, episode 0, N = 2: the balanced split's walks came out
    # at 1,773 moves against the baseline strips' 1,772 at the same final effort (balancing
    # judges splits at its lower effort); the planner now keeps the better of the two, and
    # balances the strips further at the final effort when they win (1,767 here)
    from skypilot.bench.scale_maps import scale_episode  # noqa: PLC0415

    grid, start, key = scale_episode("blocks", 0.15, 64, 0, 0)
    drones = [Drone(f"uav{i + 1}", s) for i, s in enumerate(fleet_starts(grid, start, key)[:2])]
    fleet = FleetPlanner().plan(grid, None, drones)
    base = strip_baseline(FleetTask.build(grid, None, None, drones))
    assert fleet.valid and fleet.makespan_moves < base.makespan_moves == 1772
