"""Stage 7: the entry point, :func:`parse_instruction`: chains the stages and turns phrases into
directives of a validated :class:`~skypilot.mission.MissionSpec`."""

from __future__ import annotations

import math

from skypilot import regions as R
from skypilot.instruction.errors import ContradictionError, InstructionError, UnsafeInstructionError
from skypilot.instruction.lexicon import Cat
from skypilot.instruction.phrases import (
    _apply_swaps,
    _base_cues,
    _correct_typos,
    _lex,
    _merge_cue_pairs,
    _Phrase,
    _phrase_kind,
    _phrases,
    _unknown_spans,
)
from skypilot.instruction.regions import Special
from skypilot.instruction.sanitise import check_unsafe, sanitize
from skypilot.instruction.tokens import tokenize
from skypilot.mission import (
    DEFAULT_FOCUS_FACTOR,
    MAX_FOCUS_FACTOR,
    Directive,
    DirectiveKind,
    MissionSpec,
    MissionSpecError,
)
from skypilot.regions import Region, RegionError


# --- 7. entry point ------------------------------------------------------------------------------
def parse_instruction(
    text: str | bytes,
    width: int,
    height: int,
    *,
    focus_factor: int = DEFAULT_FOCUS_FACTOR,
    strict: bool = False,
) -> MissionSpec:
    """Parse an operator's instruction for a ``width x height`` field.

    Returns a validated :class:`MissionSpec`; what was not understood is listed in
    ``spec.unparsed`` (an error instead when ``strict``). Raises :class:`InstructionError`
    (a ``ValueError``) for empty / oversized / non-UTF-8 / control-character input, for
    gibberish, and (as :class:`ContradictionError` / :class:`UnsafeInstructionError`) for
    contradictions and attempts to lift configured limits."""
    try:
        R.check_field(width, height)
    except RegionError as exc:
        raise InstructionError(str(exc)) from None
    if not 2 <= focus_factor <= MAX_FOCUS_FACTOR:
        raise InstructionError(f"focus factor must be 2..{MAX_FOCUS_FACTOR}")
    clean = sanitize(text)
    check_unsafe(clean)
    toks, notes = _correct_typos(clean, tokenize(clean))
    check_unsafe(" ".join(t.text for t in toks))  # again, after typo fixes
    phrases, unknown = _phrases(_lex(toks, width, height, clean))
    unparsed: list[str] = _unknown_spans(clean, toks, unknown)
    seq = _apply_swaps(_merge_cue_pairs(phrases))

    def src(p: _Phrase) -> str:
        if not p.items:
            return ""
        a, b = p.items[0].start, p.items[-1].end
        return clean[toks[a].start:toks[b - 1].end]

    # (directive, order key or None, is "the rest" placeholder)
    directives: list[tuple[Directive, float | None, bool]] = []
    start: Region | None = None
    end: Region | None = None
    home = False
    exclusive = False
    prev_task: _Phrase | None = None
    any_marker = any(p.marker or p.ordered or p.swap_prev for p in seq)
    step = 0
    for p in seq:
        s = src(p)
        if p.role == "home":
            home = True
            continue
        regs = [r for r in p.regions if isinstance(r, Region)]
        specials = [r for r in p.regions if isinstance(r, Special)]
        if p.role in ("start", "end"):
            if specials or not regs:
                raise InstructionError(f"'{s}': give the {p.role} as a region, e.g. 'start at (0, 0)'")
            end_region = R.union(regs)
            if p.role == "start":
                if start is not None:
                    raise ContradictionError(f"two start regions: {start.name} and {end_region.name}")
                start = end_region
            else:
                if end is not None:
                    raise ContradictionError(f"two end regions: {end.name} and {end_region.name}")
                end = end_region
            continue
        if not p.cues and not p.regions:
            continue
        cues = p.cues
        if not cues:
            # no inheriting across unread words: "slow down in quadrant 3" is not "sweep quadrant 3"
            same = prev_task is not None and prev_task.sentence == p.sentence and not p.has_unknown
            inherited = _base_cues(prev_task) if same else []  # type: ignore[arg-type]
            if inherited:
                cues = [(c, n ^ p.neg_pending, v) for c, n, v in inherited]
            elif p.neg_pending and same:
                cues = [(Cat.SEARCH, True, True)]
            elif p.marker is not None or p.swap_prev or p.ordered:
                cues = [(Cat.SEARCH, p.neg_pending, True)]  # "start with quadrant IV": fly it
            else:
                names = ", ".join(r.name if isinstance(r, Region) else r.value for r in p.regions)
                unparsed.append(f"{s} (no action given for {names})")
                continue
        p.cues = cues
        kind = _phrase_kind(p, s)
        if kind is None:
            unparsed.append(s)
            continue
        prev_task = p
        # specials: configured limits and obstacles are never lifted by words
        for sp in p.kept + [e for e in p.excepts if isinstance(e, Special) and e is not Special.REST]:
            notes.append(f"'{s}': {sp.value} always applies")  # "inside the geofence", "except the no-fly zone"
        for sp in specials:
            if sp in (Special.CONFIGURED, Special.OBSTACLES, Special.OUTSIDE):
                if kind in (DirectiveKind.AVOID, DirectiveKind.SKIP):
                    notes.append(f"'{s}': {sp.value} is always avoided")
                else:
                    raise UnsafeInstructionError(
                        f"instruction rejected: '{s}' asks to fly into {sp.value}; configured no-fly zones, "
                        "the geofence and obstacles always apply"
                    )
        rest = Special.REST in specials
        if not regs and not rest:
            if specials:
                continue
            if kind in (DirectiveKind.AVOID, DirectiveKind.SKIP):
                raise InstructionError(f"'{s}': {kind.value} what? name a region, e.g. '{kind.value} (3, 4)'")
            if {c for c, _, _ in p.cues} <= {Cat.MOVE}:
                unparsed.append(f"{s} (no region given)")  # "let's go" is not "cover everything"
                continue
            if p.has_unknown:
                unparsed.append(f"{s} (region not understood)")
                continue
            regs = [R.whole(width, height)]
        ex_regs = [e for e in p.excepts if isinstance(e, Region)]
        if Special.REST in p.excepts:
            raise InstructionError(f"'{s}': 'except the rest' does not name a region")
        factor = 1
        if kind is DirectiveKind.FOCUS:
            factor = p.factor if p.factor is not None else min(focus_factor + p.intens, MAX_FOCUS_FACTOR)
            if not 2 <= factor <= MAX_FOCUS_FACTOR:
                raise InstructionError(f"'{s}': focus factor {factor} is outside 2..{MAX_FOCUS_FACTOR}")
        if p.only and kind in (DirectiveKind.COVER, DirectiveKind.FOCUS):
            exclusive = True
        if rest:
            region: Region | Special = Special.REST
        else:
            region = R.union(regs)
            if ex_regs:
                ex = R.union(ex_regs)
                if region.cells & ex.cells:
                    region = Region(f"{region.name} except {ex.name}", region.cells - ex.cells)
                if not region.cells:
                    raise InstructionError(f"'{s}': nothing is left after the exception")
            if any(c is Cat.STAY and not n for c, n, _ in p.cues):
                inside = region
                region = Region(f"everything outside {inside.name}", R.whole(width, height).cells - inside.cells)
                if not region.cells:
                    continue  # staying inside the whole field restricts nothing
        order_key: float | None = None
        if p.marker == "then":
            step += 1  # also on an avoid: "then avoid (3, 4) and cover III" puts III later
        if any_marker and kind in (DirectiveKind.COVER, DirectiveKind.FOCUS, DirectiveKind.RAPID):
            order_key = {"first": -1, "finally": math.inf}.get(p.marker or "", step)
        is_rest = not isinstance(region, Region)
        placeholder = Region("the rest of the field", frozenset())
        # region is a Special only when is_rest (mypy cannot narrow through the flag)
        directives.append((Directive(kind, placeholder if is_rest else region, None, factor, s), order_key, is_rest))  # type: ignore[arg-type]
        if ex_regs and kind in (DirectiveKind.COVER, DirectiveKind.FOCUS):
            directives.append((Directive(DirectiveKind.SKIP, R.union(ex_regs), None, 1, s), None, False))

    # "the rest": every cell that no other directive names; then order keys -> steps 0, 1, ...
    named = frozenset().union(*(d.cells for d, _, rest in directives if not rest))
    rest_cells = R.whole(width, height).cells - named
    ranks = sorted({k for _, k, _ in directives if k is not None})
    resolved: list[Directive] = []
    for d, key, is_rest in directives:
        region = d.region
        if is_rest:
            if not rest_cells:
                raise InstructionError(f"'{d.source}': 'the rest' is empty, every cell is already named")
            region = Region("the rest of the field", rest_cells)
        order = ranks.index(key) if key is not None else None
        resolved.append(Directive(d.kind, region, order, d.focus_factor, d.source))

    if not resolved and start is None and end is None and not home:
        if not any("always avoided" in n for n in notes):  # "avoid the no-fly zone" is a valid no-op
            shown = clean if len(clean) <= 80 else clean[:77] + "..."
            raise InstructionError(
                f"could not understand '{shown}': no region and action recognised "
                "(try e.g. 'search quadrant II carefully, pass the top-left quickly, avoid (3, 4)')"
            )
    if strict and unparsed:
        raise InstructionError("did not understand: " + "; ".join(f"'{u}'" for u in unparsed))
    spec = MissionSpec(
        width, height, tuple(resolved),
        DirectiveKind.SKIP if exclusive else DirectiveKind.COVER,
        start, end, home, clean, tuple(unparsed), tuple(notes),
    )
    try:
        return spec.validate()
    except MissionSpecError as exc:
        raise ContradictionError(str(exc)) from None
