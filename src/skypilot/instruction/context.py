"""Stage 4b: sentences of context with no action, read as asides (noted in the read-back, never
a task): the field described ("Big field.", "5 by 5 field.", "long thin strip."), where the
operator's own things are ("Base is at (0,0)."), and what the operator can see of a place said
before ("we can see all of it from the road"). Each rule needs every word of the clause to be
one it names, so a clause with a word we do not know (a hazard noun: "a mast is at (3, 4)") or
any verb of flying, searching or avoiding is never one of these: it is read, or refused, as before.

The rules, exactly (tokens after typo correction, a clause ends at ".", ";", "!", "?", a line
break or a comma):

* the field described: a clause of size or shape words ("big", "long", "thin", "square" ...),
  articles, "is" and a field noun ("field", "area", "site", "grid", "map", "strip"), or such words
  and "N by M" / "N x M" before "field", "grid", "map" or "site"; N by M not the field's size
  (either way round) is an error;
* an own position: [the / our / my] + a noun of the operator's own ("base", "home", "truck",
  "car", "operator" ...; or "launch" / "landing" / "command" ... + "point" / "site" / "post" ...)
  + "is" / "are" + "at" / "in" / "on" / "near" + words of a place only (numbers, brackets,
  region words);
* a place said to be safe: words of a place only, "is" / "are", then "fine" / "ok" / "safe" ...;
* seeing a place said before: "we" / "I" / "you" / "they" + "can" / "could" + "see" + "it" /
  "all of it" / "everything" / "them" / "the whole thing" [+ "from" + words that are no place].
"""

from __future__ import annotations

from skypilot.instruction.errors import InstructionError
from skypilot.instruction.lexicon import _LEX, _NUM_WORDS, _REGION_WORDS, SHAPE_WORDS
from skypilot.instruction.lexicon_marks import SENTENCE_ENDS
from skypilot.instruction.tokens import Token

_ENDS = SENTENCE_ENDS
NOTE = "a note in brackets, not a task"
_CLAUSE_ENDS = _ENDS | {",", ":"}
_SIZE_ADJECTIVES = {"big", "small", "large", "huge", "tiny", "long", "short", "thin", "narrow", "wide", "broad",
                    "square", "rectangular", "flat", "open", "tall", "deep", "shallow", "little", "vast",
                    "very", "quite", "fairly", "rather", "pretty", "really"}
_FIELD_NOUNS = {"field", "area", "site", "grid", "map", "strip", "plot", "paddock", "meadow"}
_WHOLE = {"field", "grid", "map", "site"}  # "a 5 by 5 area" is a block, "a 5 by 5 field" the field
_ARTICLES = {"the", "a", "an", "this", "our", "its", "it's", "is", "it"}
_OWN_NOUNS = {"base", "home", "truck", "car", "van", "vehicle", "operator", "pilot", "crew", "trailer", "camp", "hq",
              "headquarters", "cp"}
_OWN_FIRSTS = {"launch", "takeoff", "landing", "command", "base", "home", "recovery"}
_OWN_TAILS = {"point", "site", "pad", "post", "zone", "spot", "position"}  # "the launch point", "the command post"
_PLACED = {"parked", "located", "stationed", "positioned", "based", "set", "waiting", "standing", "sitting"}
_COPULAS = {"is", "are", "'s", "was", "sits", "stands"}
_AT = {"at", "in", "on", "near", "by", "beside"}
_PLACE_GLUE = {"the", "of", "and", "(", ")", ",", "[", "]", "=", "-", "/"}
_SEERS = {"we", "i", "you", "they", "one"}
_CAN = {"can", "could"}
_SEE = {"see", "view", "watch", "spot"}
_SEEN = [("it",), ("all", "of", "it"), ("it", "all"), ("everything",), ("them",), ("all", "of", "them"),
         ("the", "whole", "thing"), ("the", "lot"), ("that",)]


def _clause_end(toks: list[Token], i: int) -> int:
    k, depth = i, 0
    while k < len(toks) and not (toks[k].text in _ENDS or toks[k].text in (",", ":") and depth <= 0):
        depth += (toks[k].text in ("(", "[")) - (toks[k].text in (")", "]"))  # "(0,0)" is one place
        k += 1
    return k


