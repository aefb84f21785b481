"""Stage 4a: the vocabulary: item and cue categories, the phrase tables, region words, and
typo correction of unknown words against the vocabulary."""

from __future__ import annotations

from enum import Enum

from skypilot.instruction.lexicon_filler import FILLER as _FILLER  # words read past (a table kept apart)

# the region words (numbers, sides, area nouns, shape words): a table kept apart, re-exported here
from skypilot.instruction.lexicon_regions import (  # noqa: F401
    _AREA_NOUNS,
    _COMPASS2,
    _EXTREME,
    _HALF_NOUNS,
    _HORIZ,
    _NUM_WORDS,
    _ORDINALS,
    _QUAD_OF,
    _QUAD_WORDS,
    _REGION_WORDS,
    _ROMAN,
    _SIZE_WORDS,
    _VERT,
    _WHOLE_NOUNS,
    SHAPE_WORDS,
    TENS,
)
from skypilot.instruction.lexicon_wishes import ENTRIES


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
    PRONOUN = "pronoun"  # "it", "them", "there": a region said before
    ASIDE = "aside"  # a number that is no place ("a thirty metre mast"): noted, says nothing of cells


def _ph(*phrases: str) -> list[tuple[str, ...]]:
    return [tuple(p.split()) for p in phrases]


# pronouns that stand for a region said before ("a mast on column 3, keep the drone off it")
PRONOUNS = {("it",), ("both",), ("both", "of", "them"), ("all", "of", "them"), ("them",), ("there",), ("that",), ("those",), ("this",), ("that", "one"), ("this", "one"), ("that", "area"),
            ("that", "spot"), ("that", "cell"), ("that", "place"), ("those", "cells"),
            *((d, n) for d in ("that", "this", "those", "these") for n in (
                "row", "rows", "column", "columns", "quadrant", "quadrants", "block", "corner", "strip", "area",
                "region", "zone", "part", "section", "square", "cells", "quarter", "quarters", "half", "halves"))}
PRONOUNS |= {(d, n) for d in ("whole", "entire", "same") for n in ("row", "column", "quadrant", "strip", "area", "block",
                                                                  "corner", "zone", "cell", "square", "half")}
# (item, value, verb-like?) per phrase; verb-like cues prefer to attach forward
_LEX: dict[tuple[str, ...], tuple[It, object, bool]] = {}


def _add(item: It, value: object, verb: bool, *phrases: str) -> None:
    for p in _ph(*phrases):
        _LEX[p] = (item, value, verb)


_add(It.CUE, Cat.SEARCH, True,
     "cover", "covered", "covering", "search", "searches", "searched", "searching",
     "scan", "scans", "scanned", "scanning", "sweep", "sweeps", "swept", "sweeping", "survey",
     "surveys", "surveyed", "surveying", "explore", "explores", "explored", "exploring", "inspect",
     "inspects", "inspected", "inspecting", "examine", "examines", "examined", "examining", "check",
     "checks", "checked", "checking", "map", "mapping", "patrol", "patrols", "patrolling", "visit",
     "visits", "visited", "visiting", "look at", "look over", "look around", "check out", "go over",
     "canvass", "coverage", "complete coverage", "full coverage", "normal coverage",
     "standard coverage", "regular coverage", "normal sweep", "regular sweep", "lawnmower",
     "lawn mower", "boustrophedon", "serpentine", "dense obstacle coverage", "obstacle dense coverage",
     "normal obstacle density coverage", "do", "handle", "work")
_add(It.CUE, Cat.SEARCH, False, "normally", "as usual", "as normal", "as per normal", "as standard", "as before",
     "normal density", "at normal density")
_add(It.CUE, Cat.MOVE, True,
     "enter", "entered", "entering", "fly into", "flying into", "fly in", "fly over",
     "flying over", "flown over", "fly to", "go into", "go in", "go to", "go near", "get near",
     "approach", "fly near", "flying near", "come near", "fly close to", "go close to", "get close to", "overfly", "overflying", "touch", "fly above", "hover over", "head to", "head into",
     "move into", "venture into", "stray into", "drift into", "fly", "flying", "go",
     "overflown", "overflew", "flown", "flew", "be above", "be over", "be in", "be inside",
     "go above", "go over", "hover above", "hover in")
