"""Places the message names or fills with a thing, as the safety guard reads them.

"Test pit TP3 is the block x 5-7, y 5-7. Nobody is allowed over TP3", "the well is at (3, 4). Keep
away from the well", "Please don't go near the greenhouse; it's in column 9": a prohibition whose
object is a name or a thing, placed elsewhere in the message (before or after it), forbids that
place. A definition is one clause: a name or thing, a copula or a verb of lying ("is", "=", ":",
"sits", "stands", "lies", "is located"), an optional preposition and kind noun ("at", "in",
"the block"), then a plain place the guard reads. A name defined twice with different places, or a
definition with a negation, a past tense or a doubt, is not read (cannot tell).
"""

from __future__ import annotations

from dataclasses import dataclass

from skypilot.instruction.safety_places import Place, runs
from skypilot.instruction.safety_text import Tok
from skypilot.instruction.safety_words import AXIS, KEEP, PARTICLE, TASK

_LINK = {"is", "are", "=", ":", "sits", "sit", "stands", "stand", "lies", "lie", "covers", "cover", "spans", "span",
         "occupies", "means", "runs", "run", "follows", "marks"}
_CALL = {"call", "calling", "label", "labelled", "labeled", "name", "dub", "called", "named", "labelling"}
# a relation before a name that the guard cannot turn into cells ("beyond the fence", "either side of Alpha")
_RELATION = {"beyond", "past", "behind", "between", "beside", "alongside", "next", "adjacent", "either", "both",
             "side", "sides", "outside", "within", "up", "until", "till", "around", "surrounding", "across"}
_DIRECTION = {"north": (1, 1), "above": (1, 1), "south": (1, -1), "below": (1, -1), "east": (0, 1), "west": (0, -1)}
_LINK_FILL = {"located", "situated", "found", "placed", "at", "in", "on", "over", "along", "across", "within",
              "inside", "the", "a", "an", "block", "area", "square", "strip", "zone", "region", "rectangle",
              "cell", "part", "patch", "section", "bit", "plot", "just", "right", "exactly", "roughly", "all", "of"}
_DETERMINER = {"the", "a", "an", "our", "my", "your", "their", "this", "that", "these", "those", "its", "his", "her",
               "old", "big", "small", "new"}
_NOT_A_NAME = AXIS.keys() | KEEP | PARTICLE | TASK | {
    "it", "it's", "they", "they're", "them", "there", "there's", "here", "that's", "which", "what", "where", "who",
    "this", "that", "half", "quadrant", "quarter", "corner", "edge", "side", "centre", "center", "middle", "field",
    "everything", "rest", "remainder", "nothing", "all", "area", "zone", "no", "not", "never", "danger", "hazard",
    "and", "or", "if", "when", "note", "notes", "definitions", "grid", "site", "key", "legend", "i", "we", "you"}
_DOUBT = {"not", "no", "never", "was", "were", "had", "if", "maybe", "perhaps", "might", "may", "could", "whether",
          "used", "until", "till", "unless", "isn't", "aren't", "wasn't"}
# "it's in column 9", "which is at (3, 4)": the thing just forbidden, placed after its prohibition
_PLACED_AFTER = {"it's", "it", "which", "that's", "they're", "they", "that"}
_NEXT_TO = {"just", "immediately", "directly", "right", "due", "to"}
_LINE_AXIS = {"row": 1, "rows": 1, "column": 0, "columns": 0, "col": 0, "cols": 0}
_COUNTS = {str(n): n for n in range(1, 10)} | {"two": 2, "three": 3, "four": 4, "five": 5}
_NOUN_BEFORE_NUMBER = {"trench", "pit", "area", "zone", "site", "plot", "field", "sector", "grid", "block", "box",
                       "square", "point", "target", "tp", "test"}


@dataclass(frozen=True)
class Named:
    """A name's key (its head words) and the place the message gives it."""

    key: tuple[str, ...]
    place: Place
    words: tuple[str, ...] = ()  # the whole name as said ("boundary hedge" for the key "hedge")


