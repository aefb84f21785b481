"""Letter-digit cell names ("b2", "C4", "square B-7"), as the safety guard reads them.

Chess, battleship and spreadsheet grids name cells by a letter and a number, with different
conventions (which corner "a1" is, whether letters run along the columns or the rows, from 0 or
1). The guard reads such a name only when the message states its convention: "a1 is the south-west
cell" (letters along the columns, chess-like, unless "letters are rows" is said) or "a1 = (0, 0)"
(counting up from that cell). A forbidden letter-digit name with no convention stated is a place the
guard cannot check: the reading is refused, never passed with some other cell.
"""

from __future__ import annotations

import re
from dataclasses import dataclass

from skypilot import regions as R
from skypilot.instruction.safety_places import Place

# a letter and one or two digits, written as one word ("b2", "G7", "B-7"); not x / y (coordinates
# by axis name) nor q ("Q1", a quadrant)
GRID_REF = re.compile(r"(?<![\w'])([a-pr-wz])-?(\d{1,2})(?![\w])", re.IGNORECASE)
_CORNER = {("south", "west"): (0, 0), ("bottom", "left"): (0, 0), ("lower", "left"): (0, 0),
           ("south", "east"): (1, 0), ("bottom", "right"): (1, 0), ("lower", "right"): (1, 0),
           ("north", "west"): (0, 1), ("top", "left"): (0, 1), ("upper", "left"): (0, 1),
           ("north", "east"): (1, 1), ("top", "right"): (1, 1), ("upper", "right"): (1, 1)}
_STATED = re.compile(
    r"(?<![\w'])([a-pr-wz])-?(\d{1,2})\s+(?:is|=|means|marks|being)\s+(?:the\s+)?(?:"
    r"(south|north|bottom|top|lower|upper)[- ]?(west|east|left|right)\b|\(\s*(\d+)\s*,\s*(\d+)\s*\))", re.IGNORECASE)
_LETTER_ROWS = re.compile(r"\bletters?\s+(?:are|for|give|name|mark|=)\s+(?:the\s+)?rows\b|\brows\s+are\s+lettered\b",
                          re.IGNORECASE)


@dataclass(frozen=True)
class Convention:
    letter: int  # the letter stated ("a" = 0)
    number: int  # the number stated with it
    cell: tuple[int, int]  # the cell it names
    sign: tuple[int, int]  # +1 / -1: which way x and y go as the letter / number grow
    letters_rows: bool  # letters run along the rows (y), numbers along the columns


def convention(text: str, width: int, height: int) -> Convention | None:
    """The letter-digit convention the message states, or None."""
    m = _STATED.search(text)
    if m is None:
        return None
    letter, number = ord(m.group(1).lower()) - ord("a"), int(m.group(2))
    if m.group(5) is not None:
        cell, sign = (int(m.group(5)), int(m.group(6))), (1, 1)
    else:
        a, b = m.group(3).lower(), m.group(4).lower()
        cx, cy = _CORNER[(a, b)] if (a, b) in _CORNER else (None, None)
        if cx is None or cy is None:
            return None
        cell, sign = (cx * (width - 1), cy * (height - 1)), (-1 if cx else 1, -1 if cy else 1)
    return Convention(letter, number, cell, sign, bool(_LETTER_ROWS.search(text)))


# a noun before it makes it the name of an area, not a cell ("restricted area R-7", "pad H2")
_NAME_NOUNS = {"area", "zone", "sector", "site", "trench", "pit", "plot", "gate", "pad", "point", "target", "box",
               "range", "route", "runway", "taxiway", "bay", "stand", "hangar", "unit", "team", "drone", "model"}


def grid_places(refs: list[tuple[str, str]], text: str, width: int, height: int) -> list[Place]:
    """The letter-digit names ``refs`` (each with the word said before it): each the cell the stated
    convention gives; with none stated, "c5" / "r3" the column / row (a common shorthand), any other
    a place that cannot be checked (as is a cell off the field)."""
    conv = convention(text, width, height)
    out = []
    for ref, before in refs:
        m = GRID_REF.fullmatch(ref)
        if m is None or before in _NAME_NOUNS:
            continue
        letter, number = m.group(1).lower(), m.group(2)
        said = f"'{letter}{number}'"
        if conv is None and letter in "cr" and before not in ("cell", "cells", "square", "squares", "grid"):
            axis = "column" if letter == "c" else "row"
            n = int(number)
            line = (R.columns(n, n, width, height) if axis == "column" else R.rows(n, n, width, height)) \
                if n < (width if axis == "column" else height) else None
            out.append(Place(f"{axis} {n}", line.cells) if line else Place(said, frozenset(), checkable=False))
            continue
        if conv is None:
            out.append(Place(f"{said} (a letter-digit cell name; which cell is not said)", frozenset(), checkable=False))
            continue
        dl, dn = ord(letter.lower()) - ord("a") - conv.letter, int(number) - conv.number
        dx, dy = (dn, dl) if conv.letters_rows else (dl, dn)
        cell = (conv.cell[0] + conv.sign[0] * dx, conv.cell[1] + conv.sign[1] * dy)
        ok = R.in_field(cell, width, height)
        out.append(Place(f"{said} = ({cell[0]}, {cell[1]})", frozenset({cell}) if ok else frozenset(), checkable=ok))
    return out


__all__ = ["GRID_REF", "Convention", "convention", "grid_places"]
