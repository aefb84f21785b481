"""PX4 SIH's ground truth as the world the simulated radar sees (simulation only).

PX4 SITL with SIH streams ``HIL_STATE_QUATERNION`` at 25 Hz to UDP 19410 + instance ("to display
for SIH sitl", ROMFS px4-rc.mavlink): SIH's own state, not PX4's estimate. SIH writes it as
``vehicle_global_position_groundtruth`` (lat / lon in 1e-7 degrees, alt in mm AMSL, the ground
at ``SIH_LOC_H0``), ``vehicle_local_position_groundtruth`` (vx, vy, vz in cm/s NED) and
``vehicle_attitude_groundtruth`` (body FRD in NED). ``TruthDecoder`` turns one message into
``TruthPose``, the vehicle's true pose in the field's ENU frame (``skypilot.mavlink.frames``:
the field's geodetic origin is the bridge's ``origin_lat`` / ``origin_lon``), and refuses one
that is not finite or not on the field (``TruthError``, a ``RefusedInputError`` naming the field).
``TruthStream`` decodes whole datagrams: stray bytes and other messages are counted, never raised.
The same link carries HIL_ACTUATOR_CONTROLS at 200 Hz beside the 25 Hz truth; a datagram of whole
frames none of which is the truth is counted by its frame headers, not parsed (``other_frames``):
py-spy on PX4 SIH (s19 s7) found the truth thread holding the flight process's interpreter lock for
15 % of the samples with it held, most of it pymavlink's per-byte parser on frames then dropped.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

from skypilot.errors import RefusedInputError
from skypilot.mavlink.codec import FrameCodec, LinkStats, new_mavlink
from skypilot.mavlink.frames import FieldFrame, Quat, attitude_ned_frd_to_enu_flu, ned_to_enu

SIH_TRUTH_PORT = 19410  # + the PX4 instance
SIH_GROUND_ALT_M = 32.34  # SIH_LOC_H0's default: the AMSL altitude of SIH's ground (PX4 9ececfd)
MAX_OFFSET_M = 1000.0  # a truth farther than this from the field's origin is not this field's
MAX_SPEED_M_S = 100.0
MAX_HEIGHT_M = 1000.0
HIL_STATE_QUATERNION_ID = 115


class TruthError(RefusedInputError):
    """A truth message that cannot be where the vehicle is (the message names the field)."""


@dataclass(frozen=True)
class TruthPose:
    """SIH's vehicle as it is: ENU metres (z above SIH's ground), ENU/FLU attitude (w, x, y, z),
    ENU velocity in m/s, and SIH's own time stamp (``time_usec``)."""

    x: float
    y: float
    z: float
    q: Quat
    velocity: tuple[float, float, float]
    time_usec: int


@dataclass(frozen=True)
class TruthDecoder:
    """HIL_STATE_QUATERNION -> ``TruthPose`` in ``field``'s ENU frame."""

    field: FieldFrame
    ground_alt_m: float = SIH_GROUND_ALT_M
    max_offset_m: float = MAX_OFFSET_M

    def decode(self, msg: object) -> TruthPose:
        """One HIL_STATE_QUATERNION (any object with its fields) -> the true pose; TruthError
        naming the field for a value that is not finite or not on the field."""
        try:
            lat_e7, lon_e7, alt_mm = int(msg.lat), int(msg.lon), int(msg.alt)  # type: ignore[attr-defined]
            q = tuple(float(v) for v in msg.attitude_quaternion)  # type: ignore[attr-defined]
            v_ned = (float(msg.vx), float(msg.vy), float(msg.vz))  # type: ignore[attr-defined]
            stamp = int(msg.time_usec)  # type: ignore[attr-defined]
        except (AttributeError, TypeError, ValueError, OverflowError) as exc:
            raise TruthError(f"HIL_STATE_QUATERNION: malformed ({exc})") from None
        if not -900_000_000 <= lat_e7 <= 900_000_000 or not -1_800_000_000 <= lon_e7 <= 1_800_000_000:
            raise TruthError(f"HIL_STATE_QUATERNION lat/lon ({lat_e7}, {lon_e7}) e-7 deg is not a position")
        x, y = self.field.geo_to_enu(lat_e7 / 1e7, lon_e7 / 1e7)
        z = alt_mm / 1000.0 - self.ground_alt_m
        if math.hypot(x, y) > self.max_offset_m or abs(z) > MAX_HEIGHT_M:
            raise TruthError(f"HIL_STATE_QUATERNION position ({x:.1f}, {y:.1f}, {z:.1f}) m ENU is more than "
                             f"{self.max_offset_m:g} m from the field's origin (another home?)")
        return TruthPose(x, y, z, _attitude(q), _velocity(v_ned), stamp)


