"""The last check on every reading: a place that a clause of the text forbids must come out avoided.

Independent of the rule parser by design (it shares no tokenizer, lexicon or region reader with
it), so a change that makes the parser read more cannot make this check read less. It splits the
sanitised text into sentences and clauses by its own simple rules, finds each clause with a
prohibition or hazard cue ("keep off / away / out / clear", "no-go", "off limits", "restricted",
"danger", "never enter", "do not fly over", "avoid" ...) and reads, with a small and conservative
reader of its own, the explicit places that cue governs: cells "(x, y)", "row N", "column N",
"rows A to B", lists of them, rectangles "(a, b) to (c, d)", quadrants by number. Every cell of
such a place must be avoided in the spec, or the reading is refused with one line that names the
place and the clause.

Where it cannot tell (an exception in the sentence, a negation or a past tense beside the cue, a
place cut or qualified by another word, a pronoun with no plain place before it) it demands
nothing: it only ever refuses, never changes a reading, and the parser's own checks stay. The cues
are found by :mod:`~skypilot.instruction.safety_cues`, the clauses by
:mod:`~skypilot.instruction.safety_text`, the places by :mod:`~skypilot.instruction.safety_places`,
pronouns by :mod:`~skypilot.instruction.safety_refs`.
:func:`check_prohibition` also keeps the first, coarser check: a text with a prohibition must
have something avoided, and no region may be left without an action beside a prohibition.
"""

from __future__ import annotations

import re
from collections.abc import Sequence

from skypilot.instruction.errors import InstructionError
from skypilot.instruction.safety_cues import NEGATION, PAST, VERBLESS, Cue, cues, negative_subject, someone_else
from skypilot.instruction.safety_grid import grid_places
from skypilot.instruction.safety_limits import LIFT_REQUEST, check_lift_request
from skypilot.instruction.safety_names import Named, defined_places, named_in, placed_after
from skypilot.instruction.safety_places import Place, Run, runs
from skypilot.instruction.safety_refs import (
    PRONOUN,
    bare,
    names_place,
    nearest_list,
    pronoun_subject,
    refers_back,
    said_axis,
)
from skypilot.instruction.safety_spelling import prohibitions_respelled
from skypilot.instruction.safety_text import (
    EXCEPTION,
    PLACE_WORDS,
    TEXT_DOUBT,
    Tok,
    clauses,
    corrected_sentences,
    sentences,
    sentences_with_ends,
    tokens,
)
from skypilot.instruction.safety_words import COPULA_FILL, KEEP, ORDER_LEAD, TASK
from skypilot.mission import DirectiveKind, MissionSpec

# A prohibition or hazard in words: whatever reads the text, some region must come out `avoid`.
PROHIBITION = re.compile(
    r"\b(?:keep|stay|steer)\b[^.;]{0,40}?\b(?:off|away|out|clear)\b|\bno[- ]?go\b|\boff[- ]?limits?\b"
    r"|\brestrict\w*+(?!\s+(?:the\s+)?(?:search|mission|task|survey|sweep|coverage|yourself)\s+to\b)|\bdanger\w*|\bhazard\w*|\bnever\b|\bprohibit\w*|\bforbid\w*|\bno[- ]?fly\b"
    r"|\bban(?:ned)?\b|\bbarred\b|(?<!\bit )(?<!\ball )(?<!\beverything )(?<!\beverywhere )(?<!\bthe )(?<!\ba )(?<!\bthis )"
    r"(?<!\bthat )(?<!\bour )(?<!\bthe beer )(?<!\bsnack )\bbar\b"  # "all bar X": except; "the bar area": a place
    r"|\buntouched\b|\bout of bounds\b|\bnot allowed\b",
    re.IGNORECASE)

