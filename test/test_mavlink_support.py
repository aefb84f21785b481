"""Shared helpers for the MAVLink tests (no tests here): a simulated vehicle on a free
loopback port, and clients connected to it. Everything waits with a deadline."""

from __future__ import annotations

import time

from waiting import wait_until  # noqa: F401 - the MAVLink tests import it from here

from skypilot.mavlink import BridgeConfig, LinkConfig, MavLink, SafetyLimits, VehicleBridge
from skypilot.mavlink.estimate import EstimateWatch, SettleConfig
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


# Before a take-off the bridge waits for the ground estimate to hold still for SettleConfig's
# window (2 s, after the estimator's first ESTIMATOR_STATUS: up to 1 s more). A simulated vehicle
# whose estimate is exact from the start (no estimator start-up, exact GNSS, no other horizontal
# source set) reports one position and speed 0 on the ground, so every window says the same:
# its bridges wait SHORT_SETTLE, 1.7 s less a take-off (session 21, F1: 15 take-offs were 40 s
# of test_bridge_reanchor + test_bridge_races' 175 s). Where the estimate moves (a start-up, a
# GNSS error) the bridge keeps the product's window, as does a test that passes settle=.
# The simulated PX4 starts its 1 Hz ESTIMATOR_STATUS with its other streams, so the first one
# reaches the bridge before it has locked on and is dropped: a bridge that connects at the sim's
# start always heard the estimator 1 s late. For those same vehicles the next one is sent once the
# bridge is ready (PX4's stream, in a phase that suits the test; ESTIMATOR_STATUS is read only for
# its flags, which never change on such a vehicle): 0.9 s less again.
SHORT_SETTLE = SettleConfig(window_s=0.3)
ESTIMATOR_STATUS = 230


def estimate_exact_from_the_start(sim: SimVehicle) -> bool:
    c = sim.config
    return (c.estimator_startup_s <= 0.0 and c.gps_error_m == 0.0 and c.gps_error_swing_m == 0.0
            and not any(k.startswith(("EKF2_EV", "EKF2_GPS")) for k in c.params))


def start_bridge(sim: SimVehicle, link_mode: str = "mission", timeout_s: float = 5.0,
                 link: dict | None = None, limits: dict | None = None,
                 settle: SettleConfig | None = None, **kw) -> VehicleBridge:
    cfg = BridgeConfig(link=LinkConfig(url=sim.url_for_client, **(link or {})),
                       link_mode=link_mode, limits=SafetyLimits(**(limits or {})), **kw)
    bridge = VehicleBridge(cfg)
    exact = settle is None and estimate_exact_from_the_start(sim)
    if exact:
        settle = SHORT_SETTLE
    if settle is not None:
        bridge.estimate = EstimateWatch(settle)  # before open(): the link's first frames feed it
    bridge.open()
    assert bridge.wait_ready(timeout_s), "bridge not ready (no link or no HOME_POSITION)"
    if exact:
        with sim._lock:  # the stream's next one now (a stream turned off stays off)
            sim._next_due[ESTIMATOR_STATUS] = time.monotonic()
    return bridge


def lawnmower(width: int = 10, height: int = 10) -> list[tuple[int, int]]:
    """A boustrophedon coverage path over the whole field, 4-connected."""
    return [(x if y % 2 == 0 else width - 1 - x, y) for y in range(height) for x in range(width)]
