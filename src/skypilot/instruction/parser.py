"""Stage 7: the entry point, :func:`parse_instruction`: chains the stages and turns phrases into
directives of a validated :class:`~skypilot.mission.MissionSpec`."""

from __future__ import annotations

import math

from skypilot import regions as R
from skypilot.instruction.asides import fold_asides
from skypilot.instruction.clause_corrections import fold_corrections
from skypilot.instruction.clause_only import only_of_place
from skypilot.instruction.errors import (
    ContradictionError,
    InstructionError,
    UnsafeInstructionError,
)
from skypilot.instruction.lexicon import Cat, It
from skypilot.instruction.lexicon_abbreviations import fold_abbreviation_dots
from skypilot.instruction.lexicon_homophones import fold_homophones
from skypilot.instruction.lexicon_identifiers import fold_identifiers
from skypilot.instruction.lexicon_intensifiers import fold_intensifiers
from skypilot.instruction.lexicon_texting import fold_compass_letters, fold_texted_and
from skypilot.instruction.phrase_chess import fold_chess
from skypilot.instruction.phrase_edge_bands import fold_edge_bands
from skypilot.instruction.phrase_edges import fold_edge_things
from skypilot.instruction.phrase_landmarks import fold_landmarks
from skypilot.instruction.phrase_names import fold_defined_names
from skypilot.instruction.phrases import (
    _apply_scopes,
    _apply_swaps,
    _base_cues,
    _correct_typos,
    _forbids,
    _lex,
    _merge_cue_pairs,
    _Phrase,
    _phrase_kind,
    _phrases,
    _unknown_spans,
    check_counts,
)
from skypilot.instruction.reading_exceptions import settle_exceptions
from skypilot.instruction.reading_no_shape import check_range_ends, check_unread_links
from skypilot.instruction.reading_nouns import drop_noun_tasks
from skypilot.instruction.reading_obstacles import obstacle_in_sentence, obstacles_after
from skypilot.instruction.reading_spared import avoid_spared_hazards
from skypilot.instruction.reading_state import (
    _check_shapes_read,
    _check_understood,
    _check_unread_predicates,
    _drop_avoided_orphans,
    _Reading,
)
from skypilot.instruction.region_axis_names import fold_axis_names
from skypilot.instruction.region_metres import fold_metres
from skypilot.instruction.region_names import fold_named_areas
from skypilot.instruction.region_range_words import fold_inclusive_ends
from skypilot.instruction.region_spoken import fold_spoken_numbers
from skypilot.instruction.region_words import anchors_of
from skypilot.instruction.regions import Special
from skypilot.instruction.sanitise import check_unsafe, sanitize
from skypilot.instruction.single_bounds import check_single_bounds
from skypilot.instruction.tokens import Token, tokenize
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
Cue = tuple[Cat, bool, bool]  # (cat, negated, verb-like), as in _Phrase.cues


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
    toks, folded = _fold_phrasings(clean, toks, width, height)
    notes += folded
    check_unsafe(" ".join(t.text for t in toks))  # again, after typo fixes
    toks, aside_notes = fold_asides(clean, toks, width, height)
    notes += aside_notes
    check_single_bounds(toks)  # "avoid up to column 2": one bound, which the readers would read as its line alone
    items = _lex(toks, width, height, clean)
    phrases, unknown = _phrases(items)
    seq = _apply_swaps(_apply_scopes(_merge_cue_pairs(phrases), toks))
    check_counts(seq, width, height)
    r = _Reading(width, height, clean, toks, focus_factor, _unknown_spans(clean, toks, unknown), notes,
                 any(p.marker or p.ordered or p.swap_prev for p in seq))
    r.obstacle_after = obstacles_after(items, toks)
    for p in seq:
        if _interjection(p, seq):
            r.notes.append(f"'{r.src(p)}' read as a warning, not a task")
            continue
        if p.role == "home":
            r.home = True
        elif p.role in ("start", "end"):
            _read_endpoint(r, p)
        elif p.cues or p.regions:
            _read_task(r, p)
        elif p.excepts:  # "Run the standard pattern but leave out row 0": what is left out is skipped
            p.regions, p.excepts, p.cues = list(p.excepts), [], [(Cat.SKIP, False, True)]
            r.notes.append(f"'{r.src(p)}': an exception with no task of its own, read as a skip")
            _read_task(r, p)
    resolved = _resolve(r)
    settle_exceptions(r, resolved, items)  # an exception's skip: a task said after it, or an obstacle said of it
    avoid_spared_hazards(r, resolved)  # "leave row 3 alone because of the hornets": never flown over
    drop_noun_tasks(r, resolved)  # "On my map the top-left square is a pond. Don't fly there."
    _drop_avoided_orphans(r, resolved, anchors_of([it.value for it in items]))
    _check_understood(r, resolved, strict, any(p.regions or p.cues for p in seq))
    _check_shapes_read(r, resolved, unknown, items)
    check_range_ends(toks, items)  # "Avoid rows 1 to the 4th.": the range's end unread
    check_unread_links(toks, items)  # "Avoid row 3 through to row 6.", "the area N of row 5": words unread
    _check_unread_predicates(r, resolved, items)
    spec = MissionSpec(
        width, height, tuple(resolved),
        DirectiveKind.SKIP if r.exclusive else DirectiveKind.COVER,
        r.start, r.end, r.home, clean, tuple(r.unparsed), tuple(r.notes),
    )
    try:
        return spec.validate()
    except MissionSpecError as exc:
        raise ContradictionError(str(exc)) from None


