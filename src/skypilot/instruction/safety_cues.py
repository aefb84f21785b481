"""The safety guard's cues: where a clause forbids a place, and how far back or on the cue reaches.

A cue is a prohibition said one of the ways an operator says it: keep / stay / steer ... off / away /
out / clear; avoid; a negation and a verb of flying ("never enter", "do not fly over", "under no
circumstances"); "no flying over"; a nominal one after its place ("(2, 5) is a no-go", "row 3 is
off limits", "restricted", "dangerous"); a negative subject with a verb of flying ("nothing east of
column 7 may be overflown"); a negation with no verb after a place ("row 3 no"). Someone else's
doing ("the tractor will stay out of row 3", "cows don't enter row 9"), a manner ("don't fly
quickly over") or a fact ("no drone has ever crossed column 3") is no cue. Read by
:mod:`skypilot.instruction.safety_guard`, which finds the places each cue governs.
"""

from __future__ import annotations

from dataclasses import dataclass

from skypilot.instruction.safety_refs import BARE_FILL, names_place
from skypilot.instruction.safety_text import PLACE_WORDS, Tok
from skypilot.instruction.safety_words import AXIS, KEEP, ORDER_LEAD, PARTICLE, VERB_START

NEGATION = {"not", "don't", "dont", "never", "mustn't", "mustnt", "shouldn't", "shouldnt", "can't", "cant",
             "cannot", "won't", "wont", "no", "nor", "neither", "isn't", "aren't", "doesn't", "needn't",
             "didn't", "wasn't", "weren't", "haven't", "hasn't", "nothing"}
PAST = {"did", "didn't", "was", "were", "wasn't", "weren't", "had", "been", "used",
         "yesterday", "earlier", "previously", "ago", "flown", "went", "entered"}
_MANNER = {"diagonally", "twice", "thrice", "lengthwise", "quickly", "fast", "rapidly", "slowly", "low", "high", "too", "again", "more", "back",
           "fully", "carefully", "slow", "quick", "hurry", "rush", "much", "long", "straight", "lower", "higher",
           "below", "under", "faster", "slower"}
_NOMINAL = {"avoided", "restricted", "forbidden", "prohibited", "banned", "barred", "dangerous", "danger", "hazard",
            "hazardous", "unsafe", "exclusion"}


@dataclass(frozen=True)
class Cue:
    text: str
    start: int  # first token of the cue
    end: int  # first token after it
    nominal: bool  # a place before it is governed too ("(2, 5) is a no go")
    whole: bool = False  # it governs its clause from its subject on ("nothing east of column 7 may be overflown")


_KEEP_BETWEEN_NOT = VERB_START | KEEP | {"to", "in", "on", "inside", "within", "with", "eye", "eyes", "an", "going",
                                          "at", "up", "track", "watch", "lookout"}


def _keep_cue(c: list[Tok], i: int) -> Cue | None:
    order = _is_order(c, i)
    for k in range(i + 1, min(i + 8, len(c))):
        w = c[k].text
        if (w in PARTICLE or w in ("distance", "distances")) and order:
            return Cue(" ".join(t.text for t in c[i:k + 1]), i, i + 1, False)  # "keep row 3 clear": from the verb
        if w in PARTICLE and k == i + 1 and all(t.text in BARE_FILL for t in c[k + 1:]) and names_place(c[:i]):
            return Cue(" ".join(t.text for t in c[i:k + 1]), i, k + 1, True)  # "the helipad at (8, 8) must stay clear"
        if not order:
            return None  # "the tractor will stay out of row 3": someone else keeps away
        if w in _KEEP_BETWEEN_NOT or w.endswith("ing"):
            return None  # "keep searching row 3 until you run out", "keep to row 3"
    return None


def _is_order(c: list[Tok], i: int) -> bool:
    """Only words of asking before token ``i``: an order to the drone ("please keep", "you must avoid",
    "1) avoid"), not someone else's doing ("the tractor will stay out")."""
    return all(t.text in ORDER_LEAD or t.kind == "punct" or (t.kind == "num" and k + 1 < i and c[k + 1].kind == "punct")
               for k, t in enumerate(c[:i]))


