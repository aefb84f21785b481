"""Stage 4b: numbers that cannot be places. A number said as a measure ("a thirty metre mast"),
a time ("until 1400", "for 20 minutes"), a name ("Engine 4 to drone") or a count of things
("one transformer") says nothing about which cells: the lexer reads it as an aside (noted in
the read-back), never as an unread number beside a prohibition. Each rule is narrow: a number
that could still shape a region ("20 m wide", "stay 30 m away from") is left unread as before.

The rules, exactly (tokens after typo correction):

* measure: a number, then a unit of length, height, weight, speed or angle, unless a distance
  or shape word follows the unit ("away", "from", "clear", "around", "wide", "deep", a region word);
  with "below" / "above" / "under" before it, a height ("do not fly below 50 m there");
* time: a number, then a unit of time or a clock word ("minutes", "hours", "pm", "utc"); or a
  clock time (hhmm with hh <= 24 and mm < 60, or h:mm) after a time word ("until", "by", "at" ...);
  "next" / "past" ... before a duration ("for the next 30 minutes", "the next hour");
* name: after a noun of a crew or vehicle ("drone", "team", "unit", "engine" ...), a number then a
  verb or a call word ("Camera drone two is working ...");
  at a sentence start, a word that is no region word, then a number, then "here",
  "calling", "reporting", "speaking", ":", "to" + an addressee ("Engine 4 to drone") or a verb
  ("Helicopter 2 is refuelling at (0, 0)");
* count: after a sentence start, a comma or a verb of being / having / finding, a number, then
  a word that is no place, line, shape or action ("there is one transformer", "two hikers were
  seen"); after "the", only when a place with a number follows ("the 3 pylons in row 6"); a
  number and a word like "hazard" / "things" before a colon ("one obstacle: ..."); at a sentence
  start, a number, then at most five words with a plural that is no line or shape word, then a
  colon ("Two no-go zones: column 0 and row 19": the list after the colon names the places).
"""

from __future__ import annotations

from skypilot.instruction.context import NOTE, context_at
from skypilot.instruction.lexicon import _FILLER, _LEX, _NUM_WORDS, _REGION_WORDS, SHAPE_WORDS, VOCABULARY
from skypilot.instruction.lexicon_marks import SENTENCE_ENDS
from skypilot.instruction.tokens import Token

_LENGTH_UNITS = {
    "m", "metre", "metres", "meter", "meters", "ft", "feet", "foot", "km", "kilometre", "kilometres",
    "kilometer", "kilometers", "mile", "miles", "yard", "yards", "yd", "yds", "cm", "mm", "inch", "inches",
    "kg", "kilo", "kilos", "tonne", "tonnes", "ton", "tons", "percent", "degrees", "degree", "knots", "kt",
    "kts", "kph", "kmh", "mph", "storey", "storeys", "story", "stories", "agl", "amsl",
    # electricity and pressure ("a 132 kV line"): a measure of the thing, never of a place
    "kv", "v", "volt", "volts", "kilovolt", "kilovolts", "amp", "amps", "kw", "mw", "kilowatt", "megawatt", "bar", "psi",
}
_TIME_UNITS = {
    "minute", "minutes", "min", "mins", "hour", "hours", "hr", "hrs", "h", "seconds", "sec", "secs",
    "am", "pm", "o'clock", "utc", "gmt", "z", "zulu", "local", "hundred",
}
_TIME_WORDS = {"until", "till", "til", "by", "at", "from", "before", "after", "since", "around", "about", "to"}
# after a measure, these make it a distance or a size of a region: left unread (refused beside a prohibition)
_DISTANCE_WORDS = {"away", "from", "clear", "around", "round", "of", "off", "out", "beyond", "past", "radius",
                   "buffer", "margin", "distance", "either", "each", "wide", "deep", "thick", "broad", "across",
                   "in", "inside", "within", "outside", "into", "square", "squared", "x", "by"}