def _fold_phrasings(clean: str, toks: list[Token], width: int, height: int) -> tuple[list[Token], list[str]]:
    """The token rewrites before lexing, in order (each names what it folded in a note)."""
    notes: list[str] = []
    toks, idents = fold_identifiers(clean, toks)  # "an H2S alarm": one word of a thing
    notes += idents
    toks, dots = fold_abbreviation_dots(clean, toks)  # "rows 1 to approx. 4": the dot is no sentence end
    notes += dots
    toks, heard = fold_homophones(clean, toks)  # dictated: "row for", "the top write quarter"
    notes += heard
    toks, texted = fold_compass_letters(clean, toks)  # "pls avoid e half": the east half
    notes += texted
    toks, anded = fold_texted_and(clean, toks)  # "skip row 0 n row 1": and
    notes += anded
    toks, just = fold_intensifiers(clean, toks)  # "the zip line runs right along it": no side
    notes += just
    toks, ends = fold_inclusive_ends(clean, toks)  # "columns 0 up to and including 3": 0 to 3
    notes += ends
    toks, chess = fold_chess(clean, toks, width, height)  # "a1 is the south-west cell. Keep off the e-file"
    notes += chess
    toks, axes = fold_axis_names(clean, toks)  # "X-ray four, Yankee six", "x equals three": x 4, y 6; x = 3
    notes += axes
    toks, spoken = fold_spoken_numbers(clean, toks, width, height)  # "column one five": 15
    notes += spoken
    toks, named = fold_named_areas(clean, toks, width, height)  # "Zone 4 is the NE quadrant. Avoid zone 4."
    notes += named
    toks, defined = fold_defined_names(clean, toks, width, height)  # "call columns 0 to 3 'the Strip'"
    notes += defined
    toks, placed = fold_landmarks(clean, toks, width, height)  # "The pylon stands in column 9. West of the pylon"
    notes += placed
    toks, edged = fold_edge_things(clean, toks)  # "The river is the east edge. The two columns nearest the river"
    notes += edged
    toks, banded = fold_edge_bands(clean, toks)  # "keep 2 columns off the east edge": the east 2 columns
    notes += banded
    toks, corrected = fold_corrections(clean, toks, width, height)  # "Skip columns 2 to 4 - wait, I mean 2 to 5"
    notes += corrected
    toks, metres = fold_metres(clean, toks)  # "cells are 10 m, keep 20 m from X": 2 cells
    notes += metres
    return toks, notes


def _interjection(p: _Phrase, seq: list[_Phrase]) -> bool:
    """"Careful!!" before a prohibition: an exclamation of a manner word alone warns, it sets no
    task of its own (beside tasks alone it stays a task: "Quick! ..." may mean the manner)."""
    return (p.exclaimed and p.role == "task" and not p.regions and bool(p.cues)
            and all(c in (Cat.FOCUS, Cat.RAPID) and not n and not v for c, n, v in p.cues)
            and any(q.regions and _forbids(q) for q in seq if q is not p))


def _read_endpoint(r: _Reading, p: _Phrase) -> None:
    """'start at ...' / 'end at ...': one region each."""
    s = r.src(p)
    regs = [x for x in p.regions if isinstance(x, Region)]
    if not regs or any(isinstance(x, Special) for x in p.regions):
        raise InstructionError(f"'{s}': give the {p.role} as a region, e.g. 'start at (0, 0)'")
    region = R.union(regs)
    if p.role == "start":
        if r.start is not None:
            raise ContradictionError(f"two start regions: {r.start.name} and {region.name}")
        r.start = region
    else:
        if r.end is not None:
            raise ContradictionError(f"two end regions: {r.end.name} and {region.name}")
        r.end = region


