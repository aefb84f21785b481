"""A take-off on a wrong first fix is refused (issue 21 item 2; s18 m6 on PX4 SIH: the localizer's
fixes on the ground 1.4 m off, PX4 fused them, the bridge took off and the flight left the field):
before arming, the localizer's pose and PX4's estimate must agree and lie near the start cell's
centre for ``start_fix.hold_s``, waited for (bounded) and refused with the reason otherwise."""

from __future__ import annotations

import threading
import time

import pytest
from test_mavlink_support import wait_until

from skypilot.mavlink import BridgeConfig, LinkConfig, VehicleBridge
from skypilot.mavlink.frames import FieldFrame, GeoPoint
from skypilot.mavlink.safety import SafetyLimits
from skypilot.mavlink.start_fix import StartFix, StartFixConfig, disagreement
from skypilot.mavlink.vision import VisionConfig, VisionPose
from skypilot.sim.sim_config import PX4_SITL_HOME, SimConfig
from skypilot.sim.vehicle import SimVehicle
from skypilot.validation import ValidationError

CENTRE = (3.0, 3.0)  # the centre of cell (1, 1), where the vehicle stands
GPS_OFF = {"EKF2_GPS_CTRL": 0.0, "EKF2_EV_CTRL": 1.0, "EKF2_EV_DELAY": 10.0, "EKF2_HGT_REF": 2.0,
           "EKF2_RNG_CTRL": 2.0, "EKF2_EVP_NOISE": 0.05}


def test_the_position_is_believable_only_near_the_start_and_in_agreement():
    ok = disagreement((3.1, 2.9), (3.0, 3.05), CENTRE, 0.5, vision=True)
    assert ok == ""
    # s18 m6: the pose a cell off, PX4's estimate on it: they agree, the start cell does not
    m6 = disagreement((4.0, 4.0), (3.95, 4.05), CENTRE, 0.5, vision=True)
    assert "the localizer's pose (4.00, 4.00) m is 1.41 m from the start cell's centre (3.00, 3.00)" in m6
    apart = disagreement((3.0, 3.0), (3.8, 3.0), CENTRE, 0.5, vision=True)
    assert "are 0.80 m apart" in apart
    assert disagreement(None, (3.0, 3.0), CENTRE, 0.5, vision=True) == "no recent pose from the localizer"
    assert disagreement((3.0, 3.0), None, None, 0.5, vision=True) == "no position from the autopilot"
    # no start cell configured: the agreement alone; no vision: PX4's estimate against the start
    assert disagreement((4.0, 4.0), (3.95, 4.05), None, 0.5, vision=True) == ""
    assert "the autopilot's estimate (4.00, 3.00) m is 1.00 m" in disagreement(None, (4.0, 3.0), CENTRE, 0.5, False)


NAN, INF = float("nan"), float("inf")


@pytest.mark.parametrize("bad", [(NAN, 3.0), (3.0, NAN), (INF, 3.0), (3.0, -INF)])
def test_a_non_finite_estimate_or_pose_is_never_believable(bad):
    # "d > max" is False for a NaN distance: a NaN fix passed (V1 item 3)
    for start in (CENTRE, None):
        assert "the autopilot's estimate is not finite" in disagreement((3.0, 3.0), bad, start, 0.5, True)
        assert "the autopilot's estimate is not finite" in disagreement(None, bad, start, 0.5, False)
        assert "the localizer's pose is not finite" in disagreement(bad, (3.0, 3.0), start, 0.5, True)
    fix = StartFix(StartFixConfig(max_offset_m=0.5, hold_s=0.0))
    fix.observe(0.0, bad, bad, CENTRE, True)
    assert fix.problem and not fix.held(10.0)


class _Lpos:
    """A LOCAL_POSITION_NED as pymavlink hands it over."""

    def __init__(self, x: float, y: float) -> None:
        self.x, self.y, self.z, self.vx, self.vy, self.vz = x, y, -0.1, 0.0, 0.0, 0.0

    def get_type(self) -> str:
        return "LOCAL_POSITION_NED"


@pytest.mark.parametrize("bad", [(NAN, 1.0), (1.0, NAN), (INF, 1.0), (1.0, -INF)])
def test_the_bridge_keeps_no_non_finite_local_position(bad):
    bridge = VehicleBridge(BridgeConfig(link=LinkConfig(url="udpin:127.0.0.1:0")))
    bridge._on_message(_Lpos(1.0, 2.0))
    bridge._on_message(_Lpos(*bad))
    assert bridge._pos_ned is not None and bridge._pos_ned[:2] == (1.0, 2.0)


class _ArmRecorder:
    def __init__(self) -> None:
        self.arms = 0

    def arm(self, _on: bool):
        self.arms += 1
        raise AssertionError("armed on a position that is not believable")


def _not_ready_bridge(monkeypatch, at_ned: tuple[float, float]) -> tuple[VehicleBridge, _ArmRecorder]:
    """A bridge (no link) whose autopilot never says ready to arm, the vehicle standing at
    ``at_ned`` (field NED, the field origin at home), start cell (1, 1)."""
    bridge = VehicleBridge(BridgeConfig(
        link=LinkConfig(url="udpin:127.0.0.1:0"), mission_takeoff="auto", start_cell=(1, 1),
        start_fix=StartFixConfig(max_offset_m=0.5, hold_s=0.3), arm_timeout_s=0.2))
    recorder = _ArmRecorder()
    monkeypatch.setattr(bridge, "_need_link", lambda: None)
    monkeypatch.setattr(bridge.link, "_connected", type("On", (), {"is_set": lambda self: True})())
    monkeypatch.setattr(bridge.readiness, "wait", lambda *a, **k: "not ready to arm: stub")
    monkeypatch.setattr(bridge, "commands", recorder)
    monkeypatch.setattr(bridge, "position_enu", lambda: (at_ned[1], at_ned[0], 0.0))
    return bridge, recorder


