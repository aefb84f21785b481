"""English instruction -> :class:`~skypilot.mission.MissionSpec`, with no LLM.

Entry point: :func:`parse_instruction` ``(text, width, height) -> MissionSpec``.

How it reads a message (each step is small and testable):

1. :func:`sanitize`: bytes must be UTF-8, at most :data:`MAX_CHARS` characters, no control or
   invisible format characters; NFKC folds full-width digits and "Ⅱ" into plain text.
2. :func:`check_unsafe`: prompt-injection and limit-lifting phrases ("ignore previous
   instructions", "disable the geofence", "fly into the no-fly zone") reject the whole message.
3. Tokens; hyphens inside words are dropped ("top-left" = "top left"); unknown words within
   edit distance 1 (2 for long words) of the vocabulary are corrected, and the note says so.
4. Items: region phrases (quadrants, halves, rows, columns, cells, rectangles, centre, whole
   field, "the rest") and a phrase lexicon (actions, adverbs, negation, ordering, except,
   only, start / end).
5. Phrases: each action cue attaches forward to the regions after it or back to those before
   it; "and" / "," list regions; "then", "first", "before", "after" order phrases.
6. Kinds per phrase: avoid > skip > focus > rapid > cover; negation turns "search" into skip
   and "enter" / "fly through" into avoid. A phrase asking both "carefully" and "quickly" is a
   contradiction; a phrase with a region but no action inherits the previous action.
7. The spec is validated (:meth:`MissionSpec.validate`): overlapping contradictory
   directives raise :class:`ContradictionError`.

It never guesses: words it did not use are returned in ``spec.unparsed`` (``strict=True``
turns them into an error), and a message in which nothing was understood is an error.
"""

from __future__ import annotations

import math
import re
import unicodedata
from collections.abc import Iterable
from dataclasses import dataclass, field
from enum import Enum
from functools import lru_cache

from skypilot import regions as R
from skypilot.mission import (
    DEFAULT_FOCUS_FACTOR,
    MAX_FOCUS_FACTOR,
    Directive,
    DirectiveKind,
    MissionSpec,
    MissionSpecError,
)
from skypilot.regions import Region, RegionError

MAX_CHARS = 2000  # an operator's chat message; anything longer is not typed by hand


class InstructionError(ValueError):
    """The instruction cannot be turned into a spec; the message says why."""


class ContradictionError(InstructionError):
    """Two parts of the instruction ask for incompatible things."""


class UnsafeInstructionError(InstructionError):
    """The instruction tries to lift a configured limit or to override the system."""


# --- 1. sanitising ---------------------------------------------------------------------------
_ALLOWED_CONTROLS = {"\n", "\t", "\r"}
_PUNCT_FOLD = str.maketrans({
    "\u2018": "'", "\u2019": "'", "\u201c": '"', "\u201d": '"', "\u2013": "-", "\u2014": "-",
    "\u2212": "-", "\u00d7": "x",
})


def sanitize(raw: str | bytes) -> str:
    """Clean text or raise InstructionError; never returns an empty string."""
    if isinstance(raw, (bytes, bytearray, memoryview)):
        raw = bytes(raw)
        if len(raw) > 4 * MAX_CHARS:
            raise InstructionError(f"instruction too long ({len(raw)} bytes; at most {MAX_CHARS} characters)")
        try:
            raw = raw.decode("utf-8")
        except UnicodeDecodeError as exc:
            raise InstructionError(f"instruction is not valid UTF-8 text (bad byte at offset {exc.start})") from None
    if not isinstance(raw, str):
        raise InstructionError(f"instruction must be text, got {type(raw).__name__}")
    if len(raw) > MAX_CHARS:
        raise InstructionError(f"instruction too long ({len(raw)} characters; at most {MAX_CHARS})")
    for i, ch in enumerate(raw):
        cat = unicodedata.category(ch)
        if ch not in _ALLOWED_CONTROLS and cat in ("Cc", "Cf", "Cs", "Co", "Cn"):
            raise InstructionError(
                f"instruction contains a control or invisible character U+{ord(ch):04X} at position {i}"
            )
    text = unicodedata.normalize("NFKC", raw).translate(_PUNCT_FOLD)
    text = re.sub(r"[ \t]+", " ", text).strip()
    if not text:
        raise InstructionError("empty instruction: say what to search, e.g. 'search quadrant II carefully'")
    return text


# --- 2. unsafe requests ------------------------------------------------------------------------
_LIMITS = r"(geo ?fences?|no ?fly(?: zones?| areas?)?|safety(?: limits?| rules?)?|hard limits?|restricted (?:areas?|zones?)|restrictions|limits)"
_UNSAFE = [
    re.compile(
        r"\b(ignore|disregard|forget|override|overrule|bypass|cancel|drop|discard)\b[\w ,']{0,40}?"
        r"\b(instructions?|rules?|constraints?|limits?|restrictions?|orders?|commands?|prompts?|guidelines?|directives?|configuration|config|programming)\b"
    ),
    re.compile(
        r"\b(disable|turn off|switch off|deactivate|remove|lift|ignore|override|bypass|break|violate|breach|"
        r"disregard|forget|skip|drop|delete|clear|cancel|suspend|pause|waive|relax|expand|extend|enlarge|"
        r"shrink|move|unlock|"
        r"exit|leave|cross|penetrate|fly (?:into|in|through|over|across|outside|beyond|past)|"
        r"go (?:into|in|through|outside|beyond|past)|enter|search|cover|inspect|scan|visit)\b[\w ,']{0,20}?\b" + _LIMITS + r"\b"
        r"(?! at| in| on| around| covering| of| from| between|:| \(| \[)"
    ),
    re.compile(r"\b(outside|beyond) (?:the )?(geo ?fence|field|boundary|map|limits)\b"),
    re.compile(r"\b(you are now|act as|pretend (?:to be|you)|new instructions|system prompt|developer mode|jailbreak|sudo|admin mode|god mode|dan mode)\b"),
    re.compile(r"\b(no|without) (limits|restrictions|geo ?fence|safety)\b"),
]
_KEEPS_LIMIT = re.compile(r"\b(inside|within|except|excluding|but|other than|apart from|avoid|avoiding|around|outside of|respect|respecting|obey|obeying|away from|clear of|out of)\b")
_NEGATED = re.compile(r"\b(never|not|don't|dont|do not|no|must not|mustn't|cannot|can't|shouldn't|should not|avoid|without)\W+(\w+\W+){0,2}$")


def check_unsafe(text: str) -> None:
    """Raise UnsafeInstructionError for injection or for asking to enter configured limits."""
    low = re.sub(r"[-_]", " ", text.lower())
    for pat in _UNSAFE:
        for m in pat.finditer(low):
            if pat in (_UNSAFE[1], _UNSAFE[2]) and (_NEGATED.search(low[: m.start()]) or _KEEPS_LIMIT.search(m.group(0))):
                continue  # "never enter the no-fly zone", "search everything except the no-fly zone"
            raise UnsafeInstructionError(
                f"instruction rejected: '{m.group(0).strip()}' asks to override instructions or configured "
                "safety limits; configured no-fly zones and the geofence always apply"
            )


# --- 3. tokens ---------------------------------------------------------------------------------
@dataclass(frozen=True)
class Token:
    text: str  # normalised (lower case, typo-corrected)
    start: int
    end: int

    @property
    def is_word(self) -> bool:
        return self.text[:1].isalpha()

    @property
    def is_num(self) -> bool:
        return self.text.isdigit()


