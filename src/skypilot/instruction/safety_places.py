"""The safety guard's own reading of words: tokens, sentences, clauses and explicit places.

Kept apart from the rule parser on purpose (:mod:`skypilot.instruction.safety_guard`): simple
rules that a person can check by eye, and conservative ones: a place is read only when nothing
beside it cuts, moves or qualifies it ("the north half of column 4", "above row 6", "row 3 from
the top" are not read, so nothing is demanded of them).
"""

from __future__ import annotations

import re
from dataclasses import dataclass

from skypilot import regions as R
from skypilot.instruction.safety_words import (  # noqa: F401 (the words are read from here too)
    _BEYOND,
    _CORNER,
    _CORNER_WORD,
    _CUT_AFTER,
    _CUT_BEFORE,
    _HALF_SIDE,
    _PLACE_NEXT,
    _PREP_CUTS,
    COPULA_FILL,
    KEEP,
    ORDER_LEAD,
    PARTICLE,
    TASK,
    VERB_START,
)

Cell = tuple[int, int]

# --- tokens ----------------------------------------------------------------------------------------
_TOKEN = re.compile(
    r"(?P<cell>[(\[]\s*(?P<cx>\d+)\s*[,;]\s*(?P<cy>\d+)\s*[)\]])"
    r"|(?P<dec>\d+[.,]\d+(?!\s*\)))|(?P<num>\d+)|(?P<word>[a-z]+(?:'[a-z]+)*)|(?P<punct>[^\sa-z\d])")
_NUMBER_WORDS = {w: i for i, w in enumerate(
    "zero one two three four five six seven eight nine ten eleven twelve thirteen fourteen fifteen "
    "sixteen seventeen eighteen nineteen twenty".split())} | {"nought": 0, "naught": 0}
_ROMAN = {"i": 1, "ii": 2, "iii": 3, "iv": 4}


@dataclass(frozen=True)
class Tok:
    kind: str  # word / num / cell / dec / punct
    text: str
    value: object = None


def tokens(text: str) -> list[Tok]:
    """Lower-cased tokens; a hyphen between letters is a space ("no-go" is "no go")."""
    text = re.sub(r"(?<=[a-z])-(?=[a-z])", " ", text.lower().replace("\u2019", "'"))
    out = []
    for m in _TOKEN.finditer(text):
        if m.group("cell"):
            out.append(Tok("cell", m.group(0), (int(m.group("cx")), int(m.group("cy")))))
        elif m.group("num"):
            out.append(Tok("num", m.group(0), int(m.group(0))))
        elif m.group("word"):
            w = m.group(0)
            out.append(Tok("num", w, _NUMBER_WORDS[w]) if w in _NUMBER_WORDS else Tok("word", w))
        else:
            out.append(Tok("dec" if m.group("dec") else "punct", m.group(0)))
    return _spoken_digits(out)


def _spoken_digits(toks: list[Tok]) -> list[Tok]:
    # "one five", "twenty one", "three 4": numbers said digit by digit or in parts are not read here
    out: list[Tok] = []
    for t in toks:
        prev = out[-1] if out else None
        if t.kind == "num" and prev is not None and prev.kind in ("num", "dec") and (
                not t.text.isdigit() or not prev.text.isdigit() or prev.kind == "dec"):
            out[-1] = Tok("dec", f"{prev.text} {t.text}")
        else:
            out.append(t)
    return out


# --- sentences and clauses -------------------------------------------------------------------------
_SENTENCE_END = {".", "!", "?", ";"}
_CLAUSE_WORDS = {"but", "then", "while", "whereas", "although", "though", "because", "since", "unless",
                 "however", "otherwise", "so", "instead", "meanwhile"}
# an exception anywhere in a sentence: the guard cannot tell what stays forbidden
EXCEPTION = re.compile(
    r"\b(?:except\w*|exclud\w*|apart|other than|save|besides|aside|minus|without|(?<=\w )(?<!the )(?<!a )(?<!please )(?<!must )(?<!to )(?<!then )(?<!and )bar|but (?:not|for|leave)|unless|"
    r"not including|leaving out|opposite|mirror\w*)\b")