# after a count, these make it a distance from a hazard, not a count of things ("Two either side.", "2 all round"; V1-9)
_DISTANCE_NEXT = {"either", "each", "away", "clear", "off", "around", "round", "back", "all"}
_ENDPOINT_VERBS = {"start", "begin", "starting", "beginning", "launch", "land", "end", "finish", "return", "off"}
_SPAN_WORDS = {"next", "coming", "past", "last", "following"}
_TIME_NOUNS = {"hour", "hours", "minute", "minutes", "day", "days", "week", "while", "half-hour", "fortnight"}
_NAME_VERBS = {"is", "was", "has", "will", "reports", "says", "needs", "are"}  # "Helicopter 2 is refuelling at (0, 0)"
_AREA_WORDS = {"strip", "strips", "band", "bands", "stripe", "lane", "patch", "block", "blocks", "square", "squares",
               "area", "areas", "zone", "zones", "section", "corridor", "radius", "circle", "box", "rectangle", "part",
               "region", "sector", "portion", "stretch", "swath", "margin"}
# nouns of a crew or vehicle that a number names wherever they stand ("the survey team three is in column 0")
_NAMED_NOUNS = {"drone", "team", "unit", "crew", "engine", "truck", "car", "boat", "heli", "helicopter", "chopper",
                "squad", "ladder", "medic", "tower", "callsign", "vehicle", "van", "rig", "dog", "patrol"}
_CALL_WORDS = {"here", "calling", "reporting", "speaking", ":", "copy", "copies", "roger", "acknowledges"}
_ADDRESSEES = {"drone", "pilot", "operator", "uav", "base", "control", "command", "all", "everyone", "team",
               "aircraft", "copter", "air"}
_COUNT_LEADS = {",", ":", "is", "are", "was", "were", "with", "has", "have", "had", "saw", "see", "seen",
                "spotted", "found", "there", "about", "approximately", "approx", "around", "some", "another", "only",
                "nearly", "almost", "perhaps", "maybe"}
_LABEL_NOUNS = {"hazard", "hazards", "obstacle", "obstacles", "thing", "things", "issue", "issues", "problem",
                "problems", "note", "notes", "change", "changes", "item", "items", "request", "requests", "task", "tasks"}
_SENTENCE_ENDS = SENTENCE_ENDS


ASIDE_MARK = "<aside>"  # the text of the one token an aside is folded into
NOTE_MARK = "<note>"  # ... and a note in brackets: unread words (a reason, a name) that never cut the phrase


def fold_asides(clean: str, toks: list[Token], width: int, height: int) -> tuple[list[Token], list[str]]:
    """The tokens with each aside folded into one ``ASIDE_MARK`` token (so no region reader
    reads "column 2 until 1630" as a range), and a note per aside for the read-back. A field
    size said that is not the field's is an error (the operator means another field)."""
    out: list[Token] = []
    notes: list[str] = []
    i = 0
    while i < len(toks):
        found = context_at(toks, i, width, height) or aside_at(toks, i)
        if found is None:
            out.append(toks[i])
            i += 1
            continue
        end, what = found
        notes.append(f"'{clean[toks[i].start:toks[end - 1].end]}' read as {what}")
        out.append(Token(NOTE_MARK if what == NOTE else ASIDE_MARK, toks[i].start, toks[end - 1].end))
        i = end
    return out, notes


def _thing(word: str) -> bool:
    """``word`` may name things, never a place, a line, a shape or an action."""
    return word not in VOCABULARY or (word not in _REGION_WORDS and word not in SHAPE_WORDS and (word,) not in _LEX
                                      and word not in _FILLER)


def _name_at(toks: list[Token], i: int) -> bool:
    """A call sign at ``i``: at a sentence start (or after "and" and another call sign), a word that is no
    region word, a number, then "here" / "calling" / ":" / "to" + an addressee / a verb / ", over"."""
    t, lead = toks[i], _word(toks, i - 1)
    listed = lead == "and" and _word(toks, i - 2).isdigit() and _word(toks, i - 3).isalpha()
    if not (i == 0 or lead in _SENTENCE_ENDS or listed) or not t.is_word or t.text in _REGION_WORDS or (
            t.text in SHAPE_WORDS or t.text in SIZE_NAMES or (t.text in VOCABULARY and t.text not in _FILLER)):
        return False
    if i + 1 >= len(toks) or not toks[i + 1].is_num:
        return False
    after, then = _word(toks, i + 2), _word(toks, i + 3)
    return (after in _CALL_WORDS or after in _NAME_VERBS or (after == "to" and then in _ADDRESSEES)
            or (after == "," and then in ("over", "come", "this", "copy", "calling"))
            or (after == "and" and then.isalpha() and then not in _REGION_WORDS and _word(toks, i + 4).isdigit()))


