"""Names the operator gives places in the message itself, of any shape: "Trench 1 is rows 2 to 3",
"Test pit TP3 is the block x 5-7, y 5-7", "Area North is y 20-29", "Square K is cells (4,4), (5,4)
...", "Let's call columns 0 to 3 'the Strip' and columns 16 to 19 'the Gully'", "We've labelled the
square from (1,1) to (3,3) Grid Alpha".

A definition is a clause of its own: a name, "is" / "are" / "=" / "means" / "covers", then places
read whole to the clause's end; or "call" / "label" / "name" ... places, then the name (quoted, or
capitalised words) at the clause's end. A name is quoted, or carries a label (a number, capitals
"TP3" / "K", a capitalised word after the first: "Area North"), and is no grid word itself. The
definition says nothing of what to do, so its clause is folded away (a note says so); each later
mention of the name is replaced by the places' words. A name defined twice, or a clause that does
not read whole, is left as it was (the reader then refuses what it cannot place, as before); the
shorter area names "zone 4" are ``region_names``'s, read before this."""

from __future__ import annotations

from dataclasses import dataclass, replace

from skypilot.instruction.lexicon import _LEX, It
from skypilot.instruction.lexicon_marks import PAUSES as _ENDS
from skypilot.instruction.regions import _RegionReader
from skypilot.instruction.tokens import Token
from skypilot.regions import Region, RegionError

_COPULA = {"is", "are", "=", "means", "covers", "spans"}
_NAMING = {"call", "calling", "label", "labelled", "labeled", "name", "named", "dub", "designate", "mark", "marked"}
_QUOTES = {"'", '"', "\u2018", "\u2019", "\u201c", "\u201d"}
_SHAPE_LEAD = {"the", "a", "block", "square", "rectangle", "box", "area", "patch", "cells", "cell", "squares"}
_GRID_WORDS = {"row", "rows", "column", "columns", "col", "cols", "quadrant", "quadrants", "quarter", "cell", "cells",
               "x", "y", "q", "half", "edge", "corner", "centre", "center", "field", "the", "it", "this", "that"}
_ORDERS = {It.CUE, It.NEG, It.EXCEPT, It.ONLY, It.ORDER, It.START, It.END, It.HOME, It.PRONOUN}


@dataclass(frozen=True)
class _Def:
    name: tuple[str, ...]  # the name as said (raw words), matched case-aware
    fold: tuple[int, int]  # the definition's tokens, folded away
    places: tuple[Token, ...]  # the words of its places, put in for each later mention


def fold_defined_names(clean: str, toks: list[Token], width: int, height: int) -> tuple[list[Token], list[str]]:
    """``toks`` with every name the instruction defines folded: definitions out, mentions replaced."""
    found = _definitions(clean, toks, width, height)
    found += [replace(d, name=_code(d.name)) for d in found if _code(d.name) != d.name]
    counts: dict[tuple[str, ...], int] = {}
    for d in found:
        counts[_key(d.name)] = counts.get(_key(d.name), 0) + 1
    defs = [d for d in found if counts[_key(d.name)] == 1 and not _orders_in(toks, d) and any(
        _said(clean, toks, i, d.name) for i in range(d.fold[1], len(toks)))]  # a name never used again: a fact
    if not defs:
        return toks, []
    out: list[Token] = []
    notes = [f"'{clean[toks[d.fold[0]].start:toks[d.fold[1] - 1].end]}' read as a name for a place, not a task"
             for d in defs]
    i = 0
    while i < len(toks):
        fold = next((d for d in defs if d.fold[0] == i), None)
        if fold is not None:
            i = fold.fold[1]
            continue
        used = next((d for d in defs if i >= d.fold[1] and _said(clean, toks, i, d.name)), None)
        if used is None:
            out.append(toks[i])
            i += 1
            continue
        end = toks[i + len(used.name) - 1].end
        notes.append(f"'{clean[toks[i].start:end]}' read as "
                     f"'{clean[used.places[0].start:used.places[-1].end]}', as the instruction names it")
        out += [replace(w, start=toks[i].start, end=end) for w in used.places]
        i += len(used.name)
    return out, notes


def _code(name: tuple[str, ...]) -> tuple[str, ...]:
    """The code a longer name ends in, said alone later: "Test pit TP3" -> "TP3", "Hole H1" -> "H1"."""
    for k in range(1, len(name) - 1):
        if name[k].isupper() and not name[k].isdigit() and name[k + 1].isdigit():
            return name[k:]
    return name


def _key(name: tuple[str, ...]) -> tuple[str, ...]:
    return tuple(w.lower() for w in name)


def _raw(clean: str, t: Token) -> str:
    return clean[t.start:t.end]


def _said(clean: str, toks: list[Token], i: int, name: tuple[str, ...]) -> bool:
    """The name at ``i``: each word as defined, a capitalised one capitalised here too."""
    if i + len(name) > len(toks):
        return False
    for t, w in zip(toks[i:i + len(name)], name, strict=True):
        said = _raw(clean, t)
        if said.lower() != w.lower() or (w[:1].isupper() and w.lower() != "the" and not said[:1].isupper()):
            return False
    return True


def _clause_starts(toks: list[Token]) -> list[int]:
    return [i for i in range(len(toks)) if i == 0 or toks[i - 1].text in _ENDS]