# a numbering said, a correction or a lifting anywhere in the text: the guard demands nothing
TEXT_DOUBT = re.compile(
    r"\b(?:numbered|numbering|counting|counted|based|index\w*|i mean|make that|correction|actually|scratch|meant|"
    r"instead|wait|oops|undo|no longer|any ?more|lift\w*|cleared|reopen\w*|re open\w*|now open|allowed again)\b")
PLACE_WORDS = {"row", "rows", "column", "columns", "col", "cols", "quadrant", "quadrants", "cell", "cells", "and",
                "or", "the", "&", "both", "too", "as", "well", "square", "squares", "also", "plus"}


def sentences(toks: list[Tok]) -> list[list[Tok]]:
    return [s for s, _ in sentences_with_ends(toks)]


def sentences_with_ends(toks: list[Tok]) -> list[tuple[list[Tok], str]]:
    """The sentences, each with the mark that ends it ("" at the end of the text)."""
    out: list[tuple[list[Tok], str]] = []
    cur: list[Tok] = []
    for t in toks:
        if t.kind == "punct" and t.text in _SENTENCE_END:
            if cur:
                out.append((cur, t.text))
            cur = []
        else:
            cur.append(t)
    return [*out, (cur, "")] if cur else out


_BULLETS = {"-", "*", "\u2022", "\u2013", "\u2014", "\u00b7"}
_LETTER_MARKS = set("abcdefgh") | {"i", "ii", "iii", "iv", "v", "vi", "vii", "viii", "ix", "x"}


def list_marker(toks: list[Tok], i: int) -> int:
    """How many tokens a list marker at ``i`` takes ("b )", "( 2 )", "iii )"), or 0. Not after a
    word that takes a number or goes on a list ("columns 1 through 3)", "rows 2 and 3)"), nor
    after a number, so a place said before it keeps its last number."""
    k = i + 1 if toks[i].text == "(" else i
    if k + 1 >= len(toks) or toks[k + 1].text != ")":
        return 0
    t, prev = toks[k], toks[i - 1] if i else None
    if prev is not None and (prev.text in _RANGE | _JOIN | set(AXIS) or (t.kind == "num" and prev.kind != "word")):
        return 0
    mark = (t.kind == "num" and t.text.isdigit() and int(t.text) <= 20) or (t.kind == "word" and t.text in _LETTER_MARKS)
    nxt = toks[k + 2] if k + 2 < len(toks) else None
    return k + 2 - i if mark and (nxt is None or nxt.kind != "punct" or nxt.text in ("(", "-")) else 0


def _starts_clause(toks: list[Tok], i: int) -> bool:
    t = toks[i]
    if t.kind == "punct" and t.text in _BULLETS:
        return not (0 < i < len(toks) - 1 and toks[i - 1].kind == "num" and toks[i + 1].kind == "num")
    if t.kind != "word":
        return False
    if t.text in _CLAUSE_WORDS:
        return True
    nxt = toks[i + 1] if i + 1 < len(toks) else None
    if t.text in ("and", "or") and nxt is not None and nxt.text in ("you", "we", "i", "you'll", "we'll"):
        return True  # "the sheep can't get into column 9 and you must not enter it": a clause of its own subject
    if t.text in ("and", "or") and nxt is not None and nxt.text in _ASKING and i + 2 < len(toks):
        nxt = toks[i + 2]  # "skip row 2 and row 7 and just keep away from them"
    return t.text in ("and", "or") and nxt is not None and nxt.kind == "word" and nxt.text in VERB_START


_ASKING = {"just", "please", "also", "simply", "always", "kindly", "definitely", "absolutely", "strictly", "so"}


def _list_goes_on(before: list[Tok], body: list[Tok]) -> bool:
    # "columns 2, 4 and 7 is a no go", "(1, 1), (2, 2) are off limits": the list goes on after the comma
    if len(body) > 1 and body[0].text in ("and", "or"):
        body = body[1:]  # "rows 2, 5, and 7 may be overflown"
    return (before[-1].kind in ("num", "cell") and body[0].kind == before[-1].kind
            and not (len(body) > 1 and body[1].text in (")", ":", "."))  # "2) search ...": an item's number
            and (body[0].kind == "cell" or _bare_number_item(body, 0)))


