"""A reading the model made alone must account for what the text says, and say no manner it does not.

Where the rules refuse a text softly ("which row?"), ``rules_then_llm`` uses the built-in 135M model's
reading alone. Its wrong readings there were of a few general kinds (the per-reason study,
docs/instruction_reader.md session 21 (M1)): a number the text says left out ("Search row 5 and
column 19" read as row 5 alone, "E7 N3" read as the east edge), a manner the text does not say
("search it carefully" read as a skip), a manner it says dropped ("a thorough search" read as a
normal one), one line read as several ("the column by the pump at x = 6" as columns 5 to 7), a line
said by number read as a count ("column 8" as the 8 west columns), several lines as one ("the middle
columns" as column 1), a threshold no word of comparison says ("the row at y = 4" as y > 4), a line,
edge, half, corner or quadrant the text never says, by number, middle or side, or one on the axis
the text does not name ("the column by the pump" as the bottom row, "the row by the barn" as row 1). A
reading that does any of these is refused, naming what it missed: a refusal tells the operator
what was not understood and never flies, a wrong reading flies the wrong cells.

Each check compares the model's answer (its region-language line, :mod:`skypilot.instruction.reader_dsl`,
kept in the spec's notes by ``parse_with_reader``) with the text's own words, read here by the safety
guard's tokens (:mod:`skypilot.instruction.safety_text`) and the rules' cue lexicon: no rule reading
is involved. An avoid is never checked for a cue: an avoid the text did not ask for flies less, and
a prohibition the model reads alone is refused before it gets here (``reader_policy.FORBIDS``).
A reading from a server's model (JSON, no answer line) is not checked here.
"""

from __future__ import annotations

import re
from typing import Any

from skypilot.instruction.errors import InstructionError
from skypilot.instruction.lexicon import _LEX, VOCABULARY, Cat, It
from skypilot.instruction.reader_dsl import to_schema
from skypilot.instruction.safety_text import Tok, tokens
from skypilot.instruction.spelling import correct_word
from skypilot.mission import MissionSpec

ANSWER_NOTE = "reader answer: "  # parse_with_reader's note
# a number followed by one of these measures something else than a place ("4 metres deep", "at 10 am")
_UNITS = {"m", "metre", "metres", "meter", "meters", "km", "ft", "feet", "foot", "minute", "minutes", "mins", "min",
          "hour", "hours", "hrs", "second", "seconds", "am", "pm", "times", "percent", "degrees", "knots", "mph",
          "kph", "days", "day", "weeks", "years", "year", "people", "persons", "kids", "children", "dogs", "o'clock"}
_ORDINALS = {"first": 1, "second": 2, "third": 3, "fourth": 4, "fifth": 5, "sixth": 6, "seventh": 7, "eighth": 8,
             "ninth": 9, "tenth": 10}
_TENS = {"twenty": 20, "thirty": 30, "forty": 40, "fifty": 50}
_SPOKEN = {w: i for i, w in enumerate("zero one two three four five six seven eight nine".split())} | {"niner": 9}
# the kinds whose manner the text must say, by the lexicon's cue categories ("skip" also by an exception)
_KIND_CUES = {"focus": {Cat.FOCUS}, "rapid": {Cat.RAPID, Cat.TRANSIT}, "skip": {Cat.SKIP}}
_EXCEPTION_WORDS = {"except", "excepting", "but", "apart", "other", "besides", "excluding", "exclude", "minus"}
_LINE_NOUNS = {"rows": ({"row"}, {"rows", "lines"}), "columns": ({"column", "col"}, {"columns", "cols"})}
_RANGE_WORDS = {"to", "through", "thru", "till", "until", "-"}


def model_answer(spec: MissionSpec) -> str | None:
    """The built-in reader's answer line for ``spec`` (None: not a built-in reader's reading)."""
    for note in spec.notes:
        if note.startswith(ANSWER_NOTE):
            return note[len(ANSWER_NOTE):]
    return None


def _dec_values(text: str) -> set[int]:
    # "one five" (15), "three-zero" (30), "twenty one" (21): a number said in parts
    parts = [int(p) if p.isdigit() else _SPOKEN.get(p, _TENS.get(p)) for p in re.split(r"[\s.,]+", text)]
    vals = [v for v in parts if v is not None]
    out = set(vals)
    if vals and all(v < 10 for v in vals):
        out.add(int("".join(map(str, vals))))
    if len(vals) == 2 and vals[0] % 10 == 0 and vals[1] < 10:
        out.add(sum(vals))
    return out


