"""Coordinates said by their axes' names in words (stage 3, before the asides): "X-ray four, Yankee six"
(the phonetic alphabet, as the guard reads it: ``safety_places``) is "x four, y six"; "x equals three, y
equals eleven" is "x = three, y = eleven". The region reader reads those as the cell.

Before, "Yankee six" was a call sign (``asides``: a radio word before a number) and "X-ray" two words we
do not read, so "Obstruction at X-ray four, Yankee six. Remain well clear." was refused ("avoid what?");
"x equals four" was read nowhere but in ranges ("from y equals 12 to ..."). The phonetic words are folded
only as a pair, each before a number, in one sentence: "Sierra Two", "Yankee Two to base" alone stay
call signs.

A cell said by its axes' letters glued to their numbers ("E7 N2", "N6 E2", "E 4 N 4", "E4/N5": the letters
name the axes, so either order) or by "easting 3, northing 7" is folded to "(7, 2)" here (``fold_axis_letters``),
so every later reader (a pronoun's place, an aside, the guard's place reader) sees the plain cell. Before,
"E7 N2" was two words and two numbers ("avoid what?"), and "northing 7" before a verb a thing's name. Only
a pair is a cell, each letter right before its number and the two halves side by side (a comma, slash or
space between): a lone "Bay E5", "row 3 n 4" (texted "and"), letters said of sectors ("sectors N3 E4") or a
letter whose number has a unit after it ("E 5 cells": a way to go) stay as they were."""

from __future__ import annotations

from skypilot.instruction.lexicon_marks import SENTENCE_ENDS
from skypilot.instruction.region_words import _num
from skypilot.instruction.tokens import Token

_LETTER_AXES = {"e": "x", "n": "y", "easting": "x", "northing": "y"}
_LETTER_GLUE = {",", "/", ";"}  # between the two halves of one cell: "E9,N0", "E4/N5"
# A noun before the pair that names the letters as things of its own ("sectors N3 E4", "bay E5 N1"), and a
# unit after a number that makes it a distance to go ("E 5 cells"): no cell.
_NAMING_NOUNS = {"sector", "sectors", "zone", "zones", "area", "areas", "block", "blocks", "bay", "bays", "gate",
                 "gates", "stand", "stands", "unit", "units", "hut", "huts", "pier", "piers", "route", "routes",
                 "road", "roads", "runway", "runways", "section", "sections", "plot", "plots", "field", "fields"}
_UNITS_AFTER = {"cell", "cells", "square", "squares", "m", "metre", "metres", "meter", "meters", "km", "ft", "feet",
                "yard", "yards", "row", "rows", "column", "columns", "step", "steps", "more", "times"}
_PAIR_SPAN = 6  # tokens from one axis word to the other: "X-ray four, Yankee six", "x ray one four and yankee 2"


def _word(toks: list[Token], k: int) -> str:
    return toks[k].text if 0 <= k < len(toks) else ""


def _x_word(toks: list[Token], k: int) -> int:
    """The length of a phonetic x at ``k`` ("x ray" as the tokenizer splits "X-ray", "xray") before a
    number, or 0."""
    n = 2 if _word(toks, k) == "x" and _word(toks, k + 1) == "ray" else 1 if _word(toks, k) == "xray" else 0
    return n if n and _num(toks[k + n] if k + n < len(toks) else None) is not None else 0


def _y_word(toks: list[Token], k: int) -> bool:
    return _word(toks, k) == "yankee" and _num(toks[k + 1] if k + 1 < len(toks) else None) is not None


def _pairs(toks: list[Token]) -> dict[int, int]:
    """Index -> length of each phonetic axis word that has its other axis word near it, in its sentence."""
    xs = {k: n for k in range(len(toks)) if (n := _x_word(toks, k))}
    ys = {k for k in range(len(toks)) if _y_word(toks, k)}
    out: dict[int, int] = {}
    for x, n in xs.items():
        for y in ys:
            lo, hi = min(x, y), max(x, y)
            if hi - lo <= _PAIR_SPAN and not any(toks[j].text in SENTENCE_ENDS for j in range(lo, hi)):
                out[x], out[y] = n, 1
    return out


