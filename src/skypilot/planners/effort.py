"""Search effort as a count: the default of every search planner, and the report of its cap.

A plan's search ends after a fixed number of steps (restarts, kicks, kernel nodes), so the same
request and seed give the same plan at any load and on any machine (a replayed rosbag plans as
it was recorded). The wall clock only caps a search whose process is starved, to keep the
planner node responsive; a plan the cap cut says so (``extras["search_capped"]``, its
explanation, a log warning), since it may differ from the plan an idle machine makes. Only an
explicit ``time_budget_s`` (without ``search_nodes``) asks for an anytime search instead.
What the defaults cost, and the knob for a faster plan: docs/planners.md.
"""

from __future__ import annotations

import logging
from typing import Any

from skypilot.planners.base import Plan

DEFAULT_SEARCH_NODES = 120_000  # long-walk kernel nodes of a default plan (c2 > 0, DR budget): what 0.12 s searched at idle
DEFAULT_KICKS = 800  # covering-tour kicks of a default cold plan on the closure (10 x 10: today's idle 8 ms quality)
DEFAULT_LARGE_KICKS = 600  # large fields (grid kernel): kicks per 100 cells searched, on each thread (64 x 64: the idle 0.28 s quality)
_log = logging.getLogger("skypilot.planners.effort")


def anytime(planner: Any) -> bool:
    """Whether ``planner`` runs an anytime search (the clock ends it): an explicit
    ``time_budget_s`` and no ``search_nodes``. Everything else is a fixed effort."""
    return getattr(planner, "search_nodes", None) is None and getattr(planner, "time_budget_s", None) is not None


def report_cap(plan: Plan, cap_s: float) -> Plan:
    """Mark ``plan``, whose fixed-effort search the wall-clock cap cut: ``extras["search_capped"]``,
    the explanation and a log warning. Returns the same plan."""
    plan.extras["search_capped"] = True
    plan.explanation += f"; search cut by its {cap_s:g} s safety cap (CPU starved: an idle machine may plan otherwise)"
    _log.warning("%s: plan search cut by its %g s wall-clock cap (%.3f s): not reproducible", plan.planner, cap_s, plan.latency_s)
    return plan
