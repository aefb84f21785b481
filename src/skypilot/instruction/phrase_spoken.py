"""Stage 4c (part): the small spoken forms the lexer reads before its phrase table, each a word or
two whose meaning depends on its neighbours: reported speech ("the owner said no."), a way ("run
out to x 5"), "leave X as normal", "no need to <search verb>", a movement said as done by something
else ("the burn has crossed into X", "a spill covering X"), "anything that <verb>", a verb used as a noun ("the airport
approach."), "everything bar X", a radio sign-off ("... Out."), a header ("quick: ..."), an urging
("go go go") and a hedge ("it is just the hedge line").

:func:`spoken_form` returns where the lexer goes on (appending any items it reads), or 0."""

from __future__ import annotations

from skypilot.instruction.lexicon import _LEX, VOCABULARY, Cat, It
from skypilot.instruction.lexicon_marks import SENTENCE_ENDS
from skypilot.instruction.regions import Item
from skypilot.instruction.tokens import Token

_SEPARATORS = SENTENCE_ENDS
_ENDS = _SEPARATORS | {","}
_WANT_FILLER = {"want", "wanna", "need", "the", "our", "your", "drone", "uav", "aircraft", "it", "you", "anything",
                "anyone", "to", "be", "go", "going", "flying"}  # between a negation and its "over"
_AS_USUAL = {("as", "normal"), ("as", "usual"), ("as", "standard"), ("as", "is"), ("as", "planned"), ("as", "before")}
_NO_NEED = sorted((tuple(p.split()) for p in (
    "no need to", "there is no need to", "there's no need to", "don't need to", "do not need to", "needn't",
    "need not", "you don't have to", "you do not have to", "no need for you to")), key=len, reverse=True)
_DETERMINERS = {"the", "a", "an", "its", "their", "our", "his", "her", "that's", "this"}
_HEADERS = {"quick", "quickly", "urgent", "urgently", "update", "note", "important", "fast", "careful", "correction",
            "attention", "warned"}
_HEDGED = {("it", "is"), ("it's",), ("that", "is"), ("that's",), ("they", "are"), ("they're",), ("this", "is"),
           ("those", "are"), ("it", "was"), ("that", "was")}


def _lexed(toks: list[Token], j: int) -> tuple[tuple[It, object, bool], int] | None:
    """The phrase-table entry the lexer would read at ``j`` (the longest) and its length."""
    for L in range(min(7, len(toks) - j), 0, -1):
        key = tuple(x.text for x in toks[j:j + L])
        if key in _LEX:
            return _LEX[key], L
    return None


def _no_need(toks: list[Token], i: int) -> int:
    """End of a "no need to" said before a search verb ("no need to sweep", "needn't comb"), or 0:
    it negates the verb (a skip alone, the quick pass's manner beside a quick pass)."""
    words = tuple(t.text for t in toks[i:i + 6])
    for p in _NO_NEED:
        j = i + len(p)
        if words[:len(p)] == p and j < len(toks):
            found = _lexed(toks, j)
            if found is not None and found[0][0] is It.CUE and found[0][1] in (Cat.SEARCH, Cat.FOCUS) and (
                    found[0][2] or found[0][1] is Cat.FOCUS):  # "no need to look closely"
                return j
    return 0


def _as_usual_after(toks: list[Token], i: int) -> bool:
    """"leave X as normal / as it is / as planned" (before the clause ends): X is left unchanged."""
    k = i + 1
    while k + 1 < len(toks) and toks[k].text not in _ENDS:
        if (toks[k].text, toks[k + 1].text) in _AS_USUAL or [t.text for t in toks[k:k + 3]] == ["as", "it", "is"]:
            return True
        k += 1
    return False


def _moving_verb(toks: list[Token], j: int) -> bool:
    """A one-word verb of flying or crossing at ``j`` ("crossed", "approach")."""
    found = _lexed(toks, j)
    return found is not None and found[1] == 1 and found[0][0] is It.CUE and found[0][1] in (Cat.MOVE, Cat.TRANSIT)


def _word(toks: list[Token], k: int) -> str:
    return toks[k].text if 0 <= k < len(toks) else ""


def _at_clause_end(toks: list[Token], k: int) -> bool:
    return k >= len(toks) or toks[k].text in _ENDS


_PREPOSITIONS = {"at", "of", "to", "on", "in", "for", "near", "with", "by", "from", "over", "about"}