# words a size is said with: never a call sign's name ("Never fly over (5,5), Setback Two, over." read 'Two' as a
# name and dropped the size; R2 s21, found attacking its own call-sign rule in reading_state)
SIZE_NAMES = {"radius", "width", "depth", "clearance", "setback", "diameter", "spread", "extent", "size", "range",
              "plus", "times", "extra", "length", "breadth", "thickness", "zone", "area", "band", "belt", "circle",
              "standoff", "offset", "margin", "buffer", "berth", "gap", "allowance", "halo", "ring", "cushion", "wide",
              "distance", "border", "perimeter", "clear", "cells", "cell", "squares", "square", "rows", "columns"}
_NUMBER_NOUNS = {"number", "no", "nr", "num", "the", "a", "an", "every", "each", "all", "only", "just", "first", "last"}
_NATO = {"alpha", "alfa", "bravo", "charlie", "delta", "echo", "foxtrot", "golf", "hotel", "india", "juliet", "juliett",
         "kilo", "lima", "mike", "november", "oscar", "papa", "quebec", "romeo", "sierra", "tango", "uniform",
         "victor", "whiskey", "whisky", "xray", "x-ray", "yankee", "zulu"}


def _called(toks: list[Token], i: int) -> bool:
    """The number at ``i`` is part of a call sign wherever it stands: after a radio letter word ("Sierra Two",
    "tango one"), a crew or vehicle noun or a name we do not know, then "to" + an addressee, a verb, a call
    word, "this is" or a sentence end ("Linesman Two to drone", "Cave Rescue Two to drone.", "team three is in");
    or after "this is" + a word ("this is ranger two"), or an addressee that opens its sentence ("drone one
    this is ...")."""
    prev, after, then = _word(toks, i - 1), _word(toks, i + 1), _word(toks, i + 2)
    if prev in _REGION_WORDS or prev in SHAPE_WORDS or not prev.isalpha() or prev in _NUMBER_NOUNS or prev in SIZE_NAMES:
        return False  # "row two to four", "the top two": a place; "Setback Two": a size
    # ", over" after a name and a number is a sign-off only where the name opens its sentence ("Hawk Two, over."):
    # mid-sentence it may be the avoided thing or its size ("Avoid the pylon at (4, 4), Expand Two, over.", "Avoid
    # (3, 3) and Paddock Two, over." dropped the size / the place; V1-4, S3 s21)
    signs_off = after == "," and then in ("over", "come", "this", "copy", "calling", "the") and (
        i < 2 or _word(toks, i - 2) in _SENTENCE_ENDS)
    said = (after == "to" and then in _ADDRESSEES) or after in _NAME_VERBS or after in _CALL_WORDS or (
        (after, then) == ("this", "is")) or signs_off
    named = prev in _NATO or prev in _NAMED_NOUNS or prev not in VOCABULARY
    if named and (said or prev in _NATO):
        return True
    opens = i < 2 or _word(toks, i - 2) in _SENTENCE_ENDS or _word(toks, i - 2) in ("to", "from")
    this_is = ("this", "is") in ((_word(toks, i - 2), prev), (_word(toks, i - 3), _word(toks, i - 2)))
    return this_is or (prev in _ADDRESSEES and opens and after not in _REGION_WORDS)


def _counted_at(toks: list[Token], i: int) -> bool:
    """"the 3 pylons in row 6": after "the", a count when the things are then put at a place said
    with a number ("in row 6", "at (3, 4)"), so the count never stands for lines of the field."""
    if _word(toks, i - 1) not in ("the", "those", "these") or _word(toks, i + 2) not in _AT_PLACE:
        return False
    return any(t.is_num for t in toks[i + 3:i + 6])


def _list_count_at(toks: list[Token], i: int) -> bool:
    """"Two no-go zones: column 0 and row 19", "Three areas to avoid today: ...": at a sentence start, a
    number, then at most five words before a colon, one of them a plural that is no line or shape word;
    the places are the list after the colon, so the number counts them and is none itself."""
    if not _number(toks[i]) or not (i == 0 or _word(toks, i - 1) in _SENTENCE_ENDS):
        return False
    j = i + 1
    while j < len(toks) and j <= i + 5 and toks[j].is_word and toks[j].text not in _NO_LIST_WORDS and (
            toks[j].text not in _REGION_WORDS and toks[j].text not in SHAPE_WORDS):
        j += 1
    plural = any(t.text.endswith("s") and len(t.text) > 3 for t in toks[i + 1:j])
    return j > i + 1 and _word(toks, j) in (":", "-") and plural


