"""Stage 3: split clean text into lower-case tokens; hyphens inside words join them, glued
words ("topleft", "nofly") are split."""

from __future__ import annotations

import re
import unicodedata
from dataclasses import dataclass

from skypilot.instruction.clause_lists import drop_enumerators
from skypilot.instruction.lexicon import _EXTREME, TENS, VOCABULARY


# --- 3. tokens ---------------------------------------------------------------------------------
@dataclass(frozen=True)
class Token:
    text: str  # normalised (lower case, typo-corrected)
    start: int
    end: int

    @property
    def is_word(self) -> bool:
        return self.text[:1].isalpha()

    @property
    def is_num(self) -> bool:
        return self.text.isdigit()


_EXTREME_WORDS = set(_EXTREME) | {"outermost", "innermost"}
_LINES = {"row", "rows", "column", "columns", "col", "cols", "edge", "border", "side"}
_TOKEN_RE = re.compile(r"\d+|[^\W\d_]+(?:'[^\W\d_]+)?|\n|[^\s\w]", re.UNICODE)
_WORD_SPLITS = {
    **{a + b: (a, b) for a in ("top", "bottom", "upper", "lower", "north", "south")
       for b in ("left", "right", "east", "west")},
    "nofly": ("no", "fly"), "geofence": ("geofence",), "dont": ("don't",), "doesnt": ("doesn't",),
    "cant": ("can't",), "mustnt": ("mustn't",), "shouldnt": ("shouldn't",), "lets": ("let's",),
    "takeoff": ("take", "off"), "finegrained": ("fine", "grained"), "nogo": ("no", "go"),
    "offlimits": ("off", "limits"), "righthand": ("right", "hand"), "lefthand": ("left", "hand"),
    "underneath": ("beneath",),  # "everything underneath row 3" is y < 3, as "beneath" (it was dropped: row 3)
}


_AXES = {"row": "y", "rows": "y", "y": "y", "column": "x", "columns": "x", "col": "x", "cols": "x", "x": "x"}


def _line_dash_line(raw: list[Token], i: int) -> bool:
    """``raw[i]`` is a spaced dash between "row 3" and "row 5" (the same axis on both sides)."""
    if i < 2 or i + 2 >= len(raw) or not raw[i - 1].is_num or not raw[i + 2].is_num:
        return False
    a, b = _AXES.get(raw[i - 2].text.lower()), _AXES.get(raw[i + 1].text.lower())
    return a is not None and a == b

_RANGE_NOUNS = {"cells", "squares", "from", "rectangle", "box", "block", "area", "between"}


def _slash_between_places(raw: list[Token], i: int) -> bool:
    """A spaced "/" at ``i`` between a cell or coordinate said before ("3,3", "(3, 3)", "x:7") and one after
    ("7,3", "(7, 3)", "y:1"): operators list places so; a slash between words or glued numbers ("1/3")
    is left as it is."""
    before = [x.text for x in raw[max(0, i - 3):i]]
    after = raw[i + 1:i + 4]
    cell_before = before[-1:] == [")"] or (len(before) == 3 and raw[i - 1].is_num and (
        before[1] in (",", ":", "=") and (raw[i - 3].is_num or before[0] in ("x", "y")) or before[1] in ("x", "y")))
    cell_after = bool(after) and (after[0].text == "(" or len(after) >= 2 and after[0].text in ("x", "y") and (
        after[1].is_num) or len(after) == 3 and after[2].is_num and (
        after[1].text in (",", ":", "=") and (after[0].is_num or after[0].text in ("x", "y"))))
    return cell_before and cell_after


def _cells_range_before(raw: list[Token], i: int) -> bool:
    """``raw[i]`` is a dash after a cell that a plural cell word or a range word names ("cells (2,2)
    - (2,5)", "the rectangle (1,1) - (4,4)"); "focus on (8, 1) - (3, 4) is off limits" is a pause."""
    if i < 1 or raw[i - 1].text not in (")", "]"):
        return False
    j = i - 1
    while j > 0 and raw[j].text not in ("(", "["):
        j -= 1
    return j > 0 and raw[j - 1].text.lower() in _RANGE_NOUNS


_LETTERS = {"e", "n", "x", "y"}  # "E2 N3": a cell by its axis letters (folded into a cell later)


def _cell_end(raw: list[Token], i: int) -> int | None:
    """The index after a cell starting at ``i`` ("(5, 6)", "E5 N6"), or None."""
    w = [x.text for x in raw[i:i + 5]] + [""] * 5
    if w[0] in ("(", "[") and raw[i + 1].is_num and w[2] == "," and w[3].isdigit() and w[4] in (")", "]"):
        return i + 5
    if w[0] in _LETTERS and w[1].isdigit() and w[2] in _LETTERS and w[3].isdigit() and w[0] != w[2]:
        return i + 4
    return None


