"""Stage 4c (part): clause forms the lexer reads before its phrase table, where the action is said
by a clause built another way than a verb in the imperative.

* A negative subject and a verb of flying in the third person forbid flying there: "nobody goes
  in", "nothing flies over that", "no one enters row 3" (the negation and a verb of moving; a
  third person otherwise describes: "a power line crosses row 3" is no transit); "goes near"
  is read as "fly near";
* "have it covered" / "has got the east half covered": someone has that place in hand, so the
  drone need not search it (a skip, as "done"), never a search of it; "covered" right after its
  object, with "have" / "has" / "got" before the object in its clause;
* "yes" right after a place, ending its clause ("column 9 no. rest yes."), is "as usual" there;
* "drone included" / "including the drone" after a prohibition says who it holds for: no place
  ("included" is otherwise a word of a range, "rows 2 to 4 included").

:func:`clause_form` returns where the lexer goes on (appending any items it reads), or 0.
"""

from __future__ import annotations

from skypilot.instruction.lexicon import Cat, It
from skypilot.instruction.regions import Item
from skypilot.instruction.tokens import Token

_NOBODY = {("nobody",), ("no", "one"), ("noone",), ("nothing",), ("no-one",)}
_FLIES = {"goes", "flies", "enters", "overflies", "crosses", "passes", "gets", "comes", "heads", "moves", "travels",
          "ventures"}


def _word(toks: list[Token], k: int) -> str:
    return toks[k].text if 0 <= k < len(toks) else ""


def _negative_subject(toks: list[Token], i: int) -> int:
    """The length of a negative subject ("nobody", "no one", "nothing") at ``i``, or 0."""
    for n in (2, 1):
        if tuple(t.text for t in toks[i:i + n]) in _NOBODY:
            return n
    return 0


def _drone_included(toks: list[Token], i: int, items: list[Item]) -> int:
    """End of "drone included" / "including the drone" at ``i`` after a prohibition, or 0."""
    forbidden = any(x.kind is It.NEG or x.kind is It.CUE and x.value is Cat.AVOID for x in items)
    k = i + (_word(toks, i) == "the")
    if forbidden and _word(toks, k) in _AIRCRAFT and _word(toks, k + 1) == "included":
        return k + 2
    if forbidden and _word(toks, i) == "including":
        k = i + 1 + (_word(toks, i + 1) in ("the", "our", "your"))
        if _word(toks, k) in _AIRCRAFT:
            return k + 1
    return 0


_ENDS = {".", ";", "!", "?", "\n", ",", ""}
_AIRCRAFT = {"drone", "drones", "uav", "uavs", "aircraft", "copter", "quadcopter"}


_HAVE = {"have", "has", "had", "got", "gotten"}


def _held(toks: list[Token], i: int, items: list[Item]) -> bool:
    """"covered" at ``i`` right after its object (a place or a pronoun) with "have" / "got" before it."""
    if not items or items[-1].end != i or items[-1].kind not in (It.PRONOUN, It.REGION):
        return False
    k = items[-1].start - 1
    return _word(toks, k) in _HAVE or _word(toks, k).endswith("'ve")


def clause_form(toks: list[Token], i: int, items: list[Item]) -> int:
    """Read the clause form at token ``i`` (appending its items): where to go on, or 0."""
    n = _negative_subject(toks, i)
    if n and _word(toks, i + n) in _FLIES:
        near = _word(toks, i + n + 1) == "near"
        items.append(Item(It.NEG, True, i, i + n))  # "nobody goes in", "nothing flies over that": forbidden
        items.append(Item(It.CUE, Cat.MOVE, i + n, i + n + 1 + near, verb=True))
        return i + n + 1 + near
    if toks[i].text == "covered" and _held(toks, i, items):
        items.append(Item(It.CUE, Cat.SKIP, i, i + 1))  # "the divers have it covered": in hand, not ours to search
        return i + 1
    if toks[i].text == "yes" and items and items[-1].kind is It.REGION and _word(toks, i + 1) in _ENDS and (
            items[-1].end == i or items[-1].end == i - 1 and _word(toks, i - 1) == ":"):
        items.append(Item(It.CUE, Cat.SEARCH, i, i + 1))  # "rest yes.", "Column 5: yes, carefully": fly it as usual
        return i + 1
    return _drone_included(toks, i, items)


__all__ = ["clause_form"]