def no_place(toks: list[Token], i: int, items: list[Item]) -> int:
    """Before a region is read at ``i``: "[at] anything that <verb we do not know>" ("he bolts at
    anything that buzzes") is no place, its word left unread; "every cell in X" is X. Where to go
    on, or 0."""
    t, nxt = _word(toks, i), _word(toks, i + 1)
    if t == "all" and nxt == "of" and _word(toks, i + 2) in ("the", "quadrant", "row", "rows", "column", "columns"):
        return i + 2  # "scan all of quadrant I": quadrant I ("all of it" is the place said before, read elsewhere)
    if t in ("every", "each", "all") and _word(toks, i + 1 + (nxt == "the")) in ("cell", "cells", "square", "squares") and (
            _word(toks, i + 2 + (nxt == "the")) in ("in", "of", "on", "inside", "within")):
        return i + 3 + (nxt == "the")  # "every cell in column 10 is open water": column 10
    k = i + (t in _PREPOSITIONS)
    if _word(toks, k) in ("anything", "everything", "something") and _word(toks, k + 1) in ("that", "which") and (
            _word(toks, k + 2).isalpha() and _word(toks, k + 2) not in VOCABULARY):
        items.append(Item(It.UNKNOWN, toks[k].text, k, k + 1))
        return k + 2
    return 0


_REPORTED = {"seen", "heard", "spotted", "sighted", "reported", "known", "located", "pinged", "observed", "noticed",
             "found", "contacted", "tracked", "detected"}
_SOMEONE = {"anyone", "anybody", "someone", "somebody", "he", "she", "they", "the", "a", "an", "anything", "that", "we"}
_PREDICATE_GLUE = {"a", "an", "the", "just", "only", "mostly", "merely", "all", "very", "quite", "basically",
                   "simply", "really", "pretty", "fairly", "largely", "mainly", "entirely", "our", "their", "his"}


_MANNER_HEADERS = {"quick", "quickly", "fast", "careful"}
_OPENERS = {"please", "do", "just", "so", "ok", "okay", "and", "now", "but"}


def _opens_sentence(toks: list[Token], i: int) -> bool:
    """``i`` opens its sentence, or only "be" and openers ("please", "so", "just" ...) stand before it,
    or ", but be" / ", and be" (a new clause)."""
    k = i - 1
    if k >= 0 and toks[k].text == "be":
        k -= 1
        while k >= 0 and toks[k].text in _OPENERS:
            k -= 1
        if k >= 0 and toks[k].text == "," and toks[k + 1].text in ("but", "and", "so"):
            return True  # "quick sweep of it all, but be careful: no flying over row 0"
    return k < 0 or toks[k].text in _SEPARATORS


def _cue_in_clause(toks: list[Token], k: int) -> bool:
    """The clause from ``k`` (to a comma or a sentence end) holds a cue of its own."""
    while k < len(toks) and toks[k].text not in _ENDS:
        found = _lexed(toks, k)
        if found is not None and found[0][0] in (It.CUE, It.NEG):
            return True
        k += found[1] if found is not None else 1
    return False


_PERFECT = {"have", "has", "had", "'ve", "been", "already", "did", "done", "walked", "checked", "searched", "covered",
            "swept", "flown", "flew", "went", "gone"}


_PARTICIPLES = {"searched", "checked", "covered", "swept", "flown"}
_WISHES = {"want", "wants", "need", "needs", "like", "please", "be"}  # "I want it searched twice": asked, not done


def _done_before(toks: list[Token], i: int) -> bool:
    """A word of a task done ("have been", "walked", "already") earlier in the clause of ``i``; a
    participle alone ("searched") after a wish ("I want row 3 searched twice", "to be checked") is
    asked for, not done."""
    k = i - 1
    words = []
    while k >= 0 and toks[k].text not in _ENDS:
        words.append(toks[k].text)
        k -= 1
    done = {w for w in words if w in _PERFECT}
    return bool(done) and not (done <= _PARTICIPLES and any(w in _WISHES for w in words))


def _unknown_predicate(toks: list[Token], k: int) -> bool:
    """After "it is": the first word past articles and hedges is one we do not know (a noun of a reason)."""
    while _word(toks, k) in _PREDICATE_GLUE:
        k += 1
    w = _word(toks, k)
    return w.isalpha() and w not in VOCABULARY


def _negated_mood(toks: list[Token], i: int, items: list[Item]) -> int:
    """"the owner is not happy.", "they aren't keen": a copula, "not" and one word we do not
    know ending the clause, said of no place (the subject is no region or pronoun): how someone
    feels, no prohibition; the word is appended unread. Where to go on, or 0. ("row 3 is not
    passable" is said of a place: read, or refused, as before.)"""
    t = toks[i].text
    k = i + 1 + (t in ("is", "are", "was", "were") and _word(toks, i + 1) == "not")
    if k == i + 1 and t not in ("isn't", "aren't", "wasn't", "weren't"):
        return 0
    k += _word(toks, k) in ("very", "too", "so", "at", "all") and _word(toks, k + 1) not in _ENDS
    word = _word(toks, k)
    if not word.isalpha() or word in VOCABULARY or not _at_clause_end(toks, k + 1):
        return 0
    for it in reversed(items):
        if it.kind in (It.SEP, It.CONN) and it.value in (".", ";", "!", "?", "\n", ","):
            break
        if it.kind in (It.REGION, It.PRONOUN, It.CUE, It.NEG):
            return 0  # said of a place, or beside a task: read as before
    items.append(Item(It.UNKNOWN, word, k, k + 1))
    return k + 1


