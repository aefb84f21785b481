"""A pose's age at the send instant: the part of it the carry did not cover, and what then.

PX4 9ececfd stamps each vision sample at its arrival (no TIMESYNC, ``docs/px4_vision.md`` section 1),
so whatever the bridge sends is fused as the position of *now*. ``vision.carry_forward`` moves a late
pose by PX4's own displacement from its stamp to PX4's latest position in the ``Track``, and that
latest position is only as new as the last LOCAL_POSITION_NED the link thread took in. What is left,
``now_s`` minus the instant the carry reached, is sent as if it were no time at all.

s21 m4 (PX4 SIH, mission mode, loaded): east at 1.2-1.4 m/s along row 1, the localizer's poses came
0.22 and 0.60 s late (the bag's arrival against their stamps) and went to PX4 uncarried (the
ODOMETRY equal to the pose at its stamp within 0.04 m). The second came 0.42 s after the one before,
past EKF2's 2 x 200 ms vision timeout, so fusion restarted with a reset to it (ev_control.cpp 75-89,
startEvPosFusion): PX4's estimate jumped 0.78 m back along the row to where the vehicle had been,
the position controller re-accelerated and the vehicle ran 1.21 m past the turn, 0.24 m into the
no-fly cell. The bridge's reset rule did not step (reset_counter stayed 0): PX4's own restart did it.

So at the send instant:

* the part after the carry (the whole age where nothing was carried) is extrapolated by PX4's own
  latest velocity where that is a flight velocity (at most ``max_speed_m_s``) and PX4 fuses a
  position (before that its velocity is its dead reckoning, not a motion); the variance grows by
  ``CARRY_SIGMA_M_S`` over the whole age, as ``carry_forward``'s does;
* a pose whose uncovered part is over ``LATE_UNCOVERED_S`` is refused (``VisionStale``): its error is
  the vehicle's speed times that part (0.78 m in m4), and sent it may be the one PX4 resets to. PX4
  then dead-reckons until the next pose, which is what it does in a gap anyway.
"""

from __future__ import annotations

import math
from dataclasses import replace

from .vision import CARRY_SIGMA_M_S, Track, VisionPose, VisionStale, carry_forward

# the uncovered part of a pose's age beyond which it is not sent: 0.25 s is 0.5 m at the demo's 2 m/s;
# the localizer's latency is p95 81-106 ms, max 218-391 ms in s21's clean OFFBOARD runs
LATE_UNCOVERED_S = 0.25


def to_send_instant(pose: VisionPose, track: Track, now_s: float, max_speed_m_s: float,
                    carry: bool) -> VisionPose:
    """The pose as of ``now_s``: carried by PX4's displacement where ``carry`` (PX4 fuses a position)
    and the track covers its stamp, the rest extrapolated by PX4's latest velocity; VisionStale where
    more than ``LATE_UNCOVERED_S`` of its age is covered by neither."""
    sent = carry_forward(pose, track, now_s, max_speed_m_s) if carry else pose
    latest = track.latest()
    reached = latest[0] if sent is not pose and latest is not None else pose.stamp_s
    rest = now_s - reached
    if rest > LATE_UNCOVERED_S:
        raise VisionStale(f"pose {now_s - pose.stamp_s:.2f} s old, {rest:.2f} s of it past PX4's latest "
                          f"position (LATE_UNCOVERED_S {LATE_UNCOVERED_S:g}): not sent as the position of now")
    v = track.velocity_at(latest[0]) if carry and latest is not None and rest > 0 else None
    if v is None or not math.hypot(*v) <= max_speed_m_s:
        return sent
    grown = (CARRY_SIGMA_M_S * max(now_s - pose.stamp_s, 0.0)) ** 2
    var_x, var_y = (sent.var_x, sent.var_y) if sent is not pose else (pose.var_x + grown, pose.var_y + grown)
    return replace(sent, x=sent.x + v[0] * rest, y=sent.y + v[1] * rest, stamp_s=now_s, var_x=var_x, var_y=var_y)