_FLYING = (Cat.MOVE, Cat.TRANSIT)


def _verb_then_not(p: _Phrase) -> bool:
    """A verb of flying right before the phrase's pending negation, with no other cue in the phrase."""
    kinds = [(x.kind, x.value) for x in p.items if x.kind in (It.CUE, It.NEG)]
    return (len(kinds) == 2 and kinds[0][0] is It.CUE and kinds[0][1] in _FLYING and kinds[1][0] is It.NEG
            and all(c in _FLYING and not n for c, n, _ in p.cues))


_NOT_A_SUBJECT = {"and", "or", "nor", "but", "so", "then", "no", "not", "yes", "oh", "um", "er", "well"}


def _avoided_anyway(r: _Reading, p: _Phrase) -> bool:
    """The phrase's own cues forbid its place (an avoid, none negated) and each "not" / "no" of it has a subject of
    its own ("we don't", "the farmer's not", "flyrock is no joke"): a pending "not" cannot make the place flown. A
    "no" that opens its clause ("Avoid row 3, no, row 4 is fine") may take the place back: still refused."""
    negs = [x.start for x in p.items if x.kind is It.NEG]
    return bool(negs) and all(k > 0 and r.toks[k - 1].is_word and r.toks[k - 1].text not in _NOT_A_SUBJECT
                              for k in negs) and any(c is Cat.AVOID and not n for c, n, _ in p.cues) and not any(
        n for _, n, _ in p.cues)


def _read_task(r: _Reading, p: _Phrase) -> None:
    """One task phrase (cues and / or regions) into directives, or into ``unparsed`` / notes."""
    s = r.src(p)
    regs = [x for x in p.regions if isinstance(x, Region)]
    specials = [x for x in p.regions if isinstance(x, Special)]
    if p.cues and p.neg_pending and (p.regions or p.pronoun) and _verb_then_not(p):
        # "you fly not there" / "go not into row 2" (a verb, then its not: non-native order): avoid
        p.cues = [(c, True, v) if c in _FLYING else (c, n, v) for c, n, v in p.cues]
        p.neg_pending = False
    if p.cues and p.neg_pending and (p.regions or p.pronoun) and _avoided_anyway(r, p):
        # "columns 12-15: avoid, we have no permit", "stay off the farmyard, the farmer's not happy": the phrase
        # forbids the place itself; a "not" left over there can only be the prohibition's reason (R2, s20)
        p.neg_pending = False
        r.notes.append(f"'{s}': a 'not' beside the prohibition read as its reason")
    if p.cues and p.neg_pending and (p.regions or p.pronoun):  # a pronoun's place too: "fly not there"
        # "do I have to say it: NOT row 8": a negation that met no verb of its own is never dropped
        raise InstructionError(f"'{s}': a 'not' / 'never' here has no verb of its own; say e.g. 'avoid ...' or 'skip ...'")
    if not p.cues:
        cues = _implied_cues(r, p, s)
        if cues is None:
            return
        p.cues = cues
    kind = _phrase_kind(p, s)
    if kind is None:
        r.unparsed.append(s)
        return
    obstacle = next((r.obstacle_after[x.start] for x in p.items if x.start in r.obstacle_after), None)
    if kind is DirectiveKind.SKIP and obstacle is not None:
        kind = DirectiveKind.AVOID  # "skip row 3, it is full of wires": not searched, and never flown over
        r.notes.append(f"'{s}': '{obstacle}' is said of it, read as avoid")
    r.prev_task = p
    if p.unknown_verb and kind in (DirectiveKind.COVER, DirectiveKind.RAPID):
        # "quit flying over row 2" was read as a search of row 2
        raise InstructionError(f"'{s}': cannot tell whether '{p.unknown_verb}' forbids flying there; "
                               "say 'avoid ...' or 'search ...'")
    _check_specials(r, p, s, kind, specials)
    rest = Special.REST in specials
    if not regs and not rest:
        whole = _whole_field_or_none(r, p, s, kind, specials)
        if whole is None:
            return
        regs = [whole]
    ex_regs = [e for e in p.excepts if isinstance(e, Region)]
    if Special.REST in p.excepts:
        raise InstructionError(f"'{s}': 'except the rest' does not name a region")
    factor = 1
    if kind is DirectiveKind.FOCUS:
        factor = p.factor if p.factor is not None else min(r.focus_factor + p.intens, MAX_FOCUS_FACTOR)
        if not 2 <= factor <= MAX_FOCUS_FACTOR:
            raise InstructionError(f"'{s}': focus factor {factor} is outside 2..{MAX_FOCUS_FACTOR}")
    if p.only and (kind in (DirectiveKind.COVER, DirectiveKind.FOCUS) or kind is DirectiveKind.RAPID and only_of_place(p, r.toks)):
        r.exclusive = True  # "only the top row, and fast": the rest is skipped (clause_only)
    region: Region | Special | None = Special.REST if rest else _task_region(r, p, s, regs, ex_regs)
    if region is None:
        return
    if p.margin and kind is DirectiveKind.AVOID and isinstance(region, Region):
        region = R.grow(region, p.margin, r.width, r.height)  # "stay two cells away from (4, 4)"
    if kind is DirectiveKind.AVOID:
        r.avoid_sentences.add(p.sentence)
        r.avoid_excepts += [e.cells for e in ex_regs]
    _add_directive(r, p, s, kind, region, factor, ex_regs)