def test_the_arm_after_a_not_ready_deadline_still_needs_a_believable_start(monkeypatch):
    # V1 item 4: not ready by the deadline, "one arm all the same" skipped the start-fix check
    bridge, recorder = _not_ready_bridge(monkeypatch, (5.0, 5.0))  # 2.83 m from the start centre
    out = bridge.arm()
    assert not out.ok and recorder.arms == 0, out.message
    assert "not ready to arm: stub" in out.message and "from the start cell's centre" in out.message


def test_it_must_hold_without_a_break():
    fix = StartFix(StartFixConfig(max_offset_m=0.5, hold_s=2.0))
    for t in (0.0, 1.0, 1.9):
        fix.observe(t, (3.0, 3.0), (3.0, 3.0), CENTRE, True)
    assert not fix.held(1.9)
    fix.observe(2.0, (4.0, 3.0), (3.0, 3.0), CENTRE, True)  # one bad sample: from the start again
    fix.observe(3.0, (3.0, 3.0), (3.0, 3.0), CENTRE, True)
    assert not fix.held(4.9) and fix.held(5.0)


@pytest.mark.parametrize("bad", [{"max_offset_m": 0.0}, {"hold_s": -1.0}, {"hold_s": float("nan")}])
def test_bad_settings_are_refused(bad):
    with pytest.raises(ValidationError, match="start_fix_"):
        BridgeConfig(start_fix=StartFixConfig(**bad)).validate()
    with pytest.raises(ValidationError, match="start_cell"):
        BridgeConfig(start_cell=(-1, 0)).validate()


@pytest.mark.parametrize("cell", [(10, 0), (0, 10), (99, 99), (-1, 0)])
def test_a_start_cell_outside_the_field_is_refused_by_name(cell):
    # V1 item 7: (10, 0) of a 10 x 10 field passed validation; its centre anchored the start fix
    limits = SafetyLimits(field_width=10, field_height=10)
    with pytest.raises(ValidationError, match=r"start_cell must be a cell X,Y of the field \(10 x 10"):
        BridgeConfig(limits=limits, start_cell=cell).validate()
    BridgeConfig(limits=limits, start_cell=(9, 9)).validate()


def test_a_field_adopted_later_must_hold_the_start_cell():
    bridge = VehicleBridge(BridgeConfig(link=LinkConfig(url="udpin:127.0.0.1:0"),
                                        limits=SafetyLimits(field_width=10, field_height=10), start_cell=(8, 8)))
    with pytest.raises(ValidationError, match="start_cell must be a cell X,Y of the field \\(6 x 6"):
        bridge.set_field(6, 6, 2.0, (0.0, 0.0))
    assert bridge.field_geometry()[:2] == (10, 10)  # not adopted
    bridge.set_field(12, 12, 2.0, (0.0, 0.0))
    assert bridge.field_geometry()[:2] == (12, 12)


class Poses:
    """The localizer's stand-in at 10 Hz: ``at`` (field ENU), changeable."""

    def __init__(self, bridge: VehicleBridge, at: tuple[float, float]) -> None:
        self.bridge, self.at, self.stop = bridge, at, threading.Event()
        self.thread = threading.Thread(target=self._run, daemon=True)
        self.thread.start()

    def _run(self) -> None:
        while not self.stop.wait(0.1):
            now = time.time()
            self.bridge.send_vision(VisionPose(self.at[0], self.at[1], 0.0, 1e-3, 1e-3, 0.0, now), now)

    def close(self) -> None:
        self.stop.set()
        self.thread.join(2.0)


def test_a_take_off_on_a_fix_a_cell_off_waits_then_is_refused_and_flies_once_the_fix_is_right():
    field = FieldFrame(geo_origin=PX4_SITL_HOME)
    lat, lon = field.enu_to_geo(*CENTRE)
    sim = SimVehicle(SimConfig(url="udpin:127.0.0.1:0", home=GeoPoint(lat, lon, PX4_SITL_HOME.alt_m),
                               estimator_startup_s=0.0, params=GPS_OFF)).start()
    bridge = VehicleBridge(BridgeConfig(
        link=LinkConfig(url=sim.url_for_client), link_mode="offboard", origin_lat=PX4_SITL_HOME.lat_deg,
        origin_lon=PX4_SITL_HOME.lon_deg, vision=VisionConfig("on"), offboard_warmup_s=1.0,
        start_cell=(1, 1), start_fix=StartFixConfig(max_offset_m=0.5, hold_s=1.0), arm_timeout_s=8.0)).open()
    poses = None
    try:
        assert wait_until(lambda: bridge.vision.decided and bridge.flies_on_vision, 15.0), bridge.status().vision
        poses = Poses(bridge, (CENTRE[0] + 1.0, CENTRE[1] + 1.0))  # s18 m6: 1.4 m off, a cell off
        assert wait_until(lambda: bridge.position_enu() is not None, 15.0)
        t0 = time.monotonic()
        out = bridge.takeoff(0.0)
        assert not out.ok and "position at the start is not believable" in out.message, out.message
        assert "1.41 m from the start cell's centre (3.00, 3.00)" in out.message, out.message
        assert time.monotonic() - t0 < 8.0 + 2.0  # bounded by the arm deadline
        assert not sim.snapshot()["armed"]
        poses.at = CENTRE  # the localizer locks on where the vehicle is
        out = bridge.takeoff(0.0)
        assert out.ok, out.message
        assert wait_until(lambda: sim.snapshot()["armed"], 5.0)
    finally:
        if poses is not None:
            poses.close()
        bridge.close()
        sim.stop()