def _other_line(before: list[Tok], body: list[Tok]) -> bool:
    """"column 10, row 3 is a no go": a line right after a line of the other axis, one comma between,
    names their crossing cell; kept in one clause so that the place reader sees both."""
    if len(before) < 2 or len(body) < 2 or before[-1].kind != "num" or body[1].kind != "num":
        return False
    k = len(before) - 1
    while k > 0 and (before[k].kind == "num" or before[k].text in _RANGE | _JOIN):
        k -= 1  # "columns 30 to 33, rows 8 to 12"
    a, b = AXIS.get(before[k].text), AXIS.get(body[0].text)
    return {a, b} == {"row", "column"}


def clauses(sentence: list[Tok]) -> list[list[Tok]]:
    """Split at clause words and dashes, and at commas unless what follows the comma is only
    places and list words (then it is the same list: "rows 2, 3 and 4")."""
    parts: list[list[Tok]] = [[]]
    skip = 0
    for i, t in enumerate(sentence):
        if skip:
            skip -= 1
        elif marker := list_marker(sentence, i):
            parts.append([Tok("punct", "|")])  # "a) column 0 no go b) row 11 quick pass": the marker ends a clause
            skip = marker - 1
        elif t.kind == "punct" and t.text == ",":
            parts.append([t])  # marks a comma part, merged back below when it is only a list
        elif _starts_clause(sentence, i):
            parts.append([Tok("punct", "|")] + ([] if t.text in _BULLETS else [t]))
        else:
            parts[-1].append(t)
    out: list[list[Tok]] = []
    for p in parts:
        body = p[1:] if p and p[0].kind == "punct" and p[0].text in (",", "|") else p
        comma = bool(p) and p[0].text == ","
        if comma and out and body and (all(t.kind in ("num", "cell") or t.text in PLACE_WORDS for t in body)
                                       or _other_line(out[-1], body) or _list_goes_on(out[-1], body)):
            out[-1].extend(p)
        elif body:
            out.append(body)
    return out


# --- places --------------------------------------------------------------------------------------
@dataclass(frozen=True)
class Place:
    text: str
    cells: frozenset[Cell]


@dataclass(frozen=True)
class Run:
    """Places joined as one list ("rows 2 and 4, and (3, 3)"); tokens start..end-1."""

    start: int
    end: int
    places: tuple[Place, ...]
    crossed: bool = False  # "column 3, row 8": a cell named by its two lines, not the two lines
    heads: int = 1  # line / quadrant words and cells said: "columns 2, 4 and 7" is one noun phrase


AXIS = {"row": "row", "rows": "row", "column": "column", "columns": "column", "col": "column", "cols": "column",
         "quadrant": "quadrant", "quadrants": "quadrant"}
_JOIN = {",", "and", "or", "&", "plus"}
_RANGE = {"to", "through", "thru", "-"}
def _axis_cells(axis: str, a: int, b: int, width: int, height: int) -> frozenset[Cell] | None:
    lo, hi = min(a, b), max(a, b)
    if axis == "row":
        return frozenset((x, y) for x in range(width) for y in range(lo, hi + 1)) if hi < height else None
    if axis == "column":
        return frozenset((x, y) for x in range(lo, hi + 1) for y in range(height)) if hi < width else None
    if 1 <= lo and hi <= 4 and lo == hi:
        try:
            return R.quadrant(lo, width, height).cells
        except R.RegionError:
            return None
    return None


def _quadrant_number(t: Tok) -> int | None:
    if t.kind == "num" and isinstance(t.value, int):
        return t.value
    return _ROMAN.get(t.text) if t.kind == "word" else None


