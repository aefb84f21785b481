"""The safety guard's own reading of text: tokens, sentences and clauses.

Kept apart from the rule parser on purpose (:mod:`skypilot.instruction.safety_guard`): simple
rules that a person can check by eye. The places in a clause are read by
:mod:`skypilot.instruction.safety_places`.
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from itertools import accumulate

from skypilot.instruction.safety_words import _JOIN, _RANGE, AXIS, VERB_START, X_WORDS, Y_WORDS

# --- tokens ----------------------------------------------------------------------------------------
_TOKEN = re.compile(
    r"(?P<cell>[(\[]\s*(?P<cx>\d+)\s*[,;]\s*(?P<cy>\d+)\s*[)\]])"
    r"|(?P<grid>(?<![a-z'\d])[a-pr-wz]-?\d{1,2}(?![a-z\d]))"  # "b2", "B-7": a letter-digit cell name (safety_grid)
    r"|(?P<dec>\d+[.,]\d+(?!\s*\)))|(?P<num>\d+)|(?P<word>[a-z]+(?:'[a-z]+)*)|(?P<punct>[^\sa-z\d])")
_NUMBER_WORDS = {w: i for i, w in enumerate(
    "zero one two three four five six seven eight nine ten eleven twelve thirteen fourteen fifteen "
    "sixteen seventeen eighteen nineteen twenty".split())} | {"nought": 0, "naught": 0, "niner": 9}


@dataclass(frozen=True)
class Tok:
    kind: str  # word / num / cell / dec / grid / punct
    text: str
    value: object = None


# a cell said by its axis letters, each glued to its number, side by side ("E7 N2", "N6 E2", "E4/N5", "E9,N0"): the
# cell (easting, northing), as the reader folds it (region_axis_names.fold_axis_letters, R1 s21). Read as the cell,
# the guard demands it; as a letter-digit name it could not check it and refused every such avoid (R2 s21).
_EASTING_NORTHING = re.compile(r"(?<![\w'])e(\d{1,2})\s*[,/]?\s*n(\d{1,2})(?![\w])")
_NORTHING_EASTING = re.compile(r"(?<![\w'])n(\d{1,2})\s*[,/]?\s*e(\d{1,2})(?![\w])")


def _axis_letter_cells(text: str) -> str:
    """``text`` (lower-cased) with each easting-northing pair written as its cell; none where the message states
    a letter-digit convention (safety_grid: "a1 is the south-west cell"), which names such cells its own way."""
    if re.search(r"(?<![\w'])[a-pr-wz]-?\d{1,2}\s+(?:is|=|means|marks|being)\b", text):
        return text
    text = _EASTING_NORTHING.sub(lambda m: f"({m.group(1)}, {m.group(2)})", text)
    return _NORTHING_EASTING.sub(lambda m: f"({m.group(2)}, {m.group(1)})", text)


def tokens(text: str) -> list[Tok]:
    """Lower-cased tokens; a hyphen between letters is a space ("no-go" is "no go"), "4..6" is "4 to 6"."""
    text = re.sub(r"(?<=[a-z])-(?=[a-z])", " ", text.lower().replace("\u2019", "'"))
    text = _axis_letter_cells(text)
    text = re.sub(r"(?<=\d)\s*\.\.\.?\s*(?=\d)", " to ", text)  # "x=4..6": a range, not two full stops
    out = []
    for m in _TOKEN.finditer(text):
        if m.group("cell"):
            out.append(Tok("cell", m.group(0), (int(m.group("cx")), int(m.group("cy")))))
        elif m.group("grid"):
            out.append(Tok("grid", m.group(0).replace("-", "")))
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
# a numbering said, a correction or a lifting anywhere in the text: the guard demands nothing ("being cleared",
# "not (yet) cleared" say the hazard is still there: no lifting)
TEXT_DOUBT = re.compile(
    r"\b(?:numbered|numbering|counting|counted|based|index\w*|"
    r"instead|undo|no longer|any ?more|lift\w*|(?<!being )(?<!not )(?<!yet )(?<!never )cleared(?! yet)|reopen\w*|re open\w*|now open|allowed again"
    r")\b")
# a correction takes back what was said just before it, never the whole text: the guard demands nothing in its
# sentence, in the sentence before where it opens its sentence ("Avoid row 5. Sorry, I mean row 6."), and in the
# sentence after where no place follows it in its own ("Stay out of row 2. Wait. Row 8."). Every other sentence is
# guarded as always (R2 s21: one correction word anywhere made the guard demand nothing of the whole text).
CORRECTION = re.compile(r"\b(?:i mean|make that|correction|actually|scratch|meant|wait|oops|no\s?,?\s?sorry|sorry\s?,?\s?no\b|"
                        r"hang on|hold on)\b")
_PLACE_KINDS = ("num", "cell", "grid", "dec")
PLACE_WORDS = {"row", "rows", "column", "columns", "col", "cols", "quadrant", "quadrants", "cell", "cells", "and",
                "or", "the", "&", "both", "too", "as", "well", "square", "squares", "also", "plus"}


def corrected_sentences(sents: list[list[Tok]]) -> set[int]:
    """The sentences a correction may take a place back from (:data:`CORRECTION`), by index."""
    out: set[int] = set()
    for m, sent in enumerate(sents):
        words = [t.text.lower() for t in sent]
        joined = " ".join(words)
        found = CORRECTION.search(joined)
        if found is None:
            continue
        # the token the correction starts at, by each token's own span in the joined text: a token may hold
        # spaces ("(1, 1)"), so counting spaces put ``at`` past the place said after the correction and exempted
        # the next sentence ("Keep off (1, 1), (2, 2), (3, 3) and (4, 4), wait, (5, 5). Avoid row 8."; V1-16)
        ends = list(accumulate(len(w) + 1 for w in words))  # where each token's span ends (with its space)
        at = next(k for k, end in enumerate(ends) if end > found.start())
        out.add(m)
        if not any(t.kind in _PLACE_KINDS for t in sent[:at]):
            out.add(m - 1)  # "Sorry, I mean row 6.": of the sentence before
        if not any(t.kind in _PLACE_KINDS for t in sent[at:]):
            out.add(m + 1)  # "Wait." then "Row 8."
    return out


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
    if t.kind == "punct" and t.text == ":":  # "The pylon at (5, 5): keep the drone off it": an order after it
        return i + 1 < len(toks) and toks[i + 1].kind == "word" and toks[i + 1].text in VERB_START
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


def _xy_goes_on(before: list[Tok], body: list[Tok]) -> bool:
    """"X-ray four, Yankee six", "x 5-7, y 5-7": the other coordinate after a comma stays in the clause."""
    if not body or body[0].text not in X_WORDS | Y_WORDS or before[-1].kind != "num":
        return False
    other = Y_WORDS if body[0].text in X_WORDS else X_WORDS
    return any(t.text in other for t in before[-6:])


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
            parts.append([Tok("punct", "|")] + ([] if t.text in _BULLETS or t.text == ":" else [t]))
        else:
            parts[-1].append(t)
    out: list[list[Tok]] = []
    for p in parts:
        body = p[1:] if p and p[0].kind == "punct" and p[0].text in (",", "|") else p
        comma = bool(p) and p[0].text == ","
        if comma and out and body and (all(t.kind in ("num", "cell") or t.text in PLACE_WORDS for t in body)
                                       or _other_line(out[-1], body) or _list_goes_on(out[-1], body)
                                       or _xy_goes_on(out[-1], body)):
            out[-1].extend(p)
        elif body:
            out.append(body)
    return out



_ITEM_NEXT = {"and", "or", "to", "through", "thru", ",", "&", "-", "is", "are", "inclusive", "too", "also", "please",
              "as", ":", "must", "should", "will", "but", "then", "so", "because", "since", "first", "again", "once",
              "twice", "fast", "now", "today", "both", "either", "have", "has", "need", "needs", "may", "can"}


def _bare_number_item(toks: list[Tok], k: int) -> bool:
    # "rows 2, 3 and 4" goes on; "rows 7 to 9, three pylons" does not (a count of things)
    nxt = toks[k + 1] if k + 1 < len(toks) else None
    return nxt is None or nxt.kind != "word" or nxt.text in _ITEM_NEXT or nxt.text.endswith("ly")  # "and 5 carefully"
