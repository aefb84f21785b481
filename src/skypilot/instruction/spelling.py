"""Stage 3b: typo correction of unknown words against the vocabulary (a SymSpell-style delete
index, then true Damerau-Levenshtein), with the words never corrected: hazard nouns, and every
common English word into anything but its own inflection."""

from __future__ import annotations

from functools import lru_cache

from skypilot import resources
from skypilot.instruction.lexicon import (
    _FILLER,
    _LEX,
    _NUM_WORDS,
    _ORDINALS,
    _QUAD_WORDS,
    _REGION_WORDS,
    _SIZE_WORDS,
    VOCABULARY,
    Cat,
    It,
)

# misspellings too short for the edit-distance correction (3 letters) but common enough to know
COMMON_TYPOS = {"tow": "two", "teh": "the", "hte": "the", "kep": "keep", "haf": "half", "hlf": "half", "rwo": "row",
                "clo": "col", "qaud": "quad", "aviod": "avoid", "sikp": "skip",
                "adn": "and", "nad": "and"}


# --- typo correction (SymSpell-style delete index, then true Damerau-Levenshtein) --------------
def _deletes(word: str, depth: int) -> set[str]:
    out, frontier = {word}, {word}
    for _ in range(depth):
        frontier = {w[:i] + w[i + 1:] for w in frontier for i in range(len(w))}
        out |= frontier
    return out


@lru_cache(maxsize=1)
def _delete_index() -> dict[str, set[str]]:
    index: dict[str, set[str]] = {}
    # a filler or number word as target would turn "bring" into "being", "give" into "five"
    for w in (VOCABULARY - _FILLER - set(_NUM_WORDS) - set(_ORDINALS)) | {"keep", "stay", "steer", "remain"}:
        if len(w) >= 4 and w.isalpha():
            for d in _deletes(w, 2):
                index.setdefault(d, set()).add(w)
    return index


def _dl_distance(a: str, b: str) -> int:
    # optimal string alignment: insert, delete, substitute, swap adjacent
    d = [[0] * (len(b) + 1) for _ in range(len(a) + 1)]
    for i in range(len(a) + 1):
        d[i][0] = i
    for j in range(len(b) + 1):
        d[0][j] = j
    for i in range(1, len(a) + 1):
        for j in range(1, len(b) + 1):
            cost = 0 if a[i - 1] == b[j - 1] else 1
            d[i][j] = min(d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + cost)
            if i > 1 and j > 1 and a[i - 1] == b[j - 2] and a[i - 2] == b[j - 1]:
                d[i][j] = min(d[i][j], d[i - 2][j - 2] + 1)
    return d[len(a)][len(b)]


# Plain English nouns an operator names hazards and landmarks by: never a typo of a vocabulary
# word ("a mast on column 3" is not "a most"); they stay unread words, as any unknown noun.
NEVER_CORRECTED = frozenset(
    """mast masts pole poles tower towers pylon pylons antenna antennas wire wires cable cables
    crane cranes tree trees fire fires smoke people person crowd crowds worker workers cattle
    cows horse horses dog dogs animal animals nest nests bird birds house houses roof roofs
    shed sheds barn barns hut road roads track tracks rail river pond lake pool well wall walls
    fence fences gate rock rocks hill ridge mine mines tank tanks truck trucks car cars van
    boat drone drones boulder boulders cliff cliffs crag crags walker walkers hiker hikers
    haste diligence thoroughness""".split()
) | frozenset(  # third persons of the start / end verbs describe ("the balloon lands in the middle"), never route
    "lands starts finishes returns departs launches begins".split()) | frozenset(  # abbreviations of "including":
    "incl inc".split())  # "rows 1 to incl. 4" read "inch" and dropped rows 2-4 of an avoid (region_range_words)


@lru_cache(maxsize=1)
def english_words() -> frozenset[str]:
    """Common English words (``config/instructions/english_words.txt``): a real word is what the
    operator meant, so it is never turned into another word, only into its own inflection."""
    f = resources.path("config/instructions/english_words.txt")
    if not f.exists():
        return frozenset()
    return frozenset(w for w in f.read_text(encoding="utf-8").split() if not w.startswith("#") and w.isalpha())


_TAILS = (("s", ""), ("es", ""), ("ed", ""), ("ed", "e"), ("ing", ""), ("ing", "e"), ("ies", "y"))


def is_english(word: str) -> bool:
    """``word`` is a common English word, a regular inflection of one ("hedges", "fenced",
    "grazing"): the list holds the base forms only."""
    words = english_words()
    if word in words:
        return True
    return any(word.endswith(tail) and len(word) - len(tail) >= 3 and word[:-len(tail)] + back in words
               for tail, back in _TAILS)


def _plural_of_another(word: str, best: str) -> bool:
    """``word`` is the plural of an English noun and ``best`` that plural with an "e" ("dens": den,
    never "dense"; "tens" never "tense"): another word, no inflection of it."""
    return best == word + "e" and word.endswith("s") and word[:-1] in english_words()


def agent_noun(word: str) -> bool:
    """``word`` names who does a verb ("surveyor", "inspectors", "searchers", "surfers", "hikers"): a
    noun, never a typo of a listed verb's forms ("surveyed", "surveys")."""
    stems = [word[:-len(tail)] for tail in ("or", "ors", "er", "ers", "r", "rs") if word.endswith(tail)]
    return any(len(s) >= 4 and s in english_words() and (s.endswith("e") or word[len(s)] != "r") for s in stems)


