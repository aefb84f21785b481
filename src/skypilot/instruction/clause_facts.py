"""Stage 4c (part): a negation that states a fact about others, never an order to the drone.

An order is an imperative or a modal said to the drone ("do not fly there", "never enter row 3",
"nobody goes in", "nothing flies over that"). A negation is a fact, read as no task and no place,
when its clause is one of:

* a negative subject ("nobody", "no one", "nothing") with a verb that is not a verb of moving,
  after an optional modal and "be": "nobody can hide there", "nothing could be lying in there",
  "no one would live out there" (who or what is to be found: the reason for a manner);
* someone else (a noun with a determiner, or he / she / they) with a negated "be" or a negated
  verb that is not a verb of moving: "a child won't be in it", "the cows are never in there",
  "he doesn't like drones";
* a negation in the past tense, whoever the subject: "the boy never came back from there", "my
  father went walking there and did not come home", "not came back" (an order is never in the
  past: it takes the imperative or a modal);

and the rest of its clause names no place, number or word the reader reads ("nobody can hide in
row 3" and "traffic must not enter it" are read as before: the place may be forbidden). The
drone, "you", "we" and aircraft are never someone else.

An event is no task either: a verb of losing ("dropped", "lost") with a subject before it (a person, a
noun we do not read, or none at a sentence start) and its object after it ("I dropped my ring there",
"Lost me keys out there": where to look, never "drop" = skip); and "out there" / "out here" after a
word that is no verb of ours ("keep out there" stays an avoid).

:func:`negated_fact` returns where the lexer goes on (the clause's words appended unread), or 0.
"""

from __future__ import annotations

from skypilot.instruction.lexicon import _FILLER, VOCABULARY, It
from skypilot.instruction.lexicon_marks import CLAUSE_ENDS
from skypilot.instruction.phrase_spoken import _lexed
from skypilot.instruction.regions import Item
from skypilot.instruction.tokens import Token

_NOBODY = [("no", "one"), ("no-one",), ("nobody",), ("noone",), ("nothing",), ("noboby",)]
_MODAL_NOT = {"can", "could", "would", "will", "might", "may", "should"}
_NEG_AUX = [("won't",), ("will", "not"), ("wouldn't",), ("would", "not"), ("can't",), ("cannot",), ("couldn't",),
            ("could", "not"), ("isn't",), ("aren't",), ("is", "not"), ("are", "not"), ("is", "never"),
            ("are", "never"), ("doesn't",), ("don't",), ("does", "not"), ("do", "not"), ("never",), ("not",)]
_PAST_NEG = [("didn't",), ("did", "not"), ("wasn't",), ("weren't",), ("was", "not"), ("were", "not"),
             ("hasn't",), ("haven't",), ("has", "not"), ("have", "not"), ("never",), ("not",)]
_DETERMINERS = {"the", "a", "an", "my", "his", "her", "their", "our", "your", "that", "this", "these", "those"}
_THEY = {"he", "she", "they"}
_OURS = {"drone", "drones", "uav", "uavs", "aircraft", "copter", "quadcopter", "you", "we", "i", "it", "pilot"}
# verbs of moving (any form): said of nobody / nothing they forbid the place ("nobody goes in")
_MOVING = {f + e for f in ("fly", "flie", "go", "goe", "enter", "overfly", "overflie", "cross", "crosse", "pass",
                            "passe", "come", "get", "head", "move", "travel", "venture", "approach", "land", "hover",
                            "drive", "ride", "stray", "wander", "trespass", "access", "reach", "climb", "walk")
           for e in ("", "s", "d", "ed", "ing")} | {"flew", "flown", "went", "gone", "came", "got", "gotten", "drove",
                                                     "rode", "overflew", "overflown", "flying", "coming", "moving"}
_PAST = {"came", "went", "was", "were", "got", "left", "saw", "found", "ran", "drove", "took", "made", "had",
         "did", "come", "go", "return", "turn", "show", "answer", "call", "make", "leave", "see", "find", "arrive",
         "been", "seen", "gone", "heard", "hear", "reply", "ring", "rang", "phone", "text"}
# words a fact's clause may hold beside words we do not read (where, when, how long)
_GLUE = {"in", "there", "here", "it", "back", "from", "home", "out", "up", "down", "under", "near", "at", "to", "of",
         "the", "a", "an", "that", "this", "any", "anything", "anyone", "anybody", "ever", "again", "far", "long",
         "today", "now", "yet", "all", "around", "round", "inside", "on", "them", "him", "her", "there's", "be",
         "been", "being", "really", "possibly", "even", "still", "since", "for", "hours", "days", "like", "likes",
         "much", "very", "too", "so", "well", "anywhere", "by", "their", "his", "its", "over", "beneath", "below",
         "behind", "either", "and", "not", "come", "came", "return", "returned", "show", "showed", "turn", "turned"}
