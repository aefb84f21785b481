"""Stage 4c (part): manner said as a prepositional noun phrase with words of degree of its own.

"with attention", "with full attention", "with real care", "with great diligence" are a careful
search (focus); "with less attention", "with minimal care" and "with haste" / "with all speed"
are a quick one (rapid); "at a slow pace" / "at a crawl" is careful, "at a brisk pace" / "at high
speed" quick. The phrase is a manner wherever it stands, also before a comma ("search the north
half with attention, the south half is not needed": "attention ," was read as a header, so the
north half lost its manner and was joined to the skip after it). Up to four words of degree
(a closed list: full, real, great, less, minimal ...) may stand between the preposition and the
noun; any other word there leaves the phrase to the rest of the reader. "with caution" is left
alone: it warns of a hazard, it is not a manner of search.
"""

from __future__ import annotations

from skypilot.instruction.lexicon import Cat, It
from skypilot.instruction.region_words import Item
from skypilot.instruction.tokens import Token

_CARE_NOUNS = {"attention", "care", "diligence", "precision", "thoroughness", "scrutiny", "patience", "rigour",
               "rigor", "detail"}
_SPEED_NOUNS = {"haste", "speed", "urgency", "dispatch"}
_LESS = {"less", "little", "minimal", "minimum", "reduced", "light", "limited", "lower", "least"}
_DEGREE = {"full", "real", "great", "much", "more", "extra", "special", "particular", "close", "careful", "total",
           "maximum", "max", "utmost", "high", "highest", "good", "proper", "complete", "undivided", "all", "every",
           "your", "the", "a", "an", "very", "some", "lots", "of", "plenty", "increased", "heightened", "added",
           "absolute", "extreme", "fine", "finest", "meticulous", "due", "double"} | _LESS
_PACES = {"pace", "speed", "rate", "tempo", "crawl"}
_NOUNS = _CARE_NOUNS | _SPEED_NOUNS | _PACES
_SLOW = {"slow", "slower", "low", "gentle", "walking", "leisurely", "careful", "reduced", "crawl", "snail's",
         "snails", "creeping", "minimum", "minimal"}
_FAST = {"fast", "quick", "brisk", "high", "rapid", "full", "top", "good", "faster", "quicker", "maximum", "max",
         "cracking", "lively", "fair"}


def manner_phrase(toks: list[Token], i: int, items: list[Item]) -> int:
    """The manner phrase at ``i`` ("with full attention", "at a brisk pace") appended as one cue;
    where to go on, or 0."""
    if toks[i].text not in ("with", "at"):
        return 0
    k, degree = i + 1, list[str]()
    while k < len(toks) and len(degree) < 4 and toks[k].text in _DEGREE | _SLOW | _FAST and toks[k].text not in _NOUNS:
        degree.append(toks[k].text)
        k += 1
    if k >= len(toks) or k == i + 1 and toks[i].text == "at" and toks[k].text != "crawl":
        return 0  # "at" needs its article or degree word ("at a brisk pace"), but for "at a crawl"
    noun = toks[k].text
    if toks[i].text == "with":
        cat = _with_noun(noun, degree)
    else:
        cat = _at_pace(noun, degree)
    if cat is None:
        return 0
    items.append(Item(It.CUE, cat, i, k + 1))
    return k + 1


def _with_noun(noun: str, degree: list[str]) -> Cat | None:
    """The manner of "with <degree words> <noun>", or None."""
    if noun in _CARE_NOUNS:
        return Cat.RAPID if any(d in _LESS for d in degree) else Cat.FOCUS
    if noun in _SPEED_NOUNS and not any(d in _LESS for d in degree):
        return Cat.RAPID
    return None


def _at_pace(noun: str, degree: list[str]) -> Cat | None:
    """The manner of "at <degree words> <pace noun>" ("at a brisk pace", "at a crawl"), or None."""
    if noun == "crawl":
        return Cat.FOCUS
    if noun not in _PACES:
        return None
    said = set(degree)
    if said & _SLOW and not said & _FAST:
        return Cat.FOCUS
    if said & _FAST and not said & _SLOW:
        return Cat.RAPID
    return None