_add(It.CUE, Cat.TRANSIT, True,
     "cross", "crossing", "pass through", "passing through", "pass over", "pass by",
     "pass", "passing", "transit", "transiting", "traverse", "traversing", "fly through",
     "flying through", "go through", "move through", "travel through", "cut through", "cut across",
     "fly across", "go across", "move across", "transit through", "head through")
# the other forms of the verbs above ("must never be crossed", "the mast is being approached"); the
# third person ("a power line crosses row 3") describes a place and is a filler
_add(It.CUE, Cat.MOVE, True, "approached", "approaching", "touched", "touching", "overflied")
_add(It.CUE, Cat.TRANSIT, True, "crossed", "passed", "transited", "traversed", "be crossed", "be passed")
_add(It.CUE, Cat.SEARCH, True, "canvassed", "canvassing", "patrolled", "scoured", "scouring")
_add(It.CUE, Cat.FOCUS, True, "focused", "focusing", "focussed", "combed", "combing", "scrutinized",
     "scrutinised", "scrutinizing", "scrutinising", "prioritise", "prioritize", "prioritising", "prioritizing")
# manner said as a noun phrase or an idiom: "with particular care", "a high-res sweep", "no need to linger"
_add(It.CUE, Cat.FOCUS, False,
     "with particular care", "particular care", "special care", "with special care", "extra care", "great care",
     "utmost care", "with the utmost care", "with much care", "much care", "high res", "hi res", "in high res",
     "at high res", "in high resolution", "at high resolution", "high definition", "high detail", "fine detail",
     "in fine detail", "inch by inch", "cell by cell", "square by square", "leave no stone unturned",
     "no stone unturned", "with a magnifying glass", "good look", "a good look", "a hard look", "hard look",
     "a really good look", "look closely", "look hard", "double check", "double-check", "extra thorough",
     "extra carefully", "very slowly", "go slow", "go slowly", "slower", "more slowly", "more carefully",
     "take it slow", "nice and slow", "low and slow", "scrupulously", "diligently", "minutely", "in minute detail")
_add(It.CUE, Cat.RAPID, False,
     "no need to linger", "need not linger", "needn't linger", "no need to dwell", "without dwelling",
     "don't hang around", "do not hang around", "no hanging around", "keep moving", "keep it moving",
     "don't spend long", "do not spend long", "don't spend much time", "do not spend much time",
     "don't waste time there", "do not waste time there", "without wasting time", "no time wasting",
     "quick look", "a quick look", "quick once over", "once over", "a once over", "quick sweep", "fast sweep",
     "quick scan", "fast scan", "fast pass", "a fast pass", "quick pass", "a quick pass", "cursory",
     "cursorily", "a cursory look", "roughly", "coarsely", "coarse", "low res", "low resolution", "lightly",
     "a light pass", "light pass", "light sweep", "glance", "a glance", "a quick glance", "at a glance",
     "in a rush", "hastily", "don't dawdle", "do not dawdle", "no dawdling", "pick up the pace",
     "at pace", "at a good pace", "speedy", "speedily", "a speedy pass", "fly fast", "go fast", "faster",
     "more quickly", "as quickly as possible", "asap", "in a flash", "real quick", "real fast")
_add(It.CUE, Cat.RAPID, True,
     "whip across", "whip through", "whip over", "zoom across", "zoom through", "zoom over", "blast through",
     "blast across", "shoot across", "shoot through", "fly by", "buzz through", "buzz across", "buzz over",
     "rattle through", "hurry over", "speed across", "speed over", "race past", "dash over", "rip through")
_add(It.CUE, Cat.RAPID, False, "low priority", "a low priority", "lower priority", "not a priority",
     "not much of a priority", "less important")
_add(It.CUE, Cat.FOCUS, False, "high priority", "top priority", "the priority", "a priority", "highest priority",
     "most important", "the main focus", "main focus")
_add(It.CUE, Cat.AVOID, False, "plenty of room", "lots of room", "a lot of room", "plenty of space",
     "lots of space", "a wide margin", "a lot of space", "well away", "a safe distance", "at a safe distance",
     "stay well away from", "keep well away from", "steer well clear of", "stay well clear of",
     "keep well clear of", "keep a safe distance from", "keep your distance from", "stay far from",
     "stay far away from", "keep far away from")