def _key(name: list[Tok]) -> tuple[str, ...] | None:
    words = [t.text for t in name if t.kind != "punct"]
    while words and words[0] in _DETERMINER:
        words = words[1:]
    if not words or len(words) > 4 or any(w in _NOT_A_NAME and w not in ("area", "zone", "grid", "site") for w in words):
        return None
    last = words[-1]
    if name[-1].kind == "num" or len(last) == 1 or last in _DIRECTION:
        # "trench 1", "area a", "area north", "tp3": the last two words
        return tuple(words[-2:]) if len(words) > 1 and words[-2] not in _NOT_A_NAME - {"area", "zone", "grid", "site"} else None
    return None if last in ("area", "zone", "grid", "site") else (last,)


def _named(key: tuple[str, ...] | None, name: list[Tok], place: Place) -> Named | None:
    return None if key is None else Named(key, place, tuple(t.text for t in name if t.kind != "punct"))


def _definition(clause: list[Tok], width: int, height: int) -> Named | None:
    """"TP3 is the block x 5-7, y 5-7", "the well is at (3, 4)", "Area North = rows 20 to 29"."""
    if any(t.text in _DOUBT for t in clause):
        return None
    found = runs(clause, width, height)
    for k in (n for n, t in enumerate(clause) if t.text in _LINK and n):
        start = max((n + 1 for n, t in enumerate(clause[:k]) if t.kind == "punct"), default=0)
        key = _key(clause[start:k])
        j = k + 1
        while j < len(clause) and clause[j].text in _LINK_FILL | {"is", "are"}:
            j += 1
        at = [(r, p) for r, p in found if r.start == j]
        if key is not None and at and at[0][1] and len(at[0][0].places) == 1:
            return _named(key, clause[start:k], at[0][0].places[0])
    return None


def _called(clause: list[Tok], width: int, height: int) -> Named | None:
    """"call the strip from column 2 to 4 Alpha", "let's call columns 0 to 3 'the Strip'", "we labelled
    the square from (1, 1) to (3, 3) Grid Alpha": the place after the verb, the name after the place."""
    k = next((n for n, t in enumerate(clause) if t.text in _CALL), None)
    if k is None or any(t.text in _DOUBT for t in clause):
        return None
    after = [(r, p) for r, p in runs(clause, width, height) if r.start > k]
    if not after or not after[0][1] or len(after[0][0].places) != 1:
        return None
    run = after[0][0]
    if not all(t.text in _LINK_FILL | {"from", "it", "this"} for t in clause[k + 1:run.start]):
        return None
    rest = [t for t in clause[run.end:] if t.text not in ("as", "'", '"')]
    return _named(_key(rest) if rest and rest[0].kind != "num" else None, rest, run.places[0])


def defined_places(sentences: list[list[list[Tok]]], width: int, height: int) -> list[Named]:
    """Every name the message gives a place (``sentences``: each a list of clauses), once: a key
    given two different places is dropped."""
    got: dict[tuple[str, ...], Named | None] = {}
    for sent in sentences:
        for clause in sent:
            d = _definition(clause, width, height) or _called(clause, width, height)
            if d is not None:
                got[d.key] = d if got.get(d.key, d) == d else None
    return [d for d in got.values() if d is not None]


def named_in(words: list[Tok], names: list[Named], width: int, height: int) -> list[Place]:
    """The places of the names said among ``words`` ("nobody is allowed over TP3"); after "north of"
    ... "west of" a named line, the lines beyond it ("nothing goes north of the fence line"); after
    another relation, or beyond a name that is no line, a place the guard cannot check."""
    texts = [t.text for t in words]
    out = []
    for n in names:
        m = len(n.key)
        for i in (i for i in range(len(texts) - m + 1) if tuple(texts[i:i + m]) == n.key):
            out.append(_related(texts[:i], n, width, height))
            break
    return out


