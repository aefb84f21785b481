"""Coordinates said by their axes' names in words (stage 3, before the asides): "X-ray four, Yankee six"
(the phonetic alphabet, as the guard reads it: ``safety_places``) is "x four, y six"; "x equals three, y
equals eleven" is "x = three, y = eleven". The region reader reads those as the cell.

Before, "Yankee six" was a call sign (``asides``: a radio word before a number) and "X-ray" two words we
do not read, so "Obstruction at X-ray four, Yankee six. Remain well clear." was refused ("avoid what?");
"x equals four" was read nowhere but in ranges ("from y equals 12 to ..."). The phonetic words are folded
only as a pair, each before a number, in one sentence: "Sierra Two", "Yankee Two to base" alone stay
call signs."""

from __future__ import annotations

from skypilot.instruction.lexicon_marks import SENTENCE_ENDS
from skypilot.instruction.region_words import _num
from skypilot.instruction.tokens import Token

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
    return out, notes
