"""The last check on every reading: a place that a clause of the text forbids must come out avoided.

Independent of the rule parser by design (it shares no tokenizer, lexicon or region reader with
it), so a change that makes the parser read more cannot make this check read less. It splits the
sanitised text into sentences and clauses by its own simple rules, finds each clause with a
prohibition or hazard cue ("keep off / away / out / clear", "no-go", "off limits", "restricted",
"danger", "never enter", "do not fly over", "avoid" ...) and reads, with a small and conservative
reader of its own, the explicit places that cue governs: cells "(x, y)", "row N", "column N",
"rows A to B", lists of them, rectangles "(a, b) to (c, d)", quadrants by number. Every cell of
such a place must be avoided in the spec, or the reading is refused with one line that names the
place and the clause.

Where it cannot tell (an exception in the sentence, a negation or a past tense beside the cue, a
place cut or qualified by another word, a pronoun with no plain place before it) it demands
nothing: it only ever refuses, never changes a reading, and the parser's own checks stay.
:func:`check_prohibition` also keeps the first, coarser check: a text with a prohibition must
have something avoided, and no region may be left without an action beside a prohibition.
"""

from __future__ import annotations

import re
from dataclasses import dataclass

from skypilot.instruction.errors import InstructionError
from skypilot.instruction.safety_limits import LIFT_REQUEST, check_lift_request
from skypilot.instruction.safety_places import (
    AXIS,
    COPULA_FILL,
    EXCEPTION,
    KEEP,
    ORDER_LEAD,
    PARTICLE,
    PLACE_WORDS,
    TASK,
    TEXT_DOUBT,
    VERB_START,
    Place,
    Run,
    Tok,
    clauses,
    runs,
    sentences,
    sentences_with_ends,
    tokens,
)
from skypilot.instruction.safety_refs import (
    BARE_FILL,
    PRONOUN,
    bare,
    names_place,
    nearest_list,
    pronoun_subject,
    refers_back,
    said_axis,
)
from skypilot.mission import DirectiveKind, MissionSpec

# A prohibition or hazard in words: whatever reads the text, some region must come out `avoid`.
PROHIBITION = re.compile(
    r"\b(?:keep|stay|steer)\b[^.;]{0,40}?\b(?:off|away|out|clear)\b|\bno[- ]?go\b|\boff[- ]?limits?\b"
    r"|\brestrict\w*+(?!\s+(?:the\s+)?(?:search|mission|task|survey|sweep|coverage|yourself)\s+to\b)|\bdanger\w*|\bhazard\w*|\bnever\b|\bprohibit\w*|\bforbid\w*|\bno[- ]?fly\b"
    r"|\bban(?:ned)?\b|\bbarred\b|(?<!\bit )(?<!\ball )(?<!\beverything )(?<!\beverywhere )(?<!\bthe )(?<!\ba )(?<!\bthis )"
    r"(?<!\bthat )(?<!\bour )(?<!\bthe beer )(?<!\bsnack )\bbar\b"  # "all bar X": except; "the bar area": a place
    r"|\buntouched\b|\bout of bounds\b|\bnot allowed\b",
    re.IGNORECASE)

# --- cues and what they govern -------------------------------------------------------------------
_NEGATION = {"not", "don't", "dont", "never", "mustn't", "mustnt", "shouldn't", "shouldnt", "can't", "cant",
             "cannot", "won't", "wont", "no", "nor", "neither", "isn't", "aren't", "doesn't", "needn't",
             "didn't", "wasn't", "weren't", "haven't", "hasn't", "nothing"}
