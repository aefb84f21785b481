"""A thing the operator places, then uses to place another: "The pylon stands in column 9. Two columns
west of the pylon ...", "The flagpole is on row 4. The row just south of the flagpole's row ...",
"There's a tall oak in column 12. Focus on the column immediately west of it".

A landmark is a clause of its own: an optional "there's", a determiner, one to three words we do not
read (the thing: "the old windmill", "a tall oak", "Lighthouse"), an optional "is" / "stands" / "sits"
/ "lies", then "in" / "on" / "at" and places read whole to the clause's end (or an "and"). When the
thing is said again by name ("the pylon", "the barn's column", "the gate's row"), or as "it" right
after a side word and "of" ("north of it", "either side of it") where one landmark alone is placed,
the mention is replaced by the place's words and the landmark's own clause is folded away (a note
says each): it said where a thing is, to place what follows. A thing never said again, one placed
twice, one placed at several places and then used with "of" ("east of it": of which?), or a clause holding an order, negation or hazard word is left as it was (the reader then
reads or refuses it as before); so is "the barn's row" where the barn was placed by a column."""

from __future__ import annotations

from dataclasses import dataclass, replace

from skypilot.instruction.lexicon import VOCABULARY
from skypilot.instruction.phrase_names import _clause_end, _Def, _orders_in, _places_end
from skypilot.instruction.phrase_names import _clause_starts as _starts
from skypilot.instruction.tokens import Token

_THERE = {"there's", "theres"}
_DETS = {"the", "a", "an", "our", "my", "their", "his", "her"}
_BE = {"is", "stands", "sits", "lies", "stand", "sit", "lie", "'s", "are"}
_AT = {"in", "on", "at"}
_SIDES = {"north", "south", "east", "west", "side", "sides", "left", "right", "above", "below"}
_LINES = {"row": "row", "column": "column", "col": "column"}


@dataclass(frozen=True)
class _Mark:
    thing: str  # the head word: "pylon", "tower"
    defn: _Def


def fold_landmarks(clean: str, toks: list[Token], width: int, height: int) -> tuple[list[Token], list[str]]:
    """``toks`` with each landmark said again replaced by its place, and its own clause folded away."""
    found = [m for s in _starts(toks) if (m := _landmark(toks, s, width, height)) is not None]
    things = [m.thing for m in found]
    marks = [m for m in found if things.count(m.thing) == 1 and not _orders_in(toks, m.defn)]
    out: list[Token] = []
    notes: list[str] = []
    used: set[int] = set()
    i = 0
    while i < len(toks):
        m, n = _mention(toks, i, marks)
        if m is not None and i >= 1 and toks[i - 1].text == "of" and _several(m):
            m = None  # "east of" a thing placed at two places: east of which? Left to the reader, which refuses
        if m is None:
            out.append(toks[i])
            i += 1
            continue
        used.add(id(m))
        end = toks[i + n - 1].end
        notes.append(f"'{clean[toks[i].start:end]}' read as '{_said(clean, m.defn.places)}', where the text puts it")
        out += [replace(w, start=toks[i].start, end=end) for w in m.defn.places]
        i += n
    folds = [m.defn.fold for m in marks if id(m) in used]
    notes[:0] = [f"'{_said(clean, toks[a:b])}' read as where a thing is, to place what follows" for a, b in folds]
    kept = [t for t, tok in zip(out, _origin(toks, out), strict=True) if not any(a <= tok < b for a, b in folds)]
    return (kept, notes) if folds else (toks, [])


def _several(m: _Mark) -> bool:
    """The thing was placed at more than one place ("at (4, 4) and (5, 5)", "in rows 2, 5")."""
    words, depth = [w.text for w in m.defn.places], 0
    for k, t in enumerate(words):
        depth += (t == "(") - (t == ")")  # the comma inside "(10, 10)" joins nothing
        if depth == 0 and (t in {"and", "or", "&"} or (t == "," and words[k + 1:k + 2] == ["("])):
            return True
    return False


def _said(clean: str, words: tuple[Token, ...] | list[Token]) -> str:
    return clean[words[0].start:words[-1].end]


def _origin(toks: list[Token], out: list[Token]) -> list[int]:
    """The index in ``toks`` each token of ``out`` came from (a replaced mention: -1, never folded)."""
    at = {id(t): k for k, t in enumerate(toks)}
    return [at.get(id(t), -1) for t in out]


def _landmark(toks: list[Token], s: int, width: int, height: int) -> _Mark | None:
    """"[There's] the old windmill is at cell (8, 8)" at clause start ``s``, or None."""
    k = s + (s < len(toks) and toks[s].text in _THERE)
    k += k < len(toks) and toks[k].text in _DETS
    n = k
    while n < len(toks) and n < k + 3 and toks[n].is_word and toks[n].text not in VOCABULARY | _BE:
        n += 1
    if n == k or n >= len(toks):
        return None
    thing = toks[n - 1].text
    p = n + (toks[n].text in _BE)
    if p >= len(toks) or toks[p].text not in _AT:
        return None
    end = _places_end(toks, p + 1, width, height)
    if end is None or not (_clause_end(toks, end) or toks[end].text == "and"):
        return None
    return _Mark(thing, _Def((thing,), (s, end), tuple(toks[p + 1:end])))


def _mention(toks: list[Token], i: int, marks: list[_Mark]) -> tuple[_Mark | None, int]:
    """The landmark said at ``i`` and how many tokens say it: "the pylon", "the barn's column" (a line
    word after the thing must be the line the thing was placed by), "of it" after a side word."""
    t = toks[i].text
    if t == "it" and len(marks) == 1 and i >= 2 and toks[i - 1].text == "of" and toks[i - 2].text in _SIDES and (
            i >= marks[0].defn.fold[1]):
        return marks[0], 1
    if t not in _DETS - {"a", "an"}:
        return None, 0
    for m in marks:
        if i < m.defn.fold[1]:
            continue
        j = next((j for j in range(i + 1, min(i + 4, len(toks))) if toks[j].text == m.thing), None)
        if j is None or any(toks[x].text in VOCABULARY for x in range(i + 1, j)):
            continue
        line = toks[j + 1].text if j + 1 < len(toks) else ""
        if line in _LINES:
            if not any(w.text.startswith(_LINES[line]) for w in m.defn.places):
                return None, 0  # "the barn's row" of a barn placed by its column: which row?
            return m, j + 2 - i
        return m, j + 1 - i
    return None, 0
