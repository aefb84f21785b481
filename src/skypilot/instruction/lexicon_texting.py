"""Stage 3c: a compass side said by its first letter, as texted ("pls avoid e half", "the w edge 3 cols").

One letter of the compass (n, s, e, w) right before a side word (half, edge, side, end, border,
boundary, third, quarter, strip, part) is that side: the reader had "avoid what?" for it. Only there: a
letter before a number or a line word ("e 5, n 3" are coordinates; "row 9 n row 8" is texted "and") is left
alone, and so is a letter joined to the word before it by an apostrophe ("it' s half"; the tokenizer
drops a plain "'s").
"""

from __future__ import annotations

from skypilot.instruction.tokens import Token

_LETTERS = {"n": "north", "s": "south", "e": "east", "w": "west"}
_SIDE_WORDS = {"half", "halves", "edge", "side", "end", "border", "boundary", "third", "quarter", "strip", "part"}
_APOSTROPHES = ("'", "\u2019")


def fold_compass_letters(clean: str, toks: list[Token]) -> tuple[list[Token], list[str]]:
    """The tokens with each texted compass letter before a side word spelt out, and a note for each."""
    out: list[Token] = []
    notes: list[str] = []
    for i, t in enumerate(toks):
        nxt = toks[i + 1].text if i + 1 < len(toks) else ""
        before = clean[max(t.start - 2, 0):t.start]
        if t.text in _LETTERS and nxt in _SIDE_WORDS and t.end - t.start == 1 and not any(
                a in before for a in _APOSTROPHES):
            out.append(Token(_LETTERS[t.text], t.start, t.end))
            notes.append(f"read '{clean[t.start:t.end]} {nxt}' as '{_LETTERS[t.text]} {nxt}'")
        else:
            out.append(t)
    return out, notes