def _cell_dash_cell(raw: list[Token], i: int) -> bool:
    """``raw[i]`` is a spaced dash between two cells that end their clause ("avoid (2, 3) - (5, 6).",
    "E2 N3 - E5 N6"): a range, as the glued "(2, 3)-(5, 6)" is. Read as a list of its two ends it
    would shrink a 16-cell block to 2 cells; "(8, 1) - (3, 4) is off limits" (a clause after) stays a pause."""
    before = next((j for j in (i - 5, i - 4) if j >= 0 and _cell_end(raw, j) == i), None)
    end = _cell_end(raw, i + 1)
    return before is not None and end is not None and (end >= len(raw) or raw[end].text in (".", ",", ";", "!", "and"))


_DETERMINERS = {"the", "a", "an", "my", "our", "your", "this", "that", "his", "her", "their"}


def _pictograph(merged: list[Token], t: Token) -> None:
    """An emoji after a determiner is the noun it draws ("keep the \U0001f681 clear": read past); anywhere else
    a pause, as a bullet or a full stop would be ("\U0001f440 search the west half ..., \U0001f3c3 fast pass")."""
    if unicodedata.category(t.text) == "Mn" or merged and merged[-1].text in _DETERMINERS | {","}:
        return
    if merged:
        merged.append(Token(",", t.start, t.end))


def tokenize(text: str) -> list[Token]:
    raw = [Token(m.group(0).lower(), m.start(), m.end()) for m in _TOKEN_RE.finditer(text)]
    merged: list[Token] = []
    for t in raw:
        prev = merged[-1] if merged else None
        if prev is not None and prev.is_num and prev.end == t.start and t.text in ("st", "nd", "rd", "th"):
            merged[-1] = Token(prev.text + t.text, prev.start, t.end)  # "2nd" is one word
        elif t.text.endswith("'s") and t.text not in VOCABULARY:
            merged.append(Token(t.text[:-2], t.start, t.end - 2))  # "quadrant II's corner"
        elif len(t.text) == 1 and unicodedata.category(t.text) in ("So", "Mn"):
            _pictograph(merged, t)
        else:
            merged.append(t)
    raw = _tens_and_units(_slashed_cells(drop_enumerators(_dots_as_to(merged), Token)))
    out: list[Token] = []
    for i, t in enumerate(raw):
        spaced = 0 < i < len(raw) - 1 and raw[i - 1].end < t.start and t.end < raw[i + 1].start
        if t.text == "-" and spaced and _line_dash_line(raw, i):
            out.append(t)  # "row 3 - row 5": the strip, never a list of its two ends
            continue
        if t.text == "-" and spaced and (raw[i + 1].text in ("(", "[") and _cells_range_before(raw, i) or _cell_dash_cell(
                raw, i)):
            out.append(t)  # "cells (2,2) - (2,5)": a range between two cells, never a list of its two ends
            continue
        if t.text == "/" and spaced and _slash_between_places(raw, i):
            out.append(Token(",", t.start, t.end))  # "cells 3,3 / 7,3 / 11,3", "x:7 / y:1": a list, as a comma is
            continue
        if t.text == "-" and spaced and (raw[i + 1].is_word or raw[i + 1].text in ("(", "[")):
            out.append(Token(",", t.start, t.end))  # "search everything - quadrant II is off limits": a pause
            continue
        # "top-left" -> "top left": a hyphen between two words only joins them
        if t.text == "-" and 0 < i < len(raw) - 1 and raw[i - 1].is_word and raw[i + 1].is_word:
            continue
        if t.is_num and out and out[-1].text in ("r", "c") and out[-1].end == t.start:
            out[-1] = Token("row" if out[-1].text == "r" else "column", out[-1].start, out[-1].end)  # "r3", "c5"
        if t.text == "most" and out and out[-1].text + "most" in _EXTREME_WORDS:
            out[-1] = Token(out[-1].text + "most", out[-1].start, t.end)  # "left-most", "top most"
            continue
        nxt = raw[i + 1].text if i + 1 < len(raw) else ""
        if out and (out[-1].text == "most" or out[-1].text == "far" and nxt in _LINES) and t.text + "most" in _EXTREME_WORDS:
            out[-1] = Token(t.text + "most", out[-1].start, t.end)  # "the most right column", "the far left column"
            continue
        if t.text == "down" and nxt in ("left", "right"):
            out.append(Token("bottom", t.start, t.end))  # "the down-left quarter": the bottom-left
            continue
        if t.text in ("it's", "its") and nxt in ("already", "been"):
            out += [Token("it", t.start, t.end), Token("has", t.start, t.end)]  # "..., it's already been checked":
            continue  # the place said before is the subject of its state, not the task before it
        if t.text in _WORD_SPLITS:
            out.extend(Token(p, t.start, t.end) for p in _WORD_SPLITS[t.text])
        else:
            out.append(t)
    return _ones_as_quadrants(out)


