"""The operator's configured limits over an instruction's :class:`~skypilot.mission.MissionSpec`:
configured no-fly cells and a geofence, merged so that they only ever add restrictions."""

from __future__ import annotations

from collections.abc import Iterable
from dataclasses import replace

from skypilot.mission import ORIGIN_HARD_LIMIT, Directive, DirectiveKind, MissionSpec, MissionSpecError, spec_problems
from skypilot.regions import Cell, Region, in_field


def merge_with_hard_limits(
    spec: MissionSpec,
    hard_no_fly: Iterable[Cell] = (),
    geofence: Iterable[Cell] | None = None,
) -> MissionSpec:
    """Apply the operator's configured limits to an instruction's spec. Only ever adds
    restrictions: the result avoids every cell ``spec`` avoids, every ``hard_no_fly`` cell and,
    when ``geofence`` (the allowed cells) is given, every cell outside it. Task regions, start
    and end lose those cells (with a note); a task left with no cell is dropped, never moved."""
    w, h = spec.width, spec.height
    no_fly = frozenset(c for c in hard_no_fly if in_field(c, w, h))
    fence_out: frozenset[Cell] = frozenset()
    if geofence is not None:
        allowed = frozenset(geofence)
        fence_out = frozenset((x, y) for y in range(h) for x in range(w) if (x, y) not in allowed)
    hard = no_fly | fence_out
    if not hard:
        return spec
    notes = list(spec.notes)
    kept: list[Directive] = []
    for d in spec.directives:
        if d.kind is DirectiveKind.AVOID:
            kept.append(d)
            continue
        trimmed = d.region.minus(hard, "(outside configured limits removed)")
        if not trimmed.cells:
            notes.append(f"dropped '{d.describe()}': all of it is inside a configured no-fly zone or outside the geofence")
            continue
        if trimmed is not d.region:
            notes.append(f"'{d.describe()}' loses {len(d.cells - trimmed.cells)} cell(s) to configured limits")
        kept.append(replace(d, region=trimmed))
    if no_fly:
        kept.append(Directive(DirectiveKind.AVOID, Region("configured no-fly zone", no_fly),
                              source="configuration", origin=ORIGIN_HARD_LIMIT))
    if fence_out:
        kept.append(Directive(DirectiveKind.AVOID, Region("outside the geofence", fence_out),
                              source="configuration", origin=ORIGIN_HARD_LIMIT))

    def trim_end(region: Region | None, label: str) -> Region | None:
        if region is None:
            return None
        t = region.minus(hard, "(outside configured limits removed)")
        if not t.cells:
            notes.append(f"dropped the {label} region {region.name}: it is inside configured limits")
            return None
        return t

    out = replace(
        spec,
        directives=tuple(kept),
        start=trim_end(spec.start, "start"),
        end=trim_end(spec.end, "end"),
        notes=tuple(notes),
    )
    problems = spec_problems(out)
    if problems:
        raise MissionSpecError("; ".join(problems))
    return out


__all__ = ["merge_with_hard_limits"]
