"""Reading PX4 parameters (PARAM_REQUEST_READ -> PARAM_VALUE) and the start-up safety check.

PX4 sends integer parameters byte-wise in PARAM_VALUE's float field
(MAV_PROTOCOL_CAPABILITY_PARAM_ENCODE_BYTEWISE), so INT32 values are re-interpreted, not cast.
"""

from __future__ import annotations

import struct
import time

from .link import MavLink

MAV_PARAM_TYPE_INT32 = 6
INT_TYPES = {1, 2, 3, 4, 5, 6}  # UINT8..INT32


def decode_param_value(value: float, param_type: int) -> float:
    if param_type in INT_TYPES:
        return float(struct.unpack("<i", struct.pack("<f", value))[0])
    return float(value)


def read_param(link: MavLink, name: str, timeout_s: float = 1.0, retries: int = 2) -> float | None:
    with link.subscribe({"PARAM_VALUE"}) as sub:
        for _ in range(retries + 1):
            link.send(link.mav.param_request_read_encode(link.target_system, link.target_component,
                                                         name.encode(), -1))
            deadline = time.monotonic() + timeout_s
            while (remaining := deadline - time.monotonic()) > 0:
                msg = sub.get(remaining)
                if msg is None:
                    continue
                pid = msg.param_id if isinstance(msg.param_id, str) else msg.param_id.decode()
                if pid.rstrip("\x00") == name:
                    return decode_param_value(msg.param_value, msg.param_type)
    return None


# What the bridge expects of PX4 (docs/notes R13): offboard loss acted on within a second, no
# terminate/disarm on it, and a real reaction to a geofence breach. NAV_DLL_ACT is PX4's
# reaction to losing its *ground station*: only MAV_TYPE_GCS heartbeats count as that link, and
# with NAV_DLL_ACT > 0 PX4 refuses to arm while none is heard ("No connection to the ground
# control station"). A companion-only set-up is right with NAV_DLL_ACT 0 (a lost companion is
# PX4's offboard-loss failsafe, COM_OF_LOSS_T / COM_OBL_RC_ACT, and the bridge's link loss); with
# a real GCS, NAV_DLL_ACT > 0 makes its loss a failsafe. The link's optional GCS heartbeat
# (``LinkConfig.gcs_heartbeat``, off by default) makes PX4 take the companion for that GCS:
# with NAV_DLL_ACT > 0 it then arms without a real GCS and never sees a real one lost, which
# is reported as a problem (docs/bridge_px4_texts.md).
SAFETY_PARAMS = ("COM_OF_LOSS_T", "COM_OBL_RC_ACT", "NAV_DLL_ACT", "GF_ACTION")


def check_safety_params(values: dict[str, float | None], gcs_heartbeat: bool = False) -> list[str]:
    """Human-readable problems; empty when the autopilot is configured as the bridge expects.
    ``gcs_heartbeat``: whether the link also heartbeats as a GCS (PX4 then counts the companion
    as its ground-station link)."""
    problems: list[str] = []
    v = values.get("COM_OF_LOSS_T")
    if v is None or not 0.5 <= v <= 1.0:
        problems.append(f"COM_OF_LOSS_T={v} (want 0.5..1.0 s: offboard loss must act fast)")
    v = values.get("COM_OBL_RC_ACT")
    if v is None or int(v) not in (0, 1, 3, 4, 5):
        problems.append(f"COM_OBL_RC_ACT={v} (want hold/position, RTL or land, not terminate/disarm)")
    v = values.get("NAV_DLL_ACT")
    if v is None:
        problems.append("NAV_DLL_ACT=None (not read: whether PX4 arms without a ground station "
                        "is unknown)")
    elif int(v) > 0:
        problems.append(_data_link_problem(v, gcs_heartbeat))
    v = values.get("GF_ACTION")
    if v is None or int(v) < 2:
        problems.append(f"GF_ACTION={v} (want >= 2: hold, RTL, terminate or land on breach)")
    return problems


