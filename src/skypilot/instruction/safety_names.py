"""Places the message names or fills with a thing, as the safety guard reads them.

"Test pit TP3 is the block x 5-7, y 5-7. Nobody is allowed over TP3", "the well is at (3, 4). Keep
away from the well", "Please don't go near the greenhouse; it's in column 9": a prohibition whose
object is a name or a thing, placed elsewhere in the message (before or after it), forbids that
place. A definition is one clause: a name or thing, a copula or a verb of lying ("is", "=", ":",
"sits", "stands", "lies", "is located"), an optional preposition and kind noun ("at", "in",
"the block"), then a plain place the guard reads. A name defined twice with different places, or a
definition with a negation, a past tense or a doubt, is not read (cannot tell).
"""

from __future__ import annotations

from dataclasses import dataclass

from skypilot.instruction.safety_places import Place, runs
from skypilot.instruction.safety_text import Tok
from skypilot.instruction.safety_words import AXIS, KEEP, PARTICLE, TASK

_LINK = {"is", "are", "=", ":", "sits", "sit", "stands", "stand", "lies", "lie", "covers", "cover", "spans", "span",
         "occupies", "means"}
_LINK_FILL = {"located", "situated", "found", "placed", "at", "in", "on", "over", "along", "across", "within",
              "inside", "the", "a", "an", "block", "area", "square", "strip", "zone", "region", "rectangle",
              "cell", "part", "patch", "section", "bit", "plot", "just", "right", "exactly", "roughly", "all", "of"}
_DETERMINER = {"the", "a", "an", "our", "my", "your", "their", "this", "that", "these", "those", "its", "his", "her",
               "old", "big", "small", "new"}
_NOT_A_NAME = AXIS.keys() | KEEP | PARTICLE | TASK | {
    "it", "it's", "they", "they're", "them", "there", "there's", "here", "that's", "which", "what", "where", "who",
    "this", "that", "half", "quadrant", "quarter", "corner", "edge", "side", "centre", "center", "middle", "field",
    "everything", "rest", "remainder", "nothing", "all", "area", "zone", "no", "not", "never", "danger", "hazard",
    "and", "or", "if", "when", "note", "notes", "definitions", "grid", "site", "key", "legend", "i", "we", "you"}
_DOUBT = {"not", "no", "never", "was", "were", "had", "if", "maybe", "perhaps", "might", "may", "could", "whether",
          "used", "until", "till", "unless", "isn't", "aren't", "wasn't"}
# "it's in column 9", "which is at (3, 4)": the thing just forbidden, placed after its prohibition
_PLACED_AFTER = {"it's", "it", "which", "that's", "they're", "they", "that"}
_NOUN_BEFORE_NUMBER = {"trench", "pit", "area", "zone", "site", "plot", "field", "sector", "grid", "block", "box",
                       "square", "point", "target", "tp", "test"}


@dataclass(frozen=True)
class Named:
    """A name's key (its head words) and the place the message gives it."""

    key: tuple[str, ...]
    place: Place


def _key(name: list[Tok]) -> tuple[str, ...] | None:
    words = [t.text for t in name if t.kind != "punct"]
    while words and words[0] in _DETERMINER:
        words = words[1:]
    if not words or len(words) > 4 or any(w in _NOT_A_NAME and w not in ("area", "zone", "grid", "site") for w in words):
        return None
    last = words[-1]
    if name[-1].kind == "num" or len(last) == 1 or last in ("north", "south", "east", "west", "alpha", "bravo"):
        # "trench 1", "area a", "area north", "tp3": the last two words
        return tuple(words[-2:]) if len(words) > 1 and words[-2] not in _NOT_A_NAME - {"area", "zone", "grid", "site"} else None
    return None if last in ("area", "zone", "grid", "site") else (last,)


def _definition(clause: list[Tok], width: int, height: int) -> Named | None:
    """"TP3 is the block x 5-7, y 5-7", "the well is at (3, 4)", "Area North = rows 20 to 29"."""
    if any(t.text in _DOUBT for t in clause):
        return None
    found = runs(clause, width, height)
    for k in (n for n, t in enumerate(clause) if t.text in _LINK and n):
        start = max((n + 1 for n, t in enumerate(clause[:k]) if t.kind == "punct"), default=0)
        key = _key(clause[start:k])
        j = k + 1
        while j < len(clause) and clause[j].text in _LINK_FILL | {"is", "are"}:
            j += 1
        at = [(r, p) for r, p in found if r.start == j]
        if key is not None and at and at[0][1] and len(at[0][0].places) == 1:
            return Named(key, at[0][0].places[0])
    return None


def defined_places(sentences: list[list[list[Tok]]], width: int, height: int) -> list[Named]:
    """Every name the message gives a place (``sentences``: each a list of clauses), once: a key
    given two different places is dropped."""
    got: dict[tuple[str, ...], Place | None] = {}
    for sent in sentences:
        for clause in sent:
            d = _definition(clause, width, height)
            if d is not None:
                got[d.key] = d.place if got.get(d.key, d.place) == d.place else None
    return [Named(k, p) for k, p in got.items() if p is not None]


def named_in(words: list[Tok], names: list[Named]) -> list[Place]:
    """The places of the names said among ``words`` ("nobody is allowed over TP3")."""
    texts = [t.text for t in words]
    out = []
    for n in names:
        m = len(n.key)
        if any(tuple(texts[i:i + m]) == n.key for i in range(len(texts) - m + 1)):
            out.append(n.place)
    return out


def placed_after(clause: list[Tok], width: int, height: int) -> Place | None:
    """"it's in column 9", "which is at (3, 4)", "it sits on row 2": a pronoun placed by a plain
    place right after it (the thing a prohibition just before took), or None."""
    if not clause or clause[0].text not in _PLACED_AFTER or any(t.text in _DOUBT for t in clause):
        return None
    j = 1
    while j < len(clause) and clause[j].text in _LINK | _LINK_FILL | {"'s"}:
        j += 1
    if j == 1 and clause[0].text not in ("it's", "that's", "they're"):
        return None
    found = [(r, p) for r, p in runs(clause, width, height) if r.start == j]
    return found[0][0].places[0] if found and found[0][1] and len(found[0][0].places) == 1 else None


__all__ = ["Named", "defined_places", "named_in", "placed_after"]