_ENDS = CLAUSE_ENDS
_CLAUSE_LINKS = {"and", "but", "so", "then", "or"}


def _word(toks: list[Token], k: int) -> str:
    return toks[k].text if 0 <= k < len(toks) else ""


def _match(toks: list[Token], k: int, forms: list[tuple[str, ...]]) -> int:
    """The length of the first of ``forms`` said at ``k``, or 0."""
    for f in forms:
        if tuple(_word(toks, k + m) for m in range(len(f))) == f:
            return len(f)
    return 0


def _moving(w: str) -> bool:
    return w in _MOVING


_PERMISSION = {"allowed", "permitted", "authorised", "authorized", "cleared", "supposed", "meant", "welcome",
               "licensed", "approved", "to", "must", "mustn't", "shall", "shan't", "should", "shouldn't", "ought"}


def _rest_of_clause(toks: list[Token], k: int, moving: bool) -> int:
    """Where the fact's clause ends from ``k`` (a pause, or a link before a new clause); -1 where it
    names a place, a number, a word we read, leave or duty ("nobody is allowed in there"), or (unless
    ``moving``: a report in the past) a verb of moving: read as before."""
    while k < len(toks) and toks[k].text not in _ENDS:
        t = toks[k].text
        if t in _CLAUSE_LINKS and k > 0:
            return k  # "nothing can hide there and the rest is normal": the fact ends at the link
        if not toks[k].is_word or t in _OURS or t in _PERMISSION or _moving(t) and not moving and t != "be":
            return -1
        lexed = _lexed(toks, k)
        read = t in VOCABULARY and t not in _FILLER or lexed is not None and lexed[0][0] is not It.UNKNOWN
        if read and t not in _GLUE:
            return -1
        k += 1
    return k


def _someone_else(toks: list[Token], i: int) -> int:
    """The length of a subject that is someone else at ``i`` ("the boy", "a child", "my father", "they"), or 0."""
    if toks[i].text in _THEY:
        return 1
    if toks[i].text not in _DETERMINERS:
        return 0
    n = 1
    while n <= 3 and i + n < len(toks) and toks[i + n].is_word and toks[i + n].text not in _OURS and (
            toks[i + n].text not in VOCABULARY or toks[i + n].text in _FILLER) and not _match(toks, i + n, _PAST_NEG + _NEG_AUX):
        n += 1
    return n if n > 1 else 0


def _after_nobody(toks: list[Token], k: int) -> tuple[int, bool] | None:
    """After a negative subject: (where its verb is, False) when the verb is no verb of moving, or None."""
    k += _word(toks, k) in _MODAL_NOT
    k += _word(toks, k) == "be"  # "nothing could be lying there"
    verb = _word(toks, k)
    if not verb[:1].isalpha() or _moving(verb) or verb in _PERMISSION or verb in ("is", "are", "was", "were", "'s"):
        return None  # "nobody goes in", "nothing flies over that", "nobody is allowed in": forbidden, as before
    if verb in VOCABULARY and verb not in _FILLER:
        return None
    return k, False


def _past_report(toks: list[Token], k: int) -> tuple[int, bool] | None:
    """A negated past at ``k`` ("never came back", "did not come home", "not came back"): (where its verb is,
    True), or None."""
    past = _match(toks, k, _PAST_NEG)
    if not past:
        return None
    verb = _word(toks, k + past)
    if _word(toks, k) in ("didn't", "did", "wasn't", "weren't", "was", "were", "hasn't", "haven't", "has", "have") or (
            verb in _PAST or verb.endswith("ed") and verb not in VOCABULARY):
        return k + past, True
    return None


def _after_someone(toks: list[Token], k: int) -> tuple[int, bool] | None:
    """After someone else: (where the verb is, whether it is a report in the past) for a negated past, a negated
    "be" or a negated verb of no moving; None else ("traffic must not enter it": read as before)."""
    past = _past_report(toks, k)
    if past is not None:
        return past
    now = _match(toks, k, _NEG_AUX)
    if not now:
        return None
    k += now
    if _word(toks, k - 1) in ("isn't", "aren't", "not", "never") and _word(toks, k - 2) in ("is", "are", "isn't", "aren't"):
        return k, False  # "the cows are never in there"
    k += _word(toks, k) == "be"  # "a child won't be in it"
    verb = _word(toks, k)
    if _word(toks, k - 1) == "be" or verb[:1].isalpha() and not _moving(verb) and verb not in _PERMISSION:
        return k, False  # "he doesn't like drones"
    return None