def _starts_clause(toks: list[Token], i: int) -> bool:
    return i == 0 or toks[i - 1].text in _CLAUSE_ENDS or toks[i - 1].text in ("and", "but", ":", "so", "because", "since")


def _field_size(toks: list[Token], i: int, end: int, width: int, height: int) -> bool:
    """"5 by 5 field.", "Field is 12 by 12.", "a 20 x 30 grid of cells" in toks[i:end]: True when the
    clause is nothing but the field's size (a size that is not the field's is an error); numbers in
    words count as digits ("the field is ten by six")."""
    words = [str(_NUM_WORDS[t.text]) if t.text in _NUM_WORDS else t.text for t in toks[i:end]]
    metric = [k for k in range(len(words) - 4) if words[k].isdigit() and words[k + 1] in _LENGTHS
              and words[k + 2] in ("by", "x") and words[k + 3].isdigit() and words[k + 4] in _LENGTHS]
    if metric:  # "The field is 100 m by 100 m": a size in metres, which no cell count checks
        words = words[:metric[0]] + words[metric[0] + 5:]
        return any(w in _WHOLE for w in words) and all(
            w in _ARTICLES or w in _SIZE_ADJECTIVES or w in _WHOLE or w in _COPULAS or w in _SIZE_GLUE for w in words)
    k = next((k for k in range(len(words) - 2)
              if words[k].isdigit() and words[k + 1] in ("by", "x") and words[k + 2].isdigit()), None)
    if k is None:
        return False
    rest = words[:k] + words[k + 3:]
    if (int(words[k]), int(words[k + 2])) in ((width, height), (height, width)) and all(w in _DESCRIBING for w in rest) \
            and (_opens(toks, i) or any(w in _WHOLE_SAID for w in rest)):
        return True  # "Ten by six paddock.", "the main field is 16 by 12", "twenty by twenty": a block the whole field's size
    whole = any(w in _WHOLE for w in rest)
    alone = bool(rest) and all(w in ("only", "just") or w in _SIZE_ADJECTIVES for w in rest)  # "Tiny shelf, only 5 by 5."
    if not (whole or alone or rest in (["cells"], ["squares"], ["it's"], ["it", "is"])) or not all(
            w in _ARTICLES or w in _SIZE_ADJECTIVES or w in _WHOLE or w in _COPULAS or w in _SIZE_GLUE
            or w in ("only", "just") for w in rest):
        return False  # "skip the 5 by 5 field in the corner": a block, for the region readers
    a, b = int(words[k]), int(words[k + 2])
    if (a, b) not in ((width, height), (height, width)):
        if not whole:
            return False  # "3 by 3 cells" alone may be a block said apart from its corner
        raise InstructionError(f"the instruction says a {a} by {b} field, but the field is {width} x {height}")
    return True


_SIZE_GLUE = {"cells", "squares", "size", "of"}
# Nouns that make a bare size the field's wherever it is said ("..., it's a twenty by twenty site today"); a size
# said after a place with no such noun is that place's ("Avoid the north-east corner, ten by six." on a 10 x 6
# field: the corner block is the whole field, not a quarter of it), so it is context only where it opens the text.
_WHOLE_SAID = _WHOLE | {"paddock", "meadow"}


_PLACE_SAID = {"corner", "corners", "block", "blocks", "quadrant", "quarter", "half", "edge", "side", "row", "rows",
               "column", "columns", "col", "cols", "cell", "cells", "square", "squares", "north", "south", "east",
               "west", "ne", "nw", "se", "sw", "northeast", "northwest", "southeast", "southwest", "(", "[",
               "it", "that", "this", "there", "hazard", "obstacle"}


def _opens(toks: list[Token], i: int) -> bool:
    """Whether no place (nor a word for one) is said before token ``i`` ("Big job today, twenty by twenty.",
    "Right, listen up. Big one today, forty by forty."): after "the north-east corner" a size is the corner's."""
    return not any(t.text in _PLACE_SAID for t in toks[:i])
