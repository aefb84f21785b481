"""MissionSpec: the typed meaning of an operator's instruction.

An instruction is a list of :class:`Directive` s, each a *kind* over a :class:`Region`:

``cover``  visit every free cell of the region (a normal sweep).
``focus``  search carefully: cover it first and densely, ``focus_factor`` x ``focus_factor``
           sub-cells per cell (the paper's fine-grained quadrant).
``rapid``  transit: cross with the fewest cells, no sweeping; need not be covered.
``avoid``  no-fly: hard, never entered.
``skip``   need not be covered, may be crossed.

Cells no directive names get ``default_kind`` (``cover`` for the usual complete-coverage
mission, ``skip`` when the operator said "only ..."). Where directives overlap, ``avoid``
always wins (it may punch holes in a task region, but a task lying wholly inside an avoid
region is a contradiction); otherwise the more specific (smaller) region wins where one
lies inside the other or crosses it (a row and a column, a band across a band: see
:func:`skypilot.mission_overlap.crosses`), and ``focus`` beats ``cover`` on any overlap; regions
of one size that cross give the crossing to the more thorough task (focus, cover, rapid, skip),
as a person reads "skip row 0, search column 6 carefully". Any other overlap (the same place given two kinds, parallel bands or
halves that share part of their cells) is a contradiction that :meth:`MissionSpec.validate`
rejects, e.g. "avoid quadrant I" with "search quadrant I carefully".

``order`` is an explicit step (0 first) from words such as first / then / before; directives
sharing a step, or with ``order=None``, are unordered among themselves. Hard limits from the
operator's configuration are applied with :func:`skypilot.mission_limits.merge_with_hard_limits`,
which can only add restrictions.
"""

from __future__ import annotations

import json
from collections.abc import Iterable, Sequence
from dataclasses import dataclass
from enum import Enum
from functools import cached_property
from typing import Any, cast

from skypilot.errors import RefusedInputError
from skypilot.mission_overlap import crosses
from skypilot.regions import Cell, Region, RegionError, cells_region, check_field, in_field

MAX_FOCUS_FACTOR = 4
DEFAULT_FOCUS_FACTOR = 2
SCHEMA_VERSION = 1


class MissionSpecError(RefusedInputError):
    """A spec that cannot be flown as written: out of bounds, empty, contradictory."""


class DirectiveKind(str, Enum):
    COVER = "cover"
    FOCUS = "focus"
    RAPID = "rapid"
    AVOID = "avoid"
    SKIP = "skip"


# tasks are what a planner visits; avoid / skip only constrain
TASK_KINDS = (DirectiveKind.FOCUS, DirectiveKind.COVER, DirectiveKind.RAPID)
# unordered tasks: focus first ("cover it first and densely"), then cover, then transit
_TASK_RANK = {DirectiveKind.FOCUS: 0, DirectiveKind.COVER: 1, DirectiveKind.RAPID: 2}
# where two regions of one size cross, the more thorough kind takes the shared cells
_THOROUGH = {DirectiveKind.FOCUS: 3, DirectiveKind.COVER: 2, DirectiveKind.RAPID: 1, DirectiveKind.SKIP: 0}

ORIGIN_INSTRUCTION = "instruction"
ORIGIN_HARD_LIMIT = "hard_limit"


@dataclass(frozen=True)
class Directive:
    kind: DirectiveKind
    region: Region
    order: int | None = None  # explicit step, 0 first; None = no ordering word applied
    focus_factor: int = 1  # sub-cells per cell side; >= 2 for focus, 1 otherwise
    source: str = ""  # the words it came from, echoed back to the operator
    origin: str = ORIGIN_INSTRUCTION  # or ORIGIN_HARD_LIMIT (configured, never lifted)

    @property
    def cells(self) -> frozenset[Cell]:
        return self.region.cells

    @property
    def is_task(self) -> bool:
        return self.kind in TASK_KINDS

    def describe(self) -> str:
        extra = f" x{self.focus_factor}" if self.kind is DirectiveKind.FOCUS else ""
        step = f" [step {self.order}]" if self.order is not None else ""
        return f"{self.kind.value}{extra} {self.region.name}{step}"

    def to_dict(self) -> dict[str, Any]:
        return {
            "kind": self.kind.value,
            "region": self.region.name,
            "cells": [[x, y] for x, y in self.region.sorted_cells()],
            "order": self.order,
            "focus_factor": self.focus_factor,
            "source": self.source,
            "origin": self.origin,
        }

    @classmethod
    def from_dict(cls, data: object, width: int, height: int) -> Directive:
        if not isinstance(data, dict):
            raise MissionSpecError(f"a directive must be an object, got {type(data).__name__}")
        try:
            kind = DirectiveKind(data.get("kind"))
        except ValueError:
            raise MissionSpecError(
                f"unknown directive kind {data.get('kind')!r}; expected one of "
                + ", ".join(k.value for k in DirectiveKind)
            ) from None
        region = Region.from_dict({"name": data.get("region"), "cells": data.get("cells")}, width, height)
        order = data.get("order")
        factor = data.get("focus_factor", DEFAULT_FOCUS_FACTOR if kind is DirectiveKind.FOCUS else 1)
        for label, v in (("order", order), ("focus_factor", factor)):
            if v is not None and (not isinstance(v, int) or isinstance(v, bool)):
                raise MissionSpecError(f"directive {label} must be an integer, got {v!r}")
        source, origin = data.get("source", ""), data.get("origin", ORIGIN_INSTRUCTION)
        if not isinstance(source, str) or origin not in (ORIGIN_INSTRUCTION, ORIGIN_HARD_LIMIT):
            raise MissionSpecError("directive 'source' must be a string and 'origin' instruction|hard_limit")
        return cls(kind, region, order, factor, source, origin)