def _data_link_problem(nav_dll_act: float, gcs_heartbeat: bool) -> str:
    if gcs_heartbeat:
        return (f"SAFETY: NAV_DLL_ACT={nav_dll_act:g} with the link's gcs_heartbeat on: PX4 "
                "counts this companion as its ground station, so its data-link-loss failsafe "
                "watches the companion, not the GCS: PX4 arms with no real GCS and a lost real "
                "GCS triggers nothing; turn gcs_heartbeat off (PX4's reasons still come as events)")
    return (f"NAV_DLL_ACT={nav_dll_act:g} makes PX4 refuse to arm without a ground station "
            "heartbeat (\"No connection to the ground control station\"): right with a real GCS "
            "connected (its loss is then a failsafe); for a companion-only set-up set NAV_DLL_ACT 0")


# What PX4's EKF2 needs to fly on the companion's localizer (docs/px4_vision.md): vision's
# horizontal position fused (EKF2_EV_CTRL bit 0), its velocity (bit 2) where the bridge sends one,
# its yaw (bit 3) where it sends the heading, and never its height (bit 1: the pose's z is a
# constant, fused as the height); bit 2 without a velocity sent does nothing (PX4 starts EV
# velocity fusion only on finite velocities, ev_vel_control.cpp). GPS lat/lon off (with it EKF2
# fuses vision only relative to GPS, through a bias estimator, its variance floored at
# EKF2_GPS_P_NOISE^2, so PX4's position stays GPS's).
VISION_PARAMS = ("EKF2_EV_CTRL", "EKF2_GPS_CTRL", "EKF2_EVP_NOISE")
VISION_SETTINGS = {"EKF2_EV_CTRL": 5, "EKF2_GPS_CTRL": 0, "EKF2_EV_DELAY": 50, "EKF2_EVP_NOISE": 0.05}
EVP_NOISE_MAX_M = 0.2  # a larger floor makes PX4 trust the localizer less than it measures
EV_POS, EV_VEL, EV_YAW = 1, 4, 8  # EKF2_EV_CTRL bits 0, 2, 3 (bit 1: height, never wanted)


def check_vision_params(values: dict[str, float | None], mode: str, yaw: bool = False,
                        velocity: bool = False) -> list[str]:
    """Problems with PX4's EKF2 settings for vision ``mode`` (off, auto, on); auto is checked
    only where EKF2_EV_CTRL asks for vision position (else the bridge sends none). ``yaw`` /
    ``velocity``: the bridge sends the heading / the velocity too, so EKF2_EV_CTRL must fuse it."""
    ev = values.get("EKF2_EV_CTRL")
    if mode == "off" or (mode == "auto" and (ev is None or not int(ev) & EV_POS)):
        return []
    problems: list[str] = []
    want = EV_POS | (EV_VEL if velocity else 0) | (EV_YAW if yaw else 0)
    sent = ["horizontal position"] + (["velocity"] if velocity else []) + (["yaw"] if yaw else [])
    if ev is None or not int(ev) & EV_POS:
        problems.append(f"EKF2_EV_CTRL={ev} (want {want}: vision on, but PX4 fuses no vision position)")
    elif int(ev) & ~EV_VEL != want & ~EV_VEL or (velocity and not int(ev) & EV_VEL):
        problems.append(f"EKF2_EV_CTRL={int(ev)} (want {want}: the localizer sends "
                        f"{' and '.join(sent)}; no height" + ("" if yaw else " or yaw") + ")")
    gps = values.get("EKF2_GPS_CTRL")
    if gps is None or int(gps) & 1:
        problems.append(f"EKF2_GPS_CTRL={gps} (want 0: with GPS lat/lon fused PX4 takes vision only "
                        "relative to GPS, and its position stays GPS's)")
    noise = values.get("EKF2_EVP_NOISE")
    if noise is not None and noise > EVP_NOISE_MAX_M:
        problems.append(f"EKF2_EVP_NOISE={noise:g} (want <= {EVP_NOISE_MAX_M:g} m, e.g. 0.05: PX4 floors "
                        "the localizer's variance at its square)")
    return problems