# The words of a clause that says the field's own size and nothing else ("Ten by six paddock.", "it's a twenty
# by twenty site today", "Big job today, twenty by twenty", "Our patch is 14 by 10"): a block the size of the
# whole field lies in no corner, it is the field. Only words that describe: a word the reader does not know
# ("Twelve by eight minefield") or any verb keeps the clause for the region readers (refused, or a block).
_DESCRIBING = (_ARTICLES | _SIZE_ADJECTIVES | _FIELD_NOUNS | _COPULAS | _SIZE_GLUE | {"only", "just"}
               | {"block", "pen", "patch", "plot", "yard", "lot", "enclosure", "rectangle", "square", "one", "job",
                  "main", "whole", "entire", "total", "overall", "full", "search", "survey", "working", "today", "here",
                  "now", "so", "our", "my", "your", "that's", "it's", "there's", "we're"})
_LENGTHS = {"m", "metre", "metres", "meter", "meters", "ft", "feet", "km", "yards", "yd"}


def _cell_size(toks: list[Token], i: int, end: int) -> bool:
    """"each cell is 10 m", "a square is 25 metres across", "cells are 5 m wide": the size of a cell."""
    words = [t.text for t in toks[i:end]]
    k = int(bool(words) and words[0] in ("each", "every", "a", "one", "the"))
    if k >= len(words) or words[k] not in ("cell", "cells", "square", "squares", "grid"):
        return False
    k += 1 + (k + 1 < len(words) and words[k + 1] == "square")
    tail = words[k:]
    return (len(tail) >= 3 and tail[0] in _COPULAS and tail[1].isdigit() and tail[2] in _LENGTHS
            and all(w in ("across", "wide", "square", "by", "on", "a", "side", "each") or w.isdigit() or w in _LENGTHS
                    for w in tail[3:]))


def _described_field(toks: list[Token], i: int, end: int) -> bool:
    words = [t.text for t in toks[i:end]]
    return (any(w in _FIELD_NOUNS for w in words) and any(w in _SIZE_ADJECTIVES for w in words)
            and all(w in _FIELD_NOUNS or w in _SIZE_ADJECTIVES or w in _ARTICLES for w in words))


def _own_position(toks: list[Token], i: int, end: int) -> bool:
    words = [t.text for t in toks[i:end]]
    k = int(bool(words) and words[0] in ("the", "our", "my"))
    if words[k:k + 3] == ["take", "off", "point"]:
        words = words[:k] + ["takeoff"] + words[k + 2:]
    nouns = 0
    if k + 1 < len(words) and words[k] in _OWN_FIRSTS and words[k + 1] in _OWN_TAILS:
        k, nouns = k + 2, 1
    elif k < len(words) and words[k] in _OWN_NOUNS:
        k, nouns = k + 1, 1
    if k + 1 < len(words) and words[k] in _COPULAS and words[k + 1] in _PLACED:
        del words[k + 1]  # "our van is parked at (0, 0)"
    if not nouns or k + 2 >= len(words) or words[k] not in _COPULAS or words[k + 1] not in _AT:
        return False
    place = words[k + 2:]
    return all(w.isdigit() or w in _PLACE_GLUE or (w in _REGION_WORDS and (w,) not in _LEX) or w in SHAPE_WORDS
               for w in place)


def _seeing(toks: list[Token], i: int, end: int) -> bool:
    words = [t.text for t in toks[i:end]]
    if len(words) < 4 or words[0] not in _SEERS or words[1] not in _CAN or words[2] not in _SEE:
        return False
    for obj in _SEEN:
        if tuple(words[3:3 + len(obj)]) == obj:
            rest = words[3 + len(obj):]
            return not rest or rest[0] == "from" and not any(
                w in _REGION_WORDS or w in SHAPE_WORDS or w.isdigit() for w in rest[1:] if w not in ("the", "here", "above"))
    return False


_WEATHER = {"wind", "winds", "gusts", "breeze", "rain", "drizzle", "fog", "mist", "cloud", "visibility"}
_WEATHER_WORDS = {"is", "are", "was", "blowing", "gusting", "coming", "from", "out", "of", "the", "strong", "light",
                  "moderate", "steady", "about", "around", "up", "to", "at", "and", "with", "good", "poor", "low",
                  "high", "fresh", "gentle", "today", "now"}
_REFERRING = {"it", "that", "there", "them", "this", "those", "these"}