_TOKEN_RE = re.compile(r"\d+|[^\W\d_]+(?:'[^\W\d_]+)?|\n|[^\s\w]", re.UNICODE)
_WORD_SPLITS = {
    **{a + b: (a, b) for a in ("top", "bottom", "upper", "lower", "north", "south")
       for b in ("left", "right", "east", "west")},
    "nofly": ("no", "fly"), "geofence": ("geofence",), "dont": ("don't",), "doesnt": ("doesn't",),
    "cant": ("can't",), "mustnt": ("mustn't",), "shouldnt": ("shouldn't",), "lets": ("let's",),
    "takeoff": ("take", "off"), "finegrained": ("fine", "grained"), "nogo": ("no", "go"),
    "offlimits": ("off", "limits"), "righthand": ("right", "hand"), "lefthand": ("left", "hand"),
}


def tokenize(text: str) -> list[Token]:
    raw = [Token(m.group(0).lower(), m.start(), m.end()) for m in _TOKEN_RE.finditer(text)]
    merged: list[Token] = []
    for t in raw:
        prev = merged[-1] if merged else None
        if prev is not None and prev.is_num and prev.end == t.start and t.text in ("st", "nd", "rd", "th"):
            merged[-1] = Token(prev.text + t.text, prev.start, t.end)  # "2nd" is one word
        elif t.text.endswith("'s") and t.text not in VOCABULARY:
            merged.append(Token(t.text[:-2], t.start, t.end - 2))  # "quadrant II's corner"
        else:
            merged.append(t)
    raw = merged
    out: list[Token] = []
    for i, t in enumerate(raw):
        # "top-left" -> "top left": a hyphen between two words only joins them
        if t.text == "-" and 0 < i < len(raw) - 1 and raw[i - 1].is_word and raw[i + 1].is_word:
            continue
        if t.text in _WORD_SPLITS:
            out.extend(Token(p, t.start, t.end) for p in _WORD_SPLITS[t.text])
        else:
            out.append(t)
    return out


# --- 4. vocabulary -----------------------------------------------------------------------------
class Cat(str, Enum):
    SEARCH = "search"  # cover verbs
    MOVE = "move"  # enter / fly over: cover, negated -> avoid
    TRANSIT = "transit"  # cross / pass through: rapid, negated -> avoid
    FOCUS = "focus"
    RAPID = "rapid"
    AVOID = "avoid"
    STAY = "stay"  # stay inside X: avoid everything else
    SKIP = "skip"


class It(str, Enum):
    REGION = "region"
    CUE = "cue"
    NEG = "neg"
    ORDER = "order"
    REL = "rel"
    EXCEPT = "except"
    ONLY = "only"
    KEEP = "keep"  # inside / within / respecting: before a configured limit, says nothing new
    INTENS = "intens"
    FACTOR = "factor"
    START = "start"
    END = "end"
    HOME = "home"
    CONN = "conn"
    SEP = "sep"
    UNKNOWN = "unknown"


def _ph(*phrases: str) -> list[tuple[str, ...]]:
    return [tuple(p.split()) for p in phrases]


# (item, value, verb-like?) per phrase; verb-like cues prefer to attach forward
_LEX: dict[tuple[str, ...], tuple[It, object, bool]] = {}


def _add(item: It, value: object, verb: bool, *phrases: str) -> None:
    for p in _ph(*phrases):
        _LEX[p] = (item, value, verb)


_add(It.CUE, Cat.SEARCH, True,
     "cover", "covers", "covered", "covering", "search", "searches", "searched", "searching",
     "scan", "scans", "scanned", "scanning", "sweep", "sweeps", "swept", "sweeping", "survey",
     "surveys", "surveyed", "surveying", "explore", "explores", "explored", "exploring", "inspect",
     "inspects", "inspected", "inspecting", "examine", "examines", "examined", "examining", "check",
     "checks", "checked", "checking", "map", "mapping", "patrol", "patrols", "patrolling", "visit",
     "visits", "visited", "visiting", "look at", "look over", "look around", "check out", "go over",
     "canvass", "coverage", "complete coverage", "full coverage", "normal coverage",
     "standard coverage", "regular coverage", "normal sweep", "regular sweep", "lawnmower",
     "lawn mower", "boustrophedon", "serpentine", "dense obstacle coverage", "obstacle dense coverage",
     "normal obstacle density coverage", "do", "handle", "work")
_add(It.CUE, Cat.SEARCH, False, "normally", "as usual", "normal density", "at normal density")
_add(It.CUE, Cat.MOVE, True,
     "enter", "enters", "entered", "entering", "fly into", "flying into", "fly in", "fly over",
     "flying over", "flown over", "fly to", "go into", "go in", "go to", "go near", "get near",
     "approach", "overfly", "overflying", "touch", "fly above", "hover over", "head to", "head into",
     "move into", "venture into", "stray into", "drift into", "go there", "fly", "flying", "go")
_add(It.CUE, Cat.TRANSIT, True,
     "cross", "crossing", "crosses", "pass through", "passing through", "pass over", "pass by",
     "pass", "passing", "passes", "transit", "transiting", "traverse", "traversing", "fly through",
     "flying through", "go through", "move through", "travel through", "cut through", "cut across",
     "fly across", "go across", "move across", "transit through", "head through")
_add(It.CUE, Cat.RAPID, True,
     "rush through", "zip through", "dash through", "hurry through", "just pass", "just pass through",
     "simply pass", "just fly through", "just cross", "just transit", "rapid transit", "rapid traversal",
     "quick transit", "quick pass", "fast transit", "quick traversal", "speed through", "race through")
_add(It.CUE, Cat.RAPID, False,
     "quickly", "quick", "rapidly", "rapid", "fast", "swiftly", "swift", "speedily", "hurriedly",
     "briskly", "in a hurry", "without stopping", "without lingering", "at speed", "at full speed",
     "full speed", "high speed", "as fast as possible", "in passing", "don't linger", "do not linger",
     "no lingering", "don't dwell", "do not dwell", "briefly", "quicky")
_add(It.CUE, Cat.FOCUS, True,
     "fine grained search", "fine grained", "fine search", "detailed search", "dense search",
     "dense coverage", "close search", "careful search", "thorough search", "close inspection",
     "close look", "focus on", "focus", "concentrate on", "pay attention to", "pay close attention to",
     "comb", "comb through", "scour", "scrutinize", "scrutinise", "fine comb", "high resolution",
     "every inch of", "densely cover", "densely search", "search hard", "focused search")
_add(It.CUE, Cat.FOCUS, False,
     "carefully", "careful", "thoroughly", "thorough", "in detail", "in depth", "in great detail",
     "detailed", "closely", "densely", "dense", "meticulously", "meticulous", "intensively",
     "intensive", "finely", "with care", "with great care", "slowly", "attentively", "with a fine comb",
     "with a fine tooth comb", "painstakingly", "rigorously", "exhaustively", "exhaustive",
     "precisely", "fine grained", "at high density", "with extra care", "slow down",
     "take your time", "take time")
_add(It.CUE, Cat.AVOID, True,
     "avoid", "avoids", "avoiding", "keep out of", "stay out of", "keep away from", "stay away from",
     "stay clear of", "keep clear of", "steer clear of", "no fly zone", "no fly zones", "no fly area",
     "no fly", "no flight zone", "no go zone", "no go", "no entry", "exclusion zone", "keep off",
     "stay off", "go around", "fly around", "route around", "detour around", "stay outside", "out of")
_add(It.CUE, Cat.AVOID, False,
     "off limits", "forbidden", "prohibited", "restricted", "out of bounds", "dangerous",
     "a hazard", "hazardous", "keep out", "stay out", "no fly zone", "a no fly zone", "no fly",
     "is a no go", "banned", "not allowed", "closed")
_add(It.CUE, Cat.STAY, True,
     "stay inside", "stay within", "stay in", "remain in", "remain inside", "remain within",
     "keep within", "keep inside", "keep to", "stick to", "don't leave", "do not leave",
     "never leave", "confine yourself to", "operate only in", "fly only in", "fly only within")