# verbs of a purpose that say how a flight is felt, never where it goes ("so you don't stress them");
# a verb of touching ("hit", "clip") is not here: it may say an obstacle
_PURPOSE_VERBS = {"stress", "disturb", "spook", "scare", "frighten", "upset", "wake", "startle", "bother", "annoy",
                  "panic", "worry", "agitate", "delay", "miss"}
_PURPOSE_NEGS = [("don't",), ("do", "not"), ("won't",), ("will", "not")]
_PURPOSE_OBJECTS = {"them", "it", "him", "her", "anyone", "anybody", "anything", "everyone", "us", "the", "any",
                    "a", "an", "our", "their", "too", "much", "up"}


def _purpose(toks: list[Token], i: int, items: list[Item]) -> int:
    """"... over the centre so you don't stress them", "so that we do not miss anything": a purpose
    after a task of flying, whose verb says how the flight is felt and whose object names no place;
    its words are appended unread (noted), the task stands. Where to go on, or 0. Never after a skip or
    an avoid in the same clause as its task (after one in a clause before it, with a connective
    between, it is the later task's purpose), never with a place, a number or a phrase we read in its
    clause (read, or refused, as before)."""
    k = i + 1 + (_word(toks, i + 1) == "that")
    if toks[i].text != "so" or _word(toks, k) not in ("you", "we", "i"):
        return 0
    neg = next((n for n in _PURPOSE_NEGS if tuple(_word(toks, k + 1 + m) for m in range(len(n))) == n), None)
    verb = k + 1 + len(neg) if neg else 0
    if not neg or _word(toks, verb) not in _PURPOSE_VERBS and _word(toks, verb) != "hold":
        return 0
    end = verb + 1
    while end < len(toks) and toks[end].text not in _ENDS:
        w = toks[end].text
        if w not in _PURPOSE_OBJECTS and (not w.isalpha() or w in VOCABULARY or _lexed(toks, end) is not None):
            return 0  # "so you don't disturb the horses in row 3": a place, read as before
        end += 1
    flying = False  # a task of flying said since the last pause: the purpose is of it alone
    for it in reversed(items):
        if it.kind is It.SEP or flying and it.kind is It.CONN:
            break  # "... out of rows 0 to 3, and go quickly over the rest so we don't hold up the set"
        flying |= it.kind is It.CUE and it.value in (Cat.RAPID, Cat.FOCUS, Cat.SEARCH, Cat.MOVE, Cat.TRANSIT)
        if it.kind in (It.NEG, It.EXCEPT) or it.kind is It.CUE and it.value in (Cat.SKIP, Cat.AVOID, Cat.STAY):
            return 0  # "skip row 3 so you don't disturb the cows": read, or refused, as before
    held = _word(toks, verb) == "hold" and _word(toks, verb + 1) == "up"  # "hold up" is one verb, "up" no side
    if held:
        items.append(Item(It.UNKNOWN, "hold up", verb, verb + 2))
    items.extend(Item(It.UNKNOWN, toks[j].text, j, j + 1) for j in range(verb + 2 * held, end))
    return end