_NO_NOUNS = {"fly", "flying", "flights", "flight", "entry", "entering", "overflight", "overflights", "overflying",
             "access", "drones", "drone"}
_MOTION_VERBS = {"fly", "enter", "go", "cross", "overfly", "venture", "head", "stray", "drift", "wander", "touch",
                 "approach", "be", "come", "get", "pass", "hover", "transit", "intrude", "penetrate", "drop",
                 "descend", "move", "travel", "operate", "flying", "entering", "going", "crossing"}
_MOTION_PREP = {"over", "into", "through", "across", "above", "in", "inside", "on", "onto", "within", "near"}
_NEG_FILL = {"ever", "to", "you", "even", "allowed", "permitted", "supposed", "be", "the", "drone", "at", "any",
             "point", "time", "under", "circumstances", "should", "is", "must", "we", "can", "may", "will", "uav",
             "aircraft", "it", "again"}
_PASSIVE = {"crossed", "overflown", "entered", "flown", "touched", "approached", "overflied", "flied"}


def _negated_motion(c: list[Tok], i: int) -> Cue | None:
    """"never fly over", "do not enter", "you are not allowed to go into", "no flying over":
    a negation then a verb of moving; a manner after it ("don't fly quickly") is no prohibition."""
    t = c[i].text
    if i and c[i - 1].text in PAST:
        return None  # "we did not fly row 3", "had never entered"
    if t != "no" and someone_else(c, i):
        return None  # "cows don't enter row 9", "the hikers never cross row 5": a fact about others
    k = i + 1
    if t == "no" and k < len(c) and c[k].text in ("circumstances", "circumstance", "account"):
        k += 1  # "under no circumstances enter", "on no account should the drone go"
    elif t == "no":
        if k >= len(c) or c[k].text not in _NO_NOUNS:
            return None
        k += 1
        if k < len(c) and c[k].kind == "word" and c[k].text in _FINITE:
            return None  # "no drone has ever crossed column 3": a subject, not "no drones over X"
    passive = False
    if t != "no" or c[k - 1].text in ("circumstances", "circumstance", "account"):
        while k < len(c) and c[k].text in _NEG_FILL:
            k += 1
        passive = k < len(c) and c[k].text in _PASSIVE and c[k - 1].text == "be"
        if k < len(c) and (c[k].text in _MOTION_VERBS or passive):
            k += 1
        elif not (t in ("never", "not") and k == i + 1 and k < len(c) and c[k].text in _MOTION_PREP) and not (
                t == "no" and k < len(c) and (c[k].kind == "cell" or c[k].text in AXIS or c[k].text in _MOTION_PREP)):
            return None  # "never over column 3", "under no circumstances row 7" have no verb; else no prohibition
    if any(x.text in _MANNER for x in c[k:]):  # "don't fly quickly over", "don't go over row 3 twice"
        return None
    if k < len(c) and c[k].text in _MOTION_PREP - {"near"}:
        k += 1  # "do not fly over them": the preposition is the cue's
    return Cue(" ".join(x.text for x in c[i:k]), i, k, t == "no" or passive)


_AUX = {"do", "does", "did", "can", "could", "will", "would", "may", "might", "must", "should", "shall", "'ll"}
_FINITE = {"has", "have", "had", "is", "are", "was", "were", "ever", "can", "could", "will", "would", "did", "do",
           "does"}


def someone_else(c: list[Tok], i: int) -> bool:
    """A noun right before the negation (and its auxiliary) that is not the drone, us or a place: its
    subject is someone else ("the sheep can't get into column 9"), so this is no order to the drone."""
    j = i - 1
    while j >= 0 and c[j].text in _AUX:
        j -= 1
    if j < 0 or c[j].kind != "word":
        return False
    w = c[j].text
    return not (w in ORDER_LEAD or w in PLACE_WORDS or w in AXIS or w in PARTICLE or w.endswith("ly")
                or w in ("and", "or", "but", "then", "so", "also", "please", "that", "which", "who"))


