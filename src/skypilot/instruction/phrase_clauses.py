"""Stage 4c (part): clause forms the lexer reads before its phrase table, where the action is said
by a clause built another way than a verb in the imperative.

* A negative subject and a verb of flying in the third person forbid flying there: "nobody goes
  in", "nothing flies over that", "no one enters row 3" (the negation and a verb of moving; a
  third person otherwise describes: "a power line crosses row 3" is no transit); "goes near"
  is read as "fly near"; with a verb of what people do ("nobody walks in there", "no one lives
  there") and nothing after it but "in" / "there", it is a reason: nobody to find there;
* "have it covered" / "has got the east half covered": someone has that place in hand, so the
  drone need not search it (a skip, as "done"), never a search of it; "covered" right after its
  object, with "have" / "has" / "got" before the object in its clause;
* "look there properly" / "look at it hard": a careful look at the place a pronoun stands for
  (as "look properly there", lexicon_wishes);
* "otherwise" at a clause start before a task ("Otherwise go ahead as normal.", ", otherwise
  normal coverage") or at the end of one ("Fly the rest as usual otherwise.") is the rest of the
  field; before a subject ("otherwise you will hit the mast") it is a consequence, left unread;
* "go ahead" / "carry on" / "proceed" as the task ("go ahead as normal") is a search as usual
  (never before "and": "go ahead and avoid row 3" is the avoid);
* "cleared for us to <verb>", "(you are) cleared / authorised to <verb>": leave to do it, the verb read
  (never a skip: "cleared" alone is done);
  "cleared for us" ending its clause is leave; "on the way out", "no more than a" and "we could see
  nobody there" are no task and no place;
* "the horses will be in the paddock", "they'll be at X": where others will be, no task of ours ("be in"
  is otherwise "fly in"); with "you" / "we" / "the drone" / "it" before the modal it is read as before;
* "quick quick, ..." said twice at a sentence start urges, no manner;
* "Right, so, ...", "right so there's ...", "Right then, ...": at a sentence start, "right" before a pause
  or a discourse word is an interjection, never the east side;
* a verb of flying given as leave, not asked ("you can fly over them if you have to", "he's happy for
  us to fly over it", "feel free to cross it"): no task of its own (never after a negation);
* a negation said of someone else with no place in the rest of its clause ("..., he won't have gone
  far") is a reason, its words unread (with a place, a pronoun or a word we read: as before);
* "would you mind (terribly) flying ...": a polite request, the verb after it read;
* a thing then a verb in -ing at a sentence start ("Crane jib sweeping x=10..12 all day", "Harvester
  working column 3") says what the thing does: no task of ours; "Insurance survey: ..." (a noun, a
  search word, a colon, at a sentence start) names the job, the words after the colon are read;
* a verb word inside a noun ("a moored survey vessel", "the pressure drop showed up") or the verb of
  a plural thing said with "the" ("where the three pipelines cross the site") is no task of ours;
* "very close" ending its clause after a task is a careful look ("check column 5 very close");
  a noun then "out" ("we have two teams out", "the dogs are out") says where others are, no skip;
* "has done the rest": done said of what follows it; "the collar dropped in there": a thing fell,
  no skip ("drop X" is one);
* "yes" right after a place, ending its clause ("column 9 no. rest yes."), is "as usual" there, and
  "no" / "not" / "never" there, or alone before a pause in the sentence after it ("Row 3. Absolutely
  not, rest normal."), forbids it ("row 3 no, rest normal": the clause ends with it);
* "no exceptions" / "no matter what" ending a clause after a prohibition insists, no negation of its own;
* "drone included" / "including the drone" after a prohibition says who it holds for: no place
  ("included" is otherwise a word of a range, "rows 2 to 4 included").

:func:`clause_form` returns where the lexer goes on (appending any items it reads), or 0.
"""

from __future__ import annotations

from skypilot.instruction.asides import ASIDE_MARK
from skypilot.instruction.lexicon import _FILLER, _NUM_WORDS, VOCABULARY, Cat, It
from skypilot.instruction.phrase_sought import sought_thing
from skypilot.instruction.phrase_spoken import _lexed
from skypilot.instruction.phrase_wished import wished_done
from skypilot.instruction.regions import Item, Special
from skypilot.instruction.tokens import Token

