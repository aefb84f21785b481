"""The safety guard's own reading of places: the explicit places in a clause, and whether each is plain.

Kept apart from the rule parser on purpose (:mod:`skypilot.instruction.safety_guard`): simple
rules that a person can check by eye, and conservative ones: a place is read only when nothing
beside it cuts, moves or qualifies it ("the north half of column 4", "above row 6", "row 3 from
the top" are not read, so nothing is demanded of them). The clauses come from
:mod:`skypilot.instruction.safety_text`.
"""

from __future__ import annotations

from dataclasses import dataclass

from skypilot import regions as R
from skypilot.instruction.safety_conditions import condition, lower_before
from skypilot.instruction.safety_text import Tok, _bare_number_item
from skypilot.instruction.safety_words import (
    _BEYOND,
    _CORNER,
    _CORNER_WORD,
    _CUT_AFTER,
    _CUT_BEFORE,
    _HALF_SIDE,
    _JOIN,
    _PLACE_NEXT,
    _PREP_CUTS,
    _RANGE,
    AXIS,
    PARTICLE,
    X_WORDS,
    Y_WORDS,
)

_ROMAN = {"i": 1, "ii": 2, "iii": 3, "iv": 4}
Cell = tuple[int, int]

# --- places --------------------------------------------------------------------------------------
@dataclass(frozen=True)
class Place:
    text: str
    cells: frozenset[Cell]
    checkable: bool = True  # False: forbidden, but the guard cannot tell its cells ("north of Alpha", "b2")


@dataclass(frozen=True)
class Run:
    """Places joined as one list ("rows 2 and 4, and (3, 3)"); tokens start..end-1."""

    start: int
    end: int
    places: tuple[Place, ...]
    crossed: bool = False  # "column 3, row 8": a cell named by its two lines, not the two lines
    heads: int = 1  # line / quadrant words and cells said: "columns 2, 4 and 7" is one noun phrase


def _axis_cells(axis: str, a: int, b: int, width: int, height: int) -> frozenset[Cell] | None:
    lo, hi = min(a, b), max(a, b)
    if axis == "row":
        return frozenset((x, y) for x in range(width) for y in range(lo, hi + 1)) if hi < height else None
    if axis == "column":
        return frozenset((x, y) for x in range(lo, hi + 1) for y in range(height)) if hi < width else None
    if 1 <= lo and hi <= 4 and lo == hi:
        try:
            return R.quadrant(lo, width, height).cells
        except R.RegionError:
            return None
    return None


def _quadrant_number(t: Tok) -> int | None:
    if t.kind == "num" and isinstance(t.value, int):
        return t.value
    return _ROMAN.get(t.text) if t.kind == "word" else None


def _read_run(toks: list[Tok], i: int, width: int, height: int) -> Run | None:
    """The run of places starting at token ``i`` (a line / quadrant word or a cell), or None."""
    places: list[Place] = []
    axis: str | None = None
    j = i
    crossed = False
    comma = False
    while j < len(toks):
        t = toks[j]
        if t.kind == "cell":
            got = _read_cells(toks, j, width, height)
            if got is None:
                return None
            place, j = got
            places.append(place)
            axis = None
        elif t.kind == "word" and t.text in AXIS:
            crossed = crossed or (comma and axis in ("row", "column") and AXIS[t.text] in ("row", "column")
                                  and AXIS[t.text] != axis)
            axis = AXIS[t.text]
            j += 1
            continue
        elif axis and (t.kind == "num" or (axis == "quadrant" and _quadrant_number(t) is not None)):
            got = _read_numbers(toks, j, axis, width, height)
            if got is None:
                return None
            place, j = got
            places.append(place)
        else:
            break
        if j < len(toks) and toks[j].text in _JOIN:
            k = j + 1
            while k < len(toks) and toks[k].text in _JOIN | {"the"}:
                k += 1
            if k < len(toks) and (toks[k].kind == "cell" or toks[k].text in AXIS or (
                    axis and toks[k].kind == "num" and _bare_number_item(toks, k))):
                comma = {x.text for x in toks[j:k]} <= {",", "the"}
                j = k
                continue
        break
    if not places:
        return None
    heads = sum(1 for t in toks[i:j] if t.kind == "cell" or t.text in AXIS)
    lines = {p.text.split()[0].rstrip("s") for p in places} & {"row", "column"}
    # "columns 5 to 7 and rows 8 to 9": ranges on both axes may name their block, not their union
    crossed = crossed or (len(lines) == 2 and any(" to " in p.text for p in places))
    return Run(i, j, tuple(places), crossed, heads)


