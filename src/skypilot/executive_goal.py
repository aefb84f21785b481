"""A CoverageSearch goal, checked (:class:`MissionGoal`), and the action's result codes.

Pure types of the coverage mission executive (``skypilot.executive``); no ROS.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from enum import Enum, IntEnum

from skypilot.errors import RefusedInputError


class ErrorCode(IntEnum):
    """The result codes of CoverageSearch.action (the same numbers: a test checks it)."""

    NONE = 0
    UNKNOWN = 900
    INVALID_GOAL = 901
    NO_MAP = 902
    NO_LINK = 903
    NO_PLAN = 904
    TAKEOFF_FAILED = 905
    START_FAILED = 906
    TIMEOUT = 907
    CANCELED = 908
    LINK_LOST = 909
    LAND_FAILED = 910
    FLIGHT_ENDED = 911  # the bridge or the autopilot ended the flight by itself (their reason said)



class CancelAction(str, Enum):
    LAND = "land"
    RTL = "rtl"
    HOLD = "hold"


@dataclass(frozen=True)
class MissionGoal:
    """A checked CoverageSearch goal. ``horizon`` -1 and ``dr_budget`` < 0 keep the planner's."""

    instruction: str
    planner: str = ""
    horizon: int = -1
    dr_budget: float = -1.0
    altitude_m: float = 0.0
    on_cancel: CancelAction = CancelAction.LAND
    timeout_s: float = 300.0

    @classmethod
    def checked(cls, instruction: str, planner: str = "", horizon: int = -1, dr_budget: float = -1.0,
                altitude_m: float = 0.0, on_cancel: str = "land", timeout_s: float = 0.0,
                default_instruction: str = "cover the whole field",
                default_timeout_s: float = 300.0) -> MissionGoal:
        """The goal's fields checked; ValueError names the first bad one. An empty instruction
        is ``default_instruction`` (a goal is a whole mission, not "whatever was said last")."""
        if horizon < -1:
            raise RefusedInputError(f"horizon must be -1 (keep), 0 (whole coverage) or a cell count, got {horizon}")
        if not math.isfinite(dr_budget) or dr_budget > 1.0:
            raise RefusedInputError(f"dr_budget must be a fraction in [0, 1] or negative (keep), got {dr_budget}")
        if not math.isfinite(altitude_m) or altitude_m < 0.0:
            raise RefusedInputError(f"altitude_m must be >= 0 (0 = the bridge's altitude), got {altitude_m}")
        if not math.isfinite(timeout_s) or timeout_s < 0.0:
            raise RefusedInputError(f"timeout_s must be >= 0 (0 = the executive's default), got {timeout_s}")
        try:
            cancel = CancelAction(on_cancel.strip().lower() or "land")
        except ValueError:
            raise RefusedInputError(f"on_cancel must be 'land', 'rtl' or 'hold', got {on_cancel!r}") from None
        if planner and not planner.replace("_", "").isalnum():
            raise RefusedInputError(f"planner must be a backend name such as 'mission', got {planner!r}")
        return cls(instruction=instruction.strip() or default_instruction, planner=planner.strip(),
                   horizon=int(horizon), dr_budget=float(dr_budget), altitude_m=float(altitude_m),
                   on_cancel=cancel, timeout_s=float(timeout_s) or default_timeout_s)

    def planner_parameters(self) -> dict[str, str | int | float]:
        """The planner node's parameters this goal sets (empty: the planner's stay)."""
        out: dict[str, str | int | float] = {}
        if self.planner:
            out["planner"] = self.planner
        if self.horizon >= 0:
            out["horizon"] = self.horizon
        if self.dr_budget >= 0.0:
            out["dr_budget"] = self.dr_budget
        return out