def spoken_form(toks: list[Token], i: int, items: list[Item]) -> int:
    """Read the spoken form at token ``i`` (appending its items, if any): where to go on, or 0."""
    t, nxt, prev = toks[i].text, _word(toks, i + 1), _word(toks, i - 1)
    purpose = _purpose(toks, i, items)
    if purpose:
        return purpose
    if t in ("said", "says") and nxt == "no" and _at_clause_end(toks, i + 2):
        return i + 2  # "keep out, the owner said no.": reported speech that ends its clause ("said no flights" is read)
    if t == "out" and nxt in ("to", "towards", "toward", "as"):
        return i + 1  # "wires run out to x 5": a way, not "leave out"
    if t == "out" and all(x.text in _ENDS for x in toks[i + 1:]) and (prev in _ENDS or prev == "and"):
        return len(toks)  # "... Search the rest. Out.", "over and out": a radio sign-off
    if t == "leave" and _as_usual_after(toks, i):
        return i + 1  # "leave the rest as normal": nothing changes there, no skip
    no_need = _no_need(toks, i)
    if no_need:  # "no need to sweep it": a negated search, so "zip across X, no need to sweep it" is rapid
        items.append(Item(It.NEG, True, i, no_need))
        return no_need
    if t in ("is", "are", "was", "were") and _moving_verb(toks, i + 1) and toks[i + 1].text.endswith("ing") and (
            prev not in ("you", "we", "i", "drone", "uav") and not (items and items[-1].kind is It.NEG)):
        return i + 2  # "kids are flying kites in row 9": what others do there, no task
    if t in ("has", "had") and _moving_verb(toks, i + 1) and not (items and items[-1].kind is It.NEG):
        return i + 2  # "the burn has crossed into X": what something else did, no task
    if t in _DETERMINERS:
        k = i + 1 + (nxt.isalpha() and nxt not in VOCABULARY)
        if _moving_verb(toks, k) and _at_clause_end(toks, k + 1):
            items.extend(Item(It.UNKNOWN, toks[j].text, j, j + 1) for j in range(i + 1, k + 1))
            return k + 1  # "that's the airport approach.": a noun, not "approach it"
    if t == "bar" and items and items[-1].kind is It.REGION:
        items.append(Item(It.EXCEPT, True, i, i + 1))  # "all of it bar the bottom two rows"
        return i + 1
    if t in _HEADERS and _opens_sentence(toks, i) and (  # "Careful: ...", "Be careful: there are kites ...": a warning
            nxt == ":" or nxt in ("one", "note", "update", "thing", "all", "everyone") and _word(toks, i + 2) == ":"):
        k = i + 2 + (nxt != ":")
        warns = _word(toks, k) == "there's" or (_word(toks, k) == "there" and _word(toks, k + 1) in ("is", "are"))
        if t not in _MANNER_HEADERS or warns or _cue_in_clause(toks, k):  # ("careful: there is a mast": a warning)
            return k  # "quick: col 0 no-go, ...", "quick one: ...": the tone of what follows
        # ("careful: row 9." asks a careful search of row 9: read as before)
    if t == "no" and nxt == "way" and _word(toks, i + 2) in _SOMEONE:
        return i + 2  # "there's no way anyone is out there": nobody there, not "no way!" (a prohibition)
    if t == "to" and nxt == "avoid" and _word(toks, i + 2).endswith("ing") and not _moving_verb(toks, i + 2):
        items.append(Item(It.UNKNOWN, toks[i + 2].text, i + 2, i + 3))
        return i + 3  # "skip it to avoid disturbing them": why, not a prohibition of its own
    if t in ("twice", "two") and _done_before(toks, i):
        return i + 1 + (t == "two" and nxt == "times")  # "the shepherds have been through there twice": done, no focus
    if t == "too" and items and items[-1].kind is It.REGION and _at_clause_end(toks, i + 1):
        items.append(Item(It.CONN, "and", i, i + 1))  # "Avoid row 3. Row 4 too.": as "row 4 as well"
        return i + 1
    if t == "careful" and nxt == "," and prev not in _SEPARATORS and prev not in ("", "be", ":"):
        items.append(Item(It.CUE, Cat.FOCUS, i, i + 1))  # "search X very careful, the man may be there": a manner
        return i + 1  # (at a sentence start "Careful, ..." warns, and says no task)
    if t == "last" and nxt in _REPORTED:
        return i + 1  # "the dog was last seen in X": when, not "finally"
    if t == "go" and nxt == "go":
        k = i
        while _word(toks, k) == "go":
            k += 1
        return k  # "go go go": an urging
    if t in ("over", "above", "across", "through", "into") and items and items[-1].end == i and (
            items[-1].kind is It.EXCEPT and toks[i - 1].text == "not" and i - items[-1].start == 2):
        lead = items.pop()  # "search everything, but not over row 3": not an exception, a prohibition
        items.extend((Item(It.CONN, "but", lead.start, lead.start + 1), Item(It.NEG, True, lead.start + 1, i)))
    if t in ("over", "above", "across", "through", "into") and items and items[-1].kind is It.NEG and all(
            x.text in _WANT_FILLER for x in toks[items[-1].end:i]):  # "we don't want the drone over the panels"
        items.append(Item(It.CUE, Cat.MOVE, i, i + 1, verb=True))  # "a quick pass over X but never over Y":
        return i + 1  # the verb of flying is left out after the negation; never flying over Y is avoiding it
    negated = _negated_mood(toks, i, items)
    if negated:
        return negated
    if t == "it" and nxt in ("is", "was") and _unknown_predicate(toks, i + 2):
        return i + 1  # "skip row 4, it is a tarmac road": read as "it's a tarmac road", a reason
    if t in ("just", "merely", "simply", "only") and (
            (prev,) in _HEDGED or (_word(toks, i - 2), prev) in _HEDGED):
        return i + 1  # "leave row 7 out, it is just the hedge line": merely, not "only"
    return 0