def said_numbers(toks: list[Tok]) -> set[int]:
    """Every number the text says: digits, number words, ordinals, cells, a grid name's digits."""
    out: set[int] = set()
    for t in toks:
        if t.kind == "num":
            out.add(int(t.value))  # type: ignore[call-overload]
        elif t.kind == "cell":
            out.update(t.value)  # type: ignore[arg-type]
        elif t.kind == "grid":
            out.add(int(re.sub(r"\D", "", t.text)))
        elif t.kind == "dec":
            out |= _dec_values(t.text)
        elif t.text in _ORDINALS or t.text in _TENS:
            out.add(_ORDINALS.get(t.text) or _TENS[t.text])
    return out


def _region(item: dict[str, Any]) -> tuple[str, Any]:
    (key, v), = item["region"].items()
    if key == "except":
        (key, v), = v.items()
    return key, v


def _edge_lines(side: str, n: int, width: int, height: int) -> tuple[str, range]:
    size = height if side in ("north", "south") else width
    return ("rows" if side in ("north", "south") else "columns"), (range(n) if side in ("south", "west")
                                                                  else range(size - n, size))


def lines_read(items: list[dict[str, Any]], width: int, height: int) -> dict[str, set[int]]:
    """The rows and the columns the answer reads as lines: its row / column spans, edges and thresholds."""
    out: dict[str, set[int]] = {"rows": set(), "columns": set()}
    for item in items:
        key, v = _region(item)
        if key in ("rows", "columns"):
            out[key].update(range(min(v), max(v) + 1))
        elif key == "edge":
            axis, lines = _edge_lines(v[0], v[1], width, height)
            out[axis].update(lines)
        elif key == "beyond":
            axis, size = ("columns", width) if v[0][0] == "x" else ("rows", height)
            n, op = v[1], v[0][1:]
            out[axis].update(range(n + (op == ">"), size) if op.startswith(">") else range(0, n + (op == "<=")))
    return out


def _used(items: list[dict[str, Any]], width: int, height: int) -> set[int]:
    """The numbers an answer uses: its lines' and cells' coordinates, counts and quadrant numbers."""
    lines = lines_read(items, width, height)
    out: set[int] = lines["rows"] | lines["columns"]
    for item in items:
        key, v = _region(item)
        if key == "quadrant":
            out.add(v)
        elif key == "rect":
            out.update(range(min(v[0][0], v[1][0]), max(v[0][0], v[1][0]) + 1))
            out.update(range(min(v[0][1], v[1][1]), max(v[0][1], v[1][1]) + 1))
        elif key == "cells":
            out.update(n for c in v for n in c)
        elif key in ("edge", "corner"):
            out.add(v[1])  # its count ("the last 3 rows")
            if key == "corner":
                out.update({*range(v[1]), *range(width - v[1], width), *range(height - v[1], height)})
        elif key == "beyond":
            out.add(v[1])
    return out


def unused_numbers(text: str, answer: str, width: int, height: int) -> list[str]:
    """The numbers the text says that the answer does not use; not a unit's ("4 metres"), not the
    field's size ("this 12 by 8 field"), not "one" (a pronoun as often: "the north one")."""
    items = to_schema(answer)["directives"]
    used = _used(items, width, height)
    toks = tokens(text)
    out: list[str] = []
    for i, t in enumerate(toks):
        nxt = toks[i + 1].text if i + 1 < len(toks) else ""
        prev = toks[i - 1].text if i else ""
        if t.kind == "num":
            if nxt in _UNITS or t.text == "one" or (int(t.value) in (width, height) and "by" in (nxt, prev)):  # type: ignore[call-overload]
                continue
            if int(t.value) not in used:  # type: ignore[call-overload]
                out.append(t.text)
        elif t.kind == "cell":
            if not _holds_cell(items, t.value):  # type: ignore[arg-type]
                out.append(t.text)
        elif t.kind == "grid" and int(re.sub(r"\D", "", t.text)) not in used:
            out.append(t.text)
    return list(dict.fromkeys(out))


def _holds_cell(items: list[dict[str, Any]], cell: tuple[int, int]) -> bool:
    """Whether some item of the answer reads the cell the text names by its coordinates as part of an area
    (its cells, a box, a corner block; a quadrant, half, the centre or the field, taken as holding it), not
    as lines: "cell (2, 6)" read as rows 2 to 6 uses its numbers, not the cell."""
    x, y = cell
    for item in items:
        key, v = _region(item)
        if key in ("centre", "quadrant", "half", "all", "corner"):
            return True
        if key == "cells" and [x, y] in v:
            return True
        if key == "rect" and min(v[0][0], v[1][0]) <= x <= max(v[0][0], v[1][0]) and \
                min(v[0][1], v[1][1]) <= y <= max(v[0][1], v[1][1]):
            return True
    return False


