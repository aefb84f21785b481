"""A thing the operator says is an edge of the field, then counts lines from: "The river is the east
edge. Avoid the two columns nearest the river", "The sea is the north edge of the field. The three
rows closest to the sea: fly over them fast", "Do the two rows nearest the road first, the road is
the south edge".

A definition is a clause of its own (after a pause, or an "and"): a determiner, one or two words
we do not read (the thing), "is" / "forms" / "marks" / "'s", then "the" and a side ("north",
"western", "top" ...) with an edge noun ("edge", "side", "boundary", "border"), "of the field" at
most after it, to the clause's end; or the reverse ("the north edge is the ridge"). Each mention
of the thing with its determiner, before the definition or after it, becomes "the <side> edge",
and the definition is folded away (a note says each). A thing defined twice, never said again, or
a definition with any other word, is left as it was (the reader then reads or refuses as before)."""

from __future__ import annotations

from dataclasses import dataclass

from skypilot.instruction.lexicon import VOCABULARY
from skypilot.instruction.lexicon_marks import PAUSES
from skypilot.instruction.tokens import Token

_DETS = {"the", "a", "an", "our", "my", "their"}
_BE = {"is", "'s", "forms", "marks", "makes"}
_SIDES = {"north": "north", "northern": "north", "top": "north", "south": "south", "southern": "south",
          "bottom": "south", "east": "east", "eastern": "east", "right": "east", "west": "west",
          "western": "west", "left": "west"}
_EDGES = {"edge", "side", "boundary", "border"}
_OF_FIELD = {"field", "map", "area", "grid", "site", "search"}


@dataclass(frozen=True)
class _Edge:
    thing: str  # the thing's head word: "river"
    side: str  # "north" ... "west"
    fold: tuple[int, int]  # the definition's tokens (with the "and" before it)


def fold_edge_things(clean: str, toks: list[Token]) -> tuple[list[Token], list[str]]:
    """``toks`` with each thing said to be an edge read as that edge (module docstring)."""
    found = [e for s in range(len(toks)) if (e := _definition(toks, s)) is not None]
    things = [e.thing for e in found]
    edges = [e for e in found if things.count(e.thing) == 1]
    out: list[Token] = []
    notes: list[str] = []
    used: set[str] = set()
    i = 0
    while i < len(toks):
        e = next((e for e in edges if e.fold[0] == i), None)
        if e is not None and e.thing in {m for m, _ in _mentions(toks, edges)}:
            notes.append(f"'{clean[toks[i].start:toks[e.fold[1] - 1].end]}' read as where the {e.side} edge is")
            i = e.fold[1]
            continue
        m = _mention(toks, i, edges)
        if m is None:
            out.append(toks[i])
            i += 1
            continue
        edge, n = m
        span = (toks[i].start, toks[i + n - 1].end)
        notes.append(f"'{clean[span[0]:span[1]]}' read as 'the {edge.side} edge', as the instruction says it is")
        out += [Token(w, *span) for w in ("the", edge.side, "edge")]
        used.add(edge.thing)
        i += n
    return (out, notes) if used else (toks, [])


def _definition(toks: list[Token], s: int) -> _Edge | None:
    """"[and] the river is the east edge [of the field]" or "the north edge is the ridge" at ``s``."""
    if s and toks[s - 1].text not in PAUSES and toks[s].text != "and":
        return None
    k = s + (toks[s].text == "and")
    thing = _thing(toks, k)
    side = _side(toks, thing[1] + 1) if thing is not None and _be(toks, thing[1]) else None
    if thing is None:
        side = _side(toks, k)
        thing = _thing(toks, side[1] + 1) if side is not None and _be(toks, side[1]) else None
    if thing is None or side is None:
        return None
    end = max(thing[1], side[1])
    if [t.text for t in toks[end:end + 2]] == ["of", "the"] and end + 2 < len(toks) and toks[end + 2].text in _OF_FIELD:
        end += 3
    if end < len(toks) and toks[end].text not in PAUSES:
        return None
    return _Edge(thing[0], side[0], (s, end))


def _be(toks: list[Token], k: int) -> bool:
    return k < len(toks) and toks[k].text in _BE


def _thing(toks: list[Token], k: int) -> tuple[str, int] | None:
    """"the river", "our old quarry" at ``k``: (its head word, the next index)."""
    if k >= len(toks) or toks[k].text not in _DETS:
        return None
    n = k + 1
    while n < len(toks) and n < k + 3 and toks[n].is_word and toks[n].text not in VOCABULARY | _BE | _EDGES:
        n += 1
    return (toks[n - 1].text, n) if n > k + 1 else None


def _side(toks: list[Token], k: int) -> tuple[str, int] | None:
    """"the east edge", "the northern boundary" at ``k``: (the side, the next index)."""
    words = [t.text for t in toks[k:k + 3]]
    if len(words) == 3 and words[0] == "the" and words[1] in _SIDES and words[2] in _EDGES:
        return _SIDES[words[1]], k + 3
    return None


def _mention(toks: list[Token], i: int, edges: list[_Edge]) -> tuple[_Edge, int] | None:
    """The thing said at ``i`` with its determiner ("the river", "the old quarry"): (it, how many
    tokens), outside its own definition."""
    if toks[i].text not in _DETS:
        return None
    for e in edges:
        if e.fold[0] <= i < e.fold[1]:
            continue
        j = next((j for j in range(i + 1, min(i + 3, len(toks))) if toks[j].text == e.thing), None)
        if j is not None and all(toks[x].is_word and toks[x].text not in VOCABULARY for x in range(i + 1, j)):
            return e, j + 1 - i
    return None


def _mentions(toks: list[Token], edges: list[_Edge]) -> list[tuple[str, int]]:
    return [(m[0].thing, i) for i in range(len(toks)) if (m := _mention(toks, i, edges)) is not None]