_CELL_WORDS = {"cell", "cells", "square", "squares", "at", "point", "position", "spot", "location"}
_NO_LIST_WORDS = {"by", "x", "wide", "deep", "thick", "across", "metres", "meters", "m", "lines", "strips", "bands",
                  "squares", "stripes", "lanes", "blocks", "tiles"}
_AT_PLACE = {"in", "on", "at", "along", "near", "by", "across", "inside", "around"}


def _number(t: Token) -> bool:
    return t.is_num or t.text in _NUM_WORDS


def _word(toks: list[Token], i: int) -> str:
    return toks[i].text if 0 <= i < len(toks) else ""


def _clock(toks: list[Token], i: int) -> int:
    """End of a clock time at ``i`` ("1400", "14:30", "9:05"), or 0."""
    t = toks[i]
    if not t.is_num:
        return 0
    if len(t.text) in (3, 4) and int(t.text[:-2]) <= 24 and int(t.text[-2:]) < 60:
        return i + 1
    if (len(t.text) <= 2 and int(t.text) <= 24 and _word(toks, i + 1) == ":" and i + 2 < len(toks)
            and toks[i + 2].is_num and len(toks[i + 2].text) == 2 and int(toks[i + 2].text) < 60
            and toks[i + 1].start == t.end and toks[i + 2].start == toks[i + 1].end):
        return i + 3
    return 0


def _ends_clock(toks: list[Token], i: int) -> bool:
    """A clock time ends just before ``i`` ("from 10:00 to 12:00")."""
    return any(_clock(toks, k) == i for k in range(max(0, i - 3), i))


def _measure(toks: list[Token], i: int) -> tuple[int, str] | None:
    """A number with a unit at ``i`` (a measure or a duration)."""
    if i >= len(toks) or not _number(toks[i]):  # "higher than" at the end: nothing measured
        return None
    k = i + 1 + (_word(toks, i + 1) == "-")  # "a thirty-metre mast"
    unit = _word(toks, k)
    if unit in _TIME_UNITS and unit != "hundred":
        return k + 1, "a time, not a place"
    if unit == "hundred" and _word(toks, k + 1) in ("hours", "hrs"):
        return k + 2, "a time, not a place"  # "fourteen hundred hours"
    if unit in _LENGTH_UNITS:
        after = _word(toks, k + 1)
        if (after in _DISTANCE_WORDS or after in SHAPE_WORDS or after in _REGION_WORDS - _FILLER
                or after in _AREA_WORDS or _word(toks, i - 1) in ("by", "x")):
            return None  # "stay 30 m away from", "a 20 m wide strip", "3 metre by 3 metre block": it may size the place
        return k + 1, "a measure, not a place"
    return None