_add(It.CUE, Cat.AVOID, False, "no overflight", "no overflights", "no overflying", "no flyover", "no flyovers",
     "no flights", "no flight", "no drones", "no drone", *(f"no {d}" for d in (  # any aircraft word
     "aircraft", "uav", "uavs", "uas", "rpas", "quadcopter", "quadcopters", "copter", "copters", "multirotor",
     "multirotors", "unmanned aircraft", "drone flights", "drone flying")), "a hard no", "hard no", "is a no", "a no", "no way",
     "overflight prohibited", "overflight forbidden", "overflight is prohibited", "overflight is forbidden")
_add(It.ONLY, True, False, "the search is limited to", "search is limited to", "the search is restricted to",
     "search is restricted to", "the search is confined to", "the mission is limited to", "the task is limited to")
_add(It.CUE, Cat.SEARCH, False, "normal", "normal pace", "at normal pace", "normal speed", "at normal speed",
     "regular speed", "at regular speed", "usual speed", "standard search", "normal search", *(f"just {m}" for m in (
         "normal", "normally", "as normal", "as usual", "a normal search", "standard", "regular", "the usual")))  # "merely"
_add(It.KEEP, False, False, *(f"priority {n}" for n in ("one", "two", "three", "four", "1", "2", "3", "4")),
     "first priority", "second priority", "third priority")
_add(It.ONLY, True, False, "limit the search to", "restrict the search to", "confine the search to",
     "keep the search to", "limit it to", "restrict it to", "limit yourself to", "restrict yourself to",
     "limit the mission to", "restrict the mission to")
# hazards said as what a place is ("quadrant 2 is contaminated"): a place to avoid
_add(It.CUE, Cat.AVOID, False, *(f"{a} {b}" for a in ("approach", "departure", "landing", "take-off", "takeoff")
                                 for b in ("path", "paths", "corridor", "lane", "route", "funnel", "zone")))
_add(It.CUE, Cat.AVOID, False, "toxic", "contaminated", "radioactive", "on fire", "burning", "ablaze",
     "electrified", "unstable", "collapsing", "explosive", "explosives", "mined", "a minefield", "minefield",
     "military", "a military zone", "military zone", "private property", "private land", "a nature reserve",
     "nature reserve", "a bird sanctuary", "bird sanctuary", "a wildlife sanctuary", "sanctuary", "protected area",
     "a protected area", "controlled airspace", "no drone zone", "a no drone zone", "danger area", "a danger area",
     "hazard zone", "a hazard zone", "danger zone", "a danger zone", "keep out zone", "a keep out zone",
     "exclusion area", "an exclusion area", "quarantined", "under quarantine", "cordoned off", "fenced off",
     "closed off", "sealed off", "blocked off", "taped off", "roped off", "prohibited area", "a prohibited area",
     "prohibited zone", "a prohibited zone", "perilous", "treacherous", "too risky", "high risk", "very risky",
     "risky", "high voltage", "live wires", "live power lines", "downed power lines", "a firing range",
     "firing range", "a shooting range", "shooting range", "blasting", "demolition", "under demolition")
_add(It.CUE, Cat.AVOID, False, "in peace", "leave them in peace", "leave it in peace", "leave them be",
     "undisturbed", "leave them undisturbed", "leave it undisturbed")
_add(It.CUE, Cat.SKIP, False, *(f"{a} {b}" for a in ("was", "were") for b in (
    "covered", "searched", "swept", "checked", "scanned", "inspected", "surveyed", "cleared", "done", "flown")))
_add(It.CUE, Cat.FOCUS, True, "spend extra time on", "spend more time on", "spend time on", "spend a lot of time on",
     "take extra time over", "take extra time on", "spend extra time over", "spend longer on")
_add(It.CUE, Cat.RAPID, False, "no need to be thorough", "no need to be careful", "don't need to be thorough",
     "doesn't need to be thorough", "need not be thorough", "needn't be thorough", "no need to be slow",
     "no need to go slow", "no need to go slowly")
_add(It.EXCEPT, True, False, "instead of", "rather than", "in place of")
_add(It.CUE, Cat.MOVE, True, "flights over", "flights into", "flights above", "flights in", "flying over",
     "any flight over", "any flights over", "overflights of", "overflight of", "flight over")
_add(It.CUE, Cat.AVOID, False, "not permitted", "is not permitted", "are not permitted", "not authorised",
     "not authorized", "is not authorised", "is not authorized", "no go area", "no-go area")
_add(It.CUE, Cat.SEARCH, True, "can be done", "be done", "to be done", "should be done", "needs to be done",
     "need to be done", "get done", "must be done", "will be done")
