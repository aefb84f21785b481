"""Stage 4c: tokens -> items (regions, cues, connectives), with the keep-away / keep-inside
cues and margins read where they stand."""

from __future__ import annotations

from skypilot.instruction.asides import ASIDE_MARK, NOTE_MARK
from skypilot.instruction.clause_facts import event_fact, negated_effort, negated_fact
from skypilot.instruction.clause_manner import manner_phrase
from skypilot.instruction.errors import InstructionError
from skypilot.instruction.lexicon import _FILLER, _LEX, _REGION_WORDS, SHAPE_WORDS, VOCABULARY, Cat, It
from skypilot.instruction.lexicon_marks import SENTENCE_ENDS
from skypilot.instruction.phrase_clauses import clause_form
from skypilot.instruction.phrase_extent import extent_of_field
from skypilot.instruction.phrase_others import others_do
from skypilot.instruction.phrase_spoken import no_place, spoken_form
from skypilot.instruction.phrase_under import state_under
from skypilot.instruction.regions import Item, Special, _num, _RegionReader
from skypilot.instruction.tokens import Token
from skypilot.regions import RegionError

_SEPARATORS = SENTENCE_ENDS
_ENDS = _SEPARATORS | {","}
_CONFIGURED_WORDS = {("no", "fly", "zone"), ("no", "fly", "zones"), ("no", "fly", "area"),
                     ("no", "fly", "areas"), ("geofence",), ("geo", "fence"), ("restricted", "area"),
                     ("restricted", "areas"), ("restricted", "zone"), ("restricted", "zones"),
                     ("no", "go", "zone"), ("no", "go", "zones")}


def _lex(toks: list[Token], width: int, height: int, text: str = "") -> list[Item]:
    reader = _RegionReader(toks, width, height)
    items: list[Item] = []
    i, n = 0, len(toks)
    while i < n:
        t = toks[i].text
        if t == "?" and _avoid_cue_at(toks, i + 1):
            i += 1  # "the southern half? no-go": the question names what the prohibition is about
            continue
        if t in (ASIDE_MARK, NOTE_MARK):  # "a thirty metre mast", "until 1400", "(the highway)" (asides.fold_asides)
            items.append(Item(It.ASIDE, t, i, i + 1))
            i += 1
            continue
        if t in _SEPARATORS:
            items.append(Item(It.SEP, t, i, i + 1))
            i += 1
            continue
        if t == ",":
            items.append(Item(It.CONN, ",", i, i + 1))
            i += 1
            continue
        if t in (":", '"', "'", "(", ")", "-", "[", "]", "=") and not reader.cell(i):
            i += 1  # punctuation with no meaning of its own
            continue
        _check_named_zone(toks, i)
        # "the no-fly zone" with nothing after it names the configured zones
        configured = None
        if t in ("the", "any", "all", "our", "configured", "existing", "known"):
            for p in sorted(_CONFIGURED_WORDS, key=len, reverse=True):
                if tuple(x.text for x in toks[i + 1:i + 1 + len(p)]) == p:
                    after = toks[i + 1 + len(p)].text if i + 1 + len(p) < n else ""
                    if after not in ("at", "in", "on", ":", "(", "[", "covering", "around", "from", "between"):
                        configured = (Special.CONFIGURED, i + 1 + len(p))
                    break
        unplaced = (no_place(toks, i, items) or _noun_modifier(toks, i, items) or others_do(toks, i, items)
                    or state_under(toks, i, items) or extent_of_field(toks, i, items))
        if unplaced:  # "at anything that buzzes", "the boundary stones", "are under a closure order": no place
            i = unplaced
            continue
        try:
            found = configured or reader.read(i)
        except RegionError as exc:
            shown = text[toks[i].start:toks[min(i + 6, n) - 1].end] if text else _span(toks, i, min(i + 6, n))
            raise InstructionError(f"{exc} (in '{shown}')") from None
        if found is not None and toks[i].is_num and len(items) >= 2 and items[-1].value == "," and (
            items[-2].kind is It.UNKNOWN and str(items[-2].value).isdigit()
        ):
            found = None  # "3, 4, 5": the pair after a stray number is a guess, not a cell
        if found is not None:
            region, j = found
            items.append(Item(It.REGION, region, i, j))
            if region is Special.REST and j < n and toks[j].text == "standard":
                items.append(Item(It.CUE, Cat.SEARCH, j, j + 1))  # "everything else standard": covered as usual
                j += 1
            i = j
            continue
        special = _special_items(toks, i, reader, items)
        if special:
            i = special
            continue
        # longest phrase in the lexicon
        for L in range(min(7, n - i), 0, -1):
            key = tuple(x.text for x in toks[i:i + L])
            if key in _LEX:
                kind, value, verb = _LEX[key]
                items.append(Item(kind, value, i, i + L, verb=verb))
                i += L
                break
        else:
            if t not in _FILLER:
                items.append(Item(It.UNKNOWN, t, i, i + 1))
            i += 1
    return items