def _read_run(toks: list[Tok], i: int, width: int, height: int) -> Run | None:
    """The run of places starting at token ``i`` (a line / quadrant word or a cell), or None."""
    places: list[Place] = []
    axis: str | None = None
    j = i
    crossed = False
    comma = False
    while j < len(toks):
        t = toks[j]
        if t.kind == "cell":
            got = _read_cells(toks, j, width, height)
            if got is None:
                return None
            place, j = got
            places.append(place)
            axis = None
        elif t.kind == "word" and t.text in AXIS:
            crossed = crossed or (comma and axis in ("row", "column") and AXIS[t.text] in ("row", "column")
                                  and AXIS[t.text] != axis)
            axis = AXIS[t.text]
            j += 1
            continue
        elif axis and (t.kind == "num" or (axis == "quadrant" and _quadrant_number(t) is not None)):
            got = _read_numbers(toks, j, axis, width, height)
            if got is None:
                return None
            place, j = got
            places.append(place)
        else:
            break
        if j < len(toks) and toks[j].text in _JOIN:
            k = j + 1
            while k < len(toks) and toks[k].text in _JOIN | {"the"}:
                k += 1
            if k < len(toks) and (toks[k].kind == "cell" or toks[k].text in AXIS or (
                    axis and toks[k].kind == "num" and _bare_number_item(toks, k))):
                comma = {x.text for x in toks[j:k]} <= {",", "the"}
                j = k
                continue
        break
    if not places:
        return None
    heads = sum(1 for t in toks[i:j] if t.kind == "cell" or t.text in AXIS)
    lines = {p.text.split()[0].rstrip("s") for p in places} & {"row", "column"}
    # "columns 5 to 7 and rows 8 to 9": ranges on both axes may name their block, not their union
    crossed = crossed or (len(lines) == 2 and any(" to " in p.text for p in places))
    return Run(i, j, tuple(places), crossed, heads)


_ITEM_NEXT = {"and", "or", "to", "through", "thru", ",", "&", "-", "is", "are", "inclusive", "too", "also", "please",
              "as", ":", "must", "should", "will", "but", "then", "so", "because", "since", "first", "again", "once",
              "twice", "fast", "now", "today", "both", "either", "have", "has", "need", "needs", "may", "can"}


def _bare_number_item(toks: list[Tok], k: int) -> bool:
    # "rows 2, 3 and 4" goes on; "rows 7 to 9, three pylons" does not (a count of things)
    nxt = toks[k + 1] if k + 1 < len(toks) else None
    return nxt is None or nxt.kind != "word" or nxt.text in _ITEM_NEXT or nxt.text.endswith("ly")  # "and 5 carefully"


def _read_numbers(toks: list[Tok], j: int, axis: str, width: int, height: int) -> tuple[Place, int] | None:
    a = _quadrant_number(toks[j]) if axis == "quadrant" else toks[j].value
    if not isinstance(a, int):
        return None
    b, k = a, j + 1
    if k + 1 < len(toks) and toks[k].text in _RANGE and toks[k + 1].kind == "num":
        b, k = toks[k + 1].value, k + 2  # type: ignore[assignment]
    elif k + 2 < len(toks) and toks[k].text in _RANGE and toks[k + 1].text in AXIS and toks[k + 2].kind == "num":
        b, k = toks[k + 2].value, k + 3  # type: ignore[assignment]
    assert isinstance(b, int)
    cells = _axis_cells(axis, a, b, width, height)
    if cells is None:
        return None
    return Place(f"{axis} {a}" if a == b else f"{axis}s {a} to {b}", cells), k


def _read_cells(toks: list[Tok], j: int, width: int, height: int) -> tuple[Place, int] | None:
    a = toks[j].value
    assert isinstance(a, tuple)
    k = j + 1
    b = a
    if k + 1 < len(toks) and toks[k].text in _RANGE and toks[k + 1].kind == "cell":
        b, k = toks[k + 1].value, k + 2  # type: ignore[assignment]
    assert isinstance(b, tuple)
    if not (R.in_field(a, width, height) and R.in_field(b, width, height)):
        return None
    (x0, y0), (x1, y1) = a, b
    cells = frozenset((x, y) for x in range(min(x0, x1), max(x0, x1) + 1) for y in range(min(y0, y1), max(y0, y1) + 1))
    return Place(toks[j].text if a == b else f"{toks[j].text} to {toks[k - 1].text}", cells), k