_add(It.CUE, Cat.SKIP, False, "isn't necessary", "is not necessary", "aren't necessary", "are not necessary",
     "isn't needed", "is not needed", "aren't needed", "are not needed", "isn't required", "is not required",
     "no search needed", "no search is needed", "no search required", "no need for a search")
_add(It.KEEP, False, False, "nothing special", "nothing fancy", "business as usual",
     "be careful ,", "be aware ,", "heads up ,", "warning ,", "caution ,", "attention ,", "careful ,")
_add(It.KEEP, False, False, "two things", "three things", "a few things", "one thing", "one more thing",
     "a couple of things", "couple of things", "several things")
_add(It.CUE, Cat.RAPID, False, "brief pass", "a brief pass", "a brief look", "brief look", "a short pass",
     "short pass", "a single pass", "single pass", "one pass", "one quick pass", "a brief sweep", "brief sweep")
_add(It.CUE, Cat.SKIP, False, "has cleared", "have cleared", "has been cleared", "have been cleared", "cleared",
     "has checked", "have checked", "has searched", "have searched", "has covered", "have covered")
_add(It.KEEP, False, False, "right now", "right away", "just now", "for now", "at the moment", "at present",
     "this morning", "this afternoon", "until further notice", "as soon as possible")
_add(It.CUE, Cat.SKIP, True, "forget", "drop", "remove", "take out", "cut out", "strike", "scratch", "cross off")
_add(It.CUE, Cat.SKIP, False, "a miss", "can be dropped", "be dropped", "dropped", "removed", "crossed off",
     "struck off", "ticked off", "off the list", "off our list", "off my list", "off your list", "nothing to look for",
     "nothing to find", "nothing to search for", "nothing to find there", "nothing to look for there",
     "twice already", "already twice", "twice before", "done twice")  # a second pass said done: a skip
_add(It.KEEP, False, False, "no more than that", "nothing more than that", "no more than this")  # "a fast pass, no more than that"
# a second pass over a place is a denser search ("search it twice", "twice over")
_add(It.CUE, Cat.FOCUS, False, "twice", "twice over", "two times", "a second time", "two passes", "a double pass", "double density", "at double density", "twice the density", "twice as dense",
     "extra density", "higher density", "high density", "more densely", "denser", "more thoroughly")
_add(It.CUE, Cat.AVOID, True, "hands off", "keep your hands off", "keep out", "keep clear", "stay clear",
     "do not disturb", "don't disturb")
# scope, somebody else's area, effort not to spend, "nothing else needed" (a table kept apart: lexicon_wishes)
for _item, _value, _verb, _said in ENTRIES:
    _add(It[_item], Cat[str(_value)] if _item == "CUE" else _value, _verb, *_said)
_add(It.CUE, Cat.SKIP, False, "no need", "not needed there", "no need there")
_add(It.KEEP, False, False, "nothing to avoid", *(f"{n} :" for n in (
    "one", "two", "three", "four", "five", "first", "second", "third", "fourth", "fifth")),
     *(f"{n} {w} :" for n in ("two", "three", "four", "five", "several", "some") for w in (
         "things", "points", "items", "notes", "changes", "issues", "hazards", "obstacles")))
# "too windy to fly safely": a reason that forbids
_add(It.CUE, Cat.AVOID, False, *(f"too {a}{tail}" for a in (
    "windy", "dangerous", "risky", "hot", "smoky", "turbulent", "steep", "crowded", "busy", "unsafe", "hazardous")
    for tail in ("", " to fly", " to fly safely", " to fly over", " to fly in", " to enter", " to go", " for the drone")))