def _special_items(toks: list[Token], i: int, reader: _RegionReader, items: list[Item]) -> int:
    """The items of a form read before the phrase table at ``i`` (a factor, a margin, a keep cue,
    "next to", a spoken form, a split verb), appended; where to go on, or 0."""
    factor = _factor(toks, i) or _counted_pronoun(toks, i)
    if factor is not None:
        items.append(factor)
        return factor.end
    special = _margin_items(toks, i)
    if special is not None:
        items.extend(special[0])
        return special[1]
    keep = _keep_cue(toks, i, reader)
    if keep is not None:
        items.append(keep)
        return keep.end
    if toks[i].text == "next" and i + 1 < len(toks) and toks[i + 1].text == "to":
        items.append(Item(It.UNKNOWN, "next to", i, i + 2))  # a place beside another, not "then"
        return i + 2
    if _next_as_adjective(toks, i):
        items.append(Item(It.UNKNOWN, "next " + toks[i + 1 + (toks[i + 1].text == "-")].text, i, i + 1))
        return i + 1  # "the farm next door", "the next-door garden": no order ("then") that splits the sentence
    spoken = (manner_phrase(toks, i, items) or negated_fact(toks, i, items) or event_fact(toks, i, items)
              or negated_effort(toks, i, items) or clause_form(toks, i, items) or spoken_form(toks, i, items))
    if spoken:  # "the owner said no.", "no need to sweep it", "everything bar X" (phrase_spoken)
        return spoken
    split = _split_verb(toks, i)
    if split:  # "concentrate solely on X": the verb "concentrate on", and "only"
        items.extend(split)
        return i + 3
    return 0


def _next_as_adjective(toks: list[Token], i: int) -> bool:
    """"next" at ``i`` before a noun we do not know ("next door", "next-door", "next week"): an
    adjective, never the order word "then" (it split "row 3 belongs to the farm next door, avoid it"
    before its pronoun). Before a verb, a place, a comma or a word of the lexicon it stays an order."""
    if toks[i].text != "next":
        return False
    k = i + 1 + (i + 1 < len(toks) and toks[i + 1].text == "-")
    w = toks[k].text if k < len(toks) else ""
    return w.isalpha() and w not in VOCABULARY and w not in SHAPE_WORDS and _num(toks[k]) is None


def _margin_items(toks: list[Token], i: int) -> tuple[list[Item], int] | None:
    """A margin at ``i`` ("with a margin of one cell": an avoid cue that grows the place), or
    the "around" a margin later says the size of: (items, next index), or None."""
    n = len(toks)
    if toks[i].text in _AROUND and any(_margin_after(toks, k) for k in range(i + 1, min(i + 12, n)) if toks[k].text == "by"):
        return [], i + 1  # "the area around (4, 4) by one cell": the margin says how far around
    margin = _margin_after(toks, i)
    if margin is not None:
        return [Item(It.CUE, Cat.AVOID, i, margin[0], margin=margin[1])], margin[0]
    return None


_BORDER_NOUNS = {"boundary", "border", "perimeter"}


def _noun_modifier(toks: list[Token], i: int, items: list[Item]) -> int:
    """End of "[the] boundary / border / perimeter" + a noun we do not know ("the boundary pegs",
    "the perimeter fence") at ``i``, its words appended unread; or 0: the border word names the
    thing, not the field's border."""
    k = i + (toks[i].text in ("the", "a", "its", "their", "our", "this", "that"))
    if k + 1 >= len(toks) or toks[k].text not in _BORDER_NOUNS:
        return 0
    noun = toks[k + 1].text  # a word we do not know, or one only inside a phrase ("stone" of "no stone unturned")
    if not noun.isalpha() or noun in _FILLER or (noun,) in _LEX or noun in _REGION_WORDS or noun in SHAPE_WORDS:
        return 0
    items.extend(Item(It.UNKNOWN, toks[j].text, j, j + 1) for j in (k, k + 1))
    return k + 2