# --- what the cues govern ----------------------------------------------------------------------
def _forward(c: list[Tok], cue: Cue, found: list[tuple[Run, bool]]) -> list[tuple[Run, bool]]:
    stop = next((k for k in range(cue.end, len(c)) if c[k].text in TASK and k >= cue.end), len(c))
    return [(r, p) for r, p in found if cue.start <= r.start < stop]


def _backward(c: list[Tok], cue: Cue, found: list[tuple[Run, bool]]) -> list[tuple[Run, bool]]:
    k = cue.start - 1
    while k >= 0 and c[k].text in COPULA_FILL:
        k -= 1
    for r, p in found:
        if r.end - 1 == k:
            task_before = any(t.text in TASK for t in c[:r.start])
            if r.heads > 1 and (task_before or any(c[j].text == "is" for j in range(r.end, cue.start))):
                # "X and column 4 is off limits", "skip X and quadrant II: keep off": the last is the subject
                return [(Run(r.start, r.end, r.places[-1:]), p)]
            return [(r, p)]
    return []


_TASK_MANNER = TASK | {"quick", "quickly", "fast", "careful", "carefully", "slow", "slowly", "thorough", "thoroughly",
                       "rapid", "rapidly", "normal", "normally", "once", "twice", "detailed", "close", "closely"}


def _task_follows(c: list[Tok], k: int) -> bool:
    """A task or its manner right after a place: "row 4 no go column 2 quick pass" (dictated) gives
    column 2 its own task; the no-go that governs row 4 before it does not reach it."""
    return k < len(c) and c[k].text in _TASK_MANNER


def _excluded(c: list[Tok], cue: Cue) -> bool:
    """A negation, past tense or doubt beside the cue (outside its own words): cannot tell."""
    for k, t in enumerate(c):
        if cue.start <= k < cue.end:
            continue
        if t.text in NEGATION or t.text in PAST or t.text in ("if", "whether", "maybe", "perhaps", "might"):
            return True
    return False





def demanded(clause: list[Tok], before: list[Tok] | None, width: int, height: int,
             names: Sequence[Named] = (), prev: list[Tok] | None = None) -> list[tuple[Place, str]]:
    """The places the clause forbids that the guard can read, each with its cue; ``before`` is the
    clause said just before it (a bare "keep out" or "keep off it" forbids its plain places), or all
    said since the sentence before; ``prev`` the clause just before; ``names`` the places the
    message names (:mod:`~skypilot.instruction.safety_names`)."""
    out: list[tuple[Place, str]] = []
    found = runs(clause, width, height)
    for cue in cues(clause):
        if _excluded(clause, cue):
            continue
        back = _backward(clause, cue, found) if cue.nominal else []
        subject = bool(back) or (cue.nominal and any(t.kind in ("num", "cell", "dec") for t in clause[:cue.start]))
        got = [*(f for f in _forward(clause, cue, found) if not (subject and _task_follows(clause, f[0].end))), *back]
        lead = [t for t in clause[:cue.start] if t.text not in ORDER_LEAD]
        named = [] if got else _named(clause, cue, names, prev, lead, (width, height))
        if named:  # "Nobody is allowed over TP3", "Trench 1 is flooded, avoid it": the place the name has
            out.extend((pl, cue.text) for pl in named)
            continue
        if not got and before is not None and bare(clause[cue.end:]) and (
                not cue.nominal or not lead or pronoun_subject(clause[:cue.start])):
            got = _plain_statement(before, said_axis(clause[cue.end:] if not cue.nominal else clause[:cue.start]),
                                   width, height)
        if not got and bare(clause[cue.end:]) and refers_back(clause[:cue.start] if cue.nominal else clause[cue.end:]) and (
                not cue.nominal or pronoun_subject(clause[:cue.start])):
            # "do not search row 5 and row 6, and never enter them": the whole list said before
            said = [*(before or []), Tok("punct", ","), *(t for t in lead if t.text not in PRONOUN | COPULA_FILL)]
            got = nearest_list(said, width, height)
        out.extend((pl, cue.text) for r, plain in got if plain for pl in r.places)
    return out