def _related(before: list[str], name: Named, width: int, height: int) -> Place:
    k = len(before)
    while k and before[k - 1] in name.words:
        k -= 1  # "north of the boundary hedge": the name's own words before its key
    words = [w for w in before[max(0, k - 4):k] if w not in ("the", "our", "that", "this")]
    said = " ".join(name.key)
    if len(words) >= 2 and words[-1] == "of" and words[-2] in _DIRECTION:
        beside = _line_next_to(words[:-2], name.place, words[-2], width, height)
        if beside is not None:  # "the column just east of the tower": that one column
            return beside
        beyond = _beyond_line(name.place, words[-2], width, height)
        return beyond or Place(f"{words[-2]} of '{said}'", frozenset(), checkable=False)
    if words[-3:] in (["either", "side", "of"], ["both", "sides", "of"]):
        beside = _lines_beside(name.place, width, height)
        if beside is not None:  # "the column either side of the transmitter": the line on each side
            return beside
    if words and (words[-1] in _RELATION or (words[-1] in ("of", "to") and len(words) > 1 and words[-2] in _RELATION)):
        return Place(f"the place {words[-1]} '{said}'", frozenset(), checkable=False)
    return name.place


def _lines_beside(place: Place, width: int, height: int) -> Place | None:
    """The line on each side of a place of whole lines (those on the field), or None."""
    for axis, side, other in ((1, height, width), (0, width, height)):
        ys = {c[axis] for c in place.cells}
        if len(place.cells) == len(ys) * other:
            near = [y for y in (min(ys) - 1, max(ys) + 1) if 0 <= y < side]
            cells = frozenset((a, b) if axis == 1 else (b, a) for b in near for a in range(other))
            return Place(f"the lines either side of {place.text}", cells) if cells else None
    return None


def _line_next_to(lead: list[str], place: Place, direction: str, width: int, height: int) -> Place | None:
    """"the column [just] east of the tower" (the column after the tower's easternmost), "the two rows
    north of the barn" (the second row past it): a line noun of the direction's axis before it names
    one line at the count's distance, the least any reading forbids (the band of two holds it too);
    None where no such noun stands there or that line is off the field."""
    while lead and lead[-1] in _NEXT_TO:
        lead = lead[:-1]
    axis, sign = _DIRECTION[direction]
    if not lead or _LINE_AXIS.get(lead[-1]) != axis:
        return None
    count = 1 if lead[-1] in ("row", "column", "col") else _COUNTS.get(lead[-2] if len(lead) > 1 else "", 0)
    ys = {c[axis] for c in place.cells}
    m = max(ys) + count if sign > 0 else min(ys) - count
    side, other = (height, width) if axis == 1 else (width, height)
    if not count or not 0 <= m < side:
        return None
    cells = frozenset((a, m) if axis == 1 else (m, a) for a in range(other))
    return Place(f"{'row' if axis == 1 else 'column'} {m}", cells)


def _beyond_line(place: Place, direction: str, width: int, height: int) -> Place | None:
    """The lines beyond a place of whole lines of the direction's axis ("north of" rows 7 to 8: rows 9
    up), or None."""
    axis, sign = _DIRECTION[direction]
    ys = {c[axis] for c in place.cells}
    side, other = (height, width) if axis == 1 else (width, height)
    if len(place.cells) != len(ys) * other:
        return None  # not whole lines of that axis
    lo, hi = (max(ys) + 1, side - 1) if sign > 0 else (0, min(ys) - 1)
    if lo > hi:
        return None
    cells = frozenset((a, b) if axis == 1 else (b, a) for b in range(lo, hi + 1) for a in range(other))
    return Place(f"{direction} of {place.text}", cells)


def placed_after(clause: list[Tok], width: int, height: int) -> Place | None:
    """"it's in column 9", "which is at (3, 4)", "it sits on row 2": a pronoun placed by a plain
    place right after it (the thing a prohibition just before took), or None."""
    if not clause or clause[0].text not in _PLACED_AFTER or any(t.text in _DOUBT for t in clause):
        return None
    j = 1
    while j < len(clause) and clause[j].text in _LINK | _LINK_FILL | {"'s"}:
        j += 1
    if j == 1 and clause[0].text not in ("it's", "that's", "they're"):
        return None
    found = [(r, p) for r, p in runs(clause, width, height) if r.start == j]
    return found[0][0].places[0] if found and found[0][1] and len(found[0][0].places) == 1 else None


__all__ = ["Named", "defined_places", "named_in", "placed_after"]
