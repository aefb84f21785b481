"""The benchmark's c2 operating points as configured (config/bench/table1.yaml).

Its own module so that the report and the harness both read them without importing each other
(report.py renders what table1.py measures; neither needs the other's internals)."""

from __future__ import annotations

from typing import Any


def operating_point(ops: dict[str, Any], family: str, density: str) -> dict[str, float] | None:
    """The (c1, c2) of one family and density: ``ops`` is {density: point} (all families) or
    {family: {density: point}} (per family)."""
    fam = ops.get(family)
    if isinstance(fam, dict) and density in fam:
        return fam[density]
    p = ops.get(density)
    return p if isinstance(p, dict) and "c2" in p else None