def unsaid_cells(text: str, answer: str) -> list[int]:
    """The coordinates of the answer's cells that the text never says (a cell is said, not derived)."""
    said = said_numbers(tokens(text))
    items = to_schema(answer)["directives"]
    return sorted({n for item in items if _region(item)[0] == "cells" for c in _region(item)[1] for n in c} - said)


def cue_kinds(text: str) -> set[object]:
    """The lexicon's cue categories said in ``text`` (longest phrase first; a misspelt word as the rules
    correct it), with ``It.EXCEPT`` where an exception is said."""
    words = [t.text for t in tokens(text) if t.kind == "word"]
    words = [w if w in VOCABULARY else (correct_word(w) or w) for w in words]
    found: set[object] = set()
    i = 0
    while i < len(words):
        for size in range(min(6, len(words) - i), 0, -1):
            entry = _LEX.get(tuple(words[i:i + size]))
            if entry is not None and entry[0] in (It.CUE, It.EXCEPT):
                found.add(entry[1] if entry[0] == It.CUE else It.EXCEPT)
                i += size
                break
        else:
            if words[i] in _EXCEPTION_WORDS:
                found.add(It.EXCEPT)
            i += 1
    return found


def uncued_kinds(text: str, answer: str) -> list[str]:
    """The answer's focus / rapid / skip kinds that no word of the text asks for."""
    cues = cue_kinds(text)
    kinds = {d["kind"] for d in to_schema(answer)["directives"]}
    return [k for k, cats in _KIND_CUES.items() if k in kinds and not cues & cats
            and not (k == "skip" and It.EXCEPT in cues)]


def unread_manners(text: str, answer: str) -> list[str]:
    """The manners the text says (careful, quick, skip) that the answer has no directive of; an avoid
    reads a skip cue too ("left alone" beside a hazard is an avoid: model_binding)."""
    cues = cue_kinds(text)
    kinds = {d["kind"] for d in to_schema(answer)["directives"]}
    if "avoid" in kinds:
        kinds.add("skip")
    return [k for k, cats in _KIND_CUES.items() if cues & cats and k not in kinds]


def wide_lines(text: str, answer: str) -> list[str]:
    """The answer's spans of several rows (columns) where the text names no rows (columns), only a
    row (column), and says neither "A to B" nor each end after its noun ("row 5 to row 6")."""
    toks = tokens(text)
    words = {t.text for t in toks}
    out = []
    for item in to_schema(answer)["directives"]:
        key, v = _region(item)
        if key not in _LINE_NOUNS or v[0] == v[1] or words & _LINE_NOUNS[key][1]:
            continue
        after_noun = {toks[i + 1].value for i in range(len(toks) - 1)
                      if toks[i].text in _LINE_NOUNS[key][0] and toks[i + 1].kind == "num"}
        ranged = any(toks[i].value == v[0] and toks[i + 1].text in _RANGE_WORDS and toks[i + 2].value == v[1]
                     for i in range(len(toks) - 2) if toks[i].kind == toks[i + 2].kind == "num")
        if not ranged and not {v[0], v[1]} <= after_noun:
            out.append(f"{key} {v[0]} to {v[1]}")
    return out


def unread_lines(text: str, answer: str, width: int, height: int) -> list[str]:
    """The lines the text names by number ("column 8", "rows 3 to 5") that the answer reads as no line of
    that axis: as a count ("column 8" read as the 8 west columns, "edge west 8") or not at all."""
    toks = tokens(text)
    lines = lines_read(to_schema(answer)["directives"], width, height)
    out = []
    for i in range(len(toks) - 1):
        axis = next((a for a, (one, many) in _LINE_NOUNS.items() if toks[i].text in one | many), None)
        if axis is None:
            continue
        k = i + 1
        while k < len(toks) and (toks[k].kind == "num" or toks[k].text in _RANGE_WORDS | {",", "and", "&"}):
            if toks[k].kind == "num" and int(toks[k].value) not in lines[axis]:  # type: ignore[call-overload]
                out.append(f"{toks[i].text} {toks[k].text}")
            k += 1
    return out


def narrow_lines(text: str, answer: str, width: int, height: int) -> list[str]:
    """An axis the text names only in the plural ("the middle columns") read as one line of it."""
    words = {t.text for t in tokens(text)}
    lines = lines_read(to_schema(answer)["directives"], width, height)
    return [axis for axis, (one, many) in _LINE_NOUNS.items()
            if words & many and not words & one and len(lines[axis]) == 1]


