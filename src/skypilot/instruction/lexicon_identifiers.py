"""Stage 3: a name glued of letters, digits and letters ("an H2S alarm", "the H2O tank", "NH3 store"): one word
of a thing, folded before lexing.

The tokenizer cuts such a name at each change of letters and digits ("h", "2", "s"), so its digit stood alone
beside the place, an unread number beside a prohibition: "H2S leak at (5, 5), keep clear." was refused. Only a
run glued with no space and with letters after its digits that no digit follows: never a cell by its letters
("E7", "B3", "AA12": letters then digits), nor one by its axis letters ("x3y9", "E2N3": digits after the
letters), nor an ordinal ("3rd") or a measure ("20m": no letters before the digits)."""

from __future__ import annotations

from skypilot.instruction.tokens import Token


def fold_identifiers(clean: str, toks: list[Token]) -> tuple[list[Token], list[str]]:
    """The tokens with each glued letters-digits-letters name (module docstring) as one word, and a note for each."""
    out: list[Token] = []
    notes: list[str] = []
    i = 0
    while i < len(toks):
        end = _name_end(toks, i)
        if end:
            name = clean[toks[i].start:toks[end - 1].end]
            out.append(Token(name.lower(), toks[i].start, toks[end - 1].end))
            notes.append(f"'{name}' read as a name, not a place")
            i = end
            continue
        out.append(toks[i])
        i += 1
    return out, notes


def _glued(a: Token, b: Token) -> bool:
    return a.end == b.start


def _name_end(toks: list[Token], i: int) -> int:
    """End of the glued name starting at ``i``, or 0."""
    if i + 2 >= len(toks) or not toks[i].text.isalpha() or not toks[i + 1].is_num or not toks[i + 2].text.isalpha():
        return 0
    if not (_glued(toks[i], toks[i + 1]) and _glued(toks[i + 1], toks[i + 2])):
        return 0
    if i > 0 and _glued(toks[i - 1], toks[i]):
        return 0  # part of a longer run: left as it was
    if i + 3 < len(toks) and _glued(toks[i + 2], toks[i + 3]):
        return 0  # "x3y9", "E2N3": a cell by its axis letters; "h2s2": no name we can tell
    return i + 3
