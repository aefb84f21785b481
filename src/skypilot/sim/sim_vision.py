"""``SimVehicle``'s horizontal position source as PX4 EKF2 has it: GNSS, external vision, or none.

The vehicle state ``pos`` is PX4's estimate (the controllers fly it to the setpoint); the true
vehicle is ``pos`` minus ``nav_error`` horizontally (``truth_ned``). A change of the error moves
the estimate, never the truth (an EKF correction), and the controllers then move the vehicle.

* GNSS (``EKF2_GPS_CTRL`` bit 0, no vision fused): the error PX4 SIH's EKF2 showed against SIH's
  truth, 0.4-1.2 m (docs/px4.md section 10): ``gps_error_m`` +- ``gps_error_swing_m`` over
  ``gps_error_period_s``, its direction turning once in ``5 x`` that period.
* External vision (``EKF2_EV_CTRL`` bit 0 and an ODOMETRY within ``EV_TIMEOUT_S``): each sample is
  the position of the instant ``EKF2_EV_DELAY`` before it arrived (PX4 without TIMESYNC stamps it
  at arrival); the error becomes the sample minus the truth of that instant, so a pose older than
  the configured delay shows as an error along the track, as on PX4. ODOMETRY is in PX4's local
  NED about the global origin the companion set (SET_GPS_GLOBAL_ORIGIN, answered with
  GPS_GLOBAL_ORIGIN at once and at 1 Hz); before one is set, about the vehicle's own origin.
  A sample corrects the estimate for ``EV_SAMPLE_HOLD_S``; after that, until the next, PX4
  dead-reckons: the error grows by the estimate's velocity error (``nav_vel_error``). That is
  ``-ev_velocity_lag`` x the true velocity on vision position alone, or, where
  ``EKF2_EV_CTRL`` bit 2 asks for vision velocity and the sample carries one (vx, vy, vz all
  finite, MAV_FRAME_LOCAL_NED), the sample's velocity minus the truth's of its instant.
* EKF2's innovation gate (ev_pos_control.cpp): while vision fuses, a sample farther from the
  estimate than ``EKF2_EVP_GATE`` x sqrt(its variance, floored at ``EKF2_EVP_NOISE``^2, plus the
  estimate's, ``EV_STATE_SIGMA_M`` growing by ``EV_STATE_SIGMA_M_S`` a second since the last fused
  sample) is rejected; after ``EV_FAIL_RESET_S`` of rejections PX4 resets to the sample ("fusion
  failing"); a sample whose ``reset_counter`` differs from the last one's resets at once, as does
  the first sample after vision timed out (fusion starts with a reset). s18 s6 on PX4 SIH: after a
  1.4 s gap the estimate was 3-4 m off and 3 s of accurate samples were rejected. ESTIMATOR_STATUS
  reports the last sample's innovation over its gate as ``pos_horiz_ratio`` while vision fuses (PX4:
  the EV position test ratio's square root, ekf_helper.cpp 351-354; over 1: rejected).
* Its truth as PX4 SIH streams it (``SimConfig.truth_url``, e.g. udpout:127.0.0.1:19410):
  HIL_STATE_QUATERNION at 25 Hz (``skypilot.sim.sih_truth`` decodes it), so the radar can see the
  world on the simulated PX4 as on SIH.
* Neither (``EKF2_GPS_CTRL`` 0 and no vision): no horizontal position. ESTIMATOR_STATUS says so,
  the local and global position checks fail (arming refused in every mode, as PX4 does), and the
  estimate dead-reckons on (the error held) for ``EKF2_NOAID_TOUT`` after aiding was lost.
"""

from __future__ import annotations

import math
import socket
from collections import deque

from skypilot.mavlink.frames import GeoPoint, LocalProjection
from skypilot.mavlink.transport import parse_url

