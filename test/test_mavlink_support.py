"""Shared helpers for the MAVLink tests (no tests here): a simulated vehicle on a free
loopback port, and clients connected to it. Everything waits with a deadline."""

from __future__ import annotations

import time
from collections.abc import Callable

from skypilot.mavlink import BridgeConfig, LinkConfig, MavLink, SafetyLimits, VehicleBridge
from skypilot.sim.faults import FaultConfig
from skypilot.sim.vehicle import SimConfig, SimVehicle

FAST = dict(telemetry_hz=50.0, physics_hz=100.0)
# PX4's start-up (arming refused ~30 s) and height-estimate error, off: for tests of something
# else. Tests of the product's start-up handling keep PX4's defaults or a short start-up.
BOOTED = dict(estimator_startup_s=0.0)
EXACT_HEIGHT = dict(baro_bias_m=0.0, baro_swing_m=0.0, range_error_m=0.0)
# The simulated PX4's GNSS estimate is 0.4-1.2 m off its truth by default, as PX4 SIH's was measured
# (sim_vision.py); the bridge's tests assert distances the bridge computes from the estimate, so they
# fly an exact GNSS unless a test passes its own gps_error_m (test_sim_vision.py tests the error itself).
EXACT_GNSS = dict(gps_error_m=0.0, gps_error_swing_m=0.0)
# the height settings the bridge asks for below its safe altitude: the range finder as reference
RANGE_HEIGHT = {"EKF2_HGT_REF": 2, "EKF2_RNG_CTRL": 2}


def start_sim(faults: FaultConfig | None = None, **kw) -> SimVehicle:
    cfg = SimConfig(url="udpin:127.0.0.1:0", **{**FAST, **EXACT_GNSS, **kw})
    return SimVehicle(cfg, faults).start()


def ready_sim(faults: FaultConfig | None = None, **kw) -> SimVehicle:
    """A vehicle set up as the bridge asks of PX4 (estimator settled, the range finder as height
    reference), for tests of something else than start-up or height handling."""
    params = {**RANGE_HEIGHT, **kw.pop("params", {})}
    return start_sim(faults, **{**BOOTED, "params": params, **kw})


def start_link(sim: SimVehicle, timeout_s: float = 5.0, **kw) -> MavLink:
    link = MavLink(LinkConfig(url=sim.url_for_client, **kw)).start()
    assert link.wait_connected(timeout_s), "no HEARTBEAT from the sim"
    return link


def start_bridge(sim: SimVehicle, link_mode: str = "mission", timeout_s: float = 5.0,
                 link: dict | None = None, limits: dict | None = None, **kw) -> VehicleBridge:
    cfg = BridgeConfig(link=LinkConfig(url=sim.url_for_client, **(link or {})),
                       link_mode=link_mode, limits=SafetyLimits(**(limits or {})), **kw)
    bridge = VehicleBridge(cfg).open()
    assert bridge.wait_ready(timeout_s), "bridge not ready (no link or no HOME_POSITION)"
    return bridge


def wait_until(pred: Callable[[], bool], timeout_s: float, period_s: float = 0.01) -> bool:
    deadline = time.monotonic() + timeout_s
    while time.monotonic() < deadline:
        if pred():
            return True
        time.sleep(period_s)
    return pred()


def lawnmower(width: int = 10, height: int = 10) -> list[tuple[int, int]]:
    """A boustrophedon coverage path over the whole field, 4-connected."""
    return [(x if y % 2 == 0 else width - 1 - x, y) for y in range(height) for x in range(width)]