# "do I have to say it", "did you hear": an auxiliary before its subject is no "do" of a task
_add(It.KEEP, False, False, *(f"{a} {b}" for a in ("do", "did", "does") for b in ("i", "you", "we", "they", "it")))
_add(It.KEEP, False, False, "do the needful")  # "kindly do the needful and avoid X": a politeness, no task
_add(It.CUE, Cat.RAPID, True,
     "skimmed", "rush through", "zip through", "dash through", "hurry through", "just pass", "just pass through",
     "simply pass", "just fly through", "just cross", "just transit", "rapid transit", "rapid traversal",
     "quick transit", "quick pass", "fast transit", "quick traversal", "speed through", "race through",
     "zip across", "zip over", "zip past", "skim", "skim over", "skim across", "skim through", "skims",
     "skimming", "whizz over", "whizz across", "whizz through", "breeze through", "breeze over",
     "race across", "race over", "hurry across", "dash across", "rush across", "rush over",
     *(f"{v} {p}" for v in ("zip", "whizz", "whiz", "zoom", "race", "dash", "rush", "hurry", "speed", "breeze", "nip",
                           "scoot") for p in ("along", "down", "up", "round", "around", "past", "through", "over")))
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
     "carefully", "careful", "slow", "thoroughly", "thorough", "in detail", "in depth", "in great detail",
     "detailed", "closely", "densely", "dense", "meticulously", "meticulous", "intensively",
     "intensive", "finely", "with care", "with great care", "slowly", "attentively", "with a fine comb",
     "with a fine tooth comb", "painstakingly", "rigorously", "exhaustively", "exhaustive",
     "precisely", "fine grained", "at high density", "with extra care",
     "take your time", "take time", "attention", "close attention", "special attention",
     "extra attention", "careful attention", "a closer look", "closer look", "closer", "close look")
_add(It.CUE, Cat.AVOID, True,
     "avoid", "avoids", "avoiding", "keep out of", "stay out of", "keep away from", "stay away from",
     "stay clear of", "keep clear of", "steer clear of", "no fly zone", "no fly zones", "no fly area",
     "no fly", "no flight zone", "no go zone", "no go", "no entry", "exclusion zone", "keep off",
     "stay off", "go around", "fly around", "route around", "detour around", "stay outside", "out of",
     "avoid flying", "avoid flying over", "avoid flying into", "avoid flying in", "avoid flying through",
     "avoid entering", "avoid going into", "avoid going near", "avoid crossing", "avoid passing over",
     "avoid overflying", "give a wide berth to", "give wide berth to", "bar the drone from", "bar it from",
     "ban the drone from", "ban it from", "forbid the drone from", "prohibit the drone from", "bar", "ban",
     "forbid", "prohibit", "keep the drone from", "exclude the drone from", "keep the uav from",
     "watch out for", "look out for", "beware of", "beware", "mind the", "be careful of", "be careful around",
     "careful of", "careful around", "be wary of", "wary of", "watch for")
_add(It.CUE, Cat.AVOID, False,
     "off limits", "forbidden", "prohibited", "restricted", "out of bounds", "dangerous",
     "a hazard", "hazardous", "keep out", "stay out", "no fly zone", "a no fly zone", "no fly",
     "is a no go", "banned", "not allowed", "closed", "danger", "a danger", "in danger", "hazard",
     "hazards", "unsafe", "not safe", "must be avoided", "to be avoided", "be avoided", "avoided",
     "off bounds", "not to be entered", "must not be entered", "never to be entered", "no access",
     "no entry", "out of limits", "no flying", "no flight", "a wide berth", "wide berth", "untouched",
     "barred", "off-limits to drones", "off limits to drones", "closed to flights", "closed to drones")
# "it is forbidden to fly over X": "it" is no pronoun for a place said before
_add(It.CUE, Cat.AVOID, False,
     "it is forbidden to", "it is prohibited to", "it is not allowed to", "it is dangerous to",
     "it is not safe to", "it is unsafe to", "it is not permitted to", "it is banned to",
     "it is too dangerous to", "it's forbidden to", "it's prohibited to", "it's not allowed to",
     "it's dangerous to", "it's not safe to", "it's unsafe to", "it's not permitted to", "it's banned to",
     "it's too dangerous to")
# the drone said in the third person ("the drone stays well clear of X", "the aircraft remains outside X"): an
# avoid verb of any subject only adds an avoid; "stays in X" only of the drone ("the herd stays in row 3" is none)
_add(It.CUE, Cat.AVOID, True, *(f"{v} {w}{p}" for v in ("stays", "keeps", "remains", "steers") for w in ("", "well ")
                                for p in ("away from", "clear of", "out of", "off", "outside")))
_add(It.CUE, Cat.STAY, True, *(f"{d} {v} {p}" for d in ("drone", "aircraft", "uav", "uas") for v in (
    "stays", "remains", "keeps", "must stay", "must remain") for p in ("inside", "within", "in", "to")))