_NOBODY = {("nobody",), ("no", "one"), ("noone",), ("nothing",), ("no-one",)}
_PEOPLE_DO = {"walks", "lives", "hikes", "farms", "camps", "fishes", "swims", "plays", "goes walking", "wanders",
              "strays", "hunts", "stays", "sleeps", "works"}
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
_EMPHASIS = [tuple(p.split()) for p in (
    "no exceptions", "no exception", "no excuses", "no matter what", "no ifs or buts", "no ifs and buts",
    "no ifs ands or buts", "no arguments", "no discussion")]


def _emphasis(toks: list[Token], i: int, items: list[Item]) -> int:
    """End of "no exceptions" / "no matter what" ending a clause after a prohibition, or 0."""
    forbidden = any(x.kind is It.NEG or x.kind is It.CUE and x.value is Cat.AVOID for x in items)
    for said in _EMPHASIS:
        end = i + len(said)
        if forbidden and tuple(t.text for t in toks[i:end]) == said and _word(toks, end) in _ENDS:
            return end  # "you must not fly over the actors, no exceptions": said to insist, no negation of its own
    return 0


_WAYS = {"out", "back", "home", "in", "through", "there", "over", "past"}
_SEEN = {"see", "saw", "seen", "found", "spotted", "heard", "met", "find"}


def _set_phrase(toks: list[Token], i: int, items: list[Item]) -> int:
    """Set phrases that are no task and no place: "on the way out", "no more than a rapid pass" (just a),
    "we could see nobody there" (a report), "cleared for us" ending its clause (leave); where to go on, or 0."""
    words = [t.text for t in toks[i:i + 4]]
    if words[:3] == ["on", "the", "way"] and _word(toks, i + 3) in _WAYS:
        return i + 4  # "give column 0 a quick pass on the way out": when, not "leave out"
    if words[:3] == ["no", "more", "than"] and _word(toks, i + 3) in ("a", "an", "one", "just"):
        return i + 3  # "needs no more than a rapid pass": only that
    n = _negative_subject(toks, i + 1)
    if toks[i].text in _SEEN and n:
        items.extend(Item(It.UNKNOWN, toks[j].text, j, j + 1) for j in range(i, i + 1 + n))
        return i + 1 + n  # "we could see nobody there from the tower": a report, no prohibition
    c = i + (toks[i].text in _HAVE or toks[i].text in ("is", "are", "been", "was"))
    if _word(toks, c) == "cleared" and _word(toks, c + 1) == "for" and _word(toks, c + 2) in _PERMITTED and (
            _word(toks, c + 3) in _ENDS):
        return c + 3  # "the east half, which the rail operator cleared for us": leave to fly it, not done
    return 0


_AIRCRAFT = {"drone", "drones", "uav", "uavs", "aircraft", "copter", "quadcopter"}


_PLACE_PRONOUNS = {"there", "it", "them", "that", "this"}
_HARD = {"properly", "hard", "harder", "closely", "carefully", "thoroughly"}
_OWNED = {"the", "a", "an", "my", "his", "her", "their", "our", "your", "its"}
_HAVE = {"have", "has", "had", "got", "gotten"}


def _noun_start(items: list[Item]) -> int:
    """Where the run of unread words that ends ``items`` starts ("the tracking collar": at "tracking")."""
    j = len(items) - 1
    while j > 0 and items[j - 1].kind is It.UNKNOWN and items[j - 1].end == items[j].start:
        j -= 1
    return items[j].start


def _held(toks: list[Token], i: int, items: list[Item]) -> bool:
    """"covered" at ``i`` right after its object (a place or a pronoun) with "have" / "got" before it."""
    if not items or items[-1].end != i or items[-1].kind not in (It.PRONOUN, It.REGION):
        return False
    k = items[-1].start - 1
    return _word(toks, k) in _HAVE or _word(toks, k).endswith("'ve")


_SUBJECTS = {"you", "we", "i", "it", "they", "he", "she", "the", "there", "you'll", "we'll", "it'll", "they'll",
             "that", "that's", "this", "someone", "somebody"}
_GO_ON = {("go", "ahead"), ("carry", "on"), ("proceed",), ("crack", "on"), ("press", "on")}
_PERMITTED = {"us", "you", "the", "drone", "drones", "our", "your"}


_HURRY = {"quick", "quickly", "fast", "hurry", "urgent", "now"}
_DISCOURSE = {",", ".", "!", "so", "then", "okay", "ok", "well", "now", "listen", "guys", "team", "folks", "everyone", "lads",
              "here's", "here", "let's"}
_MODALS = {"will", "might", "may", "could", "would", "should", "must", "shall"}
_OURS = {"you", "we", "i", "drone", "it", "uav", "aircraft", "you'll", "we'll", "i'll", "it'll"}