# nouns a counted pronoun counts ("those three rows", "both cells"); rows / columns by lines
_COUNTED = {"rows": "row", "columns": "column", "cells": "cell", "squares": "cell", "quadrants": "region",
            "corners": "region", "blocks": "region", "areas": "region", "zones": "region", "spots": "region",
            "places": "region", "patches": "region", "strips": "region", "sections": "region"}


_PLACE_PREPOSITIONS = {"on", "in", "at", "of", "along", "to", "from", "near", "by", "nearest", "closest", "next",
                       "beside", "around", "east", "west", "north", "south", "left", "right", "either", "each"}


def _counted_pronoun(toks: list[Token], i: int) -> Item | None:
    """"those three rows", "these 2 cells", "all four quadrants", "both columns": a pronoun for
    the places said before, with the count it claims (value ``("count", n, unit)``, checked
    against them in ``phrases.check_counts``), or None."""
    if toks[i].text not in ("those", "these", "the", "all", "both") or i + 1 >= len(toks):
        return None
    both = toks[i].text == "both"
    count = 2 if both else _num(toks[i + 1])
    k = i + 1 if both else i + 2
    if count is not None and toks[i].text in ("those", "these") and (k >= len(toks) or toks[k].text in _ENDS):
        return Item(It.PRONOUN, ("count", count, "region"), i, k)  # "keep off those two": the places said before
    if count is None or k >= len(toks) or toks[k].text not in _COUNTED:
        return None
    after = toks[k + 1].text if k + 1 < len(toks) else ""
    if after in _REGION_WORDS or after in SHAPE_WORDS or after in _PLACE_PREPOSITIONS:
        return None  # "both corners on the right", "the two rows at the top": a place described, no pronoun
    return Item(It.PRONOUN, ("count", count, _COUNTED[toks[k].text]), i, k + 1)


_ZONE_NOUNS = {"zone", "sector", "sectors", "zones", "plot", "paddock", "lot", "parcel", "grid", "square", "box"}


def _check_named_zone(toks: list[Token], i: int) -> None:
    """"Avoid zone 4", "search sector 2": a zone named by a number on some other map is not a
    place on this grid; refuse saying so (the generic "could not understand" said nothing)."""
    if toks[i].text not in _ZONE_NOUNS or i + 1 >= len(toks) or not (
            toks[i + 1].is_num or len(toks[i + 1].text) == 1 and toks[i + 1].text.isalpha() and toks[i + 1].text not in "axy"):
        return
    nxt = toks[i + 2] if i + 2 < len(toks) else None
    pair = nxt is not None and (nxt.is_num or nxt.text in ("x", "by") or (
        nxt.text == "," and i + 3 < len(toks) and toks[i + 3].is_num))
    if pair or i > 0 and toks[i - 1].text in ("a", "each", "per"):
        return  # "square 3, 4" is a cell; "a 5 by 5 square" a size
    raise InstructionError(f"'{_span(toks, i, i + 2)}' is not a place on this grid (a zone of another map?); "
                           "name it by rows, columns, a quadrant or cells, e.g. 'avoid rows 5 to 9'")


def _split_verb(toks: list[Token], i: int) -> list[Item]:
    """A two-word verb with "only" inside it ("focus only on", "concentrate solely on"): its
    cue and the only, or []."""
    if i + 2 >= len(toks) or _LEX.get((toks[i + 1].text,), (None,))[0] is not It.ONLY:
        return []
    if tuple(x.text for x in toks[i:i + 3]) in _LEX:
        return []  # "fly only over X" is a phrase of its own (stay inside X)
    entry = _LEX.get((toks[i].text, toks[i + 2].text))
    if entry is None or entry[0] is not It.CUE:
        return []
    return [Item(It.CUE, entry[1], i, i + 3, verb=entry[2]), Item(It.ONLY, True, i + 1, i + 2)]


