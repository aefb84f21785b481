"""The autopilot's height source, and the altitude the bridge will fly on it.

A low flight (0.8 m over a 2 m grid) is only as safe as the height estimate. PX4's EKF2 takes
its height from ``EKF2_HGT_REF`` (0 baro, 1 GNSS, 2 range finder, 3 vision); with baro or GNSS
the estimate of a SITL quadrotor was measured 1.6 m low to 2.1 m high, with the range finder
as reference (``EKF2_HGT_REF 2``, ``EKF2_RNG_CTRL 2``) within 0.13 m. So:

* ``precise``: the height reference is the range finder (with ``EKF2_RNG_CTRL`` not 0) or
  vision;
* a flight below ``safe_altitude_m`` on any other known source is raised to it with a warning
  (``height_policy`` ``raise``), refused (``refuse``), or flown as asked (``off``);
* an autopilot that does not answer for ``EKF2_HGT_REF`` (not PX4's EKF2) is not judged: the
  altitude stays as asked and the bridge says the source is unknown.

``read_height_params`` asks for both parameters at once (one round trip, a short timeout: an
autopilot without them must not hold up the start).
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass

from .link import MavLink
from .params import decode_param_value

HEIGHT_POLICIES = ("raise", "refuse", "off")
HEIGHT_PARAMS = ("EKF2_HGT_REF", "EKF2_RNG_CTRL")
HGT_REF_NAMES = {0: "barometer", 1: "GNSS", 2: "range finder", 3: "vision"}
HGT_REF_RANGE, HGT_REF_VISION = 2, 3
MAV_SENSOR_ROTATION_PITCH_270 = 25  # a DISTANCE_SENSOR looking down


@dataclass(frozen=True)
class HeightSource:
    hgt_ref: float | None = None    # EKF2_HGT_REF; None: not answered
    rng_ctrl: float | None = None   # EKF2_RNG_CTRL; None: not answered

    @property
    def known(self) -> bool:
        return self.hgt_ref is not None

    @property
    def precise(self) -> bool:
        if self.hgt_ref is None:
            return False
        ref = int(self.hgt_ref)
        return ref == HGT_REF_VISION or (ref == HGT_REF_RANGE
                                         and (self.rng_ctrl is None or int(self.rng_ctrl) != 0))

    def describe(self) -> str:
        if self.hgt_ref is None:
            return "height source unknown (no EKF2_HGT_REF from the autopilot)"
        name = HGT_REF_NAMES.get(int(self.hgt_ref), f"source {int(self.hgt_ref)}")
        rng = "" if self.rng_ctrl is None else f", EKF2_RNG_CTRL {int(self.rng_ctrl)}"
        return f"height reference {name} (EKF2_HGT_REF {int(self.hgt_ref)}{rng})"


@dataclass(frozen=True)
class AltitudeDecision:
    altitude_m: float | None  # what to fly; None: refused
    message: str = ""         # the warning (raised) or the refusal; "" when flown as asked


def decide_altitude(requested_m: float, source: HeightSource, safe_m: float,
                    policy: str) -> AltitudeDecision:
    """The altitude to fly for ``requested_m`` on ``source`` under ``policy``."""
    if policy == "off" or not source.known or source.precise or requested_m >= safe_m:
        return AltitudeDecision(requested_m)
    why = (f"{requested_m:.2f} m is below the safe {safe_m:.2f} m without a range-finder height "
           f"reference ({source.describe()}; set EKF2_HGT_REF 2 and EKF2_RNG_CTRL 2)")
    if policy == "refuse":
        return AltitudeDecision(None, f"refused: {why}")
    return AltitudeDecision(safe_m, f"raised to {safe_m:.2f} m: {why}")


def range_height(msg) -> float:
    """Metres below a downward DISTANCE_SENSOR, NaN when it does not look down or reads out
    of its range."""
    if getattr(msg, "orientation", MAV_SENSOR_ROTATION_PITCH_270) != MAV_SENSOR_ROTATION_PITCH_270:
        return math.nan
    d = msg.current_distance
    if d <= 0 or d < msg.min_distance or (msg.max_distance > 0 and d >= msg.max_distance):
        return math.nan
    return d / 100.0


def read_height_params(link: MavLink, timeout_s: float = 0.6, attempts: int = 2) -> HeightSource:
    """EKF2_HGT_REF and EKF2_RNG_CTRL in one round trip; None for each not answered."""
    got: dict[str, float] = {}
    with link.subscribe({"PARAM_VALUE"}) as sub:
        for _ in range(attempts):
            for name in HEIGHT_PARAMS:
                if name not in got:
                    link.send(link.mav.param_request_read_encode(
                        link.target_system, link.target_component, name.encode(), -1))
            deadline = time.monotonic() + timeout_s
            while len(got) < len(HEIGHT_PARAMS) and (left := deadline - time.monotonic()) > 0:
                msg = sub.get(left)
                if msg is None:
                    continue
                pid = msg.param_id if isinstance(msg.param_id, str) else msg.param_id.decode()
                pid = pid.rstrip("\x00")
                if pid in HEIGHT_PARAMS:
                    got[pid] = decode_param_value(msg.param_value, msg.param_type)
            if len(got) == len(HEIGHT_PARAMS):
                break
    return HeightSource(got.get("EKF2_HGT_REF"), got.get("EKF2_RNG_CTRL"))