EV_TIMEOUT_S = 1.0       # vision older than this is not fused (PX4: EV stops after about 1 s)
EV_CTRL_HPOS = GPS_CTRL_LATLON = 1
EV_CTRL_VEL = 4          # EKF2_EV_CTRL bit 2: 3-D velocity
EV_FUSION_TAU_S = 0.1    # how fast the estimate follows a vision sample (EKF gain, sim seconds)
EV_SAMPLE_HOLD_S = 0.2   # a sample corrects this long; then dead reckoning until the next (10 Hz poses)
GPS_TAU_S = 2.0          # ... and the GNSS error
TRUTH_HISTORY_S = 2.0    # the truth kept to find the instant a vision sample describes
# the estimate's horizontal sigma as EKF2 holds it while fusing vision, and its growth in dead
# reckoning: EKF2's own covariance, not its error (s18 s6: 3-4 m off after 1.4 s, still gating)
EV_STATE_SIGMA_M = 0.1
EV_STATE_SIGMA_M_S = 0.3
EV_FAIL_RESET_S = 1.0    # EKF2's no_aid_timeout_max: rejected this long, it resets to the sample


class HorizontalSourceMixin:
    """GNSS / vision / none and the estimate's horizontal error (mixed into ``SimVehicle``)."""

    nav_error: list[float]
    global_origin: GeoPoint | None
    nav_vel_error: list[float]
    vision_fused: int
    vision_refused: int
    vision_velocity_fused: int

    def _init_horizontal_source(self) -> None:
        self.nav_error = [0.0, 0.0]  # estimate minus truth, north / east metres
        self.nav_vel_error = [0.0, 0.0]  # the estimate's velocity minus the truth's, m/s
        self._vel_target: tuple[float, float] | None = None  # from the last sample's velocity
        self.global_origin = None
        self._origin_offset = (0.0, 0.0)  # the global origin in the vehicle's local NED
        self._vision_target: tuple[float, float] | None = None
        self._vision_at = -1e9  # sim time of the last fused sample
        self._aided_at = 0.0    # sim time horizontal aiding was last present
        self._truth_history: deque[tuple[float, float, float, float, float]] = deque()  # t, n, e, vn, ve
        self.vision_fused = self.vision_refused = self.vision_velocity_fused = 0
        self.vision_rejected = self.vision_resets = 0  # by the innovation gate; resets to a sample
        self.vision_counter_resets = 0  # of the resets: a changed reset_counter
        # the last sample's innovation over its gate (ESTIMATOR_STATUS pos_horiz_ratio, as PX4's sqrt of
        # the EV position test ratio; over 1: rejected)
        self.ev_pos_ratio = 0.0
        self._reset_counter: int | None = None  # the last sample's ODOMETRY reset_counter
        self._truth_socket: socket.socket | None = None
        self._truth_address: tuple[str, int] | None = None
        if self.config.truth_url:
            url = parse_url(self.config.truth_url)
            self._truth_address = (url.host, url.port)
            self._truth_socket = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
            self.intervals[115] = 0.04  # HIL_STATE_QUATERNION at 25 Hz, as SIH streams it

    def _send_truth(self) -> None:
        """HIL_STATE_QUATERNION of the vehicle as it is, as PX4 SIH sends it (lat / lon e7, alt
        mm AMSL with the ground at the home's altitude, velocities cm/s NED, attitude FRD in NED)."""
        if self._truth_socket is None or self._truth_address is None:
            return
        n, e, d = self.truth_ned()
        lat, lon = self.proj.reproject(n, e)
        q = [math.cos(self.yaw / 2), 0.0, 0.0, math.sin(self.yaw / 2)]
        vn, ve, vd = (max(-32000, min(32000, int(round(v * 100)))) for v in self.vel)
        msg = self.mav.hil_state_quaternion_encode(
            int(self.sim_time * 1e6), q, 0.0, 0.0, 0.0, int(round(lat * 1e7)), int(round(lon * 1e7)),
            int(round((self.config.home.alt_m - d) * 1000)), vn, ve, vd, 0, 0, 0, 0, 0)
        try:
            self._truth_socket.sendto(self.codec.pack(msg), self._truth_address)
        except OSError:  # nobody listening (ICMP refused): SIH does not care either
            pass

    # --- what PX4 fuses ---
    def horizontal_source(self) -> str:
        """"vision", "gps" or "none"."""
        if int(self.param("EKF2_EV_CTRL")) & EV_CTRL_HPOS and self.sim_time - self._vision_at <= EV_TIMEOUT_S:
            return "vision"
        if int(self.param("EKF2_GPS_CTRL")) & GPS_CTRL_LATLON:
            return "gps"
        return "none"

    def position_valid(self) -> bool:
        """PX4 has a horizontal position: its estimator ready and aided (or dead-reckoning for
        less than EKF2_NOAID_TOUT since it was)."""
        if not self.estimator_ready():
            return False
        if self.horizontal_source() != "none":
            return True
        return self.armed and self.sim_time - self._aided_at < self.param("EKF2_NOAID_TOUT") * 1e-6

    def gps_error_ne(self) -> tuple[float, float]:
        c, t = self.config, self.sim_time
        period = max(c.gps_error_period_s, 1e-6)
        d = c.gps_error_m + c.gps_error_swing_m * math.sin(2 * math.pi * t / period)
        heading = 2 * math.pi * t / (5 * period) + 0.7
        return d * math.cos(heading), d * math.sin(heading)

    # --- every physics step ---
    def _update_horizontal_source(self, dt: float) -> None:
        truth_n, truth_e = self.pos[0] - self.nav_error[0], self.pos[1] - self.nav_error[1]
        self._truth_history.append((self.sim_time, truth_n, truth_e, self.vel[0], self.vel[1]))
        while self._truth_history and self._truth_history[0][0] < self.sim_time - TRUTH_HISTORY_S:
            self._truth_history.popleft()
        source = self.horizontal_source()
        self._update_velocity_error(source, dt)
        if source == "none":  # dead reckoning on the estimate's velocity
            self.nav_error = [e + v * dt for e, v in zip(self.nav_error, self.nav_vel_error)]
            self.pos[0], self.pos[1] = truth_n + self.nav_error[0], truth_e + self.nav_error[1]
            return
        self._aided_at = self.sim_time
        if source == "vision" and self._vision_target is not None:
            if self.sim_time - self._vision_at > EV_SAMPLE_HOLD_S:  # between samples: dead reckoning
                self._vision_target = (self._vision_target[0] + self.nav_vel_error[0] * dt,
                                       self._vision_target[1] + self.nav_vel_error[1] * dt)
            target, tau = self._vision_target, EV_FUSION_TAU_S
        else:
            target, tau = self.gps_error_ne(), GPS_TAU_S
        k = min(1.0, dt / tau) if dt > 0 else 0.0
        new = [e + k * (t - e) for e, t in zip(self.nav_error, target)]
        self.pos[0], self.pos[1] = truth_n + new[0], truth_e + new[1]  # the truth stays put
        self.nav_error = new

    def _update_velocity_error(self, source: str, dt: float) -> None:
        """The estimate's velocity error: the last vision velocity's, or on vision position alone
        ``ev_velocity_lag`` behind the truth; none on GNSS; held while nothing aids."""
        if source == "none":
            return
        if source == "gps":
            target = (0.0, 0.0)
        elif self._vel_target is not None:
            target = self._vel_target
        else:
            lag = self.config.ev_velocity_lag
            target = (-lag * self.vel[0], -lag * self.vel[1])
        k = min(1.0, dt / EV_FUSION_TAU_S) if dt > 0 else 0.0
        self.nav_vel_error = [e + k * (t - e) for e, t in zip(self.nav_vel_error, target)]

    def _truth_at(self, t: float) -> tuple[float, float, float, float]:
        """The true horizontal position and velocity (n, e, vn, ve) at sim time ``t`` (the
        oldest kept, if older)."""
        best = None
        for when, n, e, vn, ve in self._truth_history:
            if when > t:
                break
            best = (n, e, vn, ve)
        if best is None:
            return self.pos[0] - self.nav_error[0], self.pos[1] - self.nav_error[1], self.vel[0], self.vel[1]
        return best

    # --- input ---
    def _on_set_gps_global_origin(self, msg, src) -> None:
        lat, lon = msg.latitude / 1e7, msg.longitude / 1e7
        if not (-90 <= lat <= 90 and -180 <= lon <= 180):
            self.rejected["global_origin"] += 1
            return
        self.global_origin = GeoPoint(lat, lon, msg.altitude / 1000.0)
        self._origin_offset = LocalProjection(self.config.home).project(lat, lon)
        self._send_gps_global_origin()

    def _send_gps_global_origin(self) -> None:
        o = self.global_origin
        if o is not None:
            self._send(self.mav.gps_global_origin_encode(o.lat_e7, o.lon_e7, int(round(o.alt_m * 1000)),
                                                         int(self.sim_time * 1e6)))

    def _vision_gate(self, msg, north: float, east: float) -> bool:
        """EKF2's gate on a vision sample: fuse it? A reset passes (the reset_counter changed, or
        nothing fused for ``EV_FAIL_RESET_S``: vision timed out or every sample was rejected) and
        marks ``_vision_at`` now, so the caller moves the estimate onto the sample at once."""
        counter = int(msg.reset_counter)
        stepped = self._reset_counter is not None and counter != self._reset_counter
        self._reset_counter = counter
        since = self.sim_time - self._vision_at
        if stepped or since > EV_FAIL_RESET_S:
            self.vision_resets += 1
            self.vision_counter_resets += stepped
            self._vision_at = self.sim_time
            self.ev_pos_ratio = 0.0
            return True
        var = msg.pose_covariance[0] if math.isfinite(msg.pose_covariance[0]) else 0.0
        var = max(var, self.param("EKF2_EVP_NOISE") ** 2) + (EV_STATE_SIGMA_M + EV_STATE_SIGMA_M_S * since) ** 2
        gate = self.param("EKF2_EVP_GATE") * math.sqrt(var)
        self.ev_pos_ratio = math.hypot(north - self.pos[0], east - self.pos[1]) / gate if gate > 0 else 0.0
        if self.ev_pos_ratio > 1.0:
            self.vision_rejected += 1
            return False
        return True

    def _on_odometry(self, msg, src) -> None:
        """An external vision sample: fused when EKF2_EV_CTRL asks for horizontal position,
        it is finite and in PX4's local NED frame."""
        x, y = float(msg.x), float(msg.y)
        if msg.frame_id not in (1, 20) or not (math.isfinite(x) and math.isfinite(y)) or max(abs(x), abs(y)) > 1e6:
            self.vision_refused += 1  # PX4: only MAV_FRAME_LOCAL_NED / LOCAL_FRD poses
            return
        if not int(self.param("EKF2_EV_CTRL")) & EV_CTRL_HPOS:
            return
        north, east = x + self._origin_offset[0], y + self._origin_offset[1]
        if not self._vision_gate(msg, north, east):
            return
        described = self._truth_at(self.sim_time - self.param("EKF2_EV_DELAY") * 1e-3)
        self._vision_target = (north - described[0], east - described[1])
        if self._vision_at == self.sim_time:  # a reset: the estimate jumps to the sample, the truth stays
            truth = (self.pos[0] - self.nav_error[0], self.pos[1] - self.nav_error[1])
            self.nav_error = list(self._vision_target)
            self.pos[0], self.pos[1] = truth[0] + self.nav_error[0], truth[1] + self.nav_error[1]
        self._vision_at = self.sim_time
        self.vision_fused += 1
        self._vel_target = None
        vel = (float(msg.vx), float(msg.vy), float(msg.vz))
        if int(self.param("EKF2_EV_CTRL")) & EV_CTRL_VEL and msg.child_frame_id == 1 and all(map(math.isfinite, vel)):
            self._vel_target = (vel[0] - described[2], vel[1] - described[3])  # PX4: NED, all three or none
            self.vision_velocity_fused += 1