@dataclass(frozen=True)
class MissionSpec:
    width: int
    height: int
    directives: tuple[Directive, ...] = ()
    default_kind: DirectiveKind = DirectiveKind.COVER  # for cells no directive names
    start: Region | None = None
    end: Region | None = None
    return_home: bool = False  # "come back to the start"
    text: str = ""  # the (sanitised) instruction it was parsed from
    unparsed: tuple[str, ...] = ()  # fragments the parser did not understand, reported not guessed
    notes: tuple[str, ...] = ()  # what the parser / merge did on the way (typo fixes, trims)

    # --- queries for planners --------------------------------------------------------------
    def of_kind(self, kind: DirectiveKind) -> tuple[Directive, ...]:
        return tuple(d for d in self.directives if d.kind is kind)

    def avoid_cells(self) -> frozenset[Cell]:
        """Cells that must never be entered (hard): every avoid directive, configured ones too."""
        return frozenset().union(*(d.cells for d in self.of_kind(DirectiveKind.AVOID)))

    def directives_in_order(self) -> tuple[Directive, ...]:
        """Tasks (focus / cover / rapid) in the order to fly them: explicit steps first, by step;
        then unordered tasks, focus before cover before rapid, in the order they were said."""
        tasks = [(i, d) for i, d in enumerate(self.directives) if d.is_task]

        def key(item: tuple[int, Directive]) -> tuple:
            i, d = item
            if d.order is not None:
                return (0, d.order, _TASK_RANK[d.kind], i)
            return (1, 0, _TASK_RANK[d.kind], i)

        return tuple(d for _, d in sorted(tasks, key=key))

    def tasks_in_order(self, free: Iterable[Cell] | None = None) -> list[tuple[Directive, frozenset[Cell]]]:
        """What a planner flies, in order: each task with the free cells it governs (avoid
        holes and more specific directives removed). Tasks left with no cell are dropped."""
        allowed = None if free is None else frozenset(free)
        out = []
        for d in self.directives_in_order():
            cells = self.effective_cells(d)
            if allowed is not None:
                cells &= allowed
            if cells:
                out.append((d, cells))
        return out

    def effective_kinds(self) -> dict[Cell, DirectiveKind]:
        """The kind that governs each cell of the field (see the module docstring)."""
        return dict(self._kinds)

    @cached_property
    def _kinds(self) -> dict[Cell, DirectiveKind]:
        # computed once per (immutable) spec: planners call kind_at in their inner loops
        out: dict[Cell, DirectiveKind] = {}
        owner_size: dict[Cell, int] = {}
        for d in self.directives:
            size = len(d.cells)
            for c in d.cells:
                prev = out.get(c)
                if prev is DirectiveKind.AVOID:
                    continue
                if (
                    prev is None
                    or d.kind is DirectiveKind.AVOID
                    or size < owner_size[c]
                    or (size == owner_size[c] and _THOROUGH[d.kind] > _THOROUGH[prev])
                ):
                    out[c] = d.kind
                    owner_size[c] = size
        for y in range(self.height):
            for x in range(self.width):
                out.setdefault((x, y), self.default_kind)
        return out

    def kind_at(self, cell: Cell) -> DirectiveKind:
        return self._kinds[cell]

    def effective_cells(self, directive: Directive) -> frozenset[Cell]:
        """The cells of ``directive`` that it actually governs (holes punched by avoid or by a
        more specific directive removed). Planners sweep these, not ``directive.cells``."""
        kinds = self._kinds
        # a cell shared with a smaller directive of the same kind stays in both
        return frozenset(c for c in directive.cells if kinds[c] is directive.kind)

    def focus_factor_at(self, cell: Cell) -> int:
        """Sub-cells per cell side the plan should sweep at ``cell`` (1 = cell centres only)."""
        if self.kind_at(cell) is not DirectiveKind.FOCUS:
            return 1
        return max((d.focus_factor for d in self.of_kind(DirectiveKind.FOCUS) if cell in d.cells), default=1)

    def required_cells(self, free: Iterable[Cell] | None = None) -> frozenset[Cell]:
        """Cells the mission must cover: effective cover / focus cells (incl. the default)."""
        kinds = self._kinds
        req = {c for c, k in kinds.items() if k in (DirectiveKind.COVER, DirectiveKind.FOCUS)}
        return frozenset(req if free is None else req & set(free))

    # --- checks ------------------------------------------------------------------------------
    def validate(self, obstacles: Any = None) -> MissionSpec:
        """Raise :class:`MissionSpecError` listing every problem; return ``self`` when sound.

        ``obstacles`` is an optional bool mask indexed ``[y][x]`` (True = obstacle), e.g.
        ``GridMap.obstacles`` (or the GridMap itself); with it, a task over obstacle cells only
        is an error too."""
        problems = spec_problems(self, obstacles)
        if problems:
            raise MissionSpecError("; ".join(problems))
        return self

    # --- JSON ----------------------------------------------------------------------------------
    def to_dict(self) -> dict[str, Any]:
        def reg(r: Region | None) -> dict | None:
            return None if r is None else r.to_dict()

        return {
            "schema": SCHEMA_VERSION,
            "width": self.width,
            "height": self.height,
            "default_kind": self.default_kind.value,
            "directives": [d.to_dict() for d in self.directives],
            "start": reg(self.start),
            "end": reg(self.end),
            "return_home": self.return_home,
            "text": self.text,
            "unparsed": list(self.unparsed),
            "notes": list(self.notes),
        }

    def to_json(self, indent: int | None = None) -> str:
        return json.dumps(self.to_dict(), indent=indent)

    @classmethod
    def from_dict(cls, data: object, validate: bool = True) -> MissionSpec:
        """Parse and (by default) validate a spec; anything malformed is a MissionSpecError."""
        if not isinstance(data, dict):
            raise MissionSpecError("a mission spec must be a JSON object")
        # typed as the ints check_field() below insists on (a cast only: no conversion)
        width, height = cast("int", data.get("width")), cast("int", data.get("height"))
        try:
            check_field(width, height)
            raw = data.get("directives", [])
            if not isinstance(raw, list):
                raise MissionSpecError("'directives' must be a list")
            directives = tuple(Directive.from_dict(d, width, height) for d in raw)
            start = None if data.get("start") is None else Region.from_dict(data["start"], width, height)
            end = None if data.get("end") is None else Region.from_dict(data["end"], width, height)
        except RegionError as exc:
            raise MissionSpecError(str(exc)) from None
        try:
            default = DirectiveKind(data.get("default_kind", "cover"))
        except ValueError:
            raise MissionSpecError(f"bad default_kind {data.get('default_kind')!r}") from None
        if default not in (DirectiveKind.COVER, DirectiveKind.SKIP):
            raise MissionSpecError("default_kind must be 'cover' or 'skip'")
        strs = {k: data.get(k, [] if k != "text" else "") for k in ("text", "unparsed", "notes")}
        if not isinstance(strs["text"], str) or not all(
            isinstance(v, list) and all(isinstance(s, str) for s in v) for v in (strs["unparsed"], strs["notes"])
        ):
            raise MissionSpecError("'text' must be a string, 'unparsed' and 'notes' lists of strings")
        if not isinstance(data.get("return_home", False), bool):
            raise MissionSpecError("'return_home' must be true or false")
        spec = cls(
            width, height, directives, default, start, end, data.get("return_home", False),
            strs["text"], tuple(strs["unparsed"]), tuple(strs["notes"]),
        )
        return spec.validate() if validate else spec

    @classmethod
    def from_json(cls, text: str, validate: bool = True) -> MissionSpec:
        try:
            data = json.loads(text)
        except (json.JSONDecodeError, RecursionError) as exc:
            raise MissionSpecError(f"mission spec is not valid JSON: {exc}") from None
        return cls.from_dict(data, validate=validate)

    def endpoint_phrases(self) -> list[str]:
        """Start / end / return home in words ("start in cell (0, 0)"), as every echo says them."""
        out = []
        if self.start is not None:
            out.append(f"start in {self.start.name}")
        if self.end is not None:
            out.append(f"end in {self.end.name}")
        if self.return_home:
            out.append("return to the start")
        return out

    def summary(self) -> str:
        """One line per directive, for the operator's echo."""
        lines = [d.describe() for d in self.directives] + self.endpoint_phrases()
        if self.default_kind is DirectiveKind.SKIP:
            lines.append("cells not named need not be covered")
        return "\n".join(lines) or "complete coverage"