def _others_will_be(toks: list[Token], i: int) -> bool:
    """"be" at ``i`` after a modal whose subject is someone else ("the horses will be", "they'll be")."""
    prev = _word(toks, i - 1)
    if prev in ("they'll", "he'll", "she'll"):
        return True
    return prev in _MODALS and i >= 2 and toks[i - 2].is_word and _word(toks, i - 2) not in _OURS and (
        _word(toks, i - 2) not in ("not", "never", "don't"))


_LEAVE_BEFORE = [tuple(p.split()) for p in (
    "feel free to", "you can", "you may", "you're allowed to", "you are allowed to", "allowed to", "happy for us to",
    "happy for you to", "happy for the drone to", "fine to", "ok to", "okay to", "free to")]
_LEAVE_AFTER = [tuple(p.split()) for p in (
    "if you need to", "if you have to", "if needed", "if necessary", "if you must", "if need be", "if required",
    *(f"{b} {w}" for b in ("is", "are", "'s") for w in ("fine", "ok", "okay", "allowed", "permitted", "alright")))]


def _leave_to_fly(toks: list[Token], i: int, items: list[Item]) -> int:
    """End of a verb of flying at ``i`` given as leave (see the module), read as no task; or 0."""
    found = _lexed(toks, i)
    if found is None or found[0][0] is not It.CUE or found[0][1] not in (Cat.MOVE, Cat.TRANSIT):
        return 0
    end = i + found[1]
    words = [t.text for t in toks]
    before = any(tuple(words[i - len(p):i]) == p for p in _LEAVE_BEFORE if i >= len(p))
    k = end
    while k < len(toks) and words[k] not in _ENDS:
        k += 1
    after = any(tuple(words[k - len(p):k]) == p for p in _LEAVE_AFTER)
    negated = any(x.kind is It.NEG for x in items if x.start >= _clause_start(toks, i))
    return end if (before or after) and not negated else 0


_THIRD = {"he", "she", "they", "he's", "she's", "they're", "he'll", "she'll", "they'll"}
_NOT = [("won't",), ("will", "not"), ("wouldn't",), ("would", "not"), ("can't",), ("cannot",), ("couldn't",),
        ("isn't",), ("aren't",), ("doesn't",), ("don't",), ("didn't",), ("hasn't",), ("haven't",), ("not",)]
_LET_OBJECTS = {"them", "him", "her", "anyone", "anybody", "people", "the", "any", "everyone"}
_PLACE_WORDS = {"it", "there", "them", "that", "this", "those", "here", "where"}


def _said_of_someone(toks: list[Token], i: int, items: list[Item]) -> int:
    """"..., he won't have gone far", "don't let them see you", "the team can't reach it on foot": a negation
    said of someone else (he / she / they, whom we let do something, or people who cannot reach a place said
    before), with no place, number,
    pronoun of a place or word we read in the rest of its clause, is a reason: its words unread; or 0."""
    if toks[i].text in _THIRD:
        neg = next((n for n in _NOT if tuple(_word(toks, i + 1 + m) for m in range(len(n))) == n), None)
        if neg is None:
            return 0
        end = i + 1 + len(neg)
    elif toks[i].text in ("don't", "dont", "do") and _word(toks, i + 1 + (toks[i].text == "do")) == "let" and (
            toks[i].text != "do" or _word(toks, i + 1) == "not"):
        end = i + 2 + (toks[i].text == "do")  # "avoid it, dont let them see you": how, not where
        if _word(toks, end) not in _LET_OBJECTS:
            return 0
        end += 1 + (_word(toks, end) in ("the", "any"))  # past whom: "them", "the walkers"
    elif toks[i].text in ("the", "our", "their") and _others(toks[i + 1] if i + 1 < len(toks) else None):
        neg = next((n for n in _NOT if tuple(_word(toks, i + 2 + m) for m in range(len(n))) == n), None)
        end = i + 2 + len(neg) if neg else 0
        if not neg or _word(toks, end) not in _REACH:
            return 0
        end += 1  # "the team can't reach it on foot": who cannot get there, no prohibition of ours
        while _word(toks, end) in ("it", "there", "to", "them", "that"):
            end += 1
    else:
        return 0
    while end < len(toks) and toks[end].text not in _ENDS:
        t = toks[end]
        read = t.text in VOCABULARY and t.text not in _FILLER and t.text not in ("far", "long", "see", "hear", "notice")
        if not t.is_word or t.text in _PLACE_WORDS or read or _lexed(toks, end) is not None:
            return 0  # "they won't like it if you fly over row 3": read, or refused, as before
        end += 1
    items.extend(Item(It.UNKNOWN, toks[j].text, j, j + 1) for j in range(i, end))
    return end