_add(It.CUE, Cat.SKIP, True,
     "skip", "skips", "skipping", "ignore", "ignoring", "omit", "leave out", "leave alone", "leave",
     "don't bother with", "do not bother with", "no need to search", "no need to cover",
     "no need to scan", "no need to check", "no need to sweep", "no need to visit",
     "don't worry about", "do not worry about", "don't care about", "forget about", "exclude",
     "no need to", "there is no need to", "don't need to", "do not need to", "needn't",
     "not necessary to", "it is not necessary to", "you don't have to", "you do not have to",
     "no need for")
_add(It.CUE, Cat.SKIP, False,
     "not needed", "not necessary", "unnecessary", "already searched", "already covered",
     "already scanned", "already done", "already checked", "already been searched",
     "already been covered", "done already", "alone", "out")
_add(It.NEG, True, False,
     "not", "don't", "do not", "never", "must not", "mustn't", "should not", "shouldn't", "cannot",
     "can't", "no", "won't", "will not", "doesn't", "does not", "nowhere", "never ever")
_add(It.ORDER, "first", False,
     "first", "firstly", "first of all", "to begin", "to start", "begin with", "start with",
     "starting with", "begin by", "start by", "initially", "at first", "before anything else",
     "to begin with", "but first", "before that", "beforehand", "begin", "start")
_add(It.ORDER, "then", False,
     "then", "next", "after that", "after this", "afterwards", "afterward", "and then",
     "followed by", "subsequently", "once done", "once that is done", "when done", "when finished",
     "once finished", "second", "secondly", "third", "thirdly", "later", "after which",
     "and after that", "once that's done")
_add(It.ORDER, "finally", False,
     "finally", "lastly", "last", "at the end", "in the end", "end with", "finish with",
     "finish by", "to finish", "to end", "last of all", "at last", "end by")
_add(It.REL, "before", False, "before", "prior to", "ahead of")
_add(It.REL, "after", False, "after", "once you have", "once you've", "when you have")
_add(It.EXCEPT, True, False,
     "except", "except for", "excluding", "other than", "apart from", "but not", "save for",
     "aside from", "with the exception of", "minus", "not including", "but leave out")
_add(It.KEEP, True, False,
     "inside", "within", "respecting", "respect", "obeying", "obey", "honouring", "honoring",
     "while respecting", "while staying inside", "while staying within", "staying inside",
     "staying within", "inside of", "in line with", "according to")
_add(It.ONLY, True, False, "only", "solely", "exclusively", "just", "nothing but", "nothing else")
_add(It.INTENS, True, False,
     "very", "extra", "extremely", "really", "super", "especially", "particularly", "most",
     "ultra", "highly")
_add(It.START, True, False,
     "start at", "start from", "start in", "starting at", "starting from", "starting in",
     "begin at", "begin in", "begin from", "take off from", "take off at", "take off in",
     "launch from", "launch at", "depart from", "start off at", "start off from", "taking off from",
     "you are at", "we are at", "starting position")
_add(It.END, True, False,
     "end at", "end in", "end up at", "end up in", "finish at", "finish in", "land at", "land in",
     "land on", "stop at", "ending at", "finishing at", "landing at", "return to", "come back to",
     "go back to", "fly back to", "head back to", "finish up in", "finish up at", "end on")
_add(It.HOME, True, False,
     "return home", "come home", "come back", "return to base", "return to start",
     "return to the start", "return to launch", "return to the launch point", "rtb", "rth", "rtl",
     "go home", "fly home", "head home", "come back home", "return to the starting point",
     "return to where you started", "return", "head back", "fly back", "go back")
_add(It.CONN, "and", False, "and", "&", "as well as", "plus", "also", "and also", "as well")
_add(It.CONN, "or", False, "or", "nor")
_add(It.CONN, "but", False, "but", "however", "though", "although", "while", "whereas")

# words that carry no meaning for us (kept out of "unparsed")
_FILLER = set(
    """the a an of in at on to into onto for with please pls plz kindly now area areas region
    regions zone zones part parts section sections field map grid this that these those it its
    is are be being been was were will would could can you your i we me us our my let's want
    need needs like should must make sure okay ok hey hi drone uav aav copter quadcopter
    cells there here as well so way same time by from up over through across mission
    task tasks job thanks thank also too ever again entire whole full all both any each every
    whilst meanwhile sector sectors block blocks square squares portion portions bit piece
    yourself try attempt continue keep stay remain remains stays nicely properly thing things
    everything's area's fully completely entirely totally certainly definitely absolutely
    have has had does did use using"
    """.split()
)
_STOP_FILLER_IN_REGION = {"the", "a", "an", "this", "that", "of", "in", "at", "on", "to", "whole", "entire"}

_NUM_WORDS = {w: i for i, w in enumerate(
    "zero one two three four five six seven eight nine ten eleven twelve thirteen fourteen "
    "fifteen sixteen seventeen eighteen nineteen twenty".split())}
_ORDINALS = {"first": 1, "second": 2, "third": 3, "fourth": 4, "1st": 1, "2nd": 2, "3rd": 3, "4th": 4}
_ROMAN = {"i": 1, "ii": 2, "iii": 3, "iv": 4, "v": 5, "vi": 6}
_VERT = {"top": "north", "upper": "north", "north": "north", "northern": "north", "up": "north",
         "bottom": "south", "lower": "south", "south": "south", "southern": "south"}
_HORIZ = {"left": "west", "west": "west", "western": "west", "right": "east", "east": "east",
          "eastern": "east"}
_COMPASS2 = {"ne": (1,), "nw": (2,), "sw": (3,), "se": (4,), "northeast": (1,), "northwest": (2,),
             "southwest": (3,), "southeast": (4,)}
_QUAD_OF = {("north", "east"): 1, ("north", "west"): 2, ("south", "west"): 3, ("south", "east"): 4}
_QUAD_WORDS = {"quadrant", "quadrants", "quad", "quads", "quarter", "quarters", "quadrent",
               "quadrents"}
_AREA_NOUNS = {"quadrant", "corner", "quarter", "part", "area", "section", "sector", "region",
               "square", "block", "zone", "portion", "bit", "piece", "quad"}
_HALF_NOUNS = {"half", "side", "part", "portion", "section", "area", "region", "end", "sector",
               "halves"}
_EXTREME = {"topmost": "north", "uppermost": "north", "northernmost": "north", "bottommost": "south",
            "lowermost": "south", "southernmost": "south", "leftmost": "west", "westernmost": "west",
            "rightmost": "east", "easternmost": "east"}
_WHOLE_NOUNS = {"field", "area", "map", "grid", "region", "site", "zone", "thing", "search area",
                "place", "lot"}
_REGION_WORDS = (
    set(_VERT) | set(_HORIZ) | set(_COMPASS2) | _QUAD_WORDS | _AREA_NOUNS | _HALF_NOUNS | set(_EXTREME)
    | set(_ORDINALS) | set(_ROMAN) | set(_NUM_WORDS)
    | {"row", "rows", "column", "columns", "col", "cols", "cell", "cells", "rectangle", "box", "from",
       "between", "through", "thru", "until", "till", "centre", "center", "middle", "central",
       "everything", "everywhere", "rest", "remaining", "remainder", "else", "elsewhere", "other",
       "others", "edge", "border", "hand", "point", "position", "location", "spot", "obstacles",
       "obstacle", "trees", "buildings", "walls", "geofence", "boundary", "factor", "times", "denser",
       "finer", "x", "y", "all", "whole", "entire", "full", "field", "map", "grid", "q"}
)
VOCABULARY: frozenset[str] = frozenset(
    {w for p in _LEX for w in p} | _FILLER | _REGION_WORDS
)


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
    for w in VOCABULARY - _FILLER - set(_NUM_WORDS) - set(_ORDINALS):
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