def _factor(toks: list[Token], i: int) -> Item | None:
    """A focus factor at ``i``: "factor 3", "at factor of 3", "3 times denser", "3x"."""
    n = len(toks)
    if toks[i].text == "factor":
        k = i + 1 + (i + 1 < n and toks[i + 1].text == "of")
        f = _num(toks[k]) if k < n else None
        return Item(It.FACTOR, f, i, k + 1) if f is not None else None
    if toks[i].is_num and i + 1 < n and toks[i + 1].text in ("x", "times") and (
        i + 2 >= n or toks[i + 2].text in ("denser", "finer", "density", "dense", "more", ",", ".")
    ):
        k = i + 2 + (i + 2 < n and toks[i + 2].text in ("denser", "finer", "density", "dense"))
        return Item(It.FACTOR, _num(toks[i]), i, k)
    return None


def _avoid_cue_at(toks: list[Token], i: int) -> bool:
    """An avoid cue ("no-go", "off limits", "keep out") starts at token ``i``."""
    if i < len(toks) and _keep_away(toks, i)[0]:
        return True
    return any(_LEX.get(tuple(x.text for x in toks[i:i + L]), (None, None))[:2] == (It.CUE, Cat.AVOID)
               for L in range(1, min(7, len(toks) - i) + 1))


_TASK_CUES = {Cat.SEARCH, Cat.FOCUS, Cat.RAPID, Cat.MOVE, Cat.TRANSIT}
_KEEP_VERBS = {"keep", "stay", "steer", "remain", "hold", "keeping", "staying", "steering", "remaining"}
_KEEP_OBJECTS = {"the", "drone", "uav", "aircraft", "copter", "it", "well", "far", "right", "yourself", "safely",
                 "always", "completely", "entirely", "a", "good", "safe", "bit", "us", "everything", "clear", "your",
                 "our", "large", "wide", "big", "berth", "bird", "quadcopter", "craft"}  # "keep your bird well clear"
_KEEP_PARTICLES = {"off", "away", "clear", "out", "distance", "buffer", "margin", "gap"}  # "keep your distance from"
_MARGIN_UNITS = {"cell", "cells", "square", "squares"}
_BARE_PARTICLES = {"away", "clear", "off"}  # a count said straight before one of these is a margin in cells
_LENGTH_UNITS = {"m", "metre", "metres", "meter", "meters", "ft", "foot", "feet", "yard", "yards", "yd", "yds", "km"}


_VAGUE_COUNTS = {"couple", "few", "several", "handful"}


def _refuse_odd_margin(toks: list[Token], i: int, k: int) -> None:
    """A margin said as a fraction ("keep 2.5 away") or vaguely ("keep a couple away") is refused: read as
    the whole count before the point, or skipped, it left the hazard's cell alone avoided (V1-B, session 22);
    rounding a vague word up would be a guess. ("2.5 m": the "5 m" is taken as an aside before.)"""
    def text(m: int) -> str:
        return toks[m].text if m < len(toks) else ""
    after = _KEEP_PARTICLES | _MARGIN_UNITS | _LENGTH_UNITS
    fraction = text(k).isdigit() and text(k + 1) in (".", ",") and (text(k + 2).isdigit() or text(k + 2) == ASIDE_MARK)
    if fraction and text(k + 3) in after or text(k) in _VAGUE_COUNTS and text(k + 1) in after | {"of"}:
        raise InstructionError(f"'{_span(toks, i, min(k + 4, len(toks)))}': a margin said as a fraction or "
                               "vaguely is not read; say a whole number of cells, e.g. 'keep 3 cells away'")