def _named(clause: list[Tok], cue: Cue, names: Sequence[Named], prev: list[Tok] | None, lead: list[Tok],
           size: tuple[int, int]) -> list[Place]:
    """The places of the names the cue governs: in its own clause (after it; before it too when it is
    nominal or takes its clause whole), else, for a bare cue, the name the clause before is about."""
    if not names:
        return []
    stop = next((k for k in range(cue.end, len(clause)) if clause[k].text in TASK), len(clause))
    scope = clause if cue.whole else [*(clause[:cue.start] if cue.nominal else []), *clause[cue.end:stop]]
    got = named_in(scope, list(names), *size)
    if not got and prev is not None and bare(clause[cue.end:]) and not runs(prev, *size) and (
            not cue.nominal or not lead or pronoun_subject(clause[:cue.start])):
        got = named_in(prev[:len(prev) and _subject_end(prev)], list(names), *size)  # its subject: "Trench 1 is flooded"
    return got if len(got) == 1 else []


def _subject_end(clause: list[Tok]) -> int:
    """Where the subject of a statement ends: at its first verb of being or lying."""
    return next((k for k, t in enumerate(clause) if t.text in ("is", "are", "'s", "was", "sits", "stands", "lies", "has")),
                0)


def _plain_statement(clause: list[Tok], axis: str | None, width: int, height: int) -> list[tuple[Run, bool]]:
    # "a mast stands on column 3" before "keep off it": a statement with places, no order, no doubt
    words = {t.text for t in clause}
    if words & (TASK | NEGATION | PAST | KEEP | {"avoid", "if", "when", "whether", "maybe", "perhaps"}) or cues(clause):
        return []
    if any(t.text in ("of", "to", "beside", "from") and u.text in ("it", "that", "them", "this") for t, u in zip(clause, clause[1:])):
        return []  # "The cell directly south of it is a wasp nest": a place said from the one before
    found = runs(clause, width, height)
    if axis is None:
        return found
    kind = {"row": "row", "column": "column", "quadrant": "quadrant", "cell": "("}[axis]
    return [(r, p) for r, p in found if all(pl.text.startswith(kind) for pl in r.places)]


def forbidden_places(text: str, width: int, height: int) -> list[tuple[Place, str, str]]:
    """Every place the text forbids that the guard can read: (place, cue, the clause's words)."""
    if TEXT_DOUBT.search(text.lower()):
        return []
    out: list[tuple[Place, str, str]] = []
    last: list[list[Tok]] = []  # the clauses of the sentence before: "Column 5, row 1: a cable. Stay away."
    sents = sentences_with_ends(tokens(text))
    names = defined_places([clauses(s) for s, _ in sents], width, height)
    corrected = corrected_sentences([s for s, _ in sents])
    for m, (sent, end) in enumerate(sents):
        parts = clauses(sent)
        answered = end == "?" and m + 1 < len(sents) and sents[m + 1][0][0].text in VERBLESS  # "Stay off row 3? No, ..."
        if (answered or m in corrected or EXCEPTION.search(" ".join(t.text for t in sent))
                or any(_is_exception(p) for p in parts)):
            last = []
            continue
        for n, clause in enumerate(parts):
            said_before = [*last, *parts[:n]]
            # the clause just before, or all said since the sentence before it when that names no place
            before = said_before[-1] if said_before and names_place(said_before[-1]) else _joined(said_before)
            said = " ".join(t.text for t in clause)
            got = demanded(clause, before or None, width, height, names, said_before[-1] if said_before else None)
            nxt = parts[n + 1] if n + 1 < len(parts) else (clauses(sents[m + 1][0])[:1] or [[]])[0] if m + 1 < len(sents) else []
            out.extend((place, cue, said) for place, cue in got or _thing_placed_after(clause, nxt, width, height))
            grid_said = clause if any(t.kind == "grid" for t in clause) or not said_before else [*clause, *said_before[-1]]
            named = {n.key[0] for n in names if len(n.key) == 1}  # "Test hole H1 is cell (3, 3)": a name
            out.extend((place, cue, said) for place, cue in _grid_names(clause, grid_said, named, text, (width, height)))
        last = parts
    return out


