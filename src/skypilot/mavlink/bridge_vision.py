"""The vision stream of ``VehicleBridge``: the localizer's pose to PX4 as ODOMETRY.

At connect (``vision`` not off) the bridge reads EKF2_EV_CTRL, decides whether to stream
(``vision.vision_wanted``) and, if so, sends the field's geodetic origin once as
SET_GPS_GLOBAL_ORIGIN; PX4's GPS_GLOBAL_ORIGIN confirms it (real PX4 sends that only once its
local position is valid, i.e. after the first vision samples are fused). Each pose offered is
checked (``vision.check_pose``, ``vision.check_sigma``) and sent, or refused and counted; with
``vision_velocity`` each pose sent also feeds a velocity filter (``vision_velocity``) whose
estimate goes in the same ODOMETRY, carried like the pose to the send instant. ODOMETRY's
``reset_counter`` steps, so PX4 resets to the pose, after a gap or where PX4 gates trusted poses
(``vision_reset``: ESTIMATOR_STATUS's test ratio, asked of PX4 at 10 Hz with vision). The
stream's state is one line for /diagnostics: an ERROR while the last pose was refused as
malformed, a WARN while it is stale, a pose was dropped as too uncertain (``vision_max_sigma_m``)
in the last ``UNCERTAIN_WARN_S``, no pose came for a second, or the origin is unconfirmed.
"""

from __future__ import annotations

import logging
import math
import statistics
import threading
import time
from collections import deque
from dataclasses import replace

from .bridge_types import HEALTH_ERROR, HEALTH_OK, HEALTH_WARN, BridgeConfig, Outcome
from .frames import GeoPoint, enu_to_cell
from .link import MavLink
from .params import read_param
from .vision import (
    FieldBounds,
    Track,
    VisionPose,
    VisionRefused,
    VisionStale,
    VisionUncertain,
    carry_velocity,
    check_pose,
    check_sigma,
    horizontal_sigma,
    odometry_from_pose,
    origin_matches,
    origin_message,
    vision_wanted,
)
from .vision_cells import VisionCells
from .vision_late import to_send_instant
from .vision_reset import ESTIMATOR_STATUS_INTERVAL_US, ResetRule
from .vision_velocity import VelocityFilter

log = logging.getLogger("skypilot.mavlink.bridge")

SILENT_AFTER_S = 1.0      # no pose for this long while streaming: WARN (PX4 drops vision after 1 s)
# ... this long: ERROR. PX4 dead-reckons on its IMU (s21 m7: 4.6 s after the last pose it declared no local
# position, its descend failsafe came down 1.59 m outside the field and refused the bridge's land)
LOST_AFTER_S = 2.0
ORIGIN_PATIENCE_S = 15.0  # the origin unconfirmed this long after it was sent: WARN
UNCERTAIN_WARN_S = 2.0    # a pose dropped as too uncertain within this: WARN (seen at 1 Hz diagnostics)
MAV_CMD_SET_MESSAGE_INTERVAL = 511
ESTIMATOR_STATUS_ID = 230
# a velocity older than this is not sent (the pose still is): carried further by PX4's own change of
# velocity it would carry PX4's dead-reckoning error (s18 s6: 1.5 m/s^2 in a 1.4 s gap) back to it
VELOCITY_MAX_AGE_S = 0.3