def _read_numbers(toks: list[Tok], j: int, axis: str, width: int, height: int) -> tuple[Place, int] | None:
    a = _quadrant_number(toks[j]) if axis == "quadrant" else toks[j].value
    if not isinstance(a, int):
        return None
    b, k = a, j + 1
    if k + 1 < len(toks) and toks[k].text in _RANGE and toks[k + 1].kind == "num":
        b, k = toks[k + 1].value, k + 2  # type: ignore[assignment]
    elif k + 2 < len(toks) and toks[k].text in _RANGE and toks[k + 1].text in AXIS and toks[k + 2].kind == "num":
        b, k = toks[k + 2].value, k + 3  # type: ignore[assignment]
    assert isinstance(b, int)
    cells = _axis_cells(axis, a, b, width, height)
    if cells is None:
        return None
    return Place(f"{axis} {a}" if a == b else f"{axis}s {a} to {b}", cells), k


def _read_cells(toks: list[Tok], j: int, width: int, height: int) -> tuple[Place, int] | None:
    a = toks[j].value
    assert isinstance(a, tuple)
    k = j + 1
    b = a
    if k + 1 < len(toks) and toks[k].text in _RANGE and toks[k + 1].kind == "cell":
        b, k = toks[k + 1].value, k + 2  # type: ignore[assignment]
    assert isinstance(b, tuple)
    if not (R.in_field(a, width, height) and R.in_field(b, width, height)):
        return None
    (x0, y0), (x1, y1) = a, b
    cells = frozenset((x, y) for x in range(min(x0, x1), max(x0, x1) + 1) for y in range(min(y0, y1), max(y0, y1) + 1))
    return Place(toks[j].text if a == b else f"{toks[j].text} to {toks[k - 1].text}", cells), k


def runs(clause: list[Tok], width: int, height: int) -> list[tuple[Run, bool]]:
    """Every run of places in the clause, each with whether it is plain (no word beside it cuts,
    moves or qualifies it, and no line of the other axis is joined to it as a cell)."""
    out: list[tuple[Run, bool]] = []
    i = 0
    while i < len(clause):
        t = clause[i]
        if t.kind == "cell" or t.text in AXIS:
            run = _read_run(clause, i, width, height)
        else:
            run = read_xy(clause, i, width, height) if t.text in X_WORDS | Y_WORDS else _read_named(clause, i, width, height)
        if run is None:
            i += 1
            continue
        plain = not (_cut_before(clause, run) or run.crossed)
        plain = plain and not _cut_after(clause, run.end)
        if run.end < len(clause) and clause[run.end].text in _RANGE:
            plain = plain and (run.end + 1 >= len(clause) or clause[run.end + 1].kind not in ("num", "cell"))
        out.append((run, plain))
        i = run.end
    return _crossed(out)


def _axis_value(toks: list[Tok], i: int, width: int, height: int) -> tuple[str, int, int, int] | None:
    """"x 4", "x = 4", "X-ray four", "y: 5-7", "x > 6", "3 < x < 6" at ``i``: (axis, low, high, the
    token after), or None."""
    axis = "column" if toks[i].text in X_WORDS else "row"
    j = i + 2 if toks[i].text == "x" and i + 1 < len(toks) and toks[i + 1].text == "ray" else i + 1
    side = width if axis == "column" else height
    low = lower_before(toks, i)
    cond = condition(toks, j, side)
    if cond is not None or low is not None:  # "x > 6", "3 < x < 6", "x in [2, 4]"
        lo, hi, k = cond if cond is not None else (0, side - 1, j)
        lo = max(lo, low[0]) if low is not None else lo
        return (axis, lo, hi, k) if lo <= hi else None
    while j < len(toks) and toks[j].text in ("=", ":"):
        j += 1
    if j >= len(toks) or toks[j].kind != "num" or not isinstance(toks[j].value, int):
        return None
    a = toks[j].value
    b = toks[j + 2].value if j + 2 < len(toks) and toks[j + 1].text in _RANGE and toks[j + 2].kind == "num" else None
    assert isinstance(a, int)
    return (axis, a, b, j + 3) if isinstance(b, int) else (axis, a, a, j + 1)