def runs(clause: list[Tok], width: int, height: int) -> list[tuple[Run, bool]]:
    """Every run of places in the clause, each with whether it is plain (no word beside it cuts,
    moves or qualifies it, and no line of the other axis is joined to it as a cell)."""
    out: list[tuple[Run, bool]] = []
    i = 0
    while i < len(clause):
        t = clause[i]
        run = _read_run(clause, i, width, height) if (t.kind == "cell" or t.text in AXIS) else _read_named(clause, i, width, height)
        if run is None:
            i += 1
            continue
        plain = not (_cut_before(clause, run) or run.crossed)
        plain = plain and not _cut_after(clause, run.end)
        if run.end < len(clause) and clause[run.end].text in _RANGE:
            plain = plain and (run.end + 1 >= len(clause) or clause[run.end + 1].kind not in ("num", "cell"))
        out.append((run, plain))
        i = run.end
    return _crossed(out)


def _read_named(toks: list[Tok], i: int, width: int, height: int) -> Run | None:
    """"the north half", "the south-west quadrant", "the top right quarter", "the NE quadrant"."""
    w = [t.text for t in toks[i:i + 3]] + ["", "", ""]
    if i and toks[i - 1].text in _HALF_SIDE | _CORNER_WORD:
        return None  # the second word of a pair read from its first
    if w[0] in _HALF_SIDE and w[1] == "half":
        return Run(i, i + 2, (Place(f"the {w[0]} half", R.half(_HALF_SIDE[w[0]], width, height).cells),))
    if i and toks[i - 1].text == "the" and w[0] in _HALF_SIDE and w[1] in ("row", "column"):
        return _edge_line(i, w[0], w[1], width, height)  # "the top row", "the west column"
    n, k = (_CORNER.get((w[0], w[1])), 2) if (w[0], w[1]) in _CORNER else (_CORNER_WORD.get(w[0]), 1)
    if n is not None and w[k] in ("quadrant", "quarter"):
        return Run(i, i + k + 1, (Place(f"quadrant {n}", R.quadrant(n, width, height).cells),))
    return _beyond(toks, i, width, height)


def _beyond(toks: list[Tok], i: int, width: int, height: int) -> Run | None:
    """"north of row 6" (rows 7 up), "west of column 3" (columns 0 to 2): the lines beyond the line
    named, the line itself excluded (the least any reading of it forbids). Not after a place it
    would cut ("column 3 north of row 6"), not with a second range or an end ("north of row 6 to
    row 8", "south of row 8 and north of row 2")."""
    w = [t.text for t in toks[i:i + 4]] + ["", "", "", ""]
    if w[0] in ("north", "south") and w[1] in ("east", "west") and w[2] == "of" and toks[i + 3:i + 4] \
            and toks[i + 3].kind == "cell":
        return _beyond_cell(toks, i, w[0], w[1], width, height)  # "north-east of (10, 10)": x > 10 and y > 10
    if w[0] not in _BEYOND or w[1] != "of" or AXIS.get(w[2]) != _BEYOND[w[0]][0] or toks[i + 3:i + 4] == [] \
            or toks[i + 3].kind != "num" or not isinstance(toks[i + 3].value, int):
        return None
    if i and (toks[i - 1].kind in ("num", "cell", "dec") or toks[i - 1].text in AXIS):
        return None
    if sum(1 for j in range(len(toks) - 1) if toks[j].text in _BEYOND and toks[j + 1].text == "of") > 1:
        return None
    if i + 4 < len(toks) and toks[i + 4].text in _RANGE | _JOIN | _CUT_AFTER | {"until", "till", "as", "inclusive"}:
        return None  # "south of row 2 in columns 0-3": the range is cut by what follows, not read
    axis, sign = _BEYOND[w[0]]
    n = toks[i + 3].value
    assert isinstance(n, int)
    side = height if axis == "row" else width
    lo, hi = (n + 1, side - 1) if sign > 0 else (0, n - 1)
    if not 0 <= n < side or lo > hi:
        return None
    cells = _axis_cells(axis, lo, hi, width, height)
    return None if cells is None else Run(i, i + 4, (Place(f"{w[0]} of {axis} {n}", cells),))