class VisionStream:
    """What was decided, sent and refused; the clock is the caller's (monotonic seconds)."""

    def __init__(self) -> None:
        self.decided = False  # EKF2_EV_CTRL read (auto) and the origin sent, or vision not wanted
        self.wanted = False
        self.reason = ""
        self.origin: GeoPoint | None = None
        self.origin_sent_at = 0.0
        self.origin_confirmed = False
        self.sent = self.refused = 0
        self.uncertain = 0         # of the refused: well-formed, above vision_max_sigma_m
        self.last_uncertain_at = -math.inf
        self.last_refusal = ""
        self.refusal_level = HEALTH_OK
        self.last_sent_at = 0.0
        self.ages: deque[float] = deque(maxlen=200)  # of the poses offered (s), before carry_forward
        self.track = Track()  # PX4's own position by wall-clock time (carry_forward)
        self.carried = 0      # poses moved to the send instant
        self.late = 0         # of the refused: too much of their age past PX4's latest position
        self.last_pose: VisionPose | None = None  # the last pose accepted, as the localizer made it
        self.cells = VisionCells()  # where the poses were good (monotonic clock): the landing spot
        self.velocity = VelocityFilter()  # the localizer's velocity, from the poses accepted
        self.with_velocity = 0  # poses sent with a velocity
        self.reset_counter = 0  # ODOMETRY's, stepped where PX4 must reset to the pose (``resets``)
        self.resets = ResetRule()

    def age_words(self) -> str:
        if not self.ages:
            return ""
        return f", age p50 {statistics.median(self.ages) * 1000:.0f} ms, max {max(self.ages) * 1000:.0f} ms"

    def report(self, now: float) -> tuple[int, str]:
        """(level, words) for the status; (0, "") while vision is off."""
        if not self.reason:
            return HEALTH_OK, ""
        if not self.wanted:
            return HEALTH_OK, self.reason
        with_velocity = f", {self.with_velocity} with velocity" if self.with_velocity else ""
        r = self.resets
        resets = f", {r.gap_resets} resets after a gap" if r.gap_resets else ""
        resets += f", {r.gate_resets} resets while PX4 gated trusted poses" if r.gate_resets else ""
        counts = f"{self.sent} poses sent ({self.carried} carried{with_velocity}{resets}), {self.refused} refused"
        why = [f"{self.uncertain} above vision_max_sigma_m"] if self.uncertain else []
        why += [f"{self.late} too late to carry"] if self.late else []
        counts += f" ({', '.join(why)})" if why else ""
        if self.refusal_level:
            return self.refusal_level, f"vision pose not sent: {self.last_refusal} ({counts})"
        if now - self.last_uncertain_at < UNCERTAIN_WARN_S:
            return HEALTH_WARN, f"vision: poses dropped as too uncertain ({counts})"
        if self.sent and now - self.last_sent_at > LOST_AFTER_S:
            return HEALTH_ERROR, (f"vision lost: no pose for {now - self.last_sent_at:.1f} s, PX4 dead-reckons "
                                  f"({counts})")
        if self.sent and now - self.last_sent_at > SILENT_AFTER_S:
            return HEALTH_WARN, f"vision: no pose for {now - self.last_sent_at:.1f} s ({counts})"
        if not self.origin_confirmed and now - self.origin_sent_at > ORIGIN_PATIENCE_S:
            return HEALTH_WARN, f"vision: PX4 has not confirmed the global origin ({counts})"
        origin = "origin confirmed" if self.origin_confirmed else "origin sent"
        return HEALTH_OK, f"vision to PX4: {counts}, {origin}{self.age_words()}"