def fold_axis_names(clean: str, toks: list[Token]) -> tuple[list[Token], list[str]]:
    """The tokens with phonetic axis pairs as "x" / "y" and "equals" after an axis letter as "=", and
    a note for each phonetic pair (module docstring)."""
    pairs = _pairs(toks)
    out: list[Token] = []
    notes: list[str] = []
    k = 0
    while k < len(toks):
        t = toks[k]
        if k in pairs:
            n = pairs[k]
            letter = "y" if t.text == "yankee" else "x"
            out.append(Token(letter, t.start, toks[k + n - 1].end))
            notes.append(f"read '{clean[t.start:toks[k + n - 1].end]}' as the axis {letter}")
            k += n
            continue
        if t.text in ("equals", "equal") and _word(toks, k - 1) in ("x", "y"):
            skip = 1 + (t.text == "equal" and _word(toks, k + 1) == "to")
            if _num(toks[k + skip] if k + skip < len(toks) else None) is not None:
                out.append(Token("=", t.start, toks[k + skip - 1].end))  # "x equals three": x = 3
                k += skip
                continue
        out.append(t)
        k += 1
    lettered, more = fold_axis_letters(clean, out)  # "E7 N2", "easting 3, northing 7": (7, 2), (3, 7)
    return lettered, notes + more


def _letter_half(toks: list[Token], k: int) -> tuple[str, int, int] | None:
    """One half of a cell said by its axis letter at ``k`` ("E7", "e 7", "easting 7"): (axis, number,
    next index), or None."""
    axis = _LETTER_AXES.get(_word(toks, k), "")
    n = _num(toks[k + 1]) if axis and k + 1 < len(toks) else None
    if n is None or not toks[k + 1].is_num and len(_word(toks, k)) == 1:
        return None  # "n one" may be texted "and one": a letter's number is in digits
    return (None if _word(toks, k + 2) in _UNITS_AFTER else (axis, n, k + 2))


def _letter_pair(toks: list[Token], k: int) -> tuple[tuple[int, int], int] | None:
    """The cell said by two axis halves from ``k`` ("E7 N2", "N6, E2", "easting 3, northing 7"): (cell,
    next index), or None (module docstring)."""
    if _word(toks, k - 1) in _NAMING_NOUNS:
        return None
    first = _letter_half(toks, k)
    if first is None:
        return None
    m = first[2] + (_word(toks, first[2]) in _LETTER_GLUE)
    second = _letter_half(toks, m)
    if second is None or second[0] == first[0] or (len(_word(toks, k)) == 1) != (len(_word(toks, m)) == 1):
        return None  # both letters or both words: "E7, northing 2" is no pair
    x, y = (first[1], second[1]) if first[0] == "x" else (second[1], first[1])
    return (x, y), second[2]


def fold_axis_letters(clean: str, toks: list[Token]) -> tuple[list[Token], list[str]]:
    """The tokens with each cell said by its axis letters ("E7 N2", "easting 3, northing 7") as "(7, 2)",
    and a note for each (module docstring)."""
    out: list[Token] = []
    notes: list[str] = []
    k = 0
    while k < len(toks):
        pair = _letter_pair(toks, k)
        if pair is None:
            out.append(toks[k])
            k += 1
            continue
        (x, y), end = pair
        a, b = toks[k], toks[end - 1]
        out += [Token("(", a.start, a.end), Token(str(x), a.start, b.end), Token(",", a.start, b.end),
                Token(str(y), a.start, b.end), Token(")", b.start, b.end)]
        notes.append(f"read '{clean[a.start:b.end]}' as the cell ({x}, {y})")
        k = end
    return out, notes
