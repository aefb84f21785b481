"""Stage 3b: the markers of a spoken or written list are no numbers of a region. "1) avoid row 5,
2) search ...", "a) ... b) ...", "1. Avoid the centre. 2. Search ...", "Three things. One, stay out
of row 15 ... Two, ...", "Number one: ...": each marker becomes a pause (",") between the list's
clauses, so "One" is never an unread number beside a prohibition and "b)" never glues two clauses.

The rules, exactly (tokens before tens and units are joined):

* a marker is a number (digits or "one" ... "ten") or a letter "a" ... "h", then ")" (or inside
  "(...)"), or a digit or number word then "." / "," / ":" , or "number" / "item" / "point" then a
  number; a word (no number) follows it;
* the first marker of a list is 1 (or "a") and stands at the text's start or after ":", ";", ".",
  "!", "?" or a new line (a marker with ")" after "," too: "2,1. Give ..." is a cell); each later
  one counts on by one (2 after 1, "b" after "a") and may follow any word ("avoid row 2 2) search
  ...") but one that takes a number (a line, range or shape word, "to", "through", "and": "columns 1
  through 3. Stay clear" ends its range): a count that does not go on is no list.
  A digit in brackets, "(1) ...", keeps the rule it had: after a pause, whatever its number.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Protocol, TypeVar

from skypilot.instruction.lexicon import _REGION_WORDS, SHAPE_WORDS
from skypilot.instruction.lexicon_marks import PAUSES


class _Tok(Protocol):
    """What this stage reads of a token (``tokens.Token``, which imports this module)."""

    @property
    def text(self) -> str: ...
    @property
    def start(self) -> int: ...
    @property
    def end(self) -> int: ...
    @property
    def is_word(self) -> bool: ...
    @property
    def is_num(self) -> bool: ...


T = TypeVar("T", bound=_Tok)

_PAUSES = PAUSES
# a number right after these is the line's or the range's ("columns 1 through 3. Stay clear ..."), never a marker
_TAKES_A_NUMBER = _REGION_WORDS | SHAPE_WORDS | {"to", "through", "thru", "till", "until", "and", "or", "-", "from",
                                                  "between", "by", "x", "y", "at", "&", "plus", "cells", "number", "no"}
_WORD_NUMBERS = {w: i for i, w in enumerate("one two three four five six seven eight nine ten".split(), 1)}
_LETTERS = {c: i for i, c in enumerate("abcdefgh", 1)}
_LABELS = {"number", "item", "point"}
_AFTER_WORD_NUMBER = {",", ":", ")", "."}


def _value(t: _Tok, letters: bool) -> int:
    """The list number ``t`` says (a digit, a number word, or a letter when ``letters``), else 0."""
    if t.is_num and len(t.text) <= 2:
        return int(t.text)
    if letters:
        return _LETTERS.get(t.text, 0)
    return _WORD_NUMBERS.get(t.text, 0)


def _text(raw: list[T], i: int) -> str:
    return raw[i].text if 0 <= i < len(raw) else ""


def _starts_clause(raw: list[T], i: int) -> bool:
    """A word that is no number follows the marker ending before ``i``."""
    return i < len(raw) and raw[i].is_word and raw[i].text not in _WORD_NUMBERS


def _marker_at(raw: list[T], i: int) -> tuple[int, int, bool] | None:
    """A list marker starting at ``i``: (its end, its number, whether it is a letter), else None."""
    t = raw[i]
    if t.text in _LABELS and i + 1 < len(raw):
        n = _value(raw[i + 1], False)
        end = i + 2 + (_text(raw, i + 2) in (",", ":", "."))
        return (end, n, False) if n and _starts_clause(raw, end) else None
    if t.text == "(" and _text(raw, i + 2) == ")" and i + 1 < len(raw) and raw[i + 1].text in _LETTERS:
        return (i + 3, _LETTERS[raw[i + 1].text], True) if _starts_clause(raw, i + 3) else None
    letter = t.text in _LETTERS and _text(raw, i + 1) == ")"
    n = _value(t, letter)
    if not n or i + 1 >= len(raw):
        return None
    mark = raw[i + 1]
    if letter:
        ok = True
    elif t.is_num and mark.text == ")":  # "2) search ...": after a pause any number (the rule before lists counted)
        return (i + 2, n, False) if raw[i + 2:i + 3] and (raw[i + 2].is_word or raw[i + 2].text == "(") else None
    elif t.is_num:
        ok = mark.text == "." and mark.start == t.end and i + 2 < len(raw) and raw[i + 2].start > mark.end
    else:
        ok = mark.text in _AFTER_WORD_NUMBER
    return (i + 2, n, letter) if ok and _starts_clause(raw, i + 2) else None


def drop_enumerators(raw: list[T], make: Callable[[str, int, int], T]) -> list[T]:
    """``raw`` with each list marker (see the module's rules) made a pause "," (``make`` builds it)."""
    out: list[T] = []
    depth = 0  # open brackets: "(5,6) and" closes a cell
    expect: dict[bool, int] = {}  # the next number of a list under way, by letters / numbers
    i = 0
    while i < len(raw):
        t = raw[i]
        if (t.text in ("(", "[") and i + 3 < len(raw) and raw[i + 1].is_num and raw[i + 2].text in (")", "]")
                and raw[i + 3].is_word and (i == 0 or raw[i - 1].text in _PAUSES)):
            out.append(make(",", t.start, raw[i + 2].end))  # "Please: (1) avoid row 5, (2) search ...": a list's number
            i += 3
            continue
        found = _marker_at(raw, i) if depth <= 0 else None
        if found is not None:
            end, n, letter = found
            bracket = _text(raw, i + 1) == ")" or t.text == "("
            paused = i == 0 or raw[i - 1].text in (_PAUSES if bracket else _PAUSES - {","})
            first = paused and (n == 1 or (t.is_num and bracket))
            if first or (expect.get(letter) == n and _text(raw, i - 1) not in _TAKES_A_NUMBER):
                expect[letter] = n + 1
                out.append(make(",", t.start, raw[end - 1].end))
                i = end
                continue
        depth = max(0, depth + (t.text in ("(", "[")) - (t.text in (")", "]")))  # a stray ")" opens nothing
        out.append(t)
        i += 1
    return out


__all__ = ["drop_enumerators"]
