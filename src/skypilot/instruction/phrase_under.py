""""under" said of a place's state or keeper, not of where it lies: "rows 4 to 6 are under a
closure order", "column 3 is under construction", "must not be overflown under our licence".

"under" shapes a region only before a line or a place ("under row 3", "everything under y = 4":
``region_words._RELATIVE``); left unread, it is a shape word, and beside a prohibition the reading
was refused ("a place is forbidden, but 'under' was not understood"). After a word that says
something OF a place (a copula, an adverb of time, a participle: "are under", "currently under",
"overflown under") and before a noun phrase with no number, line or region word in it, it is the
place's state; it is read past as one unread item that is no shape word. "the area under the
crane", "no flying under the wires", "stay under the trees" keep their refusal: the word before
"under" there is a place or a verb of moving, never a copula."""

from __future__ import annotations

from skypilot.instruction.lexicon import _LEX, _NUM_WORDS, _REGION_WORDS, SHAPE_WORDS, It
from skypilot.instruction.regions import Item
from skypilot.instruction.tokens import Token

# words after which "under ..." says what the place is or how it is held
_SAID_OF = {"is", "are", "was", "were", "be", "been", "being", "'s", "remains", "remain", "lies", "lie", "sits", "sit",
            "still", "currently", "now", "all", "partly", "entirely", "already", "temporarily", "presently", ",", "it's",
            "that's", "they're", "we're"}
_DETERMINERS = {"a", "an", "the", "our", "their", "his", "her", "its", "my", "your", "this", "that", "some"}
_CLAUSE_ENDS = {",", ".", ";", ":", "-", "!", "?", "(", ")", "and", "so", "but", "which", "where", "until", "till"}
_PREPOSITIONS = {"by", "of", "for", "from", "with", "to", "at"}  # "under surveillance by the police": the phrase ends


def _said_of(word: str) -> bool:
    """``word`` says something of the place before "under": a copula or adverb, or a participle
    ("overflown", "closed", "flown")."""
    return word in _SAID_OF or (word.isalpha() and len(word) > 4 and word.endswith(("ed", "wn")))


def _state_phrase(toks: list[Token], k: int) -> int:
    """The end of the noun phrase of a state at ``k`` ("a privacy order", "construction", "our
    licence"): words up to the clause's end or a word of the lexicon, none a number, line or region
    word, at least one a noun of its own; or 0 where it is not one."""
    end, content = k, 0
    while end < len(toks) and end - k < 6 and toks[end].text not in _CLAUSE_ENDS | _PREPOSITIONS:
        w = toks[end].text
        if not w.isalpha() or w in SHAPE_WORDS or w in _REGION_WORDS or w in _NUM_WORDS:
            return 0  # "under row 3", "under 5 m", "under the top row": a place or a measure
        if w not in _DETERMINERS and (w,) in _LEX:
            break  # "under no circumstances", "under it, avoid ...": a word of the lexicon ends it
        content += w not in _DETERMINERS
        end += 1
    return end if content else 0


def state_under(toks: list[Token], i: int, items: list[Item]) -> int:
    """Where to go on after an "under" at ``i`` that says a place's state (module docstring), its
    item appended (unread, no shape word); or 0."""
    if toks[i].text != "under" or i == 0 or not _said_of(toks[i - 1].text):
        return 0
    end = _state_phrase(toks, i + 1)
    if not end:
        return 0
    items.append(Item(It.UNKNOWN, "under " + " ".join(t.text for t in toks[i + 1:end]), i, i + 1))
    return i + 1