def aside_at(toks: list[Token], i: int) -> tuple[int, str] | None:
    """The end of a number that cannot be a place, starting at token ``i``, and what it is;
    None where the words at ``i`` are no such aside."""
    t = toks[i]
    found = _measure(toks, i)
    if found is not None:
        return found
    if t.text in _TIME_WORDS and i + 1 < len(toks) and _word(toks, i - 1) not in _ENDPOINT_VERBS:
        end = _clock(toks, i + 1)  # ("start at 0900 in the corner": "start at" is kept for its place)
        if end and (t.text != "to" or _word(toks, i - 2) in _TIME_WORDS or _ends_clock(toks, i)):
            return end, "a time, not a place"
    if _clock(toks, i) and _word(toks, i - 1) in _TIME_WORDS and _word(toks, i - 2) in _ENDPOINT_VERBS:
        return _clock(toks, i), "a time, not a place"
    if t.text in ("below", "above", "under", "beneath", "lower", "higher") and i + 1 < len(toks):
        height = _measure(toks, i + 1 + (_word(toks, i + 1) == "than"))
        if height is not None and height[1].startswith("a measure"):
            return height[0], "a height, not a place"  # "do not fly below 50 m there"
    if t.text in _SPAN_WORDS and i + 1 < len(toks):
        if _word(toks, i + 1) in _TIME_NOUNS:
            return i + 2, "a time, not a place"  # "for the next hour"
        later = _measure(toks, i + 1)
        if later is not None and later[1].startswith("a time"):
            return later[0], "a time, not a place"  # "for the next 30 minutes": "next" is no "then"
    travel = _travel_at(toks, i)
    if travel:
        return travel, "a direction of travel, not a place"  # "work from west to east", "then head north"
    if _number(t) and _called(toks, i):
        return i + 1, "a name, not a place"  # "Camera drone two is ...", "Linesman Two to drone", "this is tango one"
    if _name_at(toks, i):
        return i + 2, "a name, not a place"  # "Engine 4 to drone:", "Unit 3 here", "Ladder 3 and Engine 5 are"
    if _number(t) and _word(toks, i + 1) in _LABEL_NOUNS and _word(toks, i + 2) in (":", "-"):
        return i + 2, "a count, not a place"  # "one obstacle: a pylon at (7, 3)": a list's label
    if _list_count_at(toks, i):
        return i + 1, "a count, not a place"  # "Two no-go zones: column 0 and row 19"
    lead = _word(toks, i - 1)
    paired = lead == "," and t.is_num and i >= 2 and toks[i - 2].is_num and (  # "cell 3,4 theres a hot spot":
        _word(toks, i - 3) in _CELL_WORDS or toks[i - 2].end == toks[i - 1].start == t.start - 1)  # a cell, no count
    if _number(t) and not paired and (i == 0 or lead in _SENTENCE_ENDS or lead in _COUNT_LEADS or _counted_at(toks, i)) and (
            i + 1 < len(toks)):
        k = i + 1
        sized = _measure(toks, k) if toks[k].is_num else None
        if sized is not None and sized[1].startswith("a measure"):
            k = sized[0]  # "two 50 m masts": the count of things a measure describes
        noun = _word(toks, k)
        if noun.isalpha() and _thing(noun) and noun not in _DISTANCE_NEXT and not any(
                tuple(x.text for x in toks[i:i + L]) in _LEX for L in range(2, 5)):  # "two passes" is a manner
            return k, "a count, not a place"  # "there is one transformer", "two hikers", "two wind pumps"
    return None


_OPPOSITE = {"north": "south", "south": "north", "east": "west", "west": "east", "northwards": "southwards",
             "southwards": "northwards", "eastwards": "westwards", "westwards": "eastwards"}
_TRAVEL_VERBS = {"work", "working", "head", "heading", "move", "moving", "travel", "travelling", "traveling",
                 "progress", "progressing", "proceed", "proceeding", "advance", "advancing", "continue", "continuing"}
_WAY_WORDS = {"your", "its", "the", "way", "then"}
_AFTER_TRAVEL = _SENTENCE_ENDS | {",", "and", "then", "from", "across", "through", "carefully", "slowly", "quickly",
                                   "fast", "as", "until", "till", "while", "-", "over", "along", "in", "on", "within"}


def _direction(word: str) -> str:
    """The compass direction ``word`` names as a way to go ("east", "eastwards", "eastward"), or ""."""
    base = word[:-1] if word.endswith("ward") and word + "s" in _OPPOSITE else word
    return base + "s" if base + "s" in _OPPOSITE and base.endswith("ward") else (base if base in _OPPOSITE else "")


def _travel_at(toks: list[Token], i: int) -> int:
    """The end of a direction of travel at ``i``, or 0: "from west to east" / "from the north to the south"
    (two opposite directions and no place noun or "of" after), or a verb of going on ("work", "head",
    "move" ...) then a direction ("work east", "head your way north", "move southwards") before a pause, a
    manner, a connective or a preposition (the direction alone is folded: the verb stays). The order of the sweep names no cells; read as a place it was the west half
    and the east half (a contradiction), or a refusal beside a prohibition."""
    if toks[i].text == "from":
        k = i + 1 + (_word(toks, i + 1) == "the")
        d1 = _direction(_word(toks, k))
        if not d1 or _word(toks, k + 1) != "to":
            return 0
        m = k + 2 + (_word(toks, k + 2) == "the")
        if _direction(_word(toks, m)) != _OPPOSITE[d1] or _word(toks, m + 1) not in _AFTER_TRAVEL | {""}:
            return 0
        return m + 1
    if not _direction(toks[i].text) or _word(toks, i + 1) not in _AFTER_TRAVEL | {""}:
        return 0
    k = i - 1  # the direction only: the verb stays the task's ("work east along row 4")
    while _word(toks, k) in _WAY_WORDS and k > i - 4:
        k -= 1
    return i + 1 if _word(toks, k) in _TRAVEL_VERBS else 0