# a threshold ("y> 4") is said with a word of comparison: "north of y = 6", "x 5 and up", "below row 3"
_COMPARE = {">", "<", "above", "below", "over", "under", "beyond", "past", "onwards", "onward", "upwards", "downwards",
            "more", "less", "greater", "higher", "lower", "least", "most", "than", "up", "upward", "after", "before"}
_COMPASS = {"north", "south", "east", "west", "left", "right"}


def unsaid_thresholds(text: str, answer: str) -> list[str]:
    """The answer's thresholds ("y> 4") where the text says no word of comparison (nor "north of")."""
    toks = tokens(text)
    said = any(t.text in _COMPARE for t in toks) or any(
        toks[i].text in _COMPASS and toks[i + 1].text == "of" for i in range(len(toks) - 1))
    items = to_schema(answer)["directives"]
    return [] if said else [f"{v[0]} {v[1]}" for key, v in map(_region, items) if key == "beyond"]


# the words that say a side of the field; a corner says two ("north-east", "top right"), a compound both ("northeast")
_SIDE_WORDS = {
    "north": {"north", "northern", "northernmost", "top", "topmost", "upper", "uppermost", "n", "ne", "nw"},
    "south": {"south", "southern", "southernmost", "bottom", "bottommost", "lower", "lowest", "s", "se", "sw"},
    "east": {"east", "eastern", "easternmost", "right", "rightmost", "righthand", "e", "ne", "se"},
    "west": {"west", "western", "westernmost", "left", "leftmost", "lefthand", "w", "nw", "sw"},
}
_SIDE_WORDS["north"] |= {"northeast", "northwest"}
_SIDE_WORDS["south"] |= {"southeast", "southwest"}
_SIDE_WORDS["east"] |= {"northeast", "southeast"}
_SIDE_WORDS["west"] |= {"northwest", "southwest"}
_CORNER_SIDES = {"ne": ("north", "east"), "nw": ("north", "west"), "se": ("south", "east"), "sw": ("south", "west")}
_QUADRANT_CORNERS = {1: "ne", 2: "nw", 3: "sw", 4: "se"}
_ROMAN = {1: "i", 2: "ii", 3: "iii", 4: "iv"}
_MIDDLE = {"middle", "centre", "center", "central", "mid", "midfield", "halfway"}
# the words that name an axis's lines: a column's are said by "column" or "x", a row's by "row" or "y"
_AXIS_WORDS = {"rows": {"row", "rows", "lines", "y"}, "columns": {"column", "col", "columns", "cols", "x"}}
_DETERMINERS = {"the", "that", "this", "which", "each", "every", "any", "no", "a", "another"}


def _line_axes(key: str, v: Any) -> str | None:
    """The axis whose lines an answer's item reads: a span's, an edge's, a threshold's."""
    if key in ("rows", "columns"):
        return key
    if key == "edge":
        return "rows" if v[0] in ("north", "south") else "columns"
    if key == "beyond":
        return "columns" if v[0][0] == "x" else "rows"
    return None


def _said_lines(toks: list[Tok], size: int) -> set[int]:
    """The line numbers a text says for an axis of ``size`` lines: its numbers (not "one" after a
    determiner: "the one by the barn"), an ordinal counted from either end ("the second row from the top")."""
    out = said_numbers([t for i, t in enumerate(toks)
                        if not (t.text == "one" and i and toks[i - 1].text in _DETERMINERS)])
    for i, t in enumerate(toks):
        nxt = toks[i + 1].text if i + 1 < len(toks) else ""
        n = _ORDINALS.get(t.text) or (int(t.value) if t.kind == "num" and nxt in ("st", "nd", "rd", "th")  # type: ignore[call-overload]
                                      else None)
        if n:
            out |= {n - 1, size - n}
        if t.text in ("last", "final"):
            out.add(size - 1)
    return out


def _said_words(toks: list[Tok]) -> set[str]:
    """The text's words, a misspelt one also as the rules correct it ("nothern"), and a side's name for a
    word that starts with it ("souther", "westerly", "northwards")."""
    words = {t.text for t in toks if t.kind == "word"}
    words |= {c for w in words if w not in VOCABULARY and (c := correct_word(w))}
    return words | {side for w in words for side in _SIDE_WORDS if w.startswith(side)}