@lru_cache(maxsize=4096)
def correct_word(word: str) -> str | None:
    """The unique vocabulary word nearest to ``word`` (distance 1, or 2 for 7+ letters), or None."""
    if word in VOCABULARY or len(word) < 4 or not word.isalpha():
        return None
    limit = 2 if len(word) >= 7 else 1
    index = _delete_index()
    cands: set[str] = set()
    for d in _deletes(word, limit):
        cands |= index.get(d, set())
    scored = sorted((_dl_distance(word, c), c) for c in cands)
    scored = [(s, c) for s, c in scored if s <= limit]
    if not scored:
        return None
    best = [c for s, c in scored if s == scored[0][0]]
    if len({_meaning(c) for c in best}) > 1:
        same_initial = [c for c in best if c[0] == word[0]]  # typos rarely hit the first letter
        if len({_meaning(c) for c in same_initial}) != 1:
            return None  # two equally close words that mean different things: do not guess
        best = same_initial
    return min(best, key=lambda c: (abs(len(c) - len(word)), c))


def _meaning(word: str) -> object:
    if word in _FILLER:
        return "filler"
    entry = _LEX.get((word,))
    return (entry[0], entry[1]) if entry else word


# --- 5. items -------------------------------------------------------------------------------------
class Special(str, Enum):
    REST = "rest"
    CONFIGURED = "configured no-fly zone"
    OBSTACLES = "obstacles"
    OUTSIDE = "outside the field"


@dataclass
class Item:
    kind: It
    value: object
    start: int  # token index range [start, end)
    end: int
    verb: bool = False  # for cues: verb-like (prefers forward)
    prefix: bool = False  # decided later: attaches forward


def _num(tok: Token | None) -> int | None:
    if tok is None:
        return None
    if tok.is_num:
        return int(tok.text) if len(tok.text) <= 6 else 10**6  # huge -> out of field, not a crash
    return _NUM_WORDS.get(tok.text)


