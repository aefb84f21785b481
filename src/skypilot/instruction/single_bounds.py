"""Refuse a line said with ONE bound the readers do not read: "avoid up to column 2", "never go further
than column 6", "avoid columns 6+", "avoid from column 6.", "stay short of column 7", "avoid up to x=3",
"avoid row 2 down", "columns 6 to the last". The region readers took the bound's line alone (column 2,
column 6, column 7) and dropped the word that made it a range, so an avoid shrank to one line and the
rest of what was meant was flown (review V1-2, session 21). Which side such a bound runs to is not always
knowable ("no further than column 6": further from where the drone starts, and that edge is not said),
so each of these is refused with a way to say it; the two-ended and the side-said forms read as before
("columns up to 2", "rows 2 onwards", "from row 2 to row 5", "beyond column 6", "east of column 6")."""

from __future__ import annotations

from skypilot.instruction.errors import InstructionError
from skypilot.instruction.tokens import Token

_LINES = {"row", "rows", "column", "columns", "col", "cols", "line", "lines"}
_AXES = {"x", "y"}
# words before a line that bound it on one side only, the side unsaid ("up to column 2": from which edge?)
_BEFORE = [("up", "to"), ("right", "up", "to"), ("as", "far", "as"), ("till",), ("until",), ("til",), ("upto",),
           ("further", "than"), ("farther", "than"), ("short", "of"), ("no", "further", "than")]
# words after a line's number that open it on one side: "columns 6+", "row 7 on.", "row 2 down."
_AFTER = {"+", "on", "down", "up"}
# words before "from <line>" that make it the start of a range ("avoid from column 6."); "away from", "apart
# from", "bar the drone from", "clear from" say the line itself, and read as before
_FROM_AFTER = {"avoid", "avoiding", "skip", "skipping", "everything", "anything", "all", "cells", "squares", "ground",
               "area", ".", ",", ";", ":", "!", "?", ""}
_STOPS = {".", ",", ";", "!", "?", ":", "and", "then", "but", ""}


def _line_at(w: list[str], k: int) -> int | None:
    """The index after "column 2" / "x=3" / "x 3" / "y = 2" / "(5, 5)" at ``k`` (a line and its number, or a
    cell), or None."""
    if w[k] in _LINES and w[k + 1].isdigit():
        return k + 2
    if w[k] in ("(", "[") and w[k + 1].isdigit() and w[k + 2] == "," and w[k + 3].isdigit() and w[k + 4] in (")", "]"):
        return k + 5  # "the cells up to (5, 5)": up to it from which corner?
    if w[k] in _AXES:
        j = k + 1 + (w[k + 1] in ("=", ":"))
        return j + 1 if w[j].isdigit() else None
    return None


def _refuse(w: list[str], a: int, b: int) -> None:
    said = " ".join(x for x in w[a:b] if x)
    raise InstructionError(f"'{said}': one bound of a range, and from which edge it runs is not said; give both "
                           "ends, e.g. 'columns 0 to 2' or 'everything east of column 6'")


def check_single_bounds(toks: list[Token]) -> None:
    """Raise :class:`InstructionError` where a line is said with a one-sided bound the readers drop."""
    w = [t.text for t in toks] + [""] * 6
    n = len(toks)
    for i in range(n):
        for cue in _BEFORE:
            if tuple(w[i:i + len(cue)]) != cue:
                continue
            end = _line_at(w, i + len(cue))
            # "rows 2 up to 5", "from row 2 until row 5", "row 3 up to column 4": the second end of a range
            # or a cut; those read as two ends (or wider), never as the bound's line alone
            # "the rows up to row 4", "columns up to column 3": the lines said first, the bound their run from the edge
            if end is not None and not any(x.isdigit() or x in _LINES for x in w[max(0, i - 4):i]):
                _refuse(w, i, end)
        end = _line_at(w, i) if w[i] in _LINES | _AXES else None
        if end is None:
            continue
        if w[end] in _AFTER and w[end + 1] in _STOPS:
            _refuse(w, i, end + 1)  # "columns 6+", "row 7 on.", "row 2 down."
        if w[end] in ("to", "through", "thru") and w[end + 1] == "the" and w[end + 2] == "last":
            _refuse(w, i, end + 3)  # "columns 6 to the last (column)": the readers took column 6 (and the edge)
        if i > 1 and w[i - 1] == "from" and w[i - 2] in _FROM_AFTER and w[end] in (".", ";", "!", "?", "", "on"):
            _refuse(w, i - 1, end)  # "avoid from column 6.": to where?
