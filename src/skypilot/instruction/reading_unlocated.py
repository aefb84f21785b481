"""A forbidden thing the reader cannot place, listed beside a place it can: the reading is refused.

"Avoid the barn and row 3", "No-fly: the field pylon and row 9", "Avoid row 3 and the farm next door":
the operator forbids two things. The reader locates row 3 and not the barn, and the words it cannot
read were dropped, so the reading avoided row 3 alone and the barn, wherever it is, was flown. Alone,
"Avoid the barn." is refused ("avoid what?"); beside a place the drop was silent. A prohibition of a
place the reader cannot locate is never dropped: where a list item of words not read is joined
("and", ",", "or") to a place that the reading avoids, in the same sentence, the reading is refused
with a question naming the thing. A thing placed by the text ("the barn is at (3, 4)") is folded
into a place before the reader lexes it, so it is no unread word here (session 19, S1; V1's F6)."""

from __future__ import annotations

from skypilot.instruction.errors import InstructionError
from skypilot.instruction.lexicon import It
from skypilot.instruction.phrase_extent import is_span
from skypilot.instruction.regions import Item
from skypilot.instruction.tokens import Token
from skypilot.mission import Directive, DirectiveKind
from skypilot.regions import Region

_LIST_JOINS = {",", "and", "or", "&", "plus"}  # joined by one of these but a comma alone (a reason may follow one)


def check_unlocated_things(toks: list[Token], clean: str, resolved: list[Directive], items: list[Item]) -> None:
    """Raise where an unread list item stands joined to an avoided place (module docstring)."""
    avoided = frozenset().union(*(d.cells for d in resolved if d.kind is DirectiveKind.AVOID))
    if not avoided:
        return
    i = 0
    while i < len(items):
        if items[i].kind is not It.UNKNOWN:
            i += 1
            continue
        j = i
        while j + 1 < len(items) and items[j + 1].kind is It.UNKNOWN and items[j + 1].start == items[j].end:
            j += 1  # one noun phrase: "farm next door"
        a, b = _span(toks, items[i].start), items[j].end
        ends = j + 1 >= len(items) or items[j + 1].kind in (It.SEP, It.CONN)  # a list item, no clause
        short = b - items[i].start <= 3  # "the landowner is not pleased": a clause, no name of a thing
        if a < items[i].start and ends and short and _thing(items[i:j + 1]) and (
                _joined(items, j + 1, 1, avoided) or _joined(items, i - 1, -1, avoided)):
            thing = clean[toks[a].start:toks[b - 1].end]
            raise InstructionError(
                f"where is '{thing}'? it is forbidden beside places the reader can locate, and a forbidden "
                f"place is never dropped; give its cells, e.g. '{thing} is at (3, 4)', or leave it out")
        i = j + 1


def _thing(run: list[Item]) -> bool:
    """Words that may name a thing: alphabetic, no adverb in -ly ("Avoid row 3 and carefully ...")."""
    words = [str(it.value) for it in run]
    if any(is_span(w) for w in words):
        return False  # "Row 2, the full width of the field, is a hedge": said of row 2
    return all(w.replace("-", "").replace("'", "").replace(" ", "").isalpha() and not w.endswith("ly") for w in words)


def _joined(items: list[Item], k: int, step: int, avoided: frozenset) -> bool:
    """From ``k`` in direction ``step``: one or more list joins, then a place the reading avoids."""
    joins = []
    while 0 <= k < len(items) and items[k].kind is It.CONN and str(items[k].value) in _LIST_JOINS:
        joins.append(str(items[k].value))
        k += step
    if not set(joins) - {","} or not 0 <= k < len(items):  # a comma alone may start a reason: "row 1, the farmer said no"
        return False
    region = items[k].value
    return items[k].kind is It.REGION and isinstance(region, Region) and bool(region.cells) and region.cells <= avoided


def _span(toks: list[Token], start: int) -> int:
    """The thing's first token with its determiner and modifiers ("the field gate"): the words before
    ``start`` back to "the" / "a", at most two."""
    for back in (1, 2):
        if start - back >= 0 and toks[start - back].text in ("the", "a", "an", "our", "their", "that", "this"):
            return start - back
    return start