def _grid_names(clause: list[Tok], said: list[Tok], named: set[str], text: str, size: tuple[int, int]) -> list[tuple[Place, str]]:
    """"don't touch b2 and g7": the letter-digit names a cue of the clause forbids (:mod:`safety_grid`);
    for a bare cue ("Square B-7 has a mast, stay away from it"), those of the clause before too (``said``)."""
    cue = next((c for c in cues(clause) if not _excluded(clause, c)), None)
    if cue is None or (said is not clause and not bare(clause[cue.end:])):
        return []
    refs = [(t.text, said[k - 1].text if k else "") for k, t in enumerate(said) if t.kind == "grid" and t.text not in named]
    return [(pl, cue.text) for pl in grid_places(refs, text, *size)] if refs else []


def _thing_placed_after(clause: list[Tok], nxt: list[Tok], width: int, height: int) -> list[tuple[Place, str]]:
    """"Please don't go near the greenhouse; it's in column 9": a cue whose object is a thing, the
    thing placed by the clause right after it."""
    place = placed_after(nxt, width, height)
    cue = next((c for c in cues(clause) if not _excluded(clause, c)), None)
    return [(place, cue.text)] if place is not None and cue is not None and not runs(clause, width, height) else []


def _is_exception(clause: list[Tok]) -> bool:
    # "avoid column 3 but (3, 5)", "keep off rows 2 to 6, but row 4": a place taken back out
    return bool(clause) and clause[0].text == "but" and all(
        t.kind in ("num", "cell") or t.text in PLACE_WORDS | {"but", "not"} for t in clause[1:])


def verbless_negation(text: str) -> str | None:
    """The first clause that ends in a negation with no verb after a place ("row 3 no", "the left
    half: never"), or alone after a statement ("The top rows. Absolutely not."): whatever the place,
    some region must come out avoided. Alone after a task or a question ("Skip row 3? No.") it is
    an answer, not a prohibition."""
    before: list[Tok] | None = None  # the clause said before, None after a question
    for sent, end in sentences_with_ends(tokens(text)):
        whole = next((cue for i in range(len(sent)) if (cue := negative_subject(sent, i))), None)
        if whole:  # "nothing in the eastern edge, two columns deep, may be overflown"
            return whole.text
        for clause in clauses(sent):
            for cue in cues(clause):
                if cue.whole:
                    return " ".join(t.text for t in clause)  # a negative subject ("nothing ... may be overflown")
                if cue.end == len(clause) and clause[cue.start].text in VERBLESS and (
                        cue.nominal or (before is not None and not any(t.text in TASK for t in before))):
                    return " ".join(t.text for t in clause)
            before = clause
        before = None if end == "?" else before
    return None


def first_cue(text: str) -> str | None:
    """The first clause with a prohibition cue the guard reads as one (not negated, past or in doubt),
    or None: a reading of such a text must avoid something, whatever its place ("(3, 4) is of limits")."""
    if TEXT_DOUBT.search(text.lower()):
        return None
    sents = sentences_with_ends(tokens(text))
    corrected = corrected_sentences([s for s, _ in sents])
    for m, (sent, end) in enumerate(sents):
        if end == "?" and m + 1 < len(sents) and sents[m + 1][0][0].text in VERBLESS or m in corrected:
            continue  # "Stay off row 3? No, ...", "Keep off row 3, sorry, I mean row 4"
        for clause in clauses(sent):
            if not any(t.kind in ("num", "cell", "grid", "dec") or t.text in _PLACE_NOUNS for t in clause):
                continue  # "avoid obstacles", "do not go beyond the boundary": no place of the field said ("at 11,0" is one)
            if any(not _excluded(clause, cue) and not (cue.text in VERBLESS and not cue.nominal) for cue in cues(clause)):
                return " ".join(t.text for t in clause)
    return None


