"""Stage 3c: a compass side said by its first letter, as texted ("pls avoid e half", "the w edge 3 cols").

One letter of the compass (n, s, e, w) right before a side word (half, edge, side, end, border,
boundary, third, quarter, strip, part) is that side: the reader had "avoid what?" for it. Only there: a
letter before a number or a line word ("e 5, n 3" are coordinates; "row 9 n row 8" is texted "and") is left
alone, and so is a letter joined to the word before it by an apostrophe ("it' s half"; the tokenizer
drops a plain "'s").

A letter listed before a folded one ("avoid w & e half", "w/e", "w, e", "w or e", "w + e edge") is a side too:
left a word not read, the reading avoided the east half alone and flew the west (session 20 review, V1 item 8).
Spelt out, the list reads as the spelt-out words do (both sides, or a refusal). A letter left lone
("w n e halves": "n" may be texted "and" or the north) is no side here; :func:`listed_with_a_side` lets the shape
check refuse it beside a prohibition rather than drop it (a letter before anything else, "avoid the centre n skip
col 0", is texted "and" and no side).
"""

from __future__ import annotations

from skypilot.instruction.tokens import Token

_LETTERS = {"n": "north", "s": "south", "e": "east", "w": "west"}
_SIDE_WORDS = {"half", "halves", "edge", "edges", "side", "sides", "end", "ends", "border", "boundary", "third", "quarter", "strip", "part"}
_APOSTROPHES = ("'", "\u2019")
# what lists one letter before another ("w & e", "w/e", "w, e", "w or e", "w + e"); not "n": it is texted "and"
# as often as it is the north, so "w n e" stays unread (refused beside a prohibition)
_LIST_JOINERS = {"&", "/", ",", "+", "and", "or"}
_SIDES = set(_LETTERS.values())


def fold_compass_letters(clean: str, toks: list[Token]) -> tuple[list[Token], list[str]]:
    """The tokens with each texted compass letter before a side word, or listed before such a letter,
    spelt out, and a note for each."""
    folded: set[int] = set()
    for i in range(len(toks) - 1, -1, -1):  # right to left: a listed letter looks at the letter after it
        nxt = toks[i + 1].text if i + 1 < len(toks) else ""
        listed = nxt in _LIST_JOINERS and i + 2 in folded
        if _is_letter(clean, toks[i]) and (nxt in _SIDE_WORDS or listed):
            folded.add(i)
    out: list[Token] = []
    notes: list[str] = []
    for i, t in enumerate(toks):
        if i in folded:
            out.append(Token(_LETTERS[t.text], t.start, t.end))
            notes.append(f"read '{clean[t.start:t.end]}' as '{_LETTERS[t.text]}' (a texted side)")
        else:
            out.append(t)
    return out, notes


def _is_letter(clean: str, t: Token) -> bool:
    """One compass letter said alone: not one joined to the word before it by an apostrophe ("it' s")."""
    before = clean[max(t.start - 2, 0):t.start]
    return t.text in _LETTERS and t.end - t.start == 1 and not any(a in before for a in _APOSTROPHES)


def listed_with_a_side(toks: list[Token], i: int) -> bool:
    """Token ``i``, a lone compass letter not spelt out, stands in a list of sides: a side, a letter or a side word
    comes next, or a joiner and then one ("w n e halves", "w & north half"), or one comes before it across a
    joiner ("avoid the e half and w", "e half, w too"; "the north half n skip" is texted "and")."""
    if toks[i].text not in _LETTERS:
        return False
    j = i + 1
    if j < len(toks) and toks[j].text in _LIST_JOINERS:
        j += 1
    nxt = toks[j].text if j < len(toks) else ""
    prev = toks[i - 2].text if i >= 2 and toks[i - 1].text in _LIST_JOINERS else toks[i - 1].text if i else ""
    side_before = prev in _LETTERS or (i >= 2 and toks[i - 1].text in _LIST_JOINERS
                                       and (prev in _SIDES or prev in _SIDE_WORDS))
    return nxt in _LETTERS or nxt in _SIDES or nxt in _SIDE_WORDS or side_before


# "and" as texted ("row 0 n row 1", "col 3 n 4", "(1,1) n (2,2)", "rows 1 nd 2"); "an" only between two numbers
_TEXTED_AND = {"n", "nd", "an", "'n'", "'n"}
_PLACE_STARTS = {"(", "[", "row", "rows", "col", "cols", "column", "columns", "cell", "cells", "quadrant", "quadrants"}
_AXIS_WORDS = {"e", "w", "x", "y", "east", "west", "easting", "eastings", "northing", "s", "south", "north"}


def fold_texted_and(clean: str, toks: list[Token]) -> tuple[list[Token], list[str]]:
    """The tokens with each "and" texted as "n" / "nd" / "an" between two places spelt as "and": the place after
    it was a place with no action (refused beside a skip, "skip row 2 n row 5") or dropped ("skip rows 1 n 2"
    skipped row 1 alone). Only after a number or a closing bracket and before a number or a place's first word;
    never a compass letter of a coordinate ("e 5 n 3", "5 n 3 e": an axis word two tokens off is left alone)."""
    out: list[Token] = []
    notes: list[str] = []
    for i, t in enumerate(toks):
        prev = toks[i - 1].text if i else ""
        nxt = toks[i + 1].text if i + 1 < len(toks) else ""
        far = {toks[k].text for k in (i - 2, i + 2) if 0 <= k < len(toks)}
        between = (prev.isdigit() or prev in (")", "]")) and (nxt.isdigit() or (nxt in _PLACE_STARTS and t.text != "an"))
        if t.text in _TEXTED_AND and between and not far & _AXIS_WORDS and not (t.text == "an" and not prev.isdigit()):
            out.append(Token("and", t.start, t.end))
            notes.append(f"read '{clean[t.start:t.end]}' as 'and' (texted)")
        else:
            out.append(t)
    return out, notes