def read_xy(toks: list[Tok], i: int, width: int, height: int) -> Run | None:
    """A place by its coordinates' names: "x 4, y 6" / "X-ray four, Yankee six" (the cell), "x 5-7,
    y 5-7" (the block: the least any reading of both ranges forbids), "x = 4" alone (column 4).
    Not after a number ("a 3 x 3 block")."""
    first = _axis_value(toks, i, width, height) if not (i and toks[i - 1].kind in ("num", "dec")) else None
    if first is None:
        return None
    axis, a, b, k = first
    m = k
    while m < len(toks) and toks[m].text in (",", "and", "&"):
        m += 1
    other = m < len(toks) and toks[m].text in X_WORDS | Y_WORDS
    second = _axis_value(toks, m, width, height) if other else None
    if (other and second is None) or any(t.text in X_WORDS | Y_WORDS for t in toks[max(0, i - 4):i]):
        return None  # "X-ray niner, Yankee one-four": the other coordinate not read, nor this one alone
    if second is None or second[0] == axis:
        cells = _axis_cells(axis, a, b, width, height)
        return None if cells is None else Run(i, k, (Place(f"{axis} {a}" if a == b else f"{axis}s {a} to {b}", cells),))
    (x0, x1), (y0, y1) = ((a, b), second[1:3]) if axis == "column" else (second[1:3], (a, b))
    if not (R.in_field((x0, y0), width, height) and R.in_field((x1, y1), width, height)):
        return None
    cells = frozenset((x, y) for x in range(min(x0, x1), max(x0, x1) + 1) for y in range(min(y0, y1), max(y0, y1) + 1))
    text = f"({x0}, {y0})" if len(cells) == 1 else f"({min(x0, x1)}, {min(y0, y1)}) to ({max(x0, x1)}, {max(y0, y1)})"
    return Run(i, second[3], (Place(text, cells),))


def _read_named(toks: list[Tok], i: int, width: int, height: int) -> Run | None:
    """"the north half", "the south-west quadrant", "the top right quarter", "the NE quadrant"."""
    w = [t.text for t in toks[i:i + 3]] + ["", "", ""]
    if i and toks[i - 1].text in _HALF_SIDE | _CORNER_WORD:
        return None  # the second word of a pair read from its first
    if w[0] in _HALF_SIDE and w[1] == "half":
        return Run(i, i + 2, (Place(f"the {w[0]} half", R.half(_HALF_SIDE[w[0]], width, height).cells),))
    if w[0] in _HALF_SIDE and w[1] == "third":
        return _third(i, w[0], width, height)
    if i and toks[i - 1].text == "the" and w[0] in _HALF_SIDE and w[1] in ("row", "column"):
        return _edge_line(i, w[0], w[1], width, height)  # "the top row", "the west column"
    n, k = (_CORNER.get((w[0], w[1])), 2) if (w[0], w[1]) in _CORNER else (_CORNER_WORD.get(w[0]), 1)
    if n is not None and w[k] in ("quadrant", "quarter"):
        return Run(i, i + k + 1, (Place(f"quadrant {n}", R.quadrant(n, width, height).cells),))
    if n is not None and w[k] == "corner":  # "the top right corner": its corner cell at least, whatever its size
        x, y = {1: (width - 1, height - 1), 2: (0, height - 1), 3: (0, 0), 4: (width - 1, 0)}[n]
        return Run(i, i + k + 1, (Place(f"the corner cell ({x}, {y})", frozenset({(x, y)})),))
    return _beyond(toks, i, width, height)


