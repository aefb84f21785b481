"""Distances in metres where the instruction also says how big a cell is: "cells are 10 m, keep
20 m from the mast at (5,5)" is "keep 2 cells away from the mast at (5,5)"; "each cell is 25 m ...
a 100 m wide band along the east side" is a 4 cells wide band.

The cell size must be said once in the instruction ("each cell is 25 m", "cells are 10 metres",
"10 m cells", "a 10 m grid", "cell size 5 m"); two sizes, or none, leave every distance as it was
(the reader then refuses it, saying to give it in cells). Only a distance that shapes a place is
converted: one followed by from / away / clear / off / back / wide / deep / thick / either /
around, or "within N m of"; a height or a size of a thing ("a 30 m mast", "fly at 40 m") is not.
A distance that is no whole number of cells is refused, never rounded."""

from __future__ import annotations

from skypilot.instruction.errors import InstructionError
from skypilot.instruction.region_words import _num
from skypilot.instruction.tokens import Token

_UNITS = {"m", "metre", "metres", "meter", "meters", "mtr", "mtrs"}
_CELL_WORDS = {"cell", "cells", "square", "squares"}
_SIZE_VERBS = {"is", "are", "=", "measures", "measure", "of", ":"}
_ABOUT = {"about", "roughly", "approximately", "approx", "around"}
_SHAPING = {"from", "away", "clear", "off", "back", "wide", "deep", "thick", "either", "around", "round", "each"}


def fold_metres(clean: str, toks: list[Token]) -> tuple[list[Token], list[str]]:
    """``toks`` with each distance in metres that shapes a place said in cells of the size stated."""
    sizes = _cell_sizes(toks)
    if len({s for s, _ in sizes}) != 1:
        return toks, []
    size, said = sizes[0][0], {i for _, at in sizes for i in at}
    out: list[Token] = []
    notes: list[str] = []
    i = 0
    while i < len(toks):
        d = _distance_at(toks, i, said)
        if d is None:
            out.append(toks[i])
            i += 1
            continue
        metres, end = d
        shown = clean[toks[i].start:toks[end - 1].end]
        if size <= 0 or metres % size:
            raise InstructionError(f"'{shown}' is not a whole number of {size} m cells; say it in cells, "
                                   "e.g. 'stay 2 cells away from (5, 5)'")
        n = metres // size
        s, e = toks[i].start, toks[end - 1].end
        out += [Token(str(n), s, e), Token("cell" if n == 1 else "cells", s, e)]
        if end < len(toks) and toks[end].text == "from":
            out.append(Token("away", s, e))  # "keep 20 m from X": 2 cells away from X
        notes.append(f"'{shown}' read as {n} cell{'s' * (n != 1)} of {size} m")
        i = end
    return out, notes


def _number(toks: list[Token], i: int) -> int | None:
    return _num(toks[i]) if 0 <= i < len(toks) else None


def _unit_at(toks: list[Token], i: int) -> int:
    """The index after "m" / "metres" (a hyphen before it allowed) at ``i``, or 0."""
    j = i + (i < len(toks) and toks[i].text == "-")
    return j + 1 if j < len(toks) and toks[j].text in _UNITS else 0


def _cell_sizes(toks: list[Token]) -> list[tuple[int, list[int]]]:
    """Each cell size said: (metres, the indices of its number and unit)."""
    found: list[tuple[int, list[int]]] = []
    for i in range(len(toks)):
        n = _number(toks, i)
        end = _unit_at(toks, i + 1) if n is not None else 0
        if not end or n is None:
            continue
        before = [x.text for x in toks[max(0, i - 4):i]]
        after = toks[end].text if end < len(toks) else ""
        k = i - 1 - (i > 0 and toks[i - 1].text in _ABOUT)
        stated = k >= 1 and toks[k].text in _SIZE_VERBS and (toks[k - 1].text in _CELL_WORDS or (
            toks[k - 1].text == "size" and k >= 2 and toks[k - 2].text in ("cell", "grid")))
        sized = "size" in before and ("cell" in before or "grid" in before) and toks[i - 1].text in ("size", ":", "=", "is", "of")
        named = after in _CELL_WORDS or after == "grid"  # "10 m cells", "a 10 m grid"
        if stated or sized or named:
            found.append((n, list(range(i, end))))
            found += _other_size(toks, end)  # "cells are 10 m, or maybe 20 m": which? (two sizes: none used)
    return found


def _other_size(toks: list[Token], k: int) -> list[tuple[int, list[int]]]:
    """A second size said as an alternative right after one ("..., or (maybe) 20 m") at ``k``."""
    k += k < len(toks) and toks[k].text == ","
    if not (k < len(toks) and toks[k].text == "or"):
        return []
    k += 1 + (k + 1 < len(toks) and toks[k + 1].text in ("maybe", "perhaps", "possibly", "so", "about"))
    n = _number(toks, k)
    end = _unit_at(toks, k + 1) if n is not None else 0
    return [(n, list(range(k, end)))] if n is not None and end else []


def _distance_at(toks: list[Token], i: int, said: set[int]) -> tuple[int, int] | None:
    """A distance in metres that shapes a place at ``i``: (metres, index after its unit), or None."""
    n = _number(toks, i)
    end = _unit_at(toks, i + 1) if n is not None and i not in said else 0
    if not end or n is None:
        return None
    nxt = toks[end].text if end < len(toks) else ""
    within = i > 0 and toks[i - 1].text == "within" and nxt == "of"
    return (n, end) if nxt in _SHAPING or within else None