def _definitions(clean: str, toks: list[Token], width: int, height: int) -> list[_Def]:
    out: list[_Def] = []
    for s in _clause_starts(toks):
        found = _name_first(clean, toks, s, width, height) or _name_after(clean, toks, s, width, height)
        out += found
    return out


def _name_first(clean: str, toks: list[Token], s: int, width: int, height: int) -> list[_Def]:
    """"[Test pit] TP3 is the block x 5-7, y 5-7" from clause start ``s``."""
    c = next((k for k in range(s + 1, min(s + 6, len(toks))) if toks[k].text in _COPULA | _ENDS), None)
    if c is None or toks[c].text not in _COPULA:
        return []
    n = c
    while n > s and _name_word(clean, toks[n - 1]):
        n -= 1
    name = tuple(_raw(clean, t) for t in toks[n:c])
    if not name or name[0].isdigit() or not _labelled(name, n > s) or any(_ordering(t.text) for t in toks[s:n]):
        return []
    end = _places_end(toks, c + 1, width, height)
    if end is None or not _clause_end(toks, end):
        return []
    return [_Def(name, (s, end), tuple(toks[c + 1:end]))]


def _name_after(clean: str, toks: list[Token], s: int, width: int, height: int) -> list[_Def]:
    """"Let's call columns 0 to 3 'the Strip' and columns 16 to 19 'the Gully'" from ``s``."""
    v = next((k for k in range(s, min(s + 4, len(toks))) if toks[k].text in _NAMING), None)
    if v is None or any(_ordering(t.text) for t in toks[s:v]):
        return []
    out: list[_Def] = []
    k, fold_start = v + 1, s
    while True:
        end = _places_end(toks, k, width, height)
        if end is None:
            return []
        places = tuple(toks[k:end])
        j = end + (toks[end].text == "as" if end < len(toks) else 0)
        got = _name_at(clean, toks, j)
        if got is None:
            return []
        name, after = got
        out.append(_Def(name, (fold_start, after), places))
        if after < len(toks) and toks[after].text == "and" and _places_end(toks, after + 1, width, height):
            k = fold_start = after
            k += 1
            continue
        return out if _clause_end(toks, after) or toks[after].text == "and" else []  # "... 'the Orchard' and search it"


def _name_at(clean: str, toks: list[Token], j: int) -> tuple[tuple[str, ...], int] | None:
    """A quoted name at ``j`` or capitalised name words to the clause's end; (name, end)."""
    if j < len(toks) and _raw(clean, toks[j]) in _QUOTES:
        e = next((k for k in range(j + 1, min(j + 5, len(toks))) if _raw(clean, toks[k]) in _QUOTES), None)
        if e is None or e == j + 1:
            return None
        name = tuple(_raw(clean, t) for t in toks[j + 1:e])
        return (name, e + 1) if _key(name)[-1] not in _GRID_WORDS else None
    e = j
    while e < len(toks) and e < j + 3 and _name_word(clean, toks[e]):
        e += 1
    name = tuple(_raw(clean, t) for t in toks[j:e])
    return (name, e) if name and _labelled(name, True) else None


def _name_word(clean: str, t: Token) -> bool:
    said = _raw(clean, t)
    return (said[:1].isupper() or said.isdigit()) and said.lower() not in _GRID_WORDS


def _labelled(name: tuple[str, ...], not_first: bool) -> bool:
    """A name carries a label: a number, capitals ("TP", "K"), or a capitalised word after the
    clause's first ("Area North", "Grid Alpha")."""
    return any(w.isdigit() or (w.isupper() and len(w) <= 3) or (k > 0 or not_first) and w[:1].isupper()
               for k, w in enumerate(name))


def _ordering(word: str) -> bool:
    """An order word before a name: the clause is a task, not a definition."""
    entry = _LEX.get((word,))
    return entry is not None and entry[0] in _ORDERS


def _orders_in(toks: list[Token], d: _Def) -> bool:
    """An order, negation or hazard word (one to three words) in the definition outside its places
    ("No-Fly Area K is rows 0-2", "Danger Zone 3 ..."): never folded away."""
    words = [t.text for t in toks[d.fold[0]:d.fold[1]] if t not in d.places]
    return any((entry := _LEX.get(tuple(words[i:i + n]))) is not None and entry[0] in _ORDERS
               for i in range(len(words)) for n in (1, 2, 3))


def _places_end(toks: list[Token], k: int, width: int, height: int) -> int | None:
    """The end of places read whole from ``k`` ("cells (4,4), (5,4) and (5,5)": all), or None."""
    for lead in range(3):
        if lead and (k + lead > len(toks) or toks[k + lead - 1].text not in _SHAPE_LEAD):
            break
        end = _one_place(toks, k + lead, width, height)
        if end is not None:
            while end + 1 < len(toks) and toks[end].text in (",", "and"):
                more = _one_place(toks, end + 1, width, height)
                if more is None or more < len(toks) and toks[more].text in _COPULA:
                    break  # "Area North is y 20-29, Area South is ...": the next name, not a place
                end = more
            return end
    return None


def _one_place(toks: list[Token], k: int, width: int, height: int) -> int | None:
    if k >= len(toks):
        return None
    try:
        found = _RegionReader(toks, width, height).read(k)
    except RegionError:
        return None
    return found[1] if found is not None and isinstance(found[0], Region) else None


def _clause_end(toks: list[Token], end: int) -> bool:
    return end >= len(toks) or toks[end].text in _ENDS or toks[end].text in _QUOTES
