"""Coordinates said as conditions, as the safety guard reads them: "x > 6", "y <= 2", "x ≥ 7",
"3 < x < 6", "x in [2, 4]", "y ∈ (0, 3]", "y between 3 and 4": the lines whose coordinate meets it.

Read by :func:`skypilot.instruction.safety_places.read_xy` after the axis word (its tokens: ``>``,
``<``, ``=``, ``≥``, ``≤``, ``∈`` are punctuation; "[2, 4]" comes as one cell token whose brackets
say which ends are in). A bound before the axis ("3 < x") is read with it. Nothing else is guessed:
a condition the guard does not know is not read.
"""

from __future__ import annotations

from skypilot.instruction.safety_text import Tok

_GT, _LT = {">", "\u2265"}, {"<", "\u2264"}
_INCLUSIVE = {"\u2265", "\u2264"}


def _op(toks: list[Tok], j: int) -> tuple[str, bool, int] | None:
    """The comparison at ``j``: ('>' or '<', inclusive?, the token after), or None."""
    if j >= len(toks) or toks[j].text not in _GT | _LT:
        return None
    sign = ">" if toks[j].text in _GT else "<"
    if j + 1 < len(toks) and toks[j + 1].text == "=":
        return sign, True, j + 2
    return sign, toks[j].text in _INCLUSIVE, j + 1


def _int(toks: list[Tok], j: int) -> int | None:
    v = toks[j].value if j < len(toks) and toks[j].kind == "num" else None
    return v if isinstance(v, int) else None


def lower_before(toks: list[Tok], i: int) -> tuple[int, int] | None:
    """"3 < x" / "3 <= x" before the axis word at ``i``: (the least coordinate, the bound's token)."""
    if i >= 2 and toks[i - 1].text in _LT and (n := _int(toks, i - 2)) is not None:
        return (n if toks[i - 1].text in _INCLUSIVE else n + 1), i - 2
    if i >= 3 and toks[i - 1].text == "=" and toks[i - 2].text == "<" and (n := _int(toks, i - 3)) is not None:
        return n, i - 3
    return None


def condition(toks: list[Tok], j: int, side: int) -> tuple[int, int, int] | None:
    """The condition after the axis word, from token ``j``: (low, high, the token after), clipped to
    the field's ``side``; None when there is none or it holds nowhere on the field."""
    got: tuple[int, int, int] | None = None
    op = _op(toks, j)
    if op is not None and (n := _int(toks, op[2])) is not None:
        sign, inclusive, k = op
        lo, hi = ((n if inclusive else n + 1), side - 1) if sign == ">" else (0, (n if inclusive else n - 1))
        got = (lo, hi, k + 1)
    elif j < len(toks) and toks[j].text in ("in", "\u2208") and j + 1 < len(toks) and toks[j + 1].kind == "cell":
        ends = toks[j + 1].value
        assert isinstance(ends, tuple)
        text = toks[j + 1].text
        got = (ends[0] if text[0] == "[" else ends[0] + 1, ends[1] if text[-1] == "]" else ends[1] - 1, j + 2)
    elif j < len(toks) and toks[j].text == "between" and (a := _int(toks, j + 1)) is not None and j + 3 < len(toks) \
            and toks[j + 2].text == "and" and (b := _int(toks, j + 3)) is not None:
        got = (min(a, b), max(a, b), j + 4)
    if got is None:
        return None
    lo, hi, k = max(0, got[0]), min(side - 1, got[1]), got[2]
    return (lo, hi, k) if lo <= hi else None


__all__ = ["condition", "lower_before"]
