"""Before a take-off: the vehicle's position must be believable where it stands, for a while.

On PX4 SIH (s18 m6) the radar localizer's first fixes on the ground were 1.4 m off the truth, a
cell off; PX4 fused them (its estimate agreed with them), the plan was anchored on them, the
take-off went ahead, and the flight left the field at 30 s. Nothing on board can tell a wrong
lock from a right one but a reference of its own: where the operator put the vehicle (the start
cell) and PX4's own estimate. Before arming, the localizer's pose (vision) and PX4's estimate
must agree with each other, and both lie near the centre of the configured start cell, within
``max_offset_m``, without a break for ``hold_s``; the bridge waits for that (bounded by its arm
deadline, logged) and refuses the arm with the reason otherwise (``BridgeFlightStart``).

Pure logic: the caller feeds what it sees (``observe``) on its own clock.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from skypilot.validation import check_number

Point = tuple[float, float]


@dataclass(frozen=True)
class StartFixConfig:
    max_offset_m: float = 0.5  # pose, estimate and the start cell's centre at most this far apart
    hold_s: float = 2.0        # ... without a break this long; 0: the check is off

    def validate(self) -> None:
        check_number("start_fix_max_offset_m", self.max_offset_m, 0.05, 100.0)
        check_number("start_fix_hold_s", self.hold_s, 0.0, 60.0)


def disagreement(pose: Point | None, estimate: Point | None, start: Point | None, max_offset_m: float,
                 vision: bool) -> str:
    """Why the position is not believable now ("" when it is): ``pose`` the localizer's (needed
    when ``vision``), ``estimate`` PX4's, ``start`` the start cell's centre (None: not checked)."""
    if estimate is None:
        return "no position from the autopilot"
    if vision and pose is None:
        return "no recent pose from the localizer"
    # a NaN compares False with everything: "d > max" would let a NaN fix through, hence
    # the explicit finiteness check and "not d <= max" below
    for name, q in (("the autopilot's estimate", estimate), ("the localizer's pose", pose)):
        if q is not None and not all(math.isfinite(v) for v in q):
            return f"{name} is not finite ({q[0]}, {q[1]})"
    points = [("the autopilot's estimate", estimate)]
    if vision and pose is not None:
        if not (d := math.dist(pose, estimate)) <= max_offset_m:
            return (f"the localizer's pose ({pose[0]:.2f}, {pose[1]:.2f}) m and the autopilot's estimate "
                    f"({estimate[0]:.2f}, {estimate[1]:.2f}) m are {d:.2f} m apart")
        points.insert(0, ("the localizer's pose", pose))
    if start is None:
        return ""
    for name, p in points:
        if not (d := math.dist(p, start)) <= max_offset_m:
            return (f"{name} ({p[0]:.2f}, {p[1]:.2f}) m is {d:.2f} m from the start cell's centre "
                    f"({start[0]:.2f}, {start[1]:.2f})")
    return ""


class StartFix:
    """Whether the position has been believable for ``hold_s`` (``observe`` every sample)."""

    def __init__(self, config: StartFixConfig) -> None:
        self.config = config
        self.since: float | None = None  # believable since (the caller's clock)
        self.problem = "nothing observed yet"

    def observe(self, now: float, pose: Point | None, estimate: Point | None, start: Point | None,
                vision: bool) -> None:
        self.problem = disagreement(pose, estimate, start, self.config.max_offset_m, vision)
        if self.problem:
            self.since = None
        elif self.since is None:
            self.since = now

    def held(self, now: float) -> bool:
        return self.since is not None and now - self.since >= self.config.hold_s
