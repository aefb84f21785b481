"""Where each scan's fit starts, what its fix is judged against, and, after a gap in the fixes,
what decides between positions the scan fits equally well (``aliases``).

While fixes flow, the last fix predicts the next one. The localizer can also have the autopilot's
own estimate at each scan's stamp (``PriorTrack``). On external vision that estimate is the fixes'
own echo, so it seeds nothing until there is a gap of over ``after_gap_s`` since the last fix.
Over the gap the autopilot's estimate is its IMU's dead reckoning, which is a better seed than a
fix seconds old:

* **A stall leaves the seed behind.** PX4 SIH, s18 s7 (1.4 s) and s8 (2.9 s): after a stall of the
  flight process the first scans came before the bridge's next estimate. No estimate lay within
  0.3 s of the scan's stamp, so the fit started from the last fix, held where it was. From there
  the scans fit one cell south along a wall (sigma 0.06-0.09 m) and 8 m off (sigma 0.25 m). Both
  fit right from a seed within 1 m of the truth (here, on the sample field). So after a gap a scan
  with no estimate at its stamp is refused while ``wait_s`` of scans pass (the estimate comes at
  20 Hz once the process runs). Only then does the last fix seed it.
* **The reference weighs the aliases.** After a gap the matcher probes for aliases, and
  ``aliases.resolve`` weighs them against the autopilot's estimate, whose sigma grows
  over the gap (``sigma_m`` + ``drift_m_s`` x the gap). PX4's dead reckoning drifted 1.15 m in a
  2.7 s gap (s18 s10) and 1.55 m in 3.6 s (s5): about 0.4 m/s at two sigma. Seeded from the last
  fix instead, the sigma grows at the top speed, so the scan's aliases carry equal weight and the
  fix's covariance says so.
* **Without the autopilot's estimate** (no ``prior_topic``, or it seeds every scan) a gap is still a
  gap: its first fix is probed for aliases, weighed by the estimate where there is one, else by the
  last fix at the top speed (``GAP_S``).
* **Judged against the last fix.** An estimate seeds only where the vehicle can have gone since the
  last fix, and the fix is judged against that fix at the top speed, not against the estimate.
  s17 s10: PX4's estimate went 20 m off at the landing, and every true fix was refused as far from it.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from skypilot.localization.motion import MotionPrior
from skypilot.localization.scan_matcher import LocalizationError

DRIFT_SIGMA_M = 0.2     # the autopilot's estimate at the start of a gap (PX4 on vision: p95 0.24-0.47 m)
# a gap this long since the last fix is one whatever seeds the scans (``after_gap_s`` where set): the
# first fix after it is probed for aliases. Without the autopilot's estimate (the node's own defaults,
# prior_topic "") the last fix weighs them at the top speed, so an alias it cannot rule out makes the
# fix untrusted rather than a lock the bridge's after-gap reset would force on PX4 (V1, session 19)
GAP_S = 0.5
DRIFT_M_S = 0.2         # its dead reckoning's sigma growth (s18: 1.15 m in 2.7 s, 1.55 m in 3.6 s at ~2 sigma)


@dataclass(frozen=True)
class Seed:
    xy: tuple[float, float]         # where the fit starts
    from_autopilot: bool            # the autopilot's estimate of the instant (prior every scan): judged against it
    after_gap: bool                 # a gap since the last fix: probe for aliases, weigh them by ``reference``
    reference: tuple[float, float]  # where the vehicle should be by other means than the scan
    sigma_m: float                  # the reference's standard deviation


@dataclass
class SeedPolicy:
    """The seed of each scan (``seed``); ``fixed`` after each fix published."""

    motion: MotionPrior
    after_gap_s: float = 0.0        # 0: the autopilot's estimate seeds every scan (with a track)
    wait_s: float = 0.5             # after a gap, scans refused while no estimate covers their stamp
    with_track: bool = False        # the autopilot's estimate is kept (``PriorTrack``)
    _waiting_since: float | None = None

    def fixed(self) -> None:
        self._waiting_since = None

    def seed(self, t: float, prior: tuple[float, float], estimate: tuple[float, float] | None) -> Seed:
        """The seed of the scan of instant ``t``; ``estimate``: the autopilot's at ``t`` (None: none
        within the track's reach); ``prior``: the position in force before any fix. LocalizationError
        while, after a gap, the estimate of the scan's instant has not come yet."""
        m = self.motion
        gap = m.known and m.since(t) > (self.after_gap_s if self.after_gap_s > 0 else GAP_S)
        if self.with_track and self.after_gap_s <= 0:
            if estimate is not None:  # seeds every scan; after a gap it also weighs the scan's aliases
                return Seed(estimate, True, gap, estimate, DRIFT_SIGMA_M + (DRIFT_M_S * m.since(t) if gap else 0.0))
        elif self.with_track and gap:
            return self._after_gap(t, estimate)
        if not m.known:
            m.reset(*prior)
        at = m.predict(t)
        if gap:  # nothing but the last fix to weigh the scan's aliases: uncertain at the top speed
            return Seed(at, False, True, at, DRIFT_SIGMA_M + m.max_speed_m_s * m.since(t))
        return Seed(at, False, False, at, DRIFT_SIGMA_M)

    def _after_gap(self, t: float, estimate: tuple[float, float] | None) -> Seed:
        m, gap = self.motion, self.motion.since(t)
        predicted = m.predict(t)
        if estimate is None:
            self._waiting_since = t if self._waiting_since is None else self._waiting_since
            if t - self._waiting_since < self.wait_s:
                raise LocalizationError(f"{gap:.2f} s since the last fix and no autopilot estimate at the scan's "
                                        "stamp yet to seed it (waiting for one)")
        elif math.dist(estimate, predicted) <= m.allowed_jump(t):
            return Seed(estimate, False, True, estimate, DRIFT_SIGMA_M + DRIFT_M_S * gap)
        # no estimate came, or one where the vehicle cannot be: the last fix seeds, its sigma the top speed's
        return Seed(predicted, False, True, predicted, DRIFT_SIGMA_M + m.max_speed_m_s * gap)
