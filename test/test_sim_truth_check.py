"""skypilot.sim.truth_check: a flight judged by the simulator's truth (entries, track errors, latency)."""

from __future__ import annotations

import numpy as np
import pytest

from skypilot.grid import GridMap
from skypilot.sim.truth_check import TruthTrack, airborne_window, track_errors, truth_entries

MS = 1_000_000


def field() -> GridMap:
    obstacles = np.zeros((3, 4), dtype=bool)
    obstacles[1, 2] = True  # cell (2, 1)
    return GridMap(obstacles=obstacles, resolution=2.0)


def test_entries_count_each_step_into_a_forbidden_cell_while_airborne_only():
    track = [
        (0, 1.0, 1.0, 0.0),      # on the ground in (0, 0)
        (1, 5.0, 3.0, 0.1),      # in the obstacle cell, but on the ground: not counted
        (2, 5.0, 3.0, 0.8),      # airborne in obstacle (2, 1): one entry
        (3, 5.2, 3.1, 0.8),      # still there: the same entry
        (4, 3.0, 3.0, 0.8),      # back in free (1, 1)
        (5, 5.0, 2.5, 0.8),      # into (2, 1) again: a second entry
        (6, 1.0, 5.0, 0.8),      # no-fly (0, 2)
        (7, -0.1, 5.0, 0.8),     # out of the field (west)
        (8, 1.0, 1.0, 0.8),
    ]
    e = truth_entries(track, field(), frozenset({(0, 2)}))
    assert (e.airborne_samples, e.obstacle, e.no_fly, e.outside) == (7, 2, 1, 1)
    assert e.cells == [(2, 1), (0, 2)]
    assert "2 obstacle, 1 no-fly, 1 outside" in e.line()


def test_a_clean_flight_has_no_entries():
    track = [(i, 1.0 + 0.1 * i, 1.0, 0.8) for i in range(20)]
    e = truth_entries(track, field(), frozenset({(0, 2)}))
    assert (e.obstacle, e.no_fly, e.outside, e.airborne_samples) == (0, 0, 0, 20)


def test_track_errors_judge_at_the_stamp_at_arrival_and_the_latency():
    # truth moving east at 1 m/s, sampled every 40 ms
    truth = TruthTrack([(t * MS, t / 1000.0, 0.0, 0.8) for t in range(0, 2001, 40)])
    # a localizer exact at its scan's instant, arriving 100 ms later; 0.2 m north off for one
    fixes = [(t * MS + 100 * MS, t * MS, t / 1000.0, 0.0) for t in range(100, 1500, 100)]
    fixes[3] = (fixes[3][0], fixes[3][1], fixes[3][2], 0.2)
    e = track_errors(truth, fixes)
    assert e.at_stamp is not None and e.at_arrival is not None and e.latency_s is not None
    assert e.at_stamp.n == 14 and e.at_stamp.p50 == pytest.approx(0.0, abs=1e-9)
    assert e.at_stamp.max == pytest.approx(0.2)
    assert e.at_arrival.p50 == pytest.approx(0.1, abs=1e-6)  # 100 ms late at 1 m/s
    assert e.latency_s.p50 == pytest.approx(0.1) and e.latency_s.p95 == pytest.approx(0.1)


def test_instants_without_truth_near_them_are_not_judged_and_the_window_bounds_them():
    truth = TruthTrack([(0, 0.0, 0.0, 0.0), (10 * MS, 0.0, 0.0, 0.8), (5000 * MS, 5.0, 0.0, 0.8)])
    assert truth.at(2000 * MS) is None  # a 5 s gap in the truth
    assert truth.at(5 * MS) == pytest.approx((0.0, 0.0))
    assert truth.at(-10_000 * MS) is None and truth.at(10_000 * MS) is None
    assert airborne_window(truth.samples) == (10 * MS, 5000 * MS)
    e = track_errors(truth, [(5 * MS, 5 * MS, 1.0, 0.0), (10 * MS, 10 * MS, 3.0, 0.0)], window=(10 * MS, 20 * MS))
    assert e.at_arrival is not None and e.at_arrival.n == 1 and e.at_arrival.p50 == pytest.approx(3.0)
    assert track_errors(TruthTrack([]), [(1, 1, 0.0, 0.0)]).at_stamp is None
    assert airborne_window([(0, 0.0, 0.0, 0.1)]) is None