def same_stem(a: str, b: str) -> bool:
    """``a`` and ``b`` are inflections of one word ("approached" / "approach", "dangers" / "danger")."""
    n = 0
    while n < min(len(a), len(b)) and a[n] == b[n]:
        n += 1
    # what is left after the shared stem must be an inflection on both sides ("cannon" is no "cannot")
    return n >= 4 and a[n:] in _INFLECTION_TAILS and b[n:] in _INFLECTION_TAILS


_INFLECTION_TAILS = {"", "s", "es", "ed", "d", "ing", "e", "er", "ers", "ly", "ies", "ied"}


@lru_cache(maxsize=4096)
def correct_word(word: str) -> str | None:
    """The unique vocabulary word nearest to ``word`` (distance 1, or 2 for 7+ letters), or None;
    a common English word is corrected only into its own inflection ("missing" stays)."""
    if word in NEVER_CORRECTED or agent_noun(word):
        return None
    if word in COMMON_TYPOS:
        return COMMON_TYPOS[word]
    best = _nearest(word)
    if best is not None and is_english(word) and (not same_stem(word, best) or _plural_of_another(word, best)):
        return None  # an English word only into its own inflection: "dens" (den) is no "dense"
    if best is not None and _thing_form(word, best):
        return None
    return best


def _thing_form(word: str, best: str) -> bool:
    """A common word in -s is no typo of the verb or manner word it ends: a plural noun or a verb of its
    own subject ("road works", "the river rapids", "autumn leaves", "it slows the pump"), never an order
    to the drone; a forbidding word keeps its fold ("the owner forbids it" stays a prohibition)."""
    entry = _LEX.get((best,))
    sibilant = best.endswith(("s", "sh", "ch", "x", "z"))
    plural = word == best + "es" if sibilant else word == best + "s"  # "focuss" is a typo of "focus", no form of it
    return plural and is_english(word) and entry is not None and entry[0] is It.CUE and entry[1] not in _FORBIDDING


def _nearest(word: str) -> str | None:
    if len(word) == 3 and word.isalpha() and word not in VOCABULARY:
        # a dropped letter of a 4-letter word ("skp", "rwo" is not): only when one word fits
        near = {c for c in _delete_index().get(word, set()) if len(c) == 4}
        return near.pop() if len({_meaning(c) for c in near}) == 1 and len(near) == 1 else None
    if word in VOCABULARY or len(word) < 4 or not word.isalpha():
        return None
    limit = 2 if len(word) >= 7 else 1
    index = _delete_index()
    cands: set[str] = set()
    for d in _deletes(word, limit):
        cands |= index.get(d, set())
    scored = sorted((_dl_distance(word, c), c) for c in cands)
    # two edits and a new first letter is another word, not a typo ("lambing" is not "combing")
    scored = [(s, c) for s, c in scored if s <= 1 or s <= limit and c[0] == word[0]]
    # a prohibition is never made by a new first letter: "ranger" is no "danger", "wasps" no "avoid"-word
    scored = [(s, c) for s, c in scored if c[0] == word[0] or _LEX.get((c,), (None, None))[1] not in _FORBIDDING]
    if not scored:
        return None
    if len(word) <= 4 and (is_english(word) or len(word) < 4 or not english_words()):
        # "nest" is no typo of "next": a short real word never becomes an order, negation or link word,
        # which would re-cut the sentence ("never enter a nest near row 2"); "nver" is no word: "never"
        scored = [(s, c) for s, c in scored if _LEX.get((c,), (None,))[0] not in _STRUCTURE]
        if not scored:
            return None
    best = [c for s, c in scored if s == scored[0][0]]
    if len({_meaning(c) for c in best}) > 1:
        # "detaild": "detailed" (a word that says something) over "detail" (a part of "in detail")
        best = [c for c in best if (c,) in _LEX or c in _REGION_WORDS | _SIZE_WORDS] or best
    if len({_meaning(c) for c in best}) > 1:
        same_initial = [c for c in best if c[0] == word[0]]  # typos rarely hit the first letter
        if len({_meaning(c) for c in same_initial}) != 1:
            return None  # two equally close words that mean different things: do not guess
        best = same_initial
    return min(best, key=lambda c: (abs(len(c) - len(word)), c))


_LINE_FORMS = {"row": "row", "rows": "row", "column": "column", "columns": "column", "cell": "cell", "cells": "cell"}
_FORBIDDING = {Cat.AVOID, Cat.STAY, True}  # an avoid / stay cue, or a negation (its value is True)
_STRUCTURE = {It.ORDER, It.REL, It.NEG, It.CONN, It.START, It.END, It.HOME}


def _meaning(word: str) -> object:
    if word in _FILLER:
        return "filler"
    if word in _QUAD_WORDS:
        return "quadrant"  # "quadrnt": quadrant and the kept misspelling quadrent mean the same
    if word in ("centre", "center"):
        return "centre"
    if word in _LINE_FORMS:
        return _LINE_FORMS[word]  # "colums": column or columns, one line word either way
    entry = _LEX.get((word,))
    return (entry[0], entry[1]) if entry else word
