"""Task and hazard words that are no order to the drone: what other people or things do or need.

* a task word that names a crew ("survey team", "Search party notice", "the search dog team"): a
  noun, its word left unread;
* a task verb in -s / -ing right after a noun we do not read ("the crane jib sweeps over columns 9
  to 11", "a chemical spill covering the corner", "the radar beam scans column 8"): what that thing
  does there, read past (never after the drone's own name: "the drone sweeps quadrant 2");
* "go for" after a thing or someone else ("the bees will go for the rotors", "a bull that goes for anyone"): an
  attack, its words unread (the operator's "go for row 3 first" is a task as before);
* a hazard "too steep / too rough ... for" someone named ("too steep for the walkers, so search it
  from the air"): why they cannot go, read past; "too steep for the drone", or with no one named,
  stays a prohibition (``lexicon``).

None of these words may widen what is avoided: each is a task word read as no task, or a hazard
that names someone else as the one it stops."""

from __future__ import annotations

from skypilot.instruction.lexicon import _LEX, VOCABULARY, Cat, It
from skypilot.instruction.regions import Item
from skypilot.instruction.tokens import Token

_CREW_WORDS = {"search", "survey", "rescue", "sweep", "inspection", "scan"}
_CREW = {"dog", "dogs", "team", "teams", "party", "parties", "crew", "crews", "helicopter", "unit", "units", "squad"}
_DETERMINERS = {"the", "a", "an", "its", "their", "our", "his", "her", "that's", "this"}
_THING_VERBS = {"covering", "covers", "sweeps", "sweeping", "scans", "scanning", "searches", "surveys", "crosses",
                "passes", "flies"}
_DRONE = {"drone", "drones", "uav", "aircraft", "copter", "quadcopter", "it", "you", "we"}
_TOO = {"steep", "rough", "soft", "deep", "dangerous", "risky", "hot", "smoky", "crowded", "busy", "unsafe", "hazardous",
        "windy", "turbulent", "muddy", "wet", "boggy", "rocky", "dense", "thick", "overgrown", "far", "remote"}
_FOR_DETS = {"the", "a", "an", "our", "their", "any", "your"}


def _word(toks: list[Token], k: int) -> str:
    return toks[k].text if 0 <= k < len(toks) else ""


_PARTICLES = {"in", "up", "down", "out", "away", "along", "by", "on", "off", "through", "past", "across", "around"}
_BE = {"is", "are", "was", "were", "be", "been", "keeps", "kept"}


def _unread(word: str) -> bool:
    return word.isalpha() and word not in VOCABULARY and word not in _DRONE


def _thing_verb(toks: list[Token], k: int) -> bool:
    """The word at ``k`` is a verb of a thing we do not read: in -ing after its subject or "is" ("water
    is rising", "smoke spreading"), in -s after a noun ("the river flows", "the tide comes")."""
    verb, before = _word(toks, k), _word(toks, k - 1)
    if not _unread(verb):
        return False
    if verb.endswith("ing") and len(verb) > 5:
        return before in _BE or _unread(before)
    return verb.endswith("s") and not verb.endswith("ss") and len(verb) > 3 and _unread(before)


def _manner_of_a_thing(toks: list[Token], i: int) -> bool:
    """The manner word at ``i`` says how a thing moves: a thing's verb right before it (one particle
    between may stand: "comes in quickly")."""
    entry = _LEX.get((_word(toks, i),))
    if entry is None or entry[0] is not It.CUE or entry[1] not in (Cat.RAPID, Cat.FOCUS) or entry[2]:
        return False
    k = i - 1 - (_word(toks, i - 1) in _PARTICLES)
    return _thing_verb(toks, k)


_GO = {"go", "goes", "went", "going"}
_MODALS = {"will", "would", "might", "may", "can", "could", "'ll", "to", "tend", "tends", "always", "often", "usually",
           "just", "do", "does", "did", "that", "which", "who"}
_ANY_ONE = {"anything", "anyone", "anybody", "everything", "everyone", "everybody"}
_ATTACKERS = {"they", "he", "she", "they'll", "he'll", "she'll"}


def _attacker_before(toks: list[Token], i: int) -> bool:
    """The subject of the "go for" at ``i`` is a thing or someone else (a word we do not read, "they", "he"),
    past any modal ("will", "that", "tends to"): "go for" is then an attack, not a task ("go for row 3 first")."""
    k = i - 1
    while k >= 0 and _word(toks, k) in _MODALS:
        k -= 1
    who = _word(toks, k)
    obj = i + 2 + (_word(toks, i + 2) in _FOR_DETS)
    no_place = _unread(_word(toks, obj)) or _word(toks, obj) in _ANY_ONE  # "bees go for rotors": no place is gone for
    named = _unread(who) and (k < i - 1 or _word(toks, k - 1) in _DETERMINERS or no_place)  # "the bees go for ..."
    return named or who in _ATTACKERS


def others_do(toks: list[Token], i: int, items: list[Item]) -> int:
    """Where to go on after a task or hazard word at ``i`` that is no order to the drone (module
    docstring), its items appended; or 0."""
    t, nxt, prev = _word(toks, i), _word(toks, i + 1), _word(toks, i - 1)
    if t in _CREW_WORDS and (nxt in _CREW or nxt == "and" and prev in _DETERMINERS and _word(toks, i + 3) in _CREW):
        items.append(Item(It.UNKNOWN, t, i, i + 1))
        return i + 1  # "Bird survey team:", "the search and rescue team": a noun, no task
    if t in _THING_VERBS and items and items[-1].kind is It.UNKNOWN and items[-1].end == i and prev not in _DRONE:
        return i + 1  # "the crane jib sweeps over X": what a thing does there
    if _manner_of_a_thing(toks, i):
        items.append(Item(It.UNKNOWN, t, i, i + 1))
        return i + 1  # "the water is rising fast": how the water moves
    if t in _GO and nxt == "for" and _attacker_before(toks, i):
        k = i + 2 + (_word(toks, i + 2) in _ANY_ONE)  # "go for anything that buzzes": no place, the field
        items.extend(Item(It.UNKNOWN, _word(toks, j), j, j + 1) for j in range(i, k))
        return k  # "the bees will go for the rotors", "a bull that goes for anyone": what the thing does
    if t == "too" and nxt in _TOO and _word(toks, i + 2) == "for":
        k = i + 3 + (_word(toks, i + 3) in _FOR_DETS)
        who = _word(toks, k)
        if who.isalpha() and who not in _DRONE and who not in ("flying", "flight", "flights", "us", "me"):
            items.append(Item(It.UNKNOWN, f"too {nxt}", i, i + 2))
            return i + 2  # "too steep for the walkers": why they cannot go
    return 0