_SIDE_ADJECTIVES = {"northern", "southern", "eastern", "western", "north", "south", "east", "west", "top", "bottom",
                    "upper", "lower", "left", "right"}


def _ones_as_quadrants(toks: list[Token]) -> list[Token]:
    """"... quadrants. The northern ones were searched": "ones" after a side word stands for the
    quadrants said before it (only quadrants: a count of lines is never guessed)."""
    out = list(toks)
    for i, t in enumerate(out):
        if t.text == "ones" and i > 0 and out[i - 1].text in _SIDE_ADJECTIVES:
            said = next((p.text for p in reversed(out[:i - 1]) if p.text in ("quadrants", "quarters")), None)
            if said is not None:
                out[i] = Token(said, t.start, t.end)
    return out


_BRACKETS = {"{": "(", "}": ")"}
_NOT_BEFORE_SLASH = {"the", "a", "first", "last", "top", "bottom", "upper", "lower", "left", "right", "north",
                     "south", "east", "west", "northern", "southern", "eastern", "western"}


_UNITS = {w: i for i, w in enumerate("one two three four five six seven eight nine".split(), 1)}


def _tens_and_units(raw: list[Token]) -> list[Token]:
    """"thirty-two", "forty five" -> one number token ("32"); "thirty" alone stays a word."""
    out: list[Token] = []
    i = 0
    while i < len(raw):
        t = raw[i]
        k = i + 1 + (i + 1 < len(raw) and raw[i + 1].text == "-")
        if t.text in TENS and k < len(raw) and raw[k].text in _UNITS:
            out.append(Token(str(TENS[t.text] + _UNITS[raw[k].text]), t.start, raw[k].end))
            i = k + 1
            continue
        out.append(t)
        i += 1
    return out


def _slashed_cells(raw: list[Token]) -> list[Token]:
    """"1/1", "3/4" glued is a cell as operators write it ("skip cells 1/1 and 2/2"), never in
    "the top 1/3" or "3/4 of the field"; "{3, 4}" and "<3, 4>" are brackets."""
    out: list[Token] = []
    i = 0
    while i < len(raw):
        t = raw[i]
        if (t.is_num and i + 2 < len(raw) and raw[i + 1].text == "/" and raw[i + 2].is_num
                and t.end == raw[i + 1].start and raw[i + 1].end == raw[i + 2].start
                and not (out and out[-1].text in _NOT_BEFORE_SLASH)
                and not (i + 3 < len(raw) and raw[i + 3].text == "of")):
            b = raw[i + 2]
            out.extend([Token("(", t.start, t.start), t, Token(",", t.end, b.start), b, Token(")", b.end, b.end)])
            i += 3
            continue
        if t.text == "<" and [x.text for x in raw[i + 4:i + 5]] == [">"] and raw[i + 1].is_num and raw[i + 3].is_num:
            out.extend([Token("(", t.start, t.end), raw[i + 1], raw[i + 2], raw[i + 3], Token(")", raw[i + 4].start, raw[i + 4].end)])
            i += 5  # "<3, 4>" (but "x < 3" compares)
            continue
        out.append(Token(_BRACKETS[t.text], t.start, t.end) if t.text in _BRACKETS else t)
        i += 1
    return out


def _dots_as_to(raw: list[Token]) -> list[Token]:
    """"8..9", "rows 3 ... 5", "row 3 … row 5" are ranges: a run of two or more dots (or an
    ellipsis) between a number and a number, or a line of the same kind, becomes "to" (a dot is
    otherwise a sentence end, and "rows 3 ... 5" read as row 3 with the 5 dropped)."""
    out: list[Token] = []
    i = 0
    while i < len(raw):
        j = i
        while j < len(raw) and raw[j].text in (".", "\u2026") and (j == i or raw[j - 1].end == raw[j].start):
            j += 1
        dots = sum(3 if t.text == "\u2026" else 1 for t in raw[i:j])
        ends_a_range = j < len(raw) and (raw[j].is_num or (
            raw[j].text in _AXES and j + 1 < len(raw) and raw[j + 1].is_num))
        if dots >= 2 and out and out[-1].is_num and ends_a_range:
            out.append(Token("to", raw[i].start, raw[j - 1].end))
            i = j
            continue
        out.append(raw[i])
        i += 1
    return out