_PLACE_NOUNS = {"row", "rows", "column", "columns", "col", "quadrant", "quadrants", "cell", "cells", "half", "corner",
                "edge", "side", "block", "strip", "zone", "area", "centre", "center", "middle", "border", "perimeter",
                "square", "squares", "part", "bit", "section", "quarter", "third"}


def check_clauses(text: str, spec: MissionSpec) -> None:
    """Refuse (one line) when a place that a clause forbids is not avoided in ``spec``."""
    avoided = spec.avoid_cells()
    for place, cue, said in forbidden_places(text, spec.width, spec.height):
        if not place.checkable:
            raise InstructionError(
                f"'{cue}' in '{said}' forbids {place.text}, which cannot be checked against the reading; "
                "say it by rows, columns or cells, e.g. 'avoid rows 8 to 11'")
        missing = place.cells - avoided
        if missing:
            raise InstructionError(
                f"'{cue}' in '{said}' forbids {place.text}, but the reading does not avoid "
                f"{len(missing)} of its {len(place.cells)} cell(s); say it again, e.g. 'avoid {place.text}'")


def _joined(parts: list[list[Tok]]) -> list[Tok]:
    out: list[Tok] = []
    for p in parts:
        out.extend([Tok("punct", ","), *p] if out else p)
    return out


def _prohibition_word(text: str) -> re.Match[str] | None:
    """The first prohibition word of the coarse check; a "never" whose subject is someone else in
    every clause it stands in ("The dog never goes near column 0, skip it") is no order to the drone."""
    orders = [c for s in sentences(tokens(text)) for c in clauses(s)
              if any(t.text == "never" and not someone_else(c, n) for n, t in enumerate(c))]
    return next((m for m in PROHIBITION.finditer(text) if m.group(0).lower() != "never" or orders), None)


def check_prohibition(text: str, spec: MissionSpec) -> MissionSpec:
    """A text with a prohibition or hazard whose reading avoids nothing is refused: the reader
    lost the prohibition (it read it as skip or rapid, or dropped it); so is one that names a
    region with no action beside the prohibition (it may be the forbidden place), and one where a
    place a clause forbids (:func:`check_clauses`) is not avoided. Misspelled prohibition words
    count as spelled right (:mod:`~skypilot.instruction.safety_spelling`)."""
    text = prohibitions_respelled(text)
    check_lift_request(text)
    m = _prohibition_word(text)
    verbless = (verbless_negation(text) or first_cue(text)) if not spec.of_kind(DirectiveKind.AVOID) else None
    if verbless:
        raise InstructionError(f"'{verbless}' forbids a place, but no region to avoid was understood; "
                               "name it, e.g. 'avoid column 3' or 'never enter (3, 4)'")
    if m and not spec.of_kind(DirectiveKind.AVOID):
        raise InstructionError(f"'{m.group(0)}' forbids a place, but no region to avoid was understood; "
                               "name it, e.g. 'avoid column 3' or 'never enter (3, 4)'")
    orphans = [u for u in spec.unparsed if "(no action given for" in u]
    if (m or spec.of_kind(DirectiveKind.AVOID)) and orphans:  # the forbidden place may be the region nothing was said about
        said = m.group(0) if m else "an avoid"
        raise InstructionError(f"'{said}' forbids a place, and '{orphans[0].split(' (no action')[0]}' "
                               "was named with no action; say what to do there, e.g. 'avoid (3, 4)'")
    check_clauses(text, spec)
    return spec


__all__ = ["LIFT_REQUEST", "PROHIBITION", "check_lift_request", "check_clauses", "check_prohibition", "clauses", "cues", "demanded", "sentences", "tokens"]