def _attitude(q: tuple[float, ...]) -> Quat:
    if len(q) != 4 or not all(math.isfinite(c) for c in q):
        raise TruthError(f"HIL_STATE_QUATERNION attitude_quaternion {q} is not finite")
    norm = math.sqrt(sum(c * c for c in q))
    if not 0.9 <= norm <= 1.1:  # SIH sends unit quaternions; zeros: no attitude yet
        raise TruthError(f"HIL_STATE_QUATERNION attitude_quaternion has norm {norm:.3f}, not 1")
    return attitude_ned_frd_to_enu_flu((q[0], q[1], q[2], q[3]))


def _velocity(v_ned_cm_s: tuple[float, float, float]) -> tuple[float, float, float]:
    v = ned_to_enu(*(c / 100.0 for c in v_ned_cm_s))
    if math.sqrt(sum(c * c for c in v)) > MAX_SPEED_M_S:
        raise TruthError(f"HIL_STATE_QUATERNION velocity {v_ned_cm_s} cm/s is beyond {MAX_SPEED_M_S:g} m/s")
    return v


@dataclass
class TruthStream:
    """Datagrams from SIH's port -> true poses; everything else counted (``refused`` by reason,
    the codec's ``stats`` for bytes that are no frame, ``other`` for other messages)."""

    decoder: TruthDecoder
    codec: FrameCodec = field(default_factory=lambda: FrameCodec(new_mavlink(255, 190)))
    poses: int = 0
    other: int = 0
    refused: int = 0
    last_refusal: str = ""

    @property
    def stats(self) -> LinkStats:
        return self.codec.stats

    def feed(self, datagram: bytes) -> list[TruthPose]:
        skipped = other_frames(datagram)
        if skipped:
            self.other += skipped
            self.codec.stats.rx_bytes += len(datagram)
            return []
        out: list[TruthPose] = []
        for msg in self.codec.unpack(datagram):
            if msg.get_type() != "HIL_STATE_QUATERNION":
                self.other += 1
                continue
            try:
                out.append(self.decoder.decode(msg))
            except TruthError as exc:
                self.refused += 1
                self.last_refusal = str(exc)
        self.poses += len(out)
        return out


def other_frames(datagram: bytes) -> int:
    """How many frames the datagram holds if it is nothing but whole MAVLink 1 / 2 frames, none of
    them a HIL_STATE_QUATERNION (read from the headers: magic, length, message id, signature flag);
    0 otherwise (the codec then parses it and counts what is wrong)."""
    i, n, size = 0, 0, len(datagram)
    while i < size:
        magic = datagram[i]
        if magic == 0xFD and i + 10 <= size:
            length, flags = datagram[i + 1], datagram[i + 2]
            msgid = datagram[i + 7] | datagram[i + 8] << 8 | datagram[i + 9] << 16
            end = i + 10 + length + 2 + (13 if flags & 1 else 0)
        elif magic == 0xFE and i + 6 <= size:
            length, msgid = datagram[i + 1], datagram[i + 5]
            end = i + 6 + length + 2
        else:
            return 0
        if msgid == HIL_STATE_QUATERNION_ID or end > size:
            return 0
        i, n = end, n + 1
    return n
