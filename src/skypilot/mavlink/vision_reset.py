"""When the bridge makes PX4 reset its position to a pose (ODOMETRY's ``reset_counter``), and when it
lets PX4 decide.

EKF2 9ececfd resets its horizontal position to a vision sample whose ``reset_counter`` changed
(ev_control.cpp 51, ev_pos_control.cpp 183, 226-234), with no innovation gate. Left alone it gates
each sample (EKF2_EVP_GATE) and resets by itself only after 1 s of rejected samples ("fusion
failing", ev_pos_control.cpp 256-286). A step is therefore a decision to overrule PX4's own
estimate, and only a pose the bridge can trust may overrule it:

* **After a gap** (``RESET_AFTER_GAP_S`` between the poses' stamps): s18 s6, after a 1.4 s stall of
  the flight chain PX4 was 3-4 m off and gated 3 s of accurate poses while the vehicle flew into the
  no-fly cell. The first pose after the gap steps the counter if it is trusted (its largest sigma at
  most ``TRUST_SIGMA_M``); the localizer checked it against PX4's dead reckoning (its aliases).
* **PX4 gating poses it should take**: s19 s11, no gap, the poses within 0.05-0.19 m of SIH's truth,
  PX4's estimate 0.65-1.64 m off them and its EV position test ratio 1.75-5.85 for about 1 s, twice.
  The counter steps when all of these hold: PX4 says it rejects the poses (ESTIMATOR_STATUS
  ``pos_horiz_ratio`` over 1, the EV position test while vision fuses, ekf_helper.cpp 351-354) for
  ``REJECTING_S``; the last ``TRUST_POSES`` poses each lie more than ``RESET_DISAGREE_M`` from PX4's
  position, are each trusted, and agree with each other: their offsets from PX4's position at the send
  instant lie within ``CONSISTENT_M`` of one another (a localizer that jumps changes its offset; PX4
  dead-reckoning away from right poses keeps it, drifting slowly). The rule session 19 flew (53f0d57:
  any three poses 0.5 m off, 0.3 s) forced whatever the localizer said onto PX4, a wrong lock too,
  where PX4 itself would have waited 1 s.
* Otherwise, and where PX4 sends no ESTIMATOR_STATUS ratio (another autopilot, a stream turned off),
  PX4 decides.
"""

from __future__ import annotations

import math
from collections import deque
from dataclasses import dataclass, field

RESET_AFTER_GAP_S = 0.5  # the first pose this long after the last one sent (the poses' own stamps)
RESET_DISAGREE_M = 0.5   # a pose this far from PX4's position at the send instant disagrees
TRUST_SIGMA_M = 0.1      # a pose may overrule PX4 only this sure (the localizer's good fixes: p90 0.03-0.04 m)
TRUST_POSES = 3          # ... in a row, disagreeing, trusted and consistent (0.3 s at the localizer's 10 Hz)
CONSISTENT_M = 0.25      # ... their offsets from PX4 this close to one another (PX4 drifted ~1 m/s in s11)
REJECTING_S = 0.3        # PX4's EV position test ratio over 1 this long (ESTIMATOR_STATUS at 10 Hz)
RATIO_FRESH_S = 0.5      # a ratio older than this says nothing about the poses sent now
ESTIMATOR_STATUS_INTERVAL_US = 100_000  # asked of PX4 with vision (it streams 1 Hz on the onboard link)


@dataclass
class ResetRule:
    """The decision for each pose sent; the clock is the caller's (monotonic seconds)."""

    rejecting_since: float | None = None   # PX4's ratio over 1 since (None: not rejecting)
    ratio_at: float = -math.inf            # when the last ratio came
    ratio_seen: bool = False
    last_stamp_s: float | None = None      # the localizer's stamp of the last pose sent
    gap_resets: int = 0
    gate_resets: int = 0
    _offsets: deque[tuple[float, float] | None] = field(default_factory=lambda: deque(maxlen=TRUST_POSES))

    def on_ratio(self, ratio: float, now: float) -> None:
        """ESTIMATOR_STATUS ``pos_horiz_ratio`` (PX4: sqrt of the largest test ratio of the horizontal
        position sources fusing; over 1: the last sample was rejected)."""
        if not math.isfinite(ratio):
            return
        self.ratio_seen, self.ratio_at = True, now
        if ratio <= 1.0:
            self.rejecting_since = None
        elif self.rejecting_since is None:
            self.rejecting_since = now

    def px4_rejecting(self, now: float) -> bool:
        return (self.rejecting_since is not None and now - self.rejecting_since >= REJECTING_S
                and now - self.ratio_at <= RATIO_FRESH_S)

    def decide(self, stamp_s: float, sent_xy: tuple[float, float], sigma_m: float,
               px4_xy: tuple[float, float] | None, now: float) -> str:
        """For a pose about to be sent: "gap", "gate" (step the counter, and why) or "" (PX4 decides)."""
        trusted = sigma_m <= TRUST_SIGMA_M
        gap = self.last_stamp_s is not None and stamp_s - self.last_stamp_s > RESET_AFTER_GAP_S
        self.last_stamp_s = stamp_s
        offset = None
        if px4_xy is not None and trusted and math.dist(sent_xy, px4_xy) > RESET_DISAGREE_M:
            offset = (sent_xy[0] - px4_xy[0], sent_xy[1] - px4_xy[1])
        self._offsets.append(offset)
        if gap:
            self._offsets.clear()
            if trusted:
                self.gap_resets += 1
                return "gap"
            return ""
        if self._agreeing_run() and self.px4_rejecting(now):
            self._offsets.clear()
            self.rejecting_since = None  # PX4 takes the pose: its ratio must build up again
            self.gate_resets += 1
            return "gate"
        return ""

    def _agreeing_run(self) -> bool:
        if len(self._offsets) < TRUST_POSES or any(o is None for o in self._offsets):
            return False
        offs = [o for o in self._offsets if o is not None]
        return max(math.dist(a, b) for a in offs for b in offs) <= CONSISTENT_M