def cues(c: list[Tok]) -> list[Cue]:
    """The prohibition cues of one clause, in order."""
    out: list[Cue] = []
    for i, t in enumerate(c):
        w = t.text
        cue = negative_subject(c, i)
        if cue:
            out.append(cue)
            break  # it governs the whole clause
        if w in VERBLESS and all(x.text in _ELLIPSIS_TAIL or x.kind == "punct" for x in c[i + 1:]):
            cue = _ellipsis_cue(c, i)
        elif w in KEEP:
            cue = _keep_cue(c, i)
        elif w in ("bar", "ban", "forbid", "prohibit") and _is_order(c, i) and not (i and c[i - 1].text in ("the", "a")):
            cue = Cue(w, i, i + 1, False)  # "bar the drone from north of row 6", "I forbid flying over row 3"
        elif w in ("avoid", "avoiding") and _is_order(c, i):
            nxt = c[i + 1].text if i + 1 < len(c) else ""
            gerund = _gerund(nxt)
            if not (gerund and nxt not in ("flying", "going", "entering", "crossing", "overflying")) and not (
                    gerund and any(x.text in _MANNER - {"again", "more", "back", "too"} for x in c[i + 2:])):
                # "avoid flying low over row 3": the manner is avoided, not the place
                cue = Cue("avoid", i, i + 1, False)
        elif w == "no" and i + 1 < len(c) and c[i + 1].text == "go":
            cue = Cue("no go", i, i + 2, True)
        elif w == "not" and i + 1 < len(c) and c[i + 1].text in ("allowed", "permitted") and not (
                i + 2 < len(c) and c[i + 2].text == "to"):
            cue = Cue("not " + c[i + 1].text, i, i + 2, True)  # "entering (1, 1) is not allowed"
        elif w in ("never", "not", "don't", "dont", "mustn't", "mustnt", "shouldn't", "shouldnt", "cannot", "can't",
                   "cant", "no", "won't", "wont"):
            cue = _negated_motion(c, i)
        elif w in ("off", "of") and i + 1 < len(c) and c[i + 1].text in ("limits", "limit"):  # "of limits": typed
            cue = Cue("off limits", i, i + 2, True)
        elif w == "out" and i + 2 < len(c) and c[i + 1].text == "of" and c[i + 2].text == "bounds":
            cue = Cue("out of bounds", i, i + 3, True)
        elif w in _NOMINAL:
            cue = _nominal_cue(c, i)
        elif w == "give" and any(x.text in ("berth", "room", "space") for x in c[i + 1:i + 7]):
            k = next(j for j in range(i + 1, len(c)) if c[j].text in ("berth", "room", "space")) + 1
            cue = Cue(" ".join(x.text for x in c[i:k]), i, i + 1, False)  # "give it a wide berth", "give (3, 3) room"
        elif w in ("stop", "quit", "cease", "refrain") and _is_order(c, i):
            k = i + 1 + (i + 1 < len(c) and c[i + 1].text == "from")
            if k < len(c) and c[k].text in _MOTION_VERBS and c[k].text.endswith("ing"):
                k += 1 + (k + 1 < len(c) and c[k + 1].text in _MOTION_PREP - {"near"})
                cue = Cue(" ".join(x.text for x in c[i:k]), i, k, False)
        if cue and not any(o.start <= cue.start < o.end for o in out):
            out.append(cue)
    return out


# words in -ing that name a thing, never a manner avoided ("avoid everything north of row 5", "avoid building 3")
_ING_NOUNS = {"everything", "anything", "something", "nothing", "building", "ceiling", "clearing", "parking", "railing",
              "siding", "housing", "morning", "evening", "awning", "planking", "bedding", "piping", "fencing", "decking"}


def _gerund(word: str) -> bool:
    """``word`` is a verb's -ing form: a stem with a vowel before "ing" ("ring", "wing", "spring" are
    nouns), and no noun in -ing."""
    stem = word[:-3]
    return word.endswith("ing") and word not in _ING_NOUNS and any(v in stem for v in "aeiouy")


VERBLESS = ("no", "not", "never", "nope")
_HAS_OBJECT = {"has", "have", "had", "see", "saw", "found", "contains", "holds", "offers", "hold", "contain", "shows",
               "show", "find"}
_OVER_PLACE = {"over", "above", "across", "overhead"}
_NO_SUBJECT = {"one", "drone", "drones", "aircraft", "uav", "part", "flights", "flight", "cell", "square"}
_MOTION_FINITE = {"flies", "enters", "goes", "crosses", "overflies", "passes", "flown", "overflown", "entered",
                  "crossed", "overflied", "visited", "touched"}