_add(It.CUE, Cat.STAY, True,
     "stay inside", "stay within", "stay in", "remain in", "remain inside", "remain within",
     "keep within", "keep inside", "keep to", "stick to", "don't leave", "do not leave",
     "never leave", "confine yourself to", "operate only in", "fly only in", "fly only within",
     "operate only within", "operate within", "operate only inside", "operate inside", "fly only inside",
     "fly within", "stay inside of", "keep inside of", "remain inside of", "stay only in", "stay only within",
     "do not go outside", "don't go outside", "never go outside", "do not fly outside", "don't fly outside",
     "never fly outside", "not go outside", "not fly outside", "do not stray outside", "don't stray outside",
     "never stray outside", "do not stray from", "don't stray from", "never stray from", "do not wander outside",
     "don't wander outside", "do not leave the area of", "must not leave", "mustn't leave", "should not leave",
     "shouldn't leave", "can't leave", "cannot leave", "may not leave", "not leave",
     # a geofence said as a limit: "restricted to X" is inside X ("restricted" alone forbids)
     "restricted to", "is restricted to", "are restricted to", "limited to", "is limited to", "are limited to",
     "confined to", "is confined to", "are confined to", "restrict flights to", "restrict the flight to",
     "restrict the drone to", "limit flights to", "limit the flight to", "limit the drone to", "confine the drone to",
     "confine flights to", "keep the flight inside", "keep flights inside", "keep the flight within",
     "keep flights within", "keep the flight in", "keep flights in",
     "do not exit", "don't exit", "never exit", "not exit", "must not exit", "mustn't exit",
     "only allowed in", "allowed only in", "only allowed over", "allowed only over", "only allowed within",
     "only permitted in", "permitted only in", "only permitted over", "only fly in", "only fly over",
     "only fly within", "only fly inside", "fly only over", "may only fly in", "may only fly over",
     "can only fly in", "can only fly over", "must only fly in", "should only fly in", "only allowed to fly in",
     "only allowed to fly over", "allowed to fly only in", "allowed to fly only over", "only go in",
     "the permitted area is", "the allowed area is", "the safe area is", "the safe zone is",
     "the permitted zone is", "the allowed zone is", "the flyable area is",
     "may only operate in", "can only operate in", "only operate in", "only operate within", "must only operate in",
     "may operate only in", "only operates in", "operates only in", "may only operate within", "only operate inside",
     "is only allowed to operate in", "may only be flown in", "may only fly within", "can only fly within")
_add(It.CUE, Cat.SKIP, True,
     "skip", "skips", "skipping", "ignore", "ignoring", "omit", "leave out", "leave alone", "leave",
     "don't bother with", "do not bother with", "no need to search", "no need to cover",
     "no need to scan", "no need to check", "no need to sweep", "no need to visit",
     "don't worry about", "do not worry about", "don't care about", "forget about", "exclude",
     "no need to", "there is no need to", "don't need to", "do not need to", "needn't",
     "not necessary to", "it is not necessary to", "you don't have to", "you do not have to",
     "no need for", "never mind", "nevermind")
_add(It.CUE, Cat.SKIP, False,
     "not needed", "not necessary", "unnecessary", "already searched", "already covered",
     "already scanned", "already done", "already checked", "already been searched",
     "already been covered", "done already", "alone", "out", "skipped", "be skipped", "ignored",
     "omitted", "excluded", "left out", "not required", "not wanted", "out of the search",
     "out of the sweep", "out of the survey", "out of the mission", "out of the plan",
     "out of the coverage", "out of the scan", "out of the search area", "searched already",
     "covered already", "scanned already", "checked already", "swept already", "done before",
     "been searched", "been covered", "been scanned", "been checked", "been swept", "been done",
     "been inspected", "been surveyed", "already swept", "already inspected", "already surveyed",
     "already", "no point", "no point in", "no point searching", "no point in searching",
     "there is no point", "there is no point in", "pointless", "don't waste time on", "do not waste time on",
     "waste no time on", "not worth searching", "not worth it", "done", "were done", "was done",
     "doesn't matter", "does not matter", "don't matter", "do not matter", "not important",
     "unimportant", "irrelevant", "of no interest", "not of interest", "not interesting",
     "been done already", "finished", "already finished", "cleared already", "already cleared")
_add(It.NEG, True, False,
     "not", "don't", "do not", "never", "must not", "mustn't", "should not", "shouldn't", "cannot",
     "can't", "no", "won't", "will not", "doesn't", "does not", "nowhere", "never ever", "nobody",
     "no one", "noone", "neither", "stop", "quit", "cease", "refrain from", "no more", "no longer", "nothing may", "nothing must", "nothing should", "nothing can",
     "nothing is to", "nothing is allowed to", "under no circumstances", "in no case", "on no account")