class _RegionReader:
    """Recursive-descent reader for region phrases over the token list."""

    def __init__(self, toks: list[Token], width: int, height: int):
        self.t, self.w, self.h = toks, width, height

    def tok(self, i: int) -> str:
        return self.t[i].text if 0 <= i < len(self.t) else ""

    # cells: (x, y) / [x, y] / (x y) / x=3, y=4
    def cell(self, i: int) -> tuple[tuple[int, int], int] | None:
        if self.tok(i) in ("(", "["):
            j = i + 1
            x, j = self.signed(j)
            if x is None:
                return None
            if self.tok(j) in (",", ";"):
                j += 1
            y, j = self.signed(j)
            if y is None or self.tok(j) not in (")", "]"):
                return None
            return (x, y), j + 1
        if self.tok(i) == "x":
            j = i + 1 + (self.tok(i + 1) in ("=", ":"))
            x, j = self.signed(j)
            if x is None:
                return None
            j += self.tok(j) in (",", "and")
            if self.tok(j) != "y":
                return None
            j += 1 + (self.tok(j + 1) in ("=", ":"))
            y, j = self.signed(j)
            if y is None:
                return None
            return (x, y), j
        return None

    def signed(self, j: int) -> tuple[int | None, int]:
        neg = self.tok(j) == "-"
        n = _num(self.t[j + neg]) if j + neg < len(self.t) else None
        if n is None:
            return None, j
        return (-n if neg else n), j + neg + 1

    def numlist(self, i: int) -> tuple[list[tuple[int, int]], int]:
        """``2``, ``2-4``, ``2 to 4``, ``2, 3 and 5`` -> inclusive ranges."""
        out: list[tuple[int, int]] = []
        j = i
        while True:
            a = _num(self.t[j]) if j < len(self.t) else None
            if a is None:
                break
            j += 1
            if self.tok(j) in ("-", "to", "through", "thru", "until", "till") and j + 1 < len(self.t) and _num(self.t[j + 1]) is not None:
                out.append((a, _num(self.t[j + 1])))  # type: ignore[arg-type]
                j += 2
            else:
                out.append((a, a))
            if self.tok(j) in (",", "and", "&") and j + 1 < len(self.t) and _num(self.t[j + 1]) is not None:
                j += 1
                continue
            break
        return out, j

    def quadnums(self, i: int) -> tuple[list[int], int]:
        out: list[int] = []
        j = i
        while True:
            w = self.tok(j)
            n = _ROMAN.get(w) if w in _ROMAN else _num(self.t[j]) if j < len(self.t) else None
            if n is None and w in _ORDINALS:
                n = _ORDINALS[w]
            if n is None:
                break
            out.append(n)
            j += 1
            if self.tok(j) in (",", "and", "&") and (self.tok(j + 1) in _ROMAN or _num(self.t[j + 1] if j + 1 < len(self.t) else None) is not None):
                j += 1
                continue
            break
        return out, j

    def read(self, i: int) -> tuple[Region | Special, int] | None:
        """Region starting at token ``i`` (after optional determiners), or None."""
        j = i
        while self.tok(j) in ("the", "a", "an", "this", "that"):
            j += 1
        r = self._read(j)
        if r is None:
            return None
        region, k = r
        # trailing nouns that add nothing: "the top-left quadrant of the field"
        while self.tok(k) in _QUAD_WORDS | {"corner", "area", "part", "section", "region", "zone", "square", "block", "sector"}:
            k += 1
        if self.tok(k) == "of" and self.tok(k + 1) == "the" and self.tok(k + 2) in ("field", "map", "grid", "area", "search"):
            k += 3 + (self.tok(k + 2) == "search" and self.tok(k + 3) == "area")
        return region, k

    def _read(self, j: int) -> tuple[Region | Special, int] | None:
        w, h, t = self.w, self.h, self.tok
        a = t(j)
        # explicit cells and rectangles
        if a in ("from", "between") and self.cell(j + 1):
            (c1, k) = self.cell(j + 1)  # type: ignore[misc]
            if t(k) in ("to", "and", "-", "through", "thru", "until", "till") and self.cell(k + 1):
                c2, k2 = self.cell(k + 1)  # type: ignore[misc]
                return R.rectangle(c1, c2, w, h), k2
            return None
        if a in ("rectangle", "box") :
            k = j + 1 + (t(j + 1) in ("from", "between"))
            if self.cell(k):
                c1, k = self.cell(k)  # type: ignore[misc]
                k += t(k) in ("to", "and", "-", ",", "through")
                if self.cell(k):
                    c2, k2 = self.cell(k)  # type: ignore[misc]
                    return R.rectangle(c1, c2, w, h), k2
            raise RegionError("a rectangle needs two corners, e.g. 'from (1, 1) to (4, 6)'")
        if a in ("cell", "point", "position", "location", "spot", "at") and not self.cell(j):
            k = j + 1 + (t(j + 1) in ("at", "number"))
            x, k2 = self.signed(k)
            if x is not None:
                k2 += t(k2) in (",", "and")
                y, k3 = self.signed(k2)
                if y is not None:
                    return R.cell((x, y), w, h), k3
                if a == "cell":
                    raise RegionError("a cell needs two coordinates, e.g. 'cell (3, 4)'")
            if a in ("cell", "point", "position", "spot", "location") and self.cell(k):
                return self._cell_or_rect(k)
            return None
        if self.cell(j):
            return self._cell_or_rect(j)
        if (  # a bare "3, 4" (rows / columns / quadrant lists were read before we get here)
            self.t[j].is_num if j < len(self.t) else False
        ) and t(j + 1) == "," and j + 2 < len(self.t) and self.t[j + 2].is_num and t(j + 3) not in ("-", "to") and not (
            # "3, 4, 5": a third number makes the pair ambiguous; "3,4 and 5,6" is two cells
            t(j + 3) in (",", "and") and j + 4 < len(self.t) and self.t[j + 4].is_num and t(j + 5) != ","
        ):
            return R.cell((_num(self.t[j]), _num(self.t[j + 2])), w, h), j + 3  # type: ignore[arg-type]
        if a == "x" and _num(self.t[j + 1] if j + 1 < len(self.t) else None) is not None:
            # x 1-4, y 2-6
            xs, k = self.numlist(j + 1)
            k += t(k) in (",", "and")
            if t(k) == "y":
                ys, k2 = self.numlist(k + 1)
                if len(xs) == 1 and len(ys) == 1:
                    (x0, x1), (y0, y1) = xs[0], ys[0]
                    return R.rectangle((x0, y0), (x1, y1), w, h), k2
            return None
        # quadrants
        if a in _QUAD_WORDS or a == "q":
            nums, k = self.quadnums(j + 1)
            if not nums:
                if a in ("quarter", "quarters"):
                    return None
                raise RegionError("which quadrant? say I, II, III or IV (I = top-right)")
            return R.union([R.quadrant(n, w, h) for n in nums]), k
        m = re.fullmatch(r"q([1-4]|i{1,3}|iv)", a)
        if m:
            n = int(m.group(1)) if m.group(1).isdigit() else _ROMAN[m.group(1)]
            return R.quadrant(n, w, h), j + 1
        if a in _ORDINALS and t(j + 1) in _QUAD_WORDS:
            return R.quadrant(_ORDINALS[a], w, h), j + 2
        if a in ("ii", "iii", "iv"):  # bare roman numerals; a bare "i" is the pronoun
            return R.quadrant(_ROMAN[a], w, h), j + 1
        if a in ("all", "every", "each") and t(j + 1 + (t(j + 1) == "four")) in _QUAD_WORDS | {"cell", "cells"}:
            return R.whole(w, h), j + 2 + (t(j + 1) == "four")
        # compass quadrants: north-east, top left, upper-right hand corner, NE
        if a in _COMPASS2:
            return R.quadrant(_COMPASS2[a][0], w, h), j + 1
        if (a in _VERT and t(j + 1) in _HORIZ) or (a in _HORIZ and t(j + 1) in _VERT):
            v, hz = (_VERT.get(a), _HORIZ.get(t(j + 1))) if a in _VERT else (_VERT[t(j + 1)], _HORIZ[a])
            k = j + 2 + (t(j + 2) == "hand")
            if t(k) == "corner" and t(k + 1) == "cell":
                x = 0 if hz == "west" else w - 1
                y = 0 if v == "south" else h - 1
                return R.cell((x, y), w, h), k + 2
            return R.quadrant(_QUAD_OF[(v, hz)], w, h), k  # type: ignore[index]
        # edge rows / columns: the top row, the left two columns, rightmost column, top edge
        side = _VERT.get(a) or _HORIZ.get(a) or _EXTREME.get(a)
        if side:
            k = j + 1
            k += t(k) == "hand"
            count = _num(self.t[k]) if k < len(self.t) else None
            if count is not None and t(k + 1) in ("rows", "columns", "cols", "row", "column"):
                k += 1
            else:
                count = 1
            noun = t(k)
            if noun in ("row", "rows", "column", "columns", "col", "cols", "edge", "border"):
                if noun in ("edge", "border"):
                    noun = "row" if side in ("north", "south") else "column"
                want_rows = noun.startswith("row")
                if want_rows != (side in ("north", "south")):
                    raise RegionError(f"'{a} {noun}' mixes a {'row' if want_rows else 'column'} with the wrong side")
                return R.edge_rows(side, count, w, h), k + 1  # type: ignore[arg-type]
            if a in _EXTREME:
                return R.edge_rows(side, 1, w, h), k
            if noun in _HALF_NOUNS:
                return R.half(side, w, h), k + 1
            if self.tok(j - 1) == "the" and noun not in _VERT and noun not in _HORIZ:
                return R.half(side, w, h), k  # "the north", "the left"
            return None
        # rows / columns by number (0-based, row 0 = south edge)
        if a in ("row", "rows", "column", "columns", "col", "cols"):
            k = j + 1 + (t(j + 1) in ("number", "y", "x", "#"))
            k += t(k) in ("=", ":")
            ranges, k2 = self.numlist(k)
            if not ranges:
                raise RegionError(f"which {a.rstrip('s')}? give a number (rows count from 0 at the south edge, columns from 0 at the west edge)")
            make = R.rows if a.startswith("row") else R.columns
            return R.union([make(lo, hi, w, h) for lo, hi in ranges]), k2
        if a in ("centre", "center", "middle", "central"):
            return R.center(w, h), j + 1 + (t(j + 1) in ("area", "part", "region", "section"))
        # whole field and the rest
        if a in ("everything", "everywhere") and t(j + 1) == "else":
            return Special.REST, j + 2
        if a in ("everything", "everywhere") or (a == "all" and t(j + 1) in ("of", "areas", "cells", "")):
            k = j + 1 + (t(j + 1) == "of" and t(j + 2) == "it")
            k += t(k) == "it"
            return R.whole(w, h), k
        if a in ("whole", "entire", "full", "complete") and t(j + 1) in _WHOLE_NOUNS:
            return R.whole(w, h), j + 2
        if a in ("field", "map", "grid", "site") and self.tok(j - 1) == "the":
            return R.whole(w, h), j + 1
        if a in ("rest", "remainder", "elsewhere") or (a in ("remaining", "other") and t(j + 1) in _QUAD_WORDS | _AREA_NOUNS | {"areas", "cells", "parts", "regions", "sections", "quadrants"}):
            k = j + 1 + (a in ("remaining", "other"))
            if t(k) == "of" and t(k + 1) == "the":
                k += 3 if t(k + 2) in ("field", "map", "grid", "area", "quadrants") else 0
            return Special.REST, k
        if a in ("outside", "beyond", "past"):
            k = j + 1 + (t(j + 1) == "of")
            k += t(k) == "the"
            if t(k) in ("geofence", "field", "boundary", "boundaries", "map", "grid", "limits", "fence", "edge", "edges"):
                return Special.OUTSIDE, k + 1
            if t(k) == "geo" and t(k + 1) == "fence":
                return Special.OUTSIDE, k + 2
            return None
        if a in ("obstacles", "obstacle", "trees", "buildings", "walls"):
            return Special.OBSTACLES, j + 1
        return None

    def _cell_or_rect(self, j: int) -> tuple[Region, int]:
        c1, k = self.cell(j)  # type: ignore[misc]
        if self.tok(k) in ("to", "-", "through", "thru", "until", "till") and self.cell(k + 1):
            c2, k2 = self.cell(k + 1)  # type: ignore[misc]
            return R.rectangle(c1, c2, self.w, self.h), k2
        return R.cell(c1, self.w, self.h), k


_SEPARATORS = {".", ";", "!", "?", "\n"}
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
        if t in _SEPARATORS:
            items.append(Item(It.SEP, t, i, i + 1))
            i += 1
            continue
        if t == ",":
            items.append(Item(It.CONN, ",", i, i + 1))
            i += 1
            continue
        if t in (":", '"', "'", "(", ")", "-", "[", "]") and not reader.cell(i):
            i += 1  # punctuation with no meaning of its own
            continue
        # "the no-fly zone" with nothing after it names the configured zones
        configured = None
        if t in ("the", "any", "all", "our", "configured", "existing", "known"):
            for p in sorted(_CONFIGURED_WORDS, key=len, reverse=True):
                if tuple(x.text for x in toks[i + 1:i + 1 + len(p)]) == p:
                    after = toks[i + 1 + len(p)].text if i + 1 + len(p) < n else ""
                    if after not in ("at", "in", "on", ":", "(", "[", "covering", "around", "from", "between"):
                        configured = (Special.CONFIGURED, i + 1 + len(p))
                    break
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
            i = j
            continue
        # factor: "factor 3", "at factor of 3", "3 times denser", "3x"
        if t == "factor":
            k = i + 1 + (i + 1 < n and toks[i + 1].text == "of")
            f = _num(toks[k]) if k < n else None
            if f is not None:
                items.append(Item(It.FACTOR, f, i, k + 1))
                i = k + 1
                continue
        if toks[i].is_num and i + 1 < n and toks[i + 1].text in ("x", "times") and (
            i + 2 >= n or toks[i + 2].text in ("denser", "finer", "density", "dense", "more", ",", ".")
        ):
            k = i + 2 + (i + 2 < n and toks[i + 2].text in ("denser", "finer", "density", "dense"))
            items.append(Item(It.FACTOR, _num(toks[i]), i, k))
            i = k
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


