"""Numbers said digit by digit in region notations, folded into one number token before the
region reader sees them: the radio "column one five" (15), "x two-two, y one-seven" (22, 17),
"row two zero" (20), "columns one five through one nine" (15 to 19); and the radio repetition
"..., I say again one-five, ..." of words said just before, which adds nothing.

A run of digit words is one number only where one number is expected: after a singular line or
axis word ("row", "column", "x", "y"), joined by hyphens ("one-five"), or as the end of a range
whose start was such a number. After a plural ("rows one two") a run may be a list said without
commas, so it is folded only as a range's end ("rows one five to one nine"); a run followed by
"and" / "," and another number ("row one two and three") is left as it is (the reader then
refuses it), and so is a number that would lie off the field."""

from __future__ import annotations

from skypilot.instruction.tokens import Token

_DIGITS = {"zero": 0, "nought": 0, "naught": 0, "one": 1, "two": 2, "three": 3, "four": 4, "five": 5,
           "six": 6, "seven": 7, "eight": 8, "nine": 9, "niner": 9}
_ONE_NUMBER = {"row", "column", "col", "x", "y", "easting", "northing", "line", "lane"}
_MANY_NUMBERS = {"rows", "columns", "cols", "lines"}
_RANGE_WORDS = {"through", "thru", "to", "until", "till", "-"}
_LIST_WORDS = {"and", ",", "&", "or"}
_MAX_DIGITS = 3


def fold_spoken_numbers(clean: str, toks: list[Token], width: int, height: int) -> tuple[list[Token], list[str]]:
    """``toks`` with each run of digit words that says one number folded into a number token, and
    "I say again" + the words said just before it dropped; a note for each."""
    out: list[Token] = []
    notes: list[str] = []
    folded_last = -10  # index in ``out`` of the last folded number (a range's start)
    i = 0
    while i < len(toks):
        run = _digit_run(toks, i)
        if run >= 2 and _one_number(clean, toks, i, run, out, folded_last) and _value(toks, i, run) < max(width, height):
            out.append(Token(str(_value(toks, i, run)), toks[i].start, toks[i + run - 1].end))
            notes.append(f"'{clean[toks[i].start:toks[i + run - 1].end]}' read as {out[-1].text}, said digit by digit")
            folded_last = len(out) - 1
            i += run
            continue
        out.append(toks[i])
        i += 1
    kept: list[Token] = []
    i = 0
    while i < len(out):
        repeat = _repetition(out, i, kept)
        if repeat:
            notes.append(f"'{clean[out[i].start:out[i + repeat - 1].end]}' read as a repetition of the words before it")
            i += repeat
            continue
        kept.append(out[i])
        i += 1
    return kept, notes


def _digit_run(toks: list[Token], i: int) -> int:
    """How many digit words start at ``i`` (0 if more than :data:`_MAX_DIGITS`: a list, a phone number)."""
    n = 0
    while i + n < len(toks) and toks[i + n].text in _DIGITS:
        n += 1
    return n if n <= _MAX_DIGITS else 0


def _one_number(clean: str, toks: list[Token], i: int, run: int, out: list[Token], folded_last: int) -> bool:
    """Whether the digit words ``toks[i:i + run]`` say one number here (see the module's rule)."""
    after = toks[i + run].text if i + run < len(toks) else ""
    listed = after in _LIST_WORDS and i + run + 1 < len(toks) and (
        toks[i + run + 1].text in _DIGITS or toks[i + run + 1].is_num)
    if listed:
        return False  # "row one two and three": a list said without commas, or a number: never guessed
    before = out[-1].text if out else ""
    hyphened = all(clean[toks[k].end:toks[k + 1].start] == "-" for k in range(i, i + run - 1))
    if before in _ONE_NUMBER or hyphened:
        return True
    if before in _MANY_NUMBERS:
        return after in _RANGE_WORDS  # "columns one five through ...": a range's start
    return before in _RANGE_WORDS and folded_last == len(out) - 2  # "... through one nine": its end


def _value(toks: list[Token], i: int, run: int) -> int:
    return int("".join(str(_DIGITS[t.text]) for t in toks[i:i + run]))


def _repetition(toks: list[Token], i: int, out: list[Token]) -> int:
    """The length of "(I) say again" + words equal to the words right before it (after a comma
    there), at ``i``; 0 otherwise."""
    k = i + (i < len(toks) and toks[i].text == "i")
    if not (k + 1 < len(toks) and toks[k].text == "say" and toks[k + 1].text == "again"):
        return 0
    k += 2
    said = [t.text for t in out if t.text != ","][-4:]
    for n in range(len(said), 0, -1):
        if [t.text for t in toks[k:k + n]] == said[-n:]:
            return k + n - i
    return 0