def _keep_away(toks: list[Token], i: int) -> tuple[int, int]:
    """End of a "keep / stay ... off / away / clear / out [of / from]" prohibition starting at
    ``i`` (with up to four words between, "keep the drone well clear of"), or 0; and the margin
    it names ("stay at least 2 cells away from": 2; else 0)."""
    if toks[i].text not in _KEEP_VERBS:
        return 0, 0
    if i + 1 < len(toks) and toks[i + 1].text == "of" and toks[i].text in ("stay", "keep"):
        return i + 2, 0  # "stay of row 1": "off" with a letter dropped ("stay out of" is read before)
    k, margin = i + 1, 0
    while k < len(toks) and k - i <= 7 and toks[k].text not in _KEEP_PARTICLES:
        _refuse_odd_margin(toks, i, k)
        n = _num(toks[k])
        if n is not None and k + 1 < len(toks) and toks[k + 1].text in _MARGIN_UNITS:
            margin, k = n, k + 2  # "at least one cell", "two squares"
        elif n is not None and k + 1 < len(toks) and toks[k + 1].text in _BARE_PARTICLES:
            # "keep 2 away", "stay two clear": the field is counted in cells, and a bare count read as cells is
            # never smaller than one in metres would be; dropped, the hazard's cell alone was avoided (V1-9)
            margin, k = n, k + 1
        elif n is not None and k + 1 < len(toks) and toks[k + 1].text in _LENGTH_UNITS:
            # "keep 20 m away from (5, 5)": how many cells that is depends on the cell size, never guessed
            raise InstructionError(f"'{_span(toks, i, min(k + 4, len(toks)))}': a distance in "
                                   f"{toks[k + 1].text} is not read (the field is counted in cells); say it in "
                                   "cells, e.g. 'stay 2 cells away from (5, 5)'")
        elif toks[k].text in _KEEP_OBJECTS or toks[k].text in ("at", "least", "minimum", "more", "than"):
            k += 1
        else:
            break
    if k >= len(toks) or toks[k].text not in _KEEP_PARTICLES:
        if k - 1 > i and toks[k - 1].text == "clear":  # "stay well clear" with "clear" read as an object
            k -= 1
        else:
            return 0, 0
    particle = toks[k].text
    k += 1
    n = _num(toks[k + 1]) if particle in ("distance", "buffer", "margin", "gap") and k + 1 < len(toks) and toks[k].text == "of" else None
    if n is not None:  # "keep a distance of 2 cells (from X)"
        margin, k = n, k + 2 + (k + 2 < len(toks) and toks[k + 2].text in _MARGIN_UNITS)
    if k < len(toks) and toks[k].text in ("of", "from", "around", "round", "to"):
        k += 1  # "keep a two-cell buffer around (5, 5)"
    return k, margin


_MARGIN_NOUNS = {"margin", "buffer", "border", "ring", "cushion"}
_AROUND = {"around", "round", "surrounding", "about"}
# a cell's neighbours, diagonals included (for an avoid the larger reading is the safe one)
_NEIGHBOUR_NOUNS = {"cells", "cell", "squares", "square", "neighbours", "neighbors"}
# "beside", "adjoining", "abutting" say touching as "next to" does: the 8 around (for an avoid the larger reading)
_TOUCHING = {"next", "touching", "adjacent", "bordering", "neighbouring", "neighboring", "beside", "besides",
             "adjoining", "abutting"}
# Cells said by a word that gives no count or no side ("the cells by it", "the cells on each side", "near it"):
# which cells is not said, and reading the place alone would fly them, so the text is refused
_UNCLEAR_BY = {"by", "near", "on", "either", "each", "alongside", "flanking", "nearby", "close", "at", "along"}


def _diagonals_after(toks: list[Token], e: int) -> int:
    """Past ", diagonals included" / "including (the) diagonals" / "diagonals too" after the
    neighbours of a cell (they are in the margin already)."""
    w = [x.text for x in toks[e:e + 4]] + [""] * 4
    k = 1 if w[0] == "," else 0
    if w[k] in ("including", "incl") and w[k + 1] in ("diagonals", "diagonal", "diagonally"):
        return e + k + 2
    if w[k] == "including" and w[k + 1] == "the" and w[k + 2] in ("diagonals", "diagonal"):
        return e + k + 3
    if w[k] in ("diagonals", "diagonal", "diagonally") and w[k + 1] in ("included", "too", "also"):
        return e + k + 2
    return e