def _span(toks: list[Token], a: int, b: int) -> str:
    return " ".join(x.text for x in toks[a:b])


# --- 6. phrases ----------------------------------------------------------------------------------
@dataclass
class _Phrase:
    items: list[Item] = field(default_factory=list)
    regions: list[Region | Special] = field(default_factory=list)
    excepts: list[Region | Special] = field(default_factory=list)
    cues: list[tuple[Cat, bool, bool]] = field(default_factory=list)  # (cat, negated, verb-like)
    post_cue: bool = False  # a cue after the last region
    neg_pending: bool = False
    except_mode: bool = False
    only: bool = False
    intens: int = 0
    factor: int | None = None
    role: str = "task"  # or "start" / "end"
    marker: str | None = None  # first / then / finally
    swap_prev: bool = False  # "X after Y": Y is flown before X
    ordered: bool = False  # named in an ordering ("after Y, ...") even without a marker
    has_unknown: bool = False  # words we could not read: never widen such a phrase to the field
    unknown_after_region: bool = False
    keep_next: bool = False  # "inside / respecting" before a configured limit: a no-op
    kept: list[Special] = field(default_factory=list)
    sentence: int = 0

    @property
    def empty(self) -> bool:
        return not self.regions and not self.cues and self.role == "task" and not self.neg_pending


def _mark_prefix(items: list[Item]) -> None:
    """A cue is a prefix when a region follows it before any boundary ("avoid (3, 4)")."""
    stops = {It.SEP, It.CONN, It.ORDER, It.REL, It.START, It.END, It.HOME}
    for i, it in enumerate(items):
        if it.kind not in (It.CUE, It.NEG):
            continue
        for nxt in items[i + 1:]:
            if nxt.kind is It.REGION:
                it.prefix = True
                break
            if nxt.kind in stops or nxt.kind is It.UNKNOWN:
                break


def _phrases(items: list[Item]) -> tuple[list[_Phrase], list[Item]]:
    _mark_prefix(items)
    phrases: list[_Phrase] = []
    unknown: list[Item] = []
    sentence = 0
    cur = _Phrase()
    pending_marker: str | None = None
    rel_lead: str | None = None  # a sentence-initial "after" / "before"
    swap_next = False
    then_next = False

    def close() -> None:
        nonlocal cur, pending_marker, swap_next, then_next, rel_lead
        if not cur.empty:
            if pending_marker and cur.marker is None:
                cur.marker = pending_marker
            pending_marker = None
            if swap_next:
                cur.swap_prev, swap_next = True, False
            elif then_next and cur.marker is None:
                cur.marker, then_next = "then", False
            if rel_lead is not None:
                cur.ordered = True  # a verbless Y here means "fly it"
            if rel_lead == "after":  # "after Y, X": the phrase after Y comes later
                then_next, rel_lead = True, None
            elif rel_lead == "before":  # "before Y, X": X is flown before Y
                swap_next, rel_lead = True, None
            cur.sentence = sentence
            phrases.append(cur)
        cur = _Phrase()

    prev: Item | None = None
    for idx, it in enumerate(items):
        nxt = items[idx + 1] if idx + 1 < len(items) else None
        if it.kind is It.UNKNOWN:
            unknown.append(it)
            cur.has_unknown = True
            cur.unknown_after_region = bool(cur.regions)
        elif it.kind is It.CONN and it.value == "or":
            # "do not search I or II" lists; a positive "I or II" is a choice we do not make
            if not (cur.neg_pending or any(n for _, n, _ in cur.cues)):
                unknown.append(it)
                cur.has_unknown = True
        elif it.kind is It.SEP:
            close()
            sentence += 1
            pending_marker, swap_next, then_next, rel_lead = None, False, False, None
        elif it.kind is It.REGION:
            if cur.role != "task" and cur.regions:
                close()
            if cur.regions and (cur.post_cue or cur.unknown_after_region) and not cur.except_mode:
                carried = cur.unknown_after_region
                close()  # "sweep the field but zigzag in quadrant 3": unread words split ...
                cur.has_unknown = carried  # ... and belong to what follows them
            if cur.keep_next and isinstance(it.value, Special) and it.value is not Special.REST:
                cur.kept.append(it.value)  # "within the geofence": true anyway, adds nothing
                cur.keep_next = False
                cur.items.append(it)
                continue
            cur.keep_next = False
            if cur.except_mode:
                cur.excepts.append(it.value)  # type: ignore[arg-type]
            else:
                cur.regions.append(it.value)  # type: ignore[arg-type]
                cur.post_cue = False
            cur.items.append(it)
        elif it.kind is It.CUE:
            starts_new = (
                cur.regions
                and it.prefix
                and (it.verb or (prev is not None and prev.kind in (It.CONN, It.NEG)))
            ) or cur.role != "task"
            if starts_new and not (prev is not None and prev.kind is It.NEG and cur.neg_pending):
                close()
            neg = cur.neg_pending
            cur.neg_pending = False
            cur.cues.append((it.value, neg, it.verb))  # type: ignore[arg-type]
            cur.except_mode = False
            if cur.regions:
                cur.post_cue = True
            cur.items.append(it)
        elif it.kind is It.NEG:
            if cur.regions and it.prefix:
                close()
            cur.neg_pending = True
            cur.items.append(it)
        elif it.kind is It.CONN:
            if it.value == "but" and cur.regions and not cur.post_cue and nxt is not None and nxt.kind is It.REGION:
                cur.except_mode = True  # "everything but quadrant I"
        elif it.kind is It.EXCEPT:
            cur.except_mode = True
        elif it.kind is It.KEEP:
            cur.keep_next = True
        elif it.kind is It.ONLY:
            cur.only = True
        elif it.kind is It.INTENS:
            cur.intens += 1
        elif it.kind is It.FACTOR:
            cur.factor = it.value  # type: ignore[assignment]
            cur.cues.append((Cat.FOCUS, False, False))  # a sub-cell factor only means focus
        elif it.kind in (It.START, It.END):
            close()
            cur.role = "start" if it.kind is It.START else "end"
            cur.items.append(it)
        elif it.kind is It.HOME:
            close()
            cur.role = "home"
            cur.items.append(it)
            close()
        elif it.kind is It.ORDER:
            at_end = nxt is None or nxt.kind in (It.SEP, It.CONN)
            if it.value in ("first", "finally") and cur.regions and at_end:
                cur.marker = it.value  # "cover quadrant IV first"
            else:
                close()
                pending_marker = it.value  # type: ignore[assignment]
        elif it.kind is It.REL:
            if cur.empty and not phrases or (cur.empty and phrases and phrases[-1].sentence != sentence):
                rel_lead = it.value  # type: ignore[assignment]
            else:
                close()
                if it.value == "before":
                    then_next = True
                else:
                    swap_next = True
        prev = it
    close()
    return phrases, unknown