def negated_fact(toks: list[Token], i: int, items: list[Item]) -> int:
    """Read a negation that states a fact at ``i`` (see the module): where to go on, or 0."""
    if i > 0 and toks[i - 1].text not in _ENDS | _CLAUSE_LINKS | {"that", "because", "as", "since"}:
        return 0  # a subject opens its clause
    n = _match(toks, i, _NOBODY)
    found = _after_nobody(toks, i + n) if n else None
    if not n:
        n = _someone_else(toks, i)
        found = _after_someone(toks, i + n) if n else None
    if not n and i > 0 and toks[i - 1].text in ("and", "but"):
        start = i - 1
        while start > 0 and toks[start - 1].text not in _ENDS:
            start -= 1
        if _someone_else(toks, start):  # "my father went walking there and did not come home": the same subject
            found = _past_report(toks, i)
    if found is None:
        return 0
    end = _rest_of_clause(toks, found[0], found[1])
    if end < 0:
        return 0
    items.extend(Item(It.UNKNOWN, toks[j].text, j, j + 1) for j in range(i, end))
    return end


_LOSING = {"dropped", "lost", "dropt", "misplaced"}
_LOSERS = {"i", "we", "he", "she", "they", "someone", "somebody", "you", "i've", "we've", "he's", "she's", "they've"}
_OBJECTS = {"a", "an", "my", "his", "her", "their", "our", "your", "the", "some", "me", "its", "one", "two", "three"}


def event_fact(toks: list[Token], i: int, items: list[Item]) -> int:
    """Where a thing was lost, no task (see the module's second half): "I dropped my ring there", "Props
    department dropped a radio mic somewhere in columns 4 through 6", "Lost me keys out there"; and "out there" /
    "out here" after a word that is no verb of ours (where, not "leave out"). Where to go on, or 0."""
    t, prev, nxt = toks[i].text, _word(toks, i - 1), _word(toks, i + 1)
    said_by = prev in _LOSERS or bool(items) and items[-1].kind is It.UNKNOWN and items[-1].end == i or (
        i == 0 or prev in _ENDS)
    if t in _LOSING and said_by and nxt in _OBJECTS:
        items.append(Item(It.UNKNOWN, t, i, i + 1))  # an event: "drop row 3" (no subject, no object noun) stays a skip
        return i + 1
    if t == "out" and nxt in ("there", "here") and (prev not in VOCABULARY or prev in _FILLER) and prev not in _ENDS:
        items.append(Item(It.UNKNOWN, t, i, i + 1))  # "lost a glove out there": where, no leave-out
        return i + 1
    return 0


_NEGATIONS = [("don't",), ("dont",), ("do", "not"), ("never",), ("no", "need", "to")]
# verbs of spending time or effort: negated, they say how little to spend, never where not to fly
_EFFORT = {f + e for f in ("wast", "bother", "worr", "hang", "hesitat", "fuss", "faff", "dawdl", "dall", "spend",
                           "mess", "stress", "sweat", "dither", "loiter", "linger")
           for e in ("", "e", "y", "ing", "ed", "s", "es", "ies")}


def negated_effort(toks: list[Token], i: int, items: list[Item]) -> int:
    """"don't be wasting time on them", "dont hang about", "don't bother with it": a negated verb of spending time or
    effort is that verb's negation, not a prohibition (what follows it is read as before: "on them, skip them").
    Where to go on, or 0."""
    n = _match(toks, i, _NEGATIONS)
    entry = _lexed(toks, i)
    if not n or entry is not None and entry[1] > n:
        return 0  # a phrase of the table ("don't dawdle", "don't linger": a quick pass) is read as the table says
    k = i + n + (_word(toks, i + n) == "be")
    if _word(toks, k) not in _EFFORT:
        return 0
    k += 1 + (_word(toks, k + 1) in ("about", "around", "round"))
    after = _lexed(toks, k + (_word(toks, k) in ("with", "to")))
    if after is not None and after[0][0] is It.CUE:
        return 0  # "don't bother searching column 0", "don't waste time searching it": the negated search, as before
    items.extend(Item(It.UNKNOWN, toks[j].text, j, j + 1) for j in range(i, k))
    return k


__all__ = ["event_fact", "negated_effort", "negated_fact"]