_REACH = {"reach", "access", "get", "walk", "climb", "drive", "cross", "see", "find"}


def _others(t: Token | None) -> bool:
    """``t`` is a noun of people or things (not ours, no place): "team", "dogs", "walkers"."""
    return t is not None and t.is_word and t.text not in _OURS and t.text not in ("drone", "uav", "aircraft") and (
        t.text not in VOCABULARY or t.text in _FILLER) and t.text not in _PLACE_WORDS


_MIND = [tuple(p.split()) for p in (
    "would you mind terribly", "would you mind awfully", "would you mind very much", "would you mind",
    "do you mind", "could you mind", "mind terribly")]


def _polite(toks: list[Token], i: int) -> int:
    """End of "would you mind (terribly)" before a verb in -ing, or 0 (the verb is read)."""
    for said in _MIND:
        end = i + len(said)
        if tuple(t.text for t in toks[i:end]) == said and _word(toks, end).endswith("ing"):
            return end
    return 0


def _too_to(toks: list[Token], i: int, items: list[Item]) -> int:
    """"too tall to fly through", "too boggy to walk on": what cannot be done there is a reason, no task; its words
    read past (an adjective of ours is read as before: "too dangerous to enter" forbids); or 0."""
    said = _lexed(toks, i + 1) if i + 1 < len(toks) else None
    if toks[i].text != "too" or _word(toks, i + 2) != "to" or not toks[i + 1].is_word or (
            said is not None and said[0][0] is It.CUE):
        return 0
    found = _lexed(toks, i + 3)
    if found is None or found[0][0] is not It.CUE or found[0][1] not in (Cat.MOVE, Cat.TRANSIT, Cat.SEARCH):
        return 0
    end = i + 3 + found[1]
    while _word(toks, end) in ("through", "over", "into", "in", "on", "across", "it", "there"):
        end += 1
    items.extend(Item(It.UNKNOWN, toks[j].text, j, j + 1) for j in range(i, end))
    return end


def _done_by_a_thing(toks: list[Token], i: int, items: list[Item]) -> int:
    """A verb in -ing right after a thing that opens its sentence, a search word that names the job before
    a colon (see the module), or a verb of flying after "being" (the progressive passive: what others do
    there now, no task): the words appended unread, where to go on; or 0."""
    found = _lexed(toks, i)
    if found is not None and found[0][0] is It.CUE and found[0][1] in (Cat.MOVE, Cat.TRANSIT) and (
            _word(toks, i - 1) == "being"):  # "there are kites being flown over row 5": others fly there now
        items.extend(Item(It.UNKNOWN, toks[j].text, j, j + 1) for j in range(i, i + found[1]))
        return i + found[1]
    if found is None or found[0][0] is not It.CUE or found[1] != 1 or found[0][1] not in (
            Cat.SEARCH, Cat.FOCUS, Cat.MOVE, Cat.TRANSIT, Cat.SKIP):
        return 0
    if _in_a_noun(toks, i, items, found[0][1]):
        items.append(Item(It.UNKNOWN, toks[i].text, i, i + 1))
        return i + 1
    start = _clause_start(toks, i)
    lead = [x for x in items if x.start >= start and x.kind is not It.CONN]
    if not lead or any(x.kind is not It.UNKNOWN for x in lead) or lead[-1].end != i:
        return 0  # a place, a negation or a cue before it: read as before
    job = _word(toks, i + 1) == ":" and toks[i].text in _JOBS
    if found[0][1] is not Cat.SKIP and (toks[i].text.endswith("ing") or job):
        items.append(Item(It.UNKNOWN, toks[i].text, i, i + 1))
        return i + 1
    return 0