def _weather(toks: list[Token], i: int, end: int) -> bool:
    """"Wind is 20 knots from the west": a weather clause (a weather noun first, then only weather
    words, compass words, numbers and units); "from the west" is where the wind comes from."""
    words = [t.text for t in toks[i:end]]
    k = int(bool(words) and words[0] == "the")
    if k >= len(words) or words[k] not in _WEATHER:
        return False
    return all(w in _WEATHER_WORDS or w in _COMPASS or w.isdigit() or w in _WEATHER_UNITS or w == "-"
               for w in words[k + 1:])


_COMPASS = {"north", "south", "east", "west", "northerly", "southerly", "easterly", "westerly", "ne", "nw", "se",
            "sw", "northeast", "northwest", "southeast", "southwest", "northern", "southern", "eastern", "western"}
_WEATHER_UNITS = {"knots", "kt", "kts", "mph", "kph", "kmh", "m", "s", "km", "metres", "meters", "per", "hour", "second"}


_SAFE = {"fine", "ok", "okay", "safe", "good", "harmless"}


def _said_safe(toks: list[Token], i: int, end: int) -> bool:
    """"column 3 is fine", "row 2 is OK now": words of a place only, "is" / "are", then a word of
    safety: the place needs nothing done (its cells keep the default)."""
    words = [t.text for t in toks[i:end]]
    k = next((k for k, w in enumerate(words) if w in ("is", "are", "'s")), None)
    if not k or not all(w.isdigit() or w in _PLACE_GLUE or w in SHAPE_WORDS or (w in _REGION_WORDS and (w,) not in _LEX)
                        for w in words[:k]):
        return False
    tail = [w for w in words[k + 1:] if w not in ("now", "again", "actually", "after", "really", "totally")]
    return tail == ["all", "right"] or (len(tail) == 1 and tail[0] in _SAFE)


def _referred_to(toks: list[Token], end: int) -> bool:
    """A word after the clause, in its sentence or the next, refers back ("Our truck is at (0, 11),
    keep off that cell", "Our van is parked at (0, 0). Start there")."""
    k, ends = end, 0
    while k < len(toks) and ends < 2:
        ends += toks[k].text in _ENDS
        if toks[k].text in _REFERRING:
            return True
        k += 1
    return False


def _parenthetical(toks: list[Token], i: int) -> int:
    """End of "(the highway)", "(power line)" at ``i``: a bracket of words we do not know (and
    articles), a name or a reason said of the place before it; or 0 (a bracket with any word we
    read, "(danger)", "(3, 4)", is read as before)."""
    if toks[i].text != "(":
        return 0
    k = i + 1
    while k < len(toks) and k - i <= 5 and toks[k].text != ")":
        k += 1
    if k >= len(toks) or toks[k].text != ")" or k == i + 1:
        return 0
    words = [t.text for t in toks[i + 1:k]]
    if any(not w.isalpha() or w in _REGION_WORDS or w in SHAPE_WORDS for w in words) or any(
            tuple(words[a:b]) in _LEX for a in range(len(words)) for b in range(a + 1, len(words) + 1)):
        return 0  # "(off limits)", "(danger)", "(row 3)": read
    return k + 1


def context_at(toks: list[Token], i: int, width: int, height: int) -> tuple[int, str] | None:
    """The end of a clause of context starting at token ``i`` and what it is, or None."""
    bracket = _parenthetical(toks, i)
    if bracket:
        return bracket, NOTE
    if not _starts_clause(toks, i) or toks[i].text in _CLAUSE_ENDS:
        return None
    end = _clause_end(toks, i)
    if _field_size(toks, i, end, width, height) or _described_field(toks, i, end):
        return end, "context (the field described), not a task"
    if _cell_size(toks, i, end):
        return end, "context (the size of a cell), not a task"
    if _said_safe(toks, i, end):
        return end, "context (a place said to be safe), not a task"
    if _weather(toks, i, end):
        return end, "context (the weather), not a task"
    if _own_position(toks, i, end) and not _referred_to(toks, end):
        return end, "context (where the operator's own things are), not a task"
    if _seeing(toks, i, end):
        return end, "context (what can be seen of a place said before), not a task"
    return None