_add(It.ORDER, "first", False,
     "first", "firstly", "first of all", "to begin", "to start", "begin with", "start with",
     "starting with", "begin by", "start by", "initially", "at first", "before anything else",
     "to begin with", "but first", "before that", "beforehand", "begin", "start")
_add(It.ORDER, "then", False,
     "then", "next", "after that", "after this", "afterwards", "afterward", "and then",
     "followed by", "subsequently", "once done", "once that is done", "when done", "when finished",
     "once finished", "second", "secondly", "third", "thirdly", "later", "after which",
     "and after that", "once that's done", *(f"{a} {b} {c}" for a in ("when", "once", "after") for b in ("you're", "you are")
                                             for c in ("done", "finished", "through")))
_add(It.ORDER, "finally", False,
     "finally", "lastly", "last", "at the end", "in the end", "end with", "finish with",
     "finish by", "to finish", "to end", "last of all", "at last", "end by")
_add(It.REL, "before", False, "before", "prior to", "ahead of")
_add(It.REL, "after", False, "after", "once you have", "once you've", "when you have")
_add(It.EXCEPT, True, False,
     "except", "except for", "excluding", "other than", "apart from", "but not", "save for",
     "aside from", "with the exception of", "minus", "not including", "but leave out", "besides", "barring",
     "excepting", "leaving out", "leaving aside", "setting aside", "short of")
_add(It.KEEP, True, False,
     "inside", "within", "respecting", "respect", "obeying", "obey", "honouring", "honoring",
     "while respecting", "while staying inside", "while staying within", "staying inside",
     "staying within", "inside of", "in line with", "according to")
_add(It.ONLY, True, False, "only", "solely", "exclusively", "just", "nothing but", "nothing else", "nothing except",
     "nothing other than", "nothing apart from", "nothing besides", "nothing except for")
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
_add(It.PRONOUN, True, False, *(" ".join(p) for p in PRONOUNS))
# plural: "a mast at (1, 8) and a turbine at (8, 1); avoid both" stands for every place just listed
_add(It.PRONOUN, "plural", False, "both", "both of them", "them", "those", "these", "each of them")
# "we did it already": the object of a done task, not an auxiliary ("did it" alone is, below)
_add(It.PRONOUN, True, False, *(f"{a} {b} {c}" for a in ("we", "i", "they", "you", "someone", "somebody")
                                for b in ("did", "have done", "'ve done", "had done", "already did")
                                for c in ("it", "that", "this", "them")))
_add(It.PRONOUN, "which", False, "which", "which you should", "which you must", "which is", "which are")
_add(It.CONN, "and", False, "and", "&", "as well as", "plus", "also", "and also", "as well")
_add(It.CONN, "or", False, "or", "nor")
# reminders that add nothing: "don't forget to search quadrant 1" is "search quadrant 1"
_add(It.KEEP, False, False, "don't forget to", "do not forget to", "remember to", "be sure to",
     "make sure to", "make sure you", "don't forget", "do not forget", "if it's not too much trouble",
     "if it is not too much trouble", "if that's not a problem", "if that is not a problem", "no problem",
     "under any circumstances", "in any case", "at any time", "at all times", "at all costs",
     # "there is a hazard in X": "there" here is no pronoun for a place said before
     "there is", "there's", "there are", "there was", "there were", "there will be", "there may be",
     # a reason or a deferral says nothing about where to fly
     "nothing of interest", "nothing interesting", "nothing to see", "nothing there",
     "come back to it later", "come back to that later", "come back to them later", "come back later",
     "return to it later", "return to that later", "deal with it later", "get back to it later",
     "come back to it another day", "another day", "some other time")
_add(It.CONN, "but", False, "but", "however", "though", "although", "while", "whereas")

# words that carry no meaning for us (kept out of "unparsed"): lexicon_filler.FILLER
_STOP_FILLER_IN_REGION = {"the", "a", "an", "this", "that", "of", "in", "at", "on", "to", "whole", "entire"}

VOCABULARY: frozenset[str] = frozenset(
    {w for p in _LEX for w in p} | _FILLER | _REGION_WORDS | _SIZE_WORDS
)