def _end_said(end: int, axis: str, size: int, said: set[int], words: set[str]) -> bool:
    """Whether a line the answer reads is one the text says: by number, as its middle, or as the line
    (or a count of lines) at a side the text names."""
    low, high = ("south", "north") if axis == "rows" else ("west", "east")
    middle = set(range(size // 2 - 1, size // 2 + 1 + size % 2))
    counts = {n - 1 for n in said} | {size - n for n in said}
    return (end in said or (end in middle and bool(words & _MIDDLE))
            or (bool(words & _SIDE_WORDS[low]) and (end == 0 or end in counts))
            or (bool(words & _SIDE_WORDS[high]) and (end == size - 1 or end in counts)))


def unsaid_lines(text: str, answer: str, width: int, height: int) -> list[str]:
    """The answer's rows, columns, edges, corners and halves the text does not say: a line whose number
    it never says (nor its middle, nor a side it names), a line of the axis the text does not name
    ("the column by the pump" read as the bottom row), an edge, corner or half whose side it never says."""
    toks = tokens(text)
    words = _said_words(toks)
    out = []
    for item in to_schema(answer)["directives"]:
        key, v = _region(item)
        axis = _line_axes(key, v)
        if axis is not None:
            other = "columns" if axis == "rows" else "rows"
            if words & _AXIS_WORDS[other] and not words & _AXIS_WORDS[axis]:
                out.append(f"{axis} where the text names {other}")
            size = height if axis == "rows" else width
            said = _said_lines(toks, size)
            ends = ({min(v), max(v)} if key == axis else {v[1]} if key == "beyond" else set())
            out += [f"{axis[:-1]} {n}" for n in sorted(ends) if not _end_said(n, axis, size, said, words)]
        elif key == "rect":  # a box's sides are lines too: "the row by the pond" read as the box (1, 1)-(2, 2)
            for axis, i, size in (("columns", 0, width), ("rows", 1, height)):
                said = _said_lines(toks, size)
                out += [f"{axis[:-1]} {n}" for n in sorted({v[0][i], v[1][i]})
                        if not _end_said(n, axis, size, said, words)]
        out += _unsaid_sides(key, v, words, said_numbers(toks))
    return list(dict.fromkeys(out))


def _unsaid_sides(key: str, v: Any, words: set[str], said: set[int]) -> list[str]:
    """An edge, half, corner or quadrant whose side the text never says ("the column nearest the gate"
    read as the top row); a quadrant said by its number or numeral needs no side; an edge's count of
    lines above one is a number the text says ("the top 3 rows")."""
    if key == "quadrant":
        if v in said or _ROMAN[v] in words:
            return []
        key, v = "quadrant", _QUADRANT_CORNERS[v]
    sides = [v[0]] if key == "edge" else [v] if key == "half" else list(_CORNER_SIDES[v]) if key == "quadrant" \
        else list(_CORNER_SIDES[v[0]]) if key == "corner" else []
    out = [f"the {side} {key}" for side in sides if not words & _SIDE_WORDS[side]]
    if key in ("edge", "corner") and v[1] > 1 and v[1] not in said:
        out.append(f"{v[1]} lines of the {key}")
    return out


def check_model_reading(spec: MissionSpec) -> MissionSpec:
    """``spec``, a reading the built-in model made alone, if it accounts for the text (above); else an
    InstructionError saying what it missed. A spec with no answer line is returned unchecked."""
    answer = model_answer(spec)
    if answer is None or answer.strip() == "none":
        return spec
    text = spec.text
    problems = [
        *(f"uses no '{n}' the text says" for n in unused_numbers(text, answer, spec.width, spec.height)),
        *(f"reads coordinate {n}, which the text does not say" for n in unsaid_cells(text, answer)),
        *(f"reads a {k} that no word of the text asks for" for k in uncued_kinds(text, answer)),
        *(f"drops the text's {k} manner" for k in unread_manners(text, answer)),
        *(f"reads {s} where the text names one line" for s in wide_lines(text, answer)),
        *(f"reads no line '{s}' the text names" for s in unread_lines(text, answer, spec.width, spec.height)),
        *(f"reads one of the {a} the text names" for a in narrow_lines(text, answer, spec.width, spec.height)),
        *(f"reads a threshold '{s}' the text does not say" for s in unsaid_thresholds(text, answer)),
        *(f"reads {s}, which the text does not say" for s in unsaid_lines(text, answer, spec.width, spec.height)),
    ]
    if problems:
        raise InstructionError(f"the model's reading ({answer}) " + "; ".join(problems[:3])
                               + "; rephrase with the place's number, e.g. 'search row 3 carefully'")
    return spec


__all__ = ["ANSWER_NOTE", "check_model_reading", "cue_kinds", "lines_read", "model_answer", "narrow_lines", "said_numbers",
           "uncued_kinds", "unread_lines", "unread_manners", "unsaid_cells", "unsaid_lines", "unsaid_thresholds", "unused_numbers",
           "wide_lines"]