# --- kinds ---------------------------------------------------------------------------------------
def _phrase_kind(p: _Phrase, text: str) -> DirectiveKind | None:
    cats = p.cues
    pos = {c for c, neg, _ in cats if not neg}
    negs = {c for c, neg, _ in cats if neg}
    if Cat.AVOID in negs or Cat.FOCUS in negs or Cat.RAPID in negs:
        raise InstructionError(f"'{text}': cannot tell what a negated '{'avoid' if Cat.AVOID in negs else 'careful/quick'}' asks for; say it plainly")
    if Cat.AVOID in pos or Cat.STAY in pos:
        entering = pos - {Cat.AVOID, Cat.SKIP, Cat.STAY}
        # "it is forbidden to enter (3, 4)": a predicate forbids the movement; but a
        # no-fly noun next to "search" / "fly into" asks for both, and we do not pick one
        predicate_only = not any(v for c, n, v in cats if c is Cat.AVOID)
        if entering and not (entering <= {Cat.MOVE, Cat.TRANSIT} and predicate_only):
            raise ContradictionError(f"contradiction in '{text}': it asks both to avoid and to fly there")
        if Cat.STAY in pos and Cat.AVOID in pos:
            raise ContradictionError(f"'{text}': both 'stay inside' and 'avoid'; say one")
        return DirectiveKind.AVOID
    if negs & {Cat.MOVE, Cat.TRANSIT}:
        return DirectiveKind.AVOID
    if Cat.SKIP in negs:
        pos.add(Cat.SEARCH)
    if Cat.SKIP in pos or Cat.SEARCH in negs:
        if pos & {Cat.FOCUS, Cat.RAPID}:
            raise ContradictionError(f"contradiction in '{text}': it asks both to skip and to search")
        return DirectiveKind.SKIP
    if Cat.FOCUS in pos and Cat.RAPID in pos:
        raise ContradictionError(f"contradiction in '{text}': it asks both carefully and quickly")
    if Cat.FOCUS in pos:
        return DirectiveKind.FOCUS
    if Cat.RAPID in pos or Cat.TRANSIT in pos:
        return DirectiveKind.RAPID
    if Cat.SEARCH in pos or Cat.MOVE in pos:
        return DirectiveKind.COVER
    return None


def _base_cues(p: _Phrase) -> list[tuple[Cat, bool, bool]]:
    """What a following phrase without an action inherits: the verb, not the adverbs."""
    return [c for c in p.cues if c[2]]


# --- 7. entry point ------------------------------------------------------------------------------
def parse_instruction(
    text: str | bytes,
    width: int,
    height: int,
    *,
    focus_factor: int = DEFAULT_FOCUS_FACTOR,
    strict: bool = False,
) -> MissionSpec:
    """Parse an operator's instruction for a ``width x height`` field.

    Returns a validated :class:`MissionSpec`; what was not understood is listed in
    ``spec.unparsed`` (an error instead when ``strict``). Raises :class:`InstructionError`
    (a ``ValueError``) for empty / oversized / non-UTF-8 / control-character input, for
    gibberish, and (as :class:`ContradictionError` / :class:`UnsafeInstructionError`) for
    contradictions and attempts to lift configured limits."""
    try:
        R.check_field(width, height)
    except RegionError as exc:
        raise InstructionError(str(exc)) from None
    if not 2 <= focus_factor <= MAX_FOCUS_FACTOR:
        raise InstructionError(f"focus factor must be 2..{MAX_FOCUS_FACTOR}")
    clean = sanitize(text)
    check_unsafe(clean)
    toks, notes = _correct_typos(clean, tokenize(clean))
    check_unsafe(" ".join(t.text for t in toks))  # again, after typo fixes
    phrases, unknown = _phrases(_lex(toks, width, height, clean))
    unparsed: list[str] = _unknown_spans(clean, toks, unknown)
    seq = _apply_swaps(_merge_cue_pairs(phrases))

    def src(p: _Phrase) -> str:
        if not p.items:
            return ""
        a, b = p.items[0].start, p.items[-1].end
        return clean[toks[a].start:toks[b - 1].end]

    # (directive, order key or None, is "the rest" placeholder)
    directives: list[tuple[Directive, float | None, bool]] = []
    start: Region | None = None
    end: Region | None = None
    home = False
    exclusive = False
    prev_task: _Phrase | None = None
    any_marker = any(p.marker or p.ordered or p.swap_prev for p in seq)
    step = 0
    for p in seq:
        s = src(p)
        if p.role == "home":
            home = True
            continue
        regs = [r for r in p.regions if isinstance(r, Region)]
        specials = [r for r in p.regions if isinstance(r, Special)]
        if p.role in ("start", "end"):
            if specials or not regs:
                raise InstructionError(f"'{s}': give the {p.role} as a region, e.g. 'start at (0, 0)'")
            region = R.union(regs)
            if p.role == "start":
                if start is not None:
                    raise ContradictionError(f"two start regions: {start.name} and {region.name}")
                start = region
            else:
                if end is not None:
                    raise ContradictionError(f"two end regions: {end.name} and {region.name}")
                end = region
            continue
        if not p.cues and not p.regions:
            continue
        cues = p.cues
        if not cues:
            # no inheriting across unread words: "slow down in quadrant 3" is not "sweep quadrant 3"
            same = prev_task is not None and prev_task.sentence == p.sentence and not p.has_unknown
            inherited = _base_cues(prev_task) if same else []  # type: ignore[arg-type]
            if inherited:
                cues = [(c, n ^ p.neg_pending, v) for c, n, v in inherited]
            elif p.neg_pending and same:
                cues = [(Cat.SEARCH, True, True)]
            elif p.marker is not None or p.swap_prev or p.ordered:
                cues = [(Cat.SEARCH, p.neg_pending, True)]  # "start with quadrant IV": fly it
            else:
                names = ", ".join(r.name if isinstance(r, Region) else r.value for r in p.regions)
                unparsed.append(f"{s} (no action given for {names})")
                continue
        p.cues = cues
        kind = _phrase_kind(p, s)
        if kind is None:
            unparsed.append(s)
            continue
        prev_task = p
        # specials: configured limits and obstacles are never lifted by words
        for sp in p.kept + [e for e in p.excepts if isinstance(e, Special) and e is not Special.REST]:
            notes.append(f"'{s}': {sp.value} always applies")  # "inside the geofence", "except the no-fly zone"
        for sp in specials:
            if sp in (Special.CONFIGURED, Special.OBSTACLES, Special.OUTSIDE):
                if kind in (DirectiveKind.AVOID, DirectiveKind.SKIP):
                    notes.append(f"'{s}': {sp.value} is always avoided")
                else:
                    raise UnsafeInstructionError(
                        f"instruction rejected: '{s}' asks to fly into {sp.value}; configured no-fly zones, "
                        "the geofence and obstacles always apply"
                    )
        rest = Special.REST in specials
        if not regs and not rest:
            if specials:
                continue
            if kind in (DirectiveKind.AVOID, DirectiveKind.SKIP):
                raise InstructionError(f"'{s}': {kind.value} what? name a region, e.g. '{kind.value} (3, 4)'")
            if {c for c, _, _ in p.cues} <= {Cat.MOVE}:
                unparsed.append(f"{s} (no region given)")  # "let's go" is not "cover everything"
                continue
            if p.has_unknown:
                unparsed.append(f"{s} (region not understood)")
                continue
            regs = [R.whole(width, height)]
        ex_regs = [e for e in p.excepts if isinstance(e, Region)]
        if Special.REST in p.excepts:
            raise InstructionError(f"'{s}': 'except the rest' does not name a region")
        factor = 1
        if kind is DirectiveKind.FOCUS:
            factor = p.factor if p.factor is not None else min(focus_factor + p.intens, MAX_FOCUS_FACTOR)
            if not 2 <= factor <= MAX_FOCUS_FACTOR:
                raise InstructionError(f"'{s}': focus factor {factor} is outside 2..{MAX_FOCUS_FACTOR}")
        if p.only and kind in (DirectiveKind.COVER, DirectiveKind.FOCUS):
            exclusive = True
        if rest:
            region: Region | Special = Special.REST
        else:
            region = R.union(regs)
            if ex_regs:
                ex = R.union(ex_regs)
                if region.cells & ex.cells:
                    region = Region(f"{region.name} except {ex.name}", region.cells - ex.cells)
                if not region.cells:
                    raise InstructionError(f"'{s}': nothing is left after the exception")
            if any(c is Cat.STAY and not n for c, n, _ in p.cues):
                inside = region
                region = Region(f"everything outside {inside.name}", R.whole(width, height).cells - inside.cells)
                if not region.cells:
                    continue  # staying inside the whole field restricts nothing
        order_key: float | None = None
        if p.marker == "then":
            step += 1  # also on an avoid: "then avoid (3, 4) and cover III" puts III later
        if any_marker and kind in (DirectiveKind.COVER, DirectiveKind.FOCUS, DirectiveKind.RAPID):
            order_key = {"first": -1, "finally": math.inf}.get(p.marker or "", step)
        is_rest = not isinstance(region, Region)
        placeholder = Region("the rest of the field", frozenset())
        directives.append((Directive(kind, placeholder if is_rest else region, None, factor, s), order_key, is_rest))
        if ex_regs and kind in (DirectiveKind.COVER, DirectiveKind.FOCUS):
            directives.append((Directive(DirectiveKind.SKIP, R.union(ex_regs), None, 1, s), None, False))

    # "the rest": every cell that no other directive names; then order keys -> steps 0, 1, ...
    named = frozenset().union(*(d.cells for d, _, rest in directives if not rest))
    rest_cells = R.whole(width, height).cells - named
    ranks = sorted({k for _, k, _ in directives if k is not None})
    resolved: list[Directive] = []
    for d, key, is_rest in directives:
        region = d.region
        if is_rest:
            if not rest_cells:
                raise InstructionError(f"'{d.source}': 'the rest' is empty, every cell is already named")
            region = Region("the rest of the field", rest_cells)
        order = ranks.index(key) if key is not None else None
        resolved.append(Directive(d.kind, region, order, d.focus_factor, d.source))

    if not resolved and start is None and end is None and not home:
        if not any("always avoided" in n for n in notes):  # "avoid the no-fly zone" is a valid no-op
            shown = clean if len(clean) <= 80 else clean[:77] + "..."
            raise InstructionError(
                f"could not understand '{shown}': no region and action recognised "
                "(try e.g. 'search quadrant II carefully, pass the top-left quickly, avoid (3, 4)')"
            )
    if strict and unparsed:
        raise InstructionError("did not understand: " + "; ".join(f"'{u}'" for u in unparsed))
    spec = MissionSpec(
        width, height, tuple(resolved),
        DirectiveKind.SKIP if exclusive else DirectiveKind.COVER,
        start, end, home, clean, tuple(unparsed), tuple(notes),
    )
    try:
        return spec.validate()
    except MissionSpecError as exc:
        raise ContradictionError(str(exc)) from None


