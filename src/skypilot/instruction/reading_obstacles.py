"""The obstacles said of a place: a word for a thing that stands up into the flight level or carries current
("skip row 3, it is full of wires") or a hazard ("..., because of the hornets"), said of a place to skip,
makes the skip an avoid (``parser._read_task``,
``reading_exceptions``): not searched, and never flown over either. Moved out of parser.py (session 22, R1)."""

from __future__ import annotations

from skypilot.instruction.lexicon import It
from skypilot.instruction.regions import Item
from skypilot.instruction.tokens import Token

# things that stand up into the flight level or carry current; said of a place to skip, it is avoided
_OBSTACLES = {"wire", "wires", "cable", "cables", "power", "powerline", "powerlines", "mast", "masts", "pylon",
              "pylons", "antenna", "antennas", "aerial", "aerials", "tower", "towers", "crane", "cranes", "turbine",
              "turbines", "chimney", "chimneys", "transmitter", "transmitters", "pole", "poles"}

# hazards a reason names ("skip row 3 because of the hornets", "leave out row 3, there is a gas leak"): a place
# kept out of the search for a danger in it is not to be flown over either (V1-6); a reason naming none
# ("there's no need to cover quadrant II", "it was done yesterday") stays a skip
_HAZARDS = {"hornet", "hornets", "wasp", "wasps", "bee", "bees", "beehive", "beehives", "hive", "hives", "swarm",
            "swarms", "gas", "leak", "leaks", "leaking", "fumes", "smoke", "fire", "fires", "flames", "wildfire",
            "blaze", "smouldering", "chemical", "chemicals", "spill", "asbestos", "radiation", "ammonia", "chlorine",
            "ordnance", "unexploded", "uxo", "bomb", "bombs", "gunfire", "shooting", "shooters", "sniper", "snipers"}
# ... unless the word names a service or a building ("the fire station; skip it", "the fire crew swept row 3")
_NOT_HAZARD_AFTER = {"station", "stations", "crew", "crews", "brigade", "brigades", "truck", "trucks", "engine",
                     "engines", "service", "services", "department", "fighter", "fighters", "team", "teams", "chief",
                     "officer", "officers", "hall", "house", "marshal", "alarm", "drill", "exit", "door", "break",
                     "breaks", "lane", "road", "track", "watch", "tower", "towers", "keeper", "keepers", "works"}


def _said_hazard(toks: list[Token], k: int) -> bool:
    """The word at ``k`` names a thing to keep the drone away from: an obstacle or a hazard (not a service)."""
    word = toks[k].text
    if word in _OBSTACLES:
        return True
    after = toks[k + 1].text if k + 1 < len(toks) else ""
    return word in _HAZARDS and after not in _NOT_HAZARD_AFTER


def obstacle_in_sentence(toks: list[Token], at: int) -> bool:
    """An obstacle word stands in sentence ``at`` (counted from 0)."""
    sentence, ends = 0, (".", ";", "!", "?", "\n")
    for i, t in enumerate(toks):
        if t.text in ends:
            sentence += i == 0 or toks[i - 1].text not in ends  # "!!!" ends one sentence (as the grouper counts)
        elif sentence == at and _said_hazard(toks, i):
            return True
    return False


def obstacles_after(items: list[Item], toks: list[Token]) -> dict[int, str]:
    """The start of the region item said last before each unread obstacle word in its sentence (and of
    the next one in its sentence), and the word; an obstacle said in a sentence with no place before it
    is of the next place in its sentence ("Watch out for the weather mast at 2,7"), or, with none, of the
    place said last in a sentence before ("Skip row 3. There are wires.")."""
    out: dict[int, str] = {}
    last: int | None = None
    waiting: str | None = None  # "The tower at (3,8) - skip it.": said before its place, in its sentence
    before: int | None = None  # the region of an earlier sentence, for an obstacle said first in a new one
    placeless: str | None = None  # an obstacle with no place before it in its sentence, and none after yet
    for it in items:
        if it.kind is It.REGION:
            last = it.start
            if waiting is not None:
                out.setdefault(last, waiting)
            waiting, placeless = None, None
        elif it.kind is It.SEP:
            if placeless is not None and before is not None:
                out.setdefault(before, placeless)  # "Skip row 3. There are wires.": no place of its own: row 3's
            waiting, placeless = None, None
            before, last = last if last is not None else before, None
        elif it.kind is It.UNKNOWN and _said_hazard(toks, it.start) and not _vantage(toks, it.start):
            waiting = str(it.value)
            if last is not None:
                out.setdefault(last, str(it.value))
            else:
                placeless = str(it.value)
    if placeless is not None and before is not None:
        out.setdefault(before, placeless)
    return out


def _vantage(toks: list[Token], k: int) -> bool:
    """The word at ``k`` is where someone looked or came from ("we could see nobody there from the tower")."""
    before = [t.text for t in toks[max(0, k - 3):k]]
    return "from" in before and not any(t in (",", ".", ";") for t in before[before.index("from"):])