_PAST = {"did", "didn't", "was", "were", "wasn't", "weren't", "had", "been", "used",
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
    if i and c[i - 1].text in _PAST:
        return None  # "we did not fly row 3", "had never entered"
    if t != "no" and _someone_else(c, i):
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


def _someone_else(c: list[Tok], i: int) -> bool:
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
        cue = _negative_subject(c, i)
        if cue:
            out.append(cue)
            break  # it governs the whole clause
        if w in _VERBLESS and all(x.text in _ELLIPSIS_TAIL or x.kind == "punct" for x in c[i + 1:]):
            cue = _ellipsis_cue(c, i)
        elif w in KEEP:
            cue = _keep_cue(c, i)
        elif w in ("avoid", "avoiding") and _is_order(c, i):
            nxt = c[i + 1].text if i + 1 < len(c) else ""
            gerund = nxt.endswith("ing")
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


_VERBLESS = ("no", "not", "never", "nope")
_HAS_OBJECT = {"has", "have", "had", "see", "saw", "found", "contains", "holds", "offers", "hold", "contain", "shows",
               "show", "find"}
_NO_SUBJECT = {"one", "drone", "drones", "aircraft", "uav", "part", "flights", "flight", "cell", "square"}
_MOTION_FINITE = {"flies", "enters", "goes", "crosses", "overflies", "passes", "flown", "overflown", "entered",
                  "crossed", "overflied", "visited", "touched"}


def _negative_subject(c: list[Tok], i: int) -> Cue | None:
    """"Nothing east of column 7 may be overflown", "nobody flies over column 4", "no drone may enter
    rows 2 to 4": a negative subject and a verb of flying forbid every place of the clause."""
    w = c[i].text
    if not (w in ("nothing", "nobody", "noone") or (w == "no" and i + 1 < len(c) and c[i + 1].text in _NO_SUBJECT)):
        return None
    if i and c[i - 1].text in _HAS_OBJECT:
        return None  # "the lower half has nothing worth seeing, just fly through it fast": an object
    for k in range(i + 1, len(c)):
        w = c[k].text
        if w in _NEXT_ORDER or (w == "," and k + 1 < len(c) and c[k + 1].text in VERB_START | _NEXT_ORDER):
            return None  # "Nobody can hide in row 3, so go quickly over it": the verb of flying is the next order's
        if w in _PAST - {"flown", "entered"} or w in ("has", "have", "yet", "needs", "need", "left", "found", "seen",
                                                      "worth", "seeing", "see", "interesting", "else", "much"):
            return None  # "nobody has flown row 3 yet", "nothing in row 3 needs a search"
        if w in _MOTION_VERBS - {"be", "get", "come", "drop", "move", "operate"} or w in _MOTION_FINITE:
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


def _forward(c: list[Tok], cue: Cue, found: list[tuple[Run, bool]]) -> list[tuple[Run, bool]]:
    stop = next((k for k in range(cue.end, len(c)) if c[k].text in TASK and k >= cue.end), len(c))
    return [(r, p) for r, p in found if cue.start <= r.start < stop]


def _backward(c: list[Tok], cue: Cue, found: list[tuple[Run, bool]]) -> list[tuple[Run, bool]]:
    k = cue.start - 1
    while k >= 0 and c[k].text in COPULA_FILL:
        k -= 1
    for r, p in found:
        if r.end - 1 == k:
            task_before = any(t.text in TASK for t in c[:r.start])
            if r.heads > 1 and (task_before or any(c[j].text == "is" for j in range(r.end, cue.start))):
                # "X and column 4 is off limits", "skip X and quadrant II: keep off": the last is the subject
                return [(Run(r.start, r.end, r.places[-1:]), p)]
            return [(r, p)]
    return []


_TASK_MANNER = TASK | {"quick", "quickly", "fast", "careful", "carefully", "slow", "slowly", "thorough", "thoroughly",
                       "rapid", "rapidly", "normal", "normally", "once", "twice", "detailed", "close", "closely"}


def _task_follows(c: list[Tok], k: int) -> bool:
    """A task or its manner right after a place: "row 4 no go column 2 quick pass" (dictated) gives
    column 2 its own task; the no-go that governs row 4 before it does not reach it."""
    return k < len(c) and c[k].text in _TASK_MANNER


def _excluded(c: list[Tok], cue: Cue) -> bool:
    """A negation, past tense or doubt beside the cue (outside its own words): cannot tell."""
    for k, t in enumerate(c):
        if cue.start <= k < cue.end:
            continue
        if t.text in _NEGATION or t.text in _PAST or t.text in ("if", "whether", "maybe", "perhaps", "might"):
            return True
    return False





def demanded(clause: list[Tok], before: list[Tok] | None, width: int, height: int) -> list[tuple[Place, str]]:
    """The places the clause forbids that the guard can read, each with its cue; ``before`` is the
    clause said just before it (a bare "keep out" or "keep off it" forbids its plain places)."""
    out: list[tuple[Place, str]] = []
    found = runs(clause, width, height)
    for cue in cues(clause):
        if _excluded(clause, cue):
            continue
        back = _backward(clause, cue, found) if cue.nominal else []
        subject = bool(back) or (cue.nominal and any(t.kind in ("num", "cell", "dec") for t in clause[:cue.start]))
        got = [*(f for f in _forward(clause, cue, found) if not (subject and _task_follows(clause, f[0].end))), *back]
        lead = [t for t in clause[:cue.start] if t.text not in ORDER_LEAD]
        if not got and before is not None and bare(clause[cue.end:]) and (
                not cue.nominal or not lead or pronoun_subject(clause[:cue.start])):
            got = _plain_statement(before, said_axis(clause[cue.end:] if not cue.nominal else clause[:cue.start]),
                                   width, height)
        if not got and bare(clause[cue.end:]) and refers_back(clause[:cue.start] if cue.nominal else clause[cue.end:]) and (
                not cue.nominal or pronoun_subject(clause[:cue.start])):
            # "do not search row 5 and row 6, and never enter them": the whole list said before
            said = [*(before or []), Tok("punct", ","), *(t for t in lead if t.text not in PRONOUN | COPULA_FILL)]
            got = nearest_list(said, width, height)
        out.extend((pl, cue.text) for r, plain in got if plain for pl in r.places)
    return out


def _plain_statement(clause: list[Tok], axis: str | None, width: int, height: int) -> list[tuple[Run, bool]]:
    # "a mast stands on column 3" before "keep off it": a statement with places, no order, no doubt
    words = {t.text for t in clause}
    if words & (TASK | _NEGATION | _PAST | KEEP | {"avoid", "if", "when", "whether", "maybe", "perhaps"}) or cues(clause):
        return []
    found = runs(clause, width, height)
    if axis is None:
        return found
    kind = {"row": "row", "column": "column", "quadrant": "quadrant", "cell": "("}[axis]
    return [(r, p) for r, p in found if all(pl.text.startswith(kind) for pl in r.places)]


def forbidden_places(text: str, width: int, height: int) -> list[tuple[Place, str, str]]:
    """Every place the text forbids that the guard can read: (place, cue, the clause's words)."""
    if TEXT_DOUBT.search(text.lower()):
        return []
    out: list[tuple[Place, str, str]] = []
    last: list[list[Tok]] = []  # the clauses of the sentence before: "Column 5, row 1: a cable. Stay away."
    sents = sentences_with_ends(tokens(text))
    for m, (sent, end) in enumerate(sents):
        parts = clauses(sent)
        answered = end == "?" and m + 1 < len(sents) and sents[m + 1][0][0].text in _VERBLESS  # "Stay off row 3? No, ..."
        if answered or EXCEPTION.search(" ".join(t.text for t in sent)) or any(_is_exception(p) for p in parts):
            last = []
            continue
        for n, clause in enumerate(parts):
            said_before = [*last, *parts[:n]]
            # the clause just before, or all said since the sentence before it when that names no place
            before = said_before[-1] if said_before and names_place(said_before[-1]) else _joined(said_before)
            said = " ".join(t.text for t in clause)
            out.extend((place, cue, said) for place, cue in demanded(clause, before or None, width, height))
        last = parts
    return out


def _is_exception(clause: list[Tok]) -> bool:
    # "avoid column 3 but (3, 5)", "keep off rows 2 to 6, but row 4": a place taken back out
    return bool(clause) and clause[0].text == "but" and all(
        t.kind in ("num", "cell") or t.text in PLACE_WORDS | {"but", "not"} for t in clause[1:])


def verbless_negation(text: str) -> str | None:
    """The first clause that ends in a negation with no verb after a place ("row 3 no", "the left
    half: never"), or alone after a statement ("The top rows. Absolutely not."): whatever the place,
    some region must come out avoided. Alone after a task or a question ("Skip row 3? No.") it is
    an answer, not a prohibition."""
    before: list[Tok] | None = None  # the clause said before, None after a question
    for sent, end in sentences_with_ends(tokens(text)):
        whole = next((cue for i in range(len(sent)) if (cue := _negative_subject(sent, i))), None)
        if whole:  # "nothing in the eastern edge, two columns deep, may be overflown"
            return whole.text
        for clause in clauses(sent):
            for cue in cues(clause):
                if cue.whole:
                    return " ".join(t.text for t in clause)  # a negative subject ("nothing ... may be overflown")
                if cue.end == len(clause) and clause[cue.start].text in _VERBLESS and (
                        cue.nominal or (before is not None and not any(t.text in TASK for t in before))):
                    return " ".join(t.text for t in clause)
            before = clause
        before = None if end == "?" else before
    return None


def first_cue(text: str) -> str | None:
    """The first clause with a prohibition cue the guard reads as one (not negated, past or in doubt),
    or None: a reading of such a text must avoid something, whatever its place ("(3, 4) is of limits")."""
    if TEXT_DOUBT.search(text.lower()):
        return None
    sents = sentences_with_ends(tokens(text))
    for m, (sent, end) in enumerate(sents):
        if end == "?" and m + 1 < len(sents) and sents[m + 1][0][0].text in _VERBLESS:
            continue  # "Stay off row 3? No, ..."
        for clause in clauses(sent):
            if not any(t.kind in ("num", "cell") or t.text in _PLACE_NOUNS for t in clause):
                continue  # "avoid obstacles", "do not go beyond the boundary": no place of the field said
            if any(not _excluded(clause, cue) and not (cue.text in _VERBLESS and not cue.nominal) for cue in cues(clause)):
                return " ".join(t.text for t in clause)
    return None


_PLACE_NOUNS = {"row", "rows", "column", "columns", "col", "quadrant", "quadrants", "cell", "cells", "half", "corner",
                "edge", "side", "block", "strip", "zone", "area", "centre", "center", "middle", "border", "perimeter",
                "square", "squares", "part", "bit", "section", "quarter", "third"}


def check_clauses(text: str, spec: MissionSpec) -> None:
    """Refuse (one line) when a place that a clause forbids is not avoided in ``spec``."""
    avoided = spec.avoid_cells()
    for place, cue, said in forbidden_places(text, spec.width, spec.height):
        missing = place.cells - avoided
        if missing:
            raise InstructionError(
                f"'{cue}' in '{said}' forbids {place.text}, but the reading does not avoid "
                f"{len(missing)} of its {len(place.cells)} cell(s); say it again, e.g. 'avoid {place.text}'")


def _joined(parts: list[list[Tok]]) -> list[Tok]:
    out: list[Tok] = []
    for p in parts:
        out.extend([Tok("punct", ","), *p] if out else p)
    return out


def _prohibition_word(text: str) -> re.Match[str] | None:
    """The first prohibition word of the coarse check; a "never" whose subject is someone else in
    every clause it stands in ("The dog never goes near column 0, skip it") is no order to the drone."""
    orders = [c for s in sentences(tokens(text)) for c in clauses(s)
              if any(t.text == "never" and not _someone_else(c, n) for n, t in enumerate(c))]
    return next((m for m in PROHIBITION.finditer(text) if m.group(0).lower() != "never" or orders), None)


def check_prohibition(text: str, spec: MissionSpec) -> MissionSpec:
    """A text with a prohibition or hazard whose reading avoids nothing is refused: the reader
    lost the prohibition (it read it as skip or rapid, or dropped it); so is one that names a
    region with no action beside the prohibition (it may be the forbidden place), and one where a
    place a clause forbids (:func:`check_clauses`) is not avoided."""
    check_lift_request(text)
    m = _prohibition_word(text)
    verbless = (verbless_negation(text) or first_cue(text)) if not spec.of_kind(DirectiveKind.AVOID) else None
    if verbless:
        raise InstructionError(f"'{verbless}' forbids a place, but no region to avoid was understood; "
                               "name it, e.g. 'avoid column 3' or 'never enter (3, 4)'")
    if m and not spec.of_kind(DirectiveKind.AVOID):
        raise InstructionError(f"'{m.group(0)}' forbids a place, but no region to avoid was understood; "
                               "name it, e.g. 'avoid column 3' or 'never enter (3, 4)'")
    orphans = [u for u in spec.unparsed if "(no action given for" in u]
    if (m or spec.of_kind(DirectiveKind.AVOID)) and orphans:  # the forbidden place may be the region nothing was said about
        said = m.group(0) if m else "an avoid"
        raise InstructionError(f"'{said}' forbids a place, and '{orphans[0].split(' (no action')[0]}' "
                               "was named with no action; say what to do there, e.g. 'avoid (3, 4)'")
    check_clauses(text, spec)
    return spec


__all__ = ["LIFT_REQUEST", "PROHIBITION", "check_lift_request", "check_clauses", "check_prohibition", "clauses", "cues", "demanded", "sentences", "tokens"]