def negative_subject(c: list[Tok], i: int) -> Cue | None:
    """"Nothing east of column 7 may be overflown", "nobody flies over column 4", "no drone may enter
    rows 2 to 4": a negative subject and a verb of flying forbid every place of the clause."""
    w = c[i].text
    if not (w in ("nothing", "nobody", "noone") or (w == "no" and i + 1 < len(c) and c[i + 1].text in _NO_SUBJECT)):
        return None
    if i and c[i - 1].text in _HAS_OBJECT:
        return None  # "the lower half has nothing worth seeing, just fly through it fast": an object
    if w in ("nothing", "nobody", "noone") and i + 1 < len(c) and c[i + 1].text in _OVER_PLACE and (
        i + 2 < len(c) and not c[i + 2].text[:1].isdigit()
    ):
        # "Most important: nothing over the VIP stand, rows 17 to 19" (s22 j007 class: read as focus):
        # nothing over / above / across a place is nothing flying there; "nothing over 50 m" a height
        return Cue(" ".join(x.text for x in c[i:i + 2]), i, len(c), False, whole=True)
    for k in range(i + 1, len(c)):
        w = c[k].text
        if w in _NEXT_ORDER or (w == "," and k + 1 < len(c) and c[k + 1].text in VERB_START | _NEXT_ORDER):
            return None  # "Nobody can hide in row 3, so go quickly over it": the verb of flying is the next order's
        if w in PAST - {"flown", "entered"} or w in ("has", "have", "yet", "needs", "need", "left", "found", "seen",
                                                      "worth", "seeing", "see", "interesting", "else", "much"):
            return None  # "nobody has flown row 3 yet", "nothing in row 3 needs a search"
        allowed = w in ("allowed", "permitted") and k + 1 < len(c) and c[k + 1].text in _MOTION_PREP  # "allowed over TP3"
        if w in _MOTION_VERBS - {"be", "get", "come", "drop", "move", "operate"} or w in _MOTION_FINITE or allowed:
            return Cue(" ".join(x.text for x in c[i:k + 1]), i, len(c), False, whole=True)  # from its subject on
    return None
_NEXT_ORDER = {"so", "but", "then", "just", "please", "therefore", "hence"}


_ELLIPSIS_TAIL = {"there", "ever", "way", "thanks", "please", "at", "all"}
_ELLIPSIS_LEAD = {"absolutely", "definitely", "certainly", "really", "just", "please", "but", "and", "oh", "so",
                  "simply", "strictly", "totally", "that's", "is", "a", "big", "hard", "firm", "flat"}


def _ellipsis_cue(c: list[Tok], i: int) -> Cue:
    """A negation with no verb at the end of its clause: after a place ("row 3 no", "(2, 2): never")
    it forbids that place; alone ("Absolutely not.", "Not there.") the plain statement before it."""
    k = i - 1
    while k >= 0 and (c[k].kind == "punct" or c[k].text in _ELLIPSIS_LEAD):
        k -= 1  # "row 7: absolutely not"
    text = " ".join(x.text for x in c[i:])
    return Cue(text, i, len(c), k >= 0)  # a place before it, read or not ("the left half no"), or nothing


def _nominal_cue(c: list[Tok], i: int) -> Cue | None:
    if i + 1 < len(c) and c[i + 1].text in ("free", "less", "clear"):
        return None  # "row 3 is hazard-free", "danger clear"
    if i + 1 < len(c) and c[i + 1].text == "to":  # "restricted to quadrant 2" is where to stay
        k = i + 2
        if k < len(c) and c[k].text in _MOTION_VERBS:  # "it is dangerous to fly over row 3"
            k += 1 + (k + 1 < len(c) and c[k + 1].text in _MOTION_PREP - {"near"})
            return Cue(" ".join(x.text for x in c[i:k]), i, k, True)
        return None
    return Cue(c[i].text, i, i + 1, True)


__all__ = ["NEGATION", "PAST", "VERBLESS", "Cue", "cues", "negative_subject", "someone_else"]