def obstacle_mask(obstacles: Any, width: int, height: int) -> Any:
    """``obstacles`` as a ``[y][x]`` mask: a GridMap (its ``.obstacles``), an array, nested
    lists, or None. A mask of the wrong shape is a MissionSpecError, not an IndexError."""
    if obstacles is None:
        return None
    mask = getattr(obstacles, "obstacles", obstacles)
    try:
        rows = len(mask)
        cols = {len(mask[y]) for y in range(rows)}
    except TypeError:
        raise MissionSpecError("obstacles must be a [y][x] mask or a GridMap") from None
    if rows != height or cols != {width}:
        raise MissionSpecError(f"obstacle mask does not match the {width} x {height} field")
    return mask


# --- contradictions ------------------------------------------------------------------------------
def _conflict(a: Directive, b: Directive) -> str | None:
    """Why ``a`` and ``b`` cannot both hold, or None. See the precedence rule in the docstring."""
    overlap = a.cells & b.cells
    if not overlap or a.kind is b.kind:
        return None
    kinds = {a.kind, b.kind}
    if kinds == {DirectiveKind.FOCUS, DirectiveKind.COVER}:
        return None  # focus is cover and more
    if DirectiveKind.AVOID in kinds:
        av, other = (a, b) if a.kind is DirectiveKind.AVOID else (b, a)
        if other.kind is DirectiveKind.SKIP or not other.cells <= av.cells:
            return None  # no-fly holes in a task region are fine; swallowing the task is not
    elif a.cells < b.cells or b.cells < a.cells or crosses(a.cells, b.cells, overlap):
        return None  # the smaller region refines the larger one; a crossing goes to the smaller
    x, y = min(overlap)
    return (
        f"contradiction: '{a.source or a.describe()}' ({a.kind.value} {a.region.name}) and "
        f"'{b.source or b.describe()}' ({b.kind.value} {b.region.name}) both claim "
        f"{len(overlap)} cell(s), e.g. ({x}, {y})"
    )