def _margin_after(toks: list[Token], i: int) -> tuple[int, int] | None:
    """A margin said after a place: "with a margin of one cell", "with a 2-cell buffer", "plus
    one cell around it", "and the cells around it" (1), "(the area around X) by one cell":
    (end, cells), or None."""
    w = [x.text for x in toks[i:i + 8]] + [""] * 8
    at = 0
    if w[0] in ("with", "plus", "and", "or", "including") and w[1] in ("a", "an", "the", "its", "every", "each", "all", "any"):
        at = 2
    elif w[0] in ("with", "plus", "and", "or", "including"):
        at = 1
    n = _num(toks[i + at]) if at and i + at < len(toks) else None
    if at and n is not None and w[at + 1] in _MARGIN_UNITS and w[at + 2] in _MARGIN_NOUNS:
        return i + at + 3, n  # "with a 2 cell buffer"
    if at and n is not None and w[at + 1] in _MARGIN_UNITS and w[at + 2] in _AROUND and w[at + 3] in ("it", "them", "that"):
        return i + at + 4, n  # "plus one cell around it"
    if at and w[at] in _MARGIN_NOUNS and w[at + 1] == "of":
        n = _num(toks[i + at + 2]) if i + at + 2 < len(toks) else None
        if n is not None:
            return i + at + 3 + (w[at + 3] in _MARGIN_UNITS), n  # "with a margin of one (cell)"
    if at and w[at] in _NEIGHBOUR_NOUNS | {"everything", "anything"} and w[at + 1] in _AROUND | _TOUCHING and (
        w[at + 2] in ("it", "them", "that", "to")
    ):
        # "and the cells around it", "and every cell touching it", "and all cells adjacent to it"
        return _diagonals_after(toks, i + at + 3 + (w[at + 2] == "to" and w[at + 3] in ("it", "them"))), 1
    if at and w[at] in _TOUCHING | {"surrounding"} and w[at + 1] in _NEIGHBOUR_NOUNS:
        return _diagonals_after(toks, i + at + 2), 1  # "and the neighbouring cells", "and every adjacent cell"
    if at and w[at] in ("cells", "squares", "neighbours", "neighbors") and w[at + 1] in _UNCLEAR_BY:
        raise InstructionError(f"which {w[at]} {w[at + 1]} {w[at + 2]}? say e.g. '(3, 4) and the 8 cells around it' "
                               "or '(3, 4) and one cell around it'")
    if w[0] == "give" and w[1] in ("it", "them", "that", "this") and w[2] in ("a", "an"):
        n = _num(toks[i + 3]) if i + 3 < len(toks) else None
        if n is not None and w[4] in _MARGIN_UNITS and w[5] in _MARGIN_NOUNS | {"berth"}:
            return i + 6, n  # "give it a two-cell margin": the place said before, and n cells around it
    at_least = 2 if w[1:3] == ["at", "least"] else 0
    n = _num(toks[i + 1 + at_least]) if w[0] == "by" and i + 1 + at_least < len(toks) else None
    if n is not None and w[2 + at_least] in _MARGIN_UNITS and (any(x.text in _AROUND for x in toks[max(0, i - 12):i]) or (
        i > 0 and toks[i - 1].text in ("avoid", "clear", "away", "off", "it", "them")
    )):
        return i + 3 + at_least, n  # "the area around (4, 4) by one cell", "avoid by at least one cell"
    return None


def _keep_cue(toks: list[Token], i: int, reader: _RegionReader) -> Item | None:
    """A stay-inside cue ("keep the drone inside rows 0 to 5", "stay south of y = 4") or a keep-away
    cue ("keep the drone off", "stay well clear of", "stay 2 cells away from") at ``i``, or None."""
    inside = _keep_inside(toks, i, reader)
    if inside:
        return Item(It.CUE, Cat.STAY, i, inside, verb=True)
    keep, margin = _keep_away(toks, i)
    return Item(It.CUE, Cat.AVOID, i, keep, verb=True, margin=margin) if keep else None


def _keep_inside(toks: list[Token], i: int, reader: _RegionReader) -> int:
    """End of "keep / stay / remain [the drone] inside / within / in" or of a "stay" that a
    region follows at once ("stay south of y = 4"), or 0."""
    if toks[i].text not in ("keep", "stay", "remain", "keeping", "staying", "remaining"):
        return 0
    k = i + 1
    while k < len(toks) and k - i <= 3 and toks[k].text in ("the", "drone", "uav", "aircraft", "it", "always", "strictly"):
        k += 1
    if k < len(toks) and toks[k].text in ("inside", "within", "in") and k > i + 1:
        return k + 1
    if k == i + 1 and toks[i].text in ("stay", "remain", "staying", "remaining"):
        try:
            return k if reader.read(k) is not None and toks[k].text not in ("out", "off", "away", "clear") else 0
        except RegionError:
            return 0
    return 0


def _span(toks: list[Token], a: int, b: int) -> str:
    return " ".join(x.text for x in toks[a:b])