def _third(i: int, said: str, width: int, height: int) -> Run | None:
    """"the east third": the third of the lines on that side, rounded down (the least any reading of
    it forbids: "the western third" of 10 columns is columns 0 to 2 at least)."""
    side = _HALF_SIDE[said]
    n = (width if side in ("east", "west") else height) // 3
    if n == 0:
        return None
    region = {"east": lambda: R.columns(width - n, width - 1, width, height), "west": lambda: R.columns(0, n - 1, width, height),
              "north": lambda: R.rows(height - n, height - 1, width, height), "south": lambda: R.rows(0, n - 1, width, height)}[side]()
    return Run(i, i + 2, (Place(f"the {said} third", region.cells),))


def _beyond(toks: list[Tok], i: int, width: int, height: int) -> Run | None:
    """"north of row 6" (rows 7 up), "west of column 3" (columns 0 to 2): the lines beyond the line
    named, the line itself excluded (the least any reading of it forbids). Not after a place it
    would cut ("column 3 north of row 6"), not with a second range or an end ("north of row 6 to
    row 8", "south of row 8 and north of row 2")."""
    w = [t.text for t in toks[i:i + 4]] + ["", "", "", ""]
    if w[0] in ("north", "south") and w[1] in ("east", "west") and w[2] == "of" and toks[i + 3:i + 4] \
            and toks[i + 3].kind == "cell":
        return _beyond_cell(toks, i, w[0], w[1], width, height)  # "north-east of (10, 10)": x > 10 and y > 10
    if w[0] not in _BEYOND or w[1] != "of" or AXIS.get(w[2]) != _BEYOND[w[0]][0] or toks[i + 3:i + 4] == [] \
            or toks[i + 3].kind != "num" or not isinstance(toks[i + 3].value, int):
        return None
    k = i - 1
    while k >= 0 and toks[k].text in _NEXT_TO:
        k -= 1  # "the row just / immediately / right / directly south of row 4", "the column to the west of"
    if k >= 0 and toks[k].text in AXIS and k < i - 1 or (i and toks[i - 1].text in AXIS):
        return _line_beyond(toks, i, k, width, height)
    if i and toks[i - 1].kind in ("num", "cell", "dec"):
        return None
    if sum(1 for j in range(len(toks) - 1) if toks[j].text in _BEYOND and toks[j + 1].text == "of") > 1:
        return None
    if i + 4 < len(toks) and toks[i + 4].text in _RANGE | _JOIN | _CUT_AFTER | {"until", "till", "as", "inclusive"}:
        return None  # "south of row 2 in columns 0-3": the range is cut by what follows, not read
    axis, sign = _BEYOND[w[0]]
    n = toks[i + 3].value
    assert isinstance(n, int)
    side = height if axis == "row" else width
    lo, hi = (n + 1, side - 1) if sign > 0 else (0, n - 1)
    if not 0 <= n < side or lo > hi:
        return None
    cells = _axis_cells(axis, lo, hi, width, height)
    return None if cells is None else Run(i, i + 4, (Place(f"{w[0]} of {axis} {n}", cells),))


_NEXT_TO = {"just", "immediately", "directly", "right", "to", "the", "due"}


def _line_beyond(toks: list[Tok], i: int, k: int, width: int, height: int) -> Run | None:
    """"the row just south of row 4" (row 3), "two columns west of column 9" (column 7): a line noun
    before the direction names one line, next to the line or at the count's distance (the least any
    reading forbids: the band of two columns holds it too). Another axis or no line after: None."""
    axis, sign = _BEYOND[toks[i].text]
    if AXIS.get(toks[k].text) != axis or AXIS.get(toks[i + 2].text) != axis:
        return None
    n, count = toks[i + 3].value, toks[k - 1].value if k and toks[k - 1].kind == "num" else 1
    if not isinstance(n, int) or not isinstance(count, int):
        return None
    m = n + sign * count
    cells = _axis_cells(axis, m, m, width, height) if m >= 0 else None
    return None if cells is None else Run(i, i + 4, (Place(f"{axis} {m}", cells),))