def spec_problems(spec: MissionSpec, obstacles: Any = None) -> list[str]:
    problems: list[str] = []
    try:
        check_field(spec.width, spec.height)
    except RegionError as exc:
        return [str(exc)]
    w, h = spec.width, spec.height

    mask = obstacle_mask(obstacles, w, h)

    def free(c: Cell) -> bool:
        return mask is None or not bool(mask[c[1]][c[0]])

    regions = [(d.region, d.describe()) for d in spec.directives]
    regions += [(r, label) for r, label in ((spec.start, "start"), (spec.end, "end")) if r is not None]
    for region, label in regions:
        if not region.cells:
            problems.append(f"{label}: region {region.name} has no cells")
        bad = [c for c in region.cells if not in_field(c, w, h)]
        if bad:
            problems.append(f"{label}: cell {min(bad)} is outside the {w} x {h} field")
    if problems:
        return problems
    for d in spec.directives:
        if d.order is not None and d.order < 0:
            problems.append(f"{d.describe()}: order must be >= 0")
        if d.kind is DirectiveKind.FOCUS and not 2 <= d.focus_factor <= MAX_FOCUS_FACTOR:
            problems.append(f"{d.describe()}: focus factor must be 2..{MAX_FOCUS_FACTOR}")
        if d.kind is not DirectiveKind.FOCUS and d.focus_factor != 1:
            problems.append(f"{d.describe()}: only focus directives take a focus factor")
        if mask is not None and d.is_task and not any(free(c) for c in d.cells):
            problems.append(f"{d.describe()}: every cell of {d.region.name} is an obstacle")
    ds = spec.directives
    for i in range(len(ds)):
        for j in range(i + 1, len(ds)):
            msg = _conflict(ds[i], ds[j])
            if msg:
                problems.append(msg)
    avoid = spec.avoid_cells()
    for end_region, label in ((spec.start, "start"), (spec.end, "end")):
        if end_region is not None and end_region.cells <= avoid:
            problems.append(f"the {label} region {end_region.name} lies entirely inside an avoid (no-fly) region")
    if len(avoid) >= w * h:
        problems.append("every cell of the field is avoided: nothing can be flown")
    return problems


def spec_from_directives(
    width: int, height: int, directives: Sequence[Directive], **kwargs: Any
) -> MissionSpec:
    """Build and validate a spec (handy in tests and for the planner side)."""
    return MissionSpec(width, height, tuple(directives), **kwargs).validate()


__all__ = [
    "DEFAULT_FOCUS_FACTOR",
    "MAX_FOCUS_FACTOR",
    "Directive",
    "DirectiveKind",
    "MissionSpec",
    "MissionSpecError",
    "ORIGIN_HARD_LIMIT",
    "ORIGIN_INSTRUCTION",
    "TASK_KINDS",
    "cells_region",
    "obstacle_mask",
    "spec_from_directives",
    "spec_problems",
]
