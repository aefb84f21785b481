"""The understood instruction said back in one line of words, for the operator to check:
``focus quadrant IV (bottom-right) (25 cells); avoid row 7 (10 cells)``. The planner node puts
it on ``mission_spec`` and in the CoverageSearch feedback; ``skypilot instruction parse``
prints it first."""

from __future__ import annotations

from skypilot.mission import DirectiveKind, MissionSpec


def _cells(n: int) -> str:
    return f"{n} cell" if n == 1 else f"{n} cells"


def said_back(spec: MissionSpec) -> str:
    """One line: each directive with its region and cell count, then start / end / home."""
    parts = []
    for d in spec.directives:
        extra = f" x{d.focus_factor}" if d.kind is DirectiveKind.FOCUS and d.focus_factor > 2 else ""
        step = f" (step {d.order + 1})" if d.order is not None else ""
        parts.append(f"{d.kind.value}{extra} {d.region.name} ({_cells(len(d.cells))}){step}")
    parts += spec.endpoint_phrases()
    if spec.default_kind is DirectiveKind.SKIP:
        parts.append("nothing else needs covering")
    elif not any(d.is_task for d in spec.directives):
        parts.append(f"cover the rest ({spec.width} x {spec.height} field)")
    return "; ".join(parts)


__all__ = ["said_back"]
