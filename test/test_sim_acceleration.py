"""The simulated vehicle's horizontal acceleration limit (sim_physics.PhysicsMixin._accelerated,
``SimConfig.max_acc_m_s2``): PX4 SIH's truth changes speed at p99 2.9-3.0 m/s^2 in OFFBOARD, the
old point mass at any rate (4 m/s in one 20 ms step). Stepped by hand as ``_physics`` steps it."""

from __future__ import annotations

import math

import pytest

from skypilot.sim.sim_config import SimConfig
from skypilot.sim.vehicle import SimVehicle

DT = 0.02


def fly(acc: float, target: tuple[float, float], seconds: float, speed: float = 4.0) -> tuple[SimVehicle, list[float]]:
    """The vehicle from rest at (0, 0) towards ``target`` (NED); its horizontal speed each step."""
    v = SimVehicle(SimConfig(estimator_startup_s=0.0, max_acc_m_s2=acc))
    v.pos, v.vel = [0.0, 0.0, -1.0], [0.0, 0.0, 0.0]
    speeds = []
    for _ in range(int(round(seconds / DT))):
        new = v._step([target[0], target[1], -1.0], speed, DT)
        v.vel = [(n - p) / DT for n, p in zip(new, v.pos)]
        v.pos = new
        speeds.append(math.hypot(v.vel[0], v.vel[1]))
    return v, speeds


def test_from_rest_the_speed_grows_at_the_limit_and_without_one_in_a_step() -> None:
    _, limited = fly(3.0, (100.0, 0.0), 2.0)
    assert limited[0] == pytest.approx(3.0 * DT, rel=1e-6)
    assert limited[int(0.5 / DT) - 1] == pytest.approx(1.5, rel=1e-3)  # 3 m/s^2 for 0.5 s
    assert max(limited) == pytest.approx(4.0)
    _, unlimited = fly(0.0, (100.0, 0.0), 0.1)
    assert unlimited[0] == pytest.approx(4.0)


def test_it_brakes_to_stop_on_the_target_without_overshooting() -> None:
    v, speeds = fly(3.0, (4.0, 0.0), 6.0)
    assert v.pos[0] == pytest.approx(4.0, abs=1e-3) and speeds[-1] < 1e-3
    assert max(v.pos[0] for _ in [0]) <= 4.0 + 1e-3
    assert max(speeds) < 3.5  # 4 m is too short to reach 4 m/s and stop: peak sqrt(3 x 4) = 3.46
    changes = [abs(b - a) / DT for a, b in zip(speeds, speeds[1:])]
    assert max(changes) <= 3.0 + 1e-6


def test_a_turn_changes_the_velocity_at_the_limit() -> None:
    v = SimVehicle(SimConfig(estimator_startup_s=0.0, max_acc_m_s2=3.0))
    v.pos, v.vel = [0.0, 0.0, -1.0], [2.0, 0.0, 0.0]  # north at 2 m/s, then a target due east
    new = v._step([0.0, 50.0, -1.0], 2.0, DT)
    vel = [(n - p) / DT for n, p in zip(new, v.pos)]
    assert math.hypot(vel[0] - 2.0, vel[1]) == pytest.approx(3.0 * DT, rel=1e-6)