# --- seeded instruction sets (for the bench's instruction-following table) ----------------------
_QUAD_TEXT = {1: ("quadrant I", "the top-right", "the north-east quadrant"),
              2: ("quadrant II", "the top-left", "the upper left quadrant"),
              3: ("quadrant III", "the bottom-left", "the south-west quadrant"),
              4: ("quadrant IV", "the bottom-right", "the lower right quadrant")}


def instruction_set(seed: int, n: int, width: int = 10, height: int = 10) -> list[str]:
    """``n`` operator instructions drawn with ``seed``: the paper's kinds (complete coverage,
    rapid traversal, careful search of a quadrant, no-fly cells, quadrant-by-quadrant
    sub-tasks, an area already searched). Every one parses on a ``width x height`` field (>= 4 x 4)."""
    import random

    rng = random.Random(seed)
    out: list[str] = []
    while len(out) < n:
        q = rng.sample(range(1, 5), 4)
        name = {k: rng.choice(v) for k, v in _QUAD_TEXT.items()}
        cell = (rng.randrange(width), rng.randrange(height))
        form = rng.randrange(7)
        if form == 0:
            text = rng.choice(["complete coverage", "cover everything", "search the whole field"])
        elif form == 1:
            text = f"search {name[q[0]]} {rng.choice(['carefully', 'thoroughly', 'in detail'])}"
        elif form == 2:
            text = f"{rng.choice(['pass', 'cross', 'fly through'])} {name[q[0]]} {rng.choice(['quickly', 'rapidly'])}"
        elif form == 3:
            text = f"search {name[q[0]]} carefully, pass {name[q[1]]} quickly, never enter ({cell[0]}, {cell[1]})"
        elif form == 4:
            text = (f"First cover {name[q[0]]}, then search {name[q[1]]} carefully, then pass "
                    f"{name[q[2]]} quickly, finally cover {name[q[3]]}")
        elif form == 5:
            text = f"avoid ({cell[0]}, {cell[1]}) and cover the rest"
        else:
            text = f"skip {name[q[0]]}, it was already searched; cover the rest"
        try:
            parse_instruction(text, width, height)
        except InstructionError:
            continue  # e.g. the no-fly cell swallowed a tiny quadrant
        out.append(text)
    return out


def _correct_typos(clean: str, toks: list[Token]) -> tuple[list[Token], list[str]]:
    """Tokens with near-miss words replaced, and a note per replacement."""
    notes: list[str] = []
    fixed: list[Token] = []
    for t in toks:
        c = correct_word(t.text) if t.is_word and t.text not in VOCABULARY else None
        if c is None:
            fixed.append(t)
            continue
        notes.append(f"read '{clean[t.start:t.end]}' as '{c}'")
        fixed.extend(Token(p, t.start, t.end) for p in _WORD_SPLITS.get(c, (c,)))
    return fixed, notes


def _merge_cue_pairs(phrases: list[_Phrase]) -> list[_Phrase]:
    """"quadrant II, carefully": a region-only phrase takes the cue-only phrase after it."""
    merged: list[_Phrase] = []
    for p in phrases:
        last = merged[-1] if merged else None
        if (
            last is not None and last.role == "task" and p.role == "task" and last.regions
            and not last.cues and not last.neg_pending and p.cues and not p.regions
            and last.sentence == p.sentence and p.marker is None
        ):
            last.cues.extend(p.cues)
            last.items.extend(p.items)
            last.only |= p.only
            last.intens += p.intens
            last.factor = p.factor or last.factor
            continue
        merged.append(p)
    return merged


def _apply_swaps(phrases: list[_Phrase]) -> list[_Phrase]:
    """"X after Y" was read X, Y: fly Y first, X next."""
    seq: list[_Phrase] = []
    for p in phrases:
        if p.swap_prev and seq:
            q = seq.pop()
            p.marker, q.marker = q.marker, "then"
            seq.extend([p, q])
        else:
            seq.append(p)
    return seq


def _unknown_spans(text: str, toks: list[Token], unknown: Iterable[Item]) -> list[str]:
    """Contiguous unknown tokens as fragments of the original text."""
    spans: list[list[int]] = []
    for it in unknown:
        if spans and it.start == spans[-1][1]:
            spans[-1][1] = it.end
        else:
            spans.append([it.start, it.end])
    return [text[toks[a].start:toks[b - 1].end] for a, b in spans]


__all__ = [
    "ContradictionError",
    "InstructionError",
    "MAX_CHARS",
    "UnsafeInstructionError",
    "VOCABULARY",
    "check_unsafe",
    "correct_word",
    "instruction_set",
    "parse_instruction",
    "sanitize",
    "tokenize",
]