class BridgeVision:
    """Mixed into ``VehicleBridge``: uses its link, config and lock."""

    link: MavLink
    config: BridgeConfig
    vision: VisionStream
    _lock: threading.RLock

    def _vision_setup(self) -> None:
        """At connect: decide whether to stream, and send the global origin if so (once per
        bridge: a second origin while PX4 fuses vision would move its local frame)."""
        cfg = self.config.vision
        if cfg.mode == "off" or self.vision.decided:
            return
        ev_ctrl = read_param(self.link, "EKF2_EV_CTRL") if cfg.mode == "auto" else None
        wanted, reason = vision_wanted(cfg.mode, ev_ctrl)
        origin = GeoPoint(self.config.origin_lat, self.config.origin_lon, cfg.origin_alt_m)
        with self._lock:
            self.vision.wanted, self.vision.reason = wanted, reason
            if wanted:
                self.vision.origin, self.vision.origin_sent_at = origin, time.monotonic()
        if wanted:
            self.link.send(origin_message(self.link.mav, self.link.target_system, origin))
            # PX4's EV position test ratio at 10 Hz (1 Hz by default): whether it gates the poses
            self.link.add_handler(self._on_estimator_ratio)
            self.link.send(self.link.mav.command_long_encode(
                self.link.target_system, self.link.target_component, MAV_CMD_SET_MESSAGE_INTERVAL, 0,
                ESTIMATOR_STATUS_ID, ESTIMATOR_STATUS_INTERVAL_US, 0, 0, 0, 0, 0))
            log.info("%s; global origin %.7f, %.7f, %.1f m sent", reason, origin.lat_deg,
                     origin.lon_deg, origin.alt_m)
        else:
            log.info(reason)
        self.vision.decided = True

    def vision_pending(self) -> str:
        """Why configure must wait for the vision set-up ("" when done or vision is off)."""
        if self.config.vision.mode == "off" or self.vision.decided:
            return ""
        return "vision set-up (EKF2_EV_CTRL, the global origin) not done"

    @property
    def flies_on_vision(self) -> bool:
        """The autopilot's position will come from the poses this bridge sends: it has none
        before they flow, so nothing may wait for it before the bridge streams."""
        return self.vision.wanted

    def _on_global_origin(self, msg) -> None:  # link thread
        origin = self.vision.origin
        if origin is None or self.vision.origin_confirmed:
            return
        if origin_matches(msg.latitude, msg.longitude, origin):
            self.vision.origin_confirmed = True
            log.info("PX4 confirmed the global origin %.7f, %.7f", msg.latitude / 1e7, msg.longitude / 1e7)
        else:
            log.warning("PX4's global origin %.7f, %.7f is not the one sent (%.7f, %.7f)",
                        msg.latitude / 1e7, msg.longitude / 1e7, origin.lat_deg, origin.lon_deg)

    def _on_estimator_ratio(self, msg) -> None:  # link thread
        if msg.get_type() == "ESTIMATOR_STATUS":
            with self._lock:
                self.vision.resets.on_ratio(float(msg.pos_horiz_ratio), time.monotonic())

    def _px4_fuses_position(self) -> bool:
        raise NotImplementedError  # VehicleBridge: its estimate watch says PX4 fuses a horizontal position

    def send_vision(self, pose: VisionPose, now_s: float) -> Outcome:
        """Send one pose (field ENU, stamped on the clock of ``now_s``) as ODOMETRY, or refuse it."""
        v = self.vision
        if not v.wanted:
            return Outcome(False, v.reason or "vision off")
        if not self.link.connected:
            return Outcome(False, "no link to the autopilot")
        try:
            check_pose(pose, now_s, self.config.vision.max_age_s, self._field_bounds())
            check_sigma(pose, self.config.vision.max_sigma_m)
        except VisionRefused as exc:
            with self._lock:
                v.refused += 1
                v.last_refusal = exc.one_line()
                v.refusal_level = HEALTH_WARN if isinstance(exc, VisionStale) else HEALTH_ERROR
                if isinstance(exc, VisionUncertain):
                    v.uncertain += 1
                    v.last_uncertain_at = time.monotonic()
                    v.refusal_level = HEALTH_WARN
                    v.cells.dropped(self._pose_cell(pose))
            return Outcome(False, v.last_refusal)
        with self._lock:
            v.last_pose = pose
            v.ages.append(now_s - pose.stamp_s)
            prev = v.velocity.stamp_s
            dv = v.track.velocity_change(prev, pose.stamp_s) if prev is not None else None
            v.velocity.add(pose.x, pose.y, pose.var_x, pose.var_y, pose.stamp_s, dv)
            v.refusal_level, v.last_refusal = HEALTH_OK, ""
        if not self._send_pose(pose, now_s):
            return Outcome(False, v.last_refusal)
        return Outcome(True, "sent")

    def _pose_cell(self, pose: VisionPose) -> tuple[int, int]:
        lim = self.config.limits
        return enu_to_cell(pose.x, pose.y, lim.resolution, lim.origin)

    def _field_bounds(self) -> FieldBounds:
        lim = self.config.limits
        return FieldBounds(lim.origin[0], lim.origin[1], lim.origin[0] + lim.field_width * lim.resolution,
                           lim.origin[1] + lim.field_height * lim.resolution)

    def _send_pose(self, pose: VisionPose, now_s: float) -> bool:
        """One ODOMETRY for a checked pose, carried to ``now_s`` where PX4 fuses a position."""
        v, cfg = self.vision, self.config.vision
        velocity = v.velocity.estimate() if cfg.velocity else None
        if velocity is not None and now_s - velocity.stamp_s > VELOCITY_MAX_AGE_S:
            velocity = None
        carry = cfg.carry_forward and self._px4_fuses_position()
        if carry:
            velocity = velocity and carry_velocity(velocity, v.track, now_s)
        try:
            # as of now: PX4 fuses it as the position of its arrival (vision_late: s21 m4)
            sent = to_send_instant(pose, v.track, now_s, self.config.limits.max_speed_m_s * 1.5, carry)
            odo = odometry_from_pose(sent, now_s, cfg.max_age_s, self._field_bounds(),
                                     math.radians(cfg.yaw_sigma_deg) if cfg.yaw else None, velocity)
        except VisionRefused as exc:  # carried out of the field or too late: the next pose decides
            with self._lock:
                v.refused += 1
                v.late += isinstance(exc, VisionStale)
                v.last_refusal, v.refusal_level = exc.one_line(), HEALTH_WARN
            log.debug("vision pose not sent: %s", exc.one_line())
            return False
        latest = v.track.latest()
        gap_s = pose.stamp_s - v.resets.last_stamp_s if v.resets.last_stamp_s is not None else 0.0
        with self._lock:
            why = v.resets.decide(pose.stamp_s, (sent.x, sent.y), horizontal_sigma(sent.var_x, sent.var_y, sent.cov_xy),
                                  latest[1] if latest is not None else None, time.monotonic())
        reset = bool(why)
        self.link.send(replace(odo, reset_counter=(v.reset_counter + reset) & 0xFF).encode(self.link.mav))
        if why == "gap":
            log.info("vision: first pose after %.2f s without one: reset_counter %d, PX4 resets to it",
                     gap_s, v.reset_counter + 1)
        elif why == "gate":
            off = math.dist((sent.x, sent.y), latest[1]) if latest is not None else math.nan
            log.info("vision: PX4 gates trusted poses (its position %.2f m from them): reset_counter %d, "
                     "PX4 resets to the pose", off, v.reset_counter + 1)
        with self._lock:
            v.reset_counter += reset
            v.sent += 1
            v.last_sent_at = time.monotonic()
            v.carried += sent is not pose
            v.with_velocity += odo.velocity is not None
            v.cells.sent(self._pose_cell(pose), v.last_sent_at)
        return True