def _in_a_noun(toks: list[Token], i: int, items: list[Item], cat: object) -> bool:
    """The verb word at ``i`` is inside a noun: between two words we do not read ("a moored survey vessel",
    "the pressure drop showed up"), or the verb of a plural thing said with "the" ("where the three pipelines
    cross the site"): it says what things are or do, no task of ours."""
    before = items[-1] if items else None
    nxt = toks[i + 1] if i + 1 < len(toks) else None
    if toks[i].text in _JOBS and i > 0 and toks[i - 1].text in _OWNED | {"this", "that"} and nxt is not None and nxt.is_word and (
            nxt.text not in VOCABULARY and nxt.text not in _WHEN):
        return True  # "the survey mast", "a search vessel": the verb word names what the noun after it is for
    if toks[i].text in _JOBS | {"work"} and (toks[i].text == "work" and _word(toks, i - 1) == "at" or _word(
            toks, i - 1) in _OWNED | {"this", "that"} and _word(toks, i - 2) in _SOURCE):
        return True  # "the crew at work", "From the survey: ...", "in the last search": what was or is done, no task
    if toks[i].text in ("works", "work") and before is not None and before.kind is It.UNKNOWN and before.end == i and (
            _word(toks, before.start - 1) in _OWNED and _word(toks, i + 1) in _ENDS | {"so", "and", "but", "is", "are"}):
        return True  # "that's the sewage works, so ...": the works (a plant), no verb
    if before is None or before.kind is not It.UNKNOWN or before.end != i:
        return False
    if nxt is not None and nxt.is_word and nxt.text not in VOCABULARY:
        return True  # a noun compound
    plural = str(before.value).endswith("s") and len(str(before.value)) > 3
    lead = [t.text for t in toks[max(0, before.start - 2):before.start]]
    return cat in (Cat.MOVE, Cat.TRANSIT) and plural and (
        "the" in lead or any(w in _NUM_WORDS or w == ASIDE_MARK for w in lead))


_SOURCE = {"from", "in", "per", "during", "since", "after"}  # "from the survey": a noun of what was done
_WHEN = {"tonight", "tomorrow", "morning", "afternoon", "evening", "later", "soon", "asap", "thoroughly", "properly"}
_JOBS = {"survey", "search", "inspection", "patrol", "check", "sweep", "job", "run", "scan"}


def _clause_start(toks: list[Token], i: int) -> int:
    k = i
    while k > 0 and toks[k - 1].text not in _ENDS:
        k -= 1
    return k


def _otherwise(toks: list[Token], i: int, items: list[Item]) -> int:
    """"otherwise" as the rest, "go ahead" as the task, "cleared for us to" (see the module); or 0."""
    t, prev, nxt = toks[i].text, _word(toks, i - 1), _word(toks, i + 1)
    if t == "otherwise" and nxt not in _SUBJECTS and (prev in _ENDS or nxt in _ENDS):
        items.append(Item(It.REGION, Special.REST, i, i + 1))  # "Otherwise go ahead as normal.": the rest
        return i + 1
    for said in _GO_ON:
        end = i + len(said)
        if tuple(x.text for x in toks[i:end]) == said and _word(toks, end) != "and":
            items.append(Item(It.CUE, Cat.SEARCH, i, end))  # "go ahead as normal": the usual search
            return end
    c = i + (t in _HAVE or t in ("is", "are", "been", "was"))  # "has cleared for us to": not "has cleared" (done)
    if _word(toks, c) == "cleared" and _word(toks, c + 1) == "for":
        k = c + 2
        while _word(toks, k) in _PERMITTED:
            k += 1
        if _word(toks, k) == "to" and k > c + 2:
            return k + 1  # "which the owner has cleared for us to search": leave to search, not "done"
    if _word(toks, c) in ("cleared", "clear", "authorised", "authorized", "approved") and _word(toks, c + 1) == "to":
        verb = _lexed(toks, c + 2)  # "you are cleared to search the whole field": leave to search it
        if verb is not None and verb[0][0] is It.CUE and verb[0][1] in (Cat.SEARCH, Cat.FOCUS, Cat.RAPID, Cat.MOVE):
            return c + 2
    return 0