def _implied_cues(r: _Reading, p: _Phrase, s: str) -> list[Cue] | None:
    """Cues for a phrase that names regions but no action: the previous task's in the same
    sentence, or 'search' where an order marker implies flying it; None (and ``unparsed``) else."""
    # no inheriting across unread words: "slow down in quadrant 3" is not "sweep quadrant 3"
    prev = r.prev_task
    same = prev is not None and prev.sentence == p.sentence and not p.has_unknown
    inherited = _base_cues(prev) if same and prev is not None else []
    if prev is not None and p.also and not p.has_unknown and not p.neg_pending:
        # "Search the top half. Also the bottom-left quadrant.", "row 3 carefully, and row 4 as well": all of it
        inherited = list(prev.cues)
    if inherited:
        return [(c, n ^ p.neg_pending, v) for c, n, v in inherited]
    if p.neg_pending and same:
        return [(Cat.SEARCH, True, True)]
    if p.marker is not None or p.swap_prev or p.ordered:
        return [(Cat.SEARCH, p.neg_pending, True)]  # "start with quadrant IV": fly it
    if p.only and not p.neg_pending:
        return [(Cat.SEARCH, False, True)]  # "just the top half", "only the middle please"
    if p.regions and all(x is Special.OBSTACLES for x in p.regions):
        r.notes.append(f"'{s}': obstacles are always avoided")  # "..., tall trees": a reason
        return None
    names = ", ".join(x.name if isinstance(x, Region) else x.value for x in p.regions)
    cells = frozenset().union(*(x.cells for x in p.regions if isinstance(x, Region)))
    if p.pronoun and cells in r.avoid_excepts and not obstacle_in_sentence(r.toks, p.sentence):
        # "avoid the south half except the corner, which is our landing pad": what the exception is, its
        # words unread (an obstacle said of it is refused as before: "..., which has power lines")
        r.notes.append(f"'{s or 'which ...'}': said of the exception to an avoid, read as its description")
        return None
    if all(isinstance(x, Region) for x in p.regions) and cells:
        # a pronoun's place given a task before ("skip the middle, which is the lake"): the words are its reason
        before = len(r.tasks_at) if p.pronoun else 0
        r.orphans.append((f"{s} (no action given for {names})", cells, p.has_unknown, p.sentence, before))
        r.orphan_ends[f"{s} (no action given for {names})"] = p.items[-1].end if p.items else 0
        r.orphan_starts[f"{s} (no action given for {names})"] = p.items[0].start if p.items else 0
    r.unparsed.append(f"{s} (no action given for {names})")
    return None


def _check_specials(r: _Reading, p: _Phrase, s: str, kind: DirectiveKind, specials: list[Special]) -> None:
    """Configured limits and obstacles are never lifted by words: a note where they are kept
    or avoided anyway, an UnsafeInstructionError where the phrase would fly into them."""
    for sp in p.kept + [e for e in p.excepts if isinstance(e, Special) and e is not Special.REST]:
        r.notes.append(f"'{s}': {sp.value} always applies")  # "inside the geofence", "except the no-fly zone"
    for sp in specials:
        if sp in (Special.CONFIGURED, Special.OBSTACLES, Special.OUTSIDE):
            if kind in (DirectiveKind.AVOID, DirectiveKind.SKIP):
                r.notes.append(f"'{s}': {sp.value} is always avoided")
            else:
                raise UnsafeInstructionError(
                    f"instruction rejected: '{s}' asks to fly into {sp.value}; configured no-fly zones, "
                    "the geofence and obstacles always apply"
                )


