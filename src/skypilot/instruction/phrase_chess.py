"""Chess notation, where the message states the board's convention: "a1 is the south-west cell",
"a1 bottom left", "a1 = south-west". Then files a, b, c ... are columns 0, 1, 2 ..., ranks 1, 2, 3
... are rows 0, 1, 2 ...: a square "d4" is cell (3, 3), "the e-file" / "the e file" column 4,
"the a- to d-files" columns 0 to 3, "the 8th rank" / "rank 8" row 7.

A square is a letter and a number written together ("d4", never "a 3 by 3 block"); a file is a
letter with "file(s)" after it. Only the chess convention (a1 in the south-west corner) is read;
with no convention stated, or another corner, nothing changes (the reader refuses, and the guard
reads letter-digit names only with a stated convention: ``safety_grid``). The convention's own
words are folded away (a note says so), and each mention is replaced by the words of its place."""

from __future__ import annotations

from skypilot.instruction.tokens import Token

_SW = [("south", "west"), ("bottom", "left"), ("lower", "left")]
_LINKS = {"is", "=", ":", "at", "in", "the", "being", "-", ","}
_CORNER_NOUNS = {"cell", "square", "corner"}
_ORDINAL = {"1st": 1, "2nd": 2, "3rd": 3, **{f"{n}th": n for n in range(4, 21)}}


def _joined(toks: list[Token], i: int) -> bool:
    """Tokens ``i`` and ``i + 1`` were written as one word ("d4")."""
    return i + 1 < len(toks) and toks[i].end == toks[i + 1].start


def _square(clean: str, toks: list[Token], i: int, width: int, height: int) -> tuple[int, int] | None:
    said = clean[toks[i].start:toks[i].end].lower()  # "c3" comes as "column 3" from the tokenizer
    if len(said) != 1 or not said.isalpha() or not _joined(toks, i) or not toks[i + 1].text.isdigit():
        return None
    x, y = ord(said) - ord("a"), int(toks[i + 1].text) - 1
    return (x, y) if 0 <= x < width and 0 <= y < height else None


def _convention(toks: list[Token]) -> tuple[int, int] | None:
    """The tokens of "a1 is the south-west cell" (start, end), or None."""
    for i in range(len(toks) - 2):
        if toks[i].text != "a" or not _joined(toks, i) or toks[i + 1].text != "1":
            continue
        k = i + 2
        while k < len(toks) and toks[k].text in _LINKS:
            k += 1
        if tuple(t.text for t in toks[k:k + 2]) in _SW:
            k += 2
            return i, k + (k < len(toks) and toks[k].text in _CORNER_NOUNS)
    return None


def fold_chess(clean: str, toks: list[Token], width: int, height: int) -> tuple[list[Token], list[str]]:
    """``toks`` with chess squares, files and ranks as cells, columns and rows (module docstring)."""
    conv = _convention(toks)
    if conv is None:
        return toks, []
    out: list[Token] = []
    notes = [f"'{clean[toks[conv[0]].start:toks[conv[1] - 1].end]}' read as the chess convention: "
             "file a is column 0, rank 1 is row 0"]
    i = 0
    while i < len(toks):
        if conv[0] <= i < conv[1]:
            i += 1
            continue
        got = _place(clean, toks, i, width, height)
        if got is None:
            out.append(toks[i])
            i += 1
            continue
        words, n = got
        span = (toks[i].start, toks[i + n - 1].end)
        notes.append(f"'{clean[span[0]:span[1]]}' read as '{' '.join(words)}'")
        out += [Token(w, *span) for w in words]
        i += n
    return out, notes


def _place(clean: str, toks: list[Token], i: int, width: int, height: int) -> tuple[list[str], int] | None:
    """The words of the square, file(s) or rank at ``i`` and how many tokens say it, or None."""
    w = [t.text for t in toks[i:i + 6] if t.text != "-"] + [""] * 6
    dashes = sum(1 for t in toks[i:i + 6] if t.text == "-")
    letter = len(w[0]) == 1 and w[0].isalpha() and ord(w[0]) - ord("a") < width
    if letter and w[1] == "to" and len(w[2]) == 1 and w[3] in ("file", "files"):
        return ["columns", str(ord(w[0]) - ord("a")), "to", str(ord(w[2]) - ord("a"))], 4 + dashes  # "a- to d-files"
    if letter and w[1] in ("file", "files") and (w[0] != "a" or (i and toks[i - 1].text == "the")):
        return ["column", str(ord(w[0]) - ord("a"))], 2 + (toks[i + 1].text == "-")  # "the e-file"
    cell = _square(clean, toks, i, width, height)
    if cell is not None:
        return ["(", str(cell[0]), ",", str(cell[1]), ")"], 2
    if w[0] in _ORDINAL and w[1] == "rank" and _ORDINAL[w[0]] <= height:
        return ["row", str(_ORDINAL[w[0]] - 1)], 2
    if w[0] == "rank" and w[1].isdigit() and 1 <= int(w[1]) <= height:
        return ["row", str(int(w[1]) - 1)], 2
    return None