def _beyond_cell(toks: list[Tok], i: int, ns: str, ew: str, width: int, height: int) -> Run | None:
    if i and (toks[i - 1].kind in ("num", "cell", "dec") or toks[i - 1].text in AXIS):
        return None
    if i + 4 < len(toks) and toks[i + 4].text in _RANGE | _JOIN | _CUT_AFTER | {"until", "till", "as", "inclusive"}:
        return None
    value = toks[i + 3].value
    assert isinstance(value, tuple)
    x, y = value
    xs = range(x + 1, width) if ew == "east" else range(0, min(x, width))
    ys = range(y + 1, height) if ns == "north" else range(0, min(y, height))
    cells = frozenset((a, b) for a in xs for b in ys)
    return Run(i, i + 4, (Place(f"{ns}-{ew} of {toks[i + 3].text}", cells),)) if cells and R.in_field(value, width, height) else None


def _edge_line(i: int, said: str, axis: str, width: int, height: int) -> Run | None:
    """"the top row" (the north edge's row), "the left column": the line on that side, or None when
    the side is not of that axis ("the left row")."""
    side = _HALF_SIDE[said]
    cells = {("north", "row"): R.rows(height - 1, height - 1, width, height), ("south", "row"): R.rows(0, 0, width, height),
             ("west", "column"): R.columns(0, 0, width, height),
             ("east", "column"): R.columns(width - 1, width - 1, width, height)}.get((side, axis))
    return None if cells is None else Run(i, i + 2, (Place(f"the {said} {axis}", cells.cells),))


def _cut_after(clause: list[Tok], k: int) -> bool:
    if k >= len(clause) or clause[k].text not in _CUT_AFTER:
        return False
    nxt = clause[k + 1] if k + 1 < len(clause) else None
    if clause[k].text == "of" and [t.text for t in clause[k + 1:k + 3]] in (["the", "field"], ["the", "site"],
                                                                               ["the", "map"], ["the", "area"]):
        return _cut_after(clause, k + 3)  # "the north half of the field"
    if clause[k].text == "right" and nxt is not None and nxt.text == "now":
        return False  # "in quadrant III right now"
    if clause[k].text in _PREP_CUTS:  # "at noon" is a time; "at the east end", "in row 4" cut the place
        return nxt is None or nxt.kind in ("num", "cell") or nxt.text in _PLACE_NEXT
    return True


def _cut_before(clause: list[Tok], run: Run) -> bool:
    start = run.start - 1 if run.start and clause[run.start - 1].text == "the" else run.start
    if start != run.start:  # "the top half": the word before "the" says
        return _cut_before(clause, Run(start, run.end, run.places))
    before = clause[run.start - 1].text if run.start else ""
    if before == "of" and run.start >= 2 and clause[run.start - 2].text in PARTICLE | {
            "bounds", "free", "distance", "length", "whole", "all", "entirety"}:
        return False  # "out of row 3", "clear of (2, 2)", "the whole of column 5": the place itself
    if before in ("cell", "cells", "square", "squares"):  # "the cell x 4, y 6" is that cell too
        return clause[run.start].kind != "cell" and clause[run.start].text not in X_WORDS | Y_WORDS  # "the cell row 3, column 4" is one cell; "cells (2, 2)" are those
    return before in _CUT_BEFORE


def _crossed(found: list[tuple[Run, bool]]) -> list[tuple[Run, bool]]:
    # "row 3, column 4" / "row 3 column 4": a cell named by its two lines, not the two lines
    out = list(found)
    for n in range(len(out) - 1):
        (a, _), (b, _) = out[n], out[n + 1]
        kinds = {p.text.split()[0].rstrip("s") for p in a.places + b.places}
        if b.start - a.end <= 1 and {"row", "column"} <= kinds:
            out[n], out[n + 1] = (a, False), (b, False)
    return out