def _beyond_cell(toks: list[Tok], i: int, ns: str, ew: str, width: int, height: int) -> Run | None:
    if i and (toks[i - 1].kind in ("num", "cell", "dec") or toks[i - 1].text in AXIS):
        return None
    if i + 4 < len(toks) and toks[i + 4].text in _RANGE | _JOIN | _CUT_AFTER | {"until", "till", "as", "inclusive"}:
        return None
    value = toks[i + 3].value
    assert isinstance(value, tuple)
    x, y = value
    xs = range(x + 1, width) if ew == "east" else range(0, min(x, width))
    ys = range(y + 1, height) if ns == "north" else range(0, min(y, height))
    cells = frozenset((a, b) for a in xs for b in ys)
    return Run(i, i + 4, (Place(f"{ns}-{ew} of {toks[i + 3].text}", cells),)) if cells and R.in_field(value, width, height) else None


def _edge_line(i: int, said: str, axis: str, width: int, height: int) -> Run | None:
    """"the top row" (the north edge's row), "the left column": the line on that side, or None when
    the side is not of that axis ("the left row")."""
    side = _HALF_SIDE[said]
    cells = {("north", "row"): R.rows(height - 1, height - 1, width, height), ("south", "row"): R.rows(0, 0, width, height),
             ("west", "column"): R.columns(0, 0, width, height),
             ("east", "column"): R.columns(width - 1, width - 1, width, height)}.get((side, axis))
    return None if cells is None else Run(i, i + 2, (Place(f"the {said} {axis}", cells.cells),))


def _cut_after(clause: list[Tok], k: int) -> bool:
    if k >= len(clause) or clause[k].text not in _CUT_AFTER:
        return False
    nxt = clause[k + 1] if k + 1 < len(clause) else None
    if clause[k].text == "of" and [t.text for t in clause[k + 1:k + 3]] in (["the", "field"], ["the", "site"],
                                                                               ["the", "map"], ["the", "area"]):
        return _cut_after(clause, k + 3)  # "the north half of the field"
    if clause[k].text == "right" and nxt is not None and nxt.text == "now":
        return False  # "in quadrant III right now"
    if clause[k].text in _PREP_CUTS:  # "at noon" is a time; "at the east end", "in row 4" cut the place
        return nxt is None or nxt.kind in ("num", "cell") or nxt.text in _PLACE_NEXT
    return True


def _cut_before(clause: list[Tok], run: Run) -> bool:
    start = run.start - 1 if run.start and clause[run.start - 1].text == "the" else run.start
    if start != run.start:  # "the top half": the word before "the" says
        return _cut_before(clause, Run(start, run.end, run.places))
    before = clause[run.start - 1].text if run.start else ""
    if before == "of" and run.start >= 2 and clause[run.start - 2].text in PARTICLE | {
            "bounds", "free", "distance", "length", "whole", "all", "entirety"}:
        return False  # "out of row 3", "clear of (2, 2)", "the whole of column 5": the place itself
    if before in ("cell", "cells", "square", "squares"):
        return clause[run.start].kind != "cell"  # "the cell row 3, column 4" is one cell; "cells (2, 2)" are those
    return before in _CUT_BEFORE


def _crossed(found: list[tuple[Run, bool]]) -> list[tuple[Run, bool]]:
    # "row 3, column 4" / "row 3 column 4": a cell named by its two lines, not the two lines
    out = list(found)
    for n in range(len(out) - 1):
        (a, _), (b, _) = out[n], out[n + 1]
        kinds = {p.text.split()[0].rstrip("s") for p in a.places + b.places}
        if b.start - a.end <= 1 and {"row", "column"} <= kinds:
            out[n], out[n + 1] = (a, False), (b, False)
    return out