def clause_form(toks: list[Token], i: int, items: list[Item]) -> int:
    """Read the clause form at token ``i`` (appending its items): where to go on, or 0."""
    n = _negative_subject(toks, i)
    if n and _word(toks, i + n) in _PEOPLE_DO and toks[i].text != "nothing":
        k = i + n + 1  # "skip it, nobody walks in there": no one is there to find, no prohibition
        while _word(toks, k) in ("in", "there", "here", "round", "around", "through", "near", "past", "by", "ever"):
            k += 1
        if _word(toks, k) in _ENDS:
            items.extend(Item(It.UNKNOWN, toks[j].text, j, j + 1) for j in range(i, k))
            return k
    if n and _word(toks, i + n) in _FLIES:
        near = _word(toks, i + n + 1) == "near"
        items.append(Item(It.NEG, True, i, i + n))  # "nobody goes in", "nothing flies over that": forbidden
        items.append(Item(It.CUE, Cat.MOVE, i + n, i + n + 1 + near, verb=True))
        return i + n + 1 + near
    if toks[i].text in _HURRY and _word(toks, i + 1) == toks[i].text and (i == 0 or _word(toks, i - 1) in _ENDS):
        return i + 2  # "quick quick, swimmer in trouble ...": urgency, no manner of a task
    if toks[i].text == "right" and (i == 0 or _word(toks, i - 1) in _ENDS - {","}) and _word(toks, i + 1) in _DISCOURSE:
        then = _word(toks, i + 1) == "then" and _word(toks, i + 2) == ","
        return i + 1 + 2 * then  # "Right, so, the vet's coming ...": an interjection, no side
    if toks[i].text == "be" and _others_will_be(toks, i):
        return i + 1  # "the horses will be in the paddock": where they will be, not "fly in"
    found = (_otherwise(toks, i, items) or _leave_to_fly(toks, i, items) or _said_of_someone(toks, i, items)
             or _polite(toks, i) or _done_by_a_thing(toks, i, items) or _too_to(toks, i, items)
             or wished_done(toks, i, items) or sought_thing(toks, i, items))  # "we need rows 1 to 3 done": a search asked for, no report
    if found:
        return found
    if toks[i].text == "close" and _word(toks, i - 1) in ("very", "really", "extra") and _word(toks, i + 1) in _ENDS:
        items.append(Item(It.CUE, Cat.FOCUS, i, i + 1))  # "check column 5 very close": closely
        return i + 1
    k = i - (_word(toks, i - 1) in ("are", "is", "were", "was"))
    if toks[i].text == "out" and items and items[-1].kind is It.UNKNOWN and items[-1].end == k and (
            _word(toks, i + 1) in _ENDS | {"and", "but", "so"}):
        return i + 1  # "we have two teams out": where they are, not "leave X out"
    k = i + 1 + (_word(toks, i + 1) == "at")
    if toks[i].text == "look" and _word(toks, k) in _PLACE_PRONOUNS and _word(toks, k + 1) in _HARD:
        items.append(Item(It.CUE, Cat.FOCUS, i, i + 1, verb=True))  # "so look there properly": a careful look there
        items.append(Item(It.PRONOUN, True, k, k + 1))
        return k + 2
    if toks[i].text == "done" and (_word(toks, i - 1) in _HAVE or _word(toks, i - 1).endswith("'ve")) and (
            _word(toks, i + 1) in ("the", "all", "that", "those", "rows", "row", "column", "columns", "quadrant")):
        items.append(Item(It.CUE, Cat.SKIP, i, i + 1, verb=True))  # "the dog handler has done the rest of the hill":
        return i + 1  # done said of what follows it
    if toks[i].text in ("dropped", "fell", "landed") and items and items[-1].kind is It.UNKNOWN and (
            items[-1].end == i) and _word(toks, _noun_start(items) - 1) in _OWNED:
        items.append(Item(It.UNKNOWN, toks[i].text, i, i + 1))  # "the tracking collar dropped in there": it fell
        return i + 1
    if toks[i].text == "covered" and _held(toks, i, items):
        items.append(Item(It.CUE, Cat.SKIP, i, i + 1))  # "the divers have it covered": in hand, not ours to search
        return i + 1
    said_of_place = items and items[-1].kind is It.REGION and _word(toks, i + 1) in _ENDS and (
        items[-1].end == i or items[-1].end == i - 1 and _word(toks, i - 1) in (":", ")", "]"))
    if toks[i].text == "yes" and said_of_place:
        items.append(Item(It.CUE, Cat.SEARCH, i, i + 1))  # "rest yes.", "Column 5: yes, carefully": fly it as usual
        return i + 1
    after_place = len(items) >= 2 and items[-1].kind is It.SEP and items[-2].kind is It.REGION and (
        _word(toks, i + 1) in _ENDS)  # "Row 3. Absolutely not, rest normal.": of the place just said
    if toks[i].text in ("no", "not", "never", "nope") and (said_of_place or after_place):
        items.append(Item(It.CUE, Cat.AVOID, i, i + 1))  # "row 3 no, rest normal": that place is forbidden, and the
        return i + 1  # clause ends there (a "no" left pending negated "normal": the rest was skipped)
    return _drone_included(toks, i, items) or _emphasis(toks, i, items) or _set_phrase(toks, i, items)


__all__ = ["clause_form"]