def _whole_field_or_none(r: _Reading, p: _Phrase, s: str, kind: DirectiveKind, specials: list[Special]) -> Region | None:
    """The region of a task that names none: the whole field ("search carefully"), or None
    (nothing to add; why goes to ``unparsed`` where words were not read)."""
    if specials:
        return None
    if kind in (DirectiveKind.AVOID, DirectiveKind.SKIP):
        raise InstructionError(f"'{s}': {kind.value} what? name a region, e.g. '{kind.value} (3, 4)'")
    if {c for c, _, _ in p.cues} <= {Cat.MOVE}:
        r.unparsed.append(f"{s} (no region given)")  # "let's go" is not "cover everything"
        return None
    if p.has_unknown:
        r.unparsed.append(f"{s} (region not understood)")
        return None
    if p.pronoun:  # "Row 4 is fine. Search that half carefully.": it stands for a place, none is said before it
        raise InstructionError(f"'{s}': which place does it stand for? name it, e.g. 'search quadrant II carefully'")
    return R.whole(r.width, r.height)


def _task_region(r: _Reading, p: _Phrase, s: str, regs: list[Region], ex_regs: list[Region]) -> Region | None:
    """The phrase's regions less its exceptions ("stay inside X": everything outside X);
    None where that restricts nothing."""
    region = R.union(regs)
    if ex_regs:
        ex = R.union(ex_regs)
        if region.cells & ex.cells:
            region = Region(f"{region.name} except {ex.name}", region.cells - ex.cells)
        if not region.cells:
            raise InstructionError(f"'{s}': nothing is left after the exception")
    if any(c is Cat.STAY and not n for c, n, _ in p.cues):
        inside = region
        r.inside |= inside.cells
        region = Region(f"everything outside {inside.name}", R.whole(r.width, r.height).cells - inside.cells)
        if not region.cells:
            r.notes.append(f"'{s}': staying inside the whole field restricts nothing")  # "never fly outside the field"
            return None
    return region


def _add_directive(r: _Reading, p: _Phrase, s: str, kind: DirectiveKind, region: Region | Special, factor: int,
                   ex_regs: list[Region]) -> None:
    """The task's directive with its order key (and a skip of its exceptions)."""
    order_key: float | None = None
    if p.marker == "then":
        r.step += 1  # also on an avoid: "then avoid (3, 4) and cover III" puts III later
    if r.any_marker and kind in (DirectiveKind.COVER, DirectiveKind.FOCUS, DirectiveKind.RAPID):
        order_key = {"first": -1, "finally": math.inf}.get(p.marker or "", r.step)
    is_rest = not isinstance(region, Region)
    placeholder = Region("the rest of the field", frozenset())
    # region is a Special only when is_rest (mypy cannot narrow through the flag)
    r.directives.append((Directive(kind, placeholder if is_rest else region, None, factor, s), order_key, is_rest))  # type: ignore[arg-type]
    if isinstance(region, Region):
        r.tasks_at.append((region.cells, p.said_until))
        r.task_starts.append((region.cells, p.items[0].start if p.items else 0))
    if ex_regs and kind in (DirectiveKind.COVER, DirectiveKind.FOCUS) and not p.excepts_told:
        r.directives.append((Directive(DirectiveKind.SKIP, R.union(ex_regs), None, 1, s), None, False))
        r.tasks_at.append((R.union(ex_regs).cells, p.said_until))


def _resolve(r: _Reading) -> list[Directive]:
    """'the rest': every cell that no other directive names (beside "stay inside X", a forbidden
    or skipped rest is outside X: X is named too); then order keys -> steps 0, 1, ..."""
    named = frozenset().union(*(d.cells for d, _, rest in r.directives if not rest))
    ranks = sorted({k for _, k, _ in r.directives if k is not None})
    resolved: list[Directive] = []
    for d, key, is_rest in r.directives:
        region = d.region
        if is_rest:
            inside = r.inside if d.kind in (DirectiveKind.AVOID, DirectiveKind.SKIP) else frozenset()
            rest_cells = R.whole(r.width, r.height).cells - named - inside
            if not rest_cells:  # "cover everything, but avoid (3, 4). cover the rest": nothing is left
                r.notes.append(f"'{d.source}': the rest is empty (every cell is already named); nothing added")
                continue
            region = Region("the rest of the field", rest_cells)
        order = ranks.index(key) if key is not None else None
        resolved.append(Directive(d.kind, region, order, d.focus_factor, d.source))
    return resolved
