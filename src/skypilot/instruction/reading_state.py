"""What the phrases of one instruction have said so far (:class:`_Reading`), and the checks
the entry point runs on it at the end: unread shape words beside a prohibition, places said to be
something not read, nothing understood."""

from __future__ import annotations

from dataclasses import dataclass, field

from skypilot.instruction.errors import InstructionError, NotUnderstoodError, UnreadShapeError
from skypilot.instruction.lexicon import SHAPE_WORDS, VOCABULARY, Cat, It
from skypilot.instruction.lexicon_texting import listed_with_a_side
from skypilot.instruction.phrase_group import _Phrase
from skypilot.instruction.phrase_lex import _SEPARATORS
from skypilot.instruction.reading_no_shape import _SIZE_NOUNS, counted_distance
from skypilot.instruction.reading_unlocated import check_unlocated_things
from skypilot.instruction.regions import Item, _num
from skypilot.instruction.tokens import Token
from skypilot.mission import Directive, DirectiveKind
from skypilot.regions import Region


@dataclass
class _Reading:
    """What the phrases of one instruction have said so far, read in order."""

    width: int
    height: int
    clean: str  # the sanitised text
    toks: list[Token]
    focus_factor: int
    unparsed: list[str]
    notes: list[str]
    any_marker: bool  # some phrase carries an order ("first", "then", "after Y")
    # (directive, order key or None, is "the rest" placeholder)
    directives: list[tuple[Directive, float | None, bool]] = field(default_factory=list)
    start: Region | None = None
    end: Region | None = None
    home: bool = False
    exclusive: bool = False  # "only ...": everything not named is skipped
    prev_task: _Phrase | None = None
    step: int = 0  # "then" steps so far
    avoid_sentences: set[int] = field(default_factory=set)  # sentences that gave an avoid directive
    # regions named with no action: (what ``unparsed`` says, their cells); one the reading avoids
    # anyway is no loose end ("a crane by column 4, so keep away from column 4")
    # + words not read, its sentence, and (for a pronoun) how many tasks came before it
    orphans: list[tuple[str, frozenset[tuple[int, int]], bool, int, int]] = field(default_factory=list)
    # the cells of each task's region and its sentence: a place said first with no action may be given one later
    tasks_at: list[tuple[frozenset[tuple[int, int]], int]] = field(default_factory=list)
    # ... and the token each task's words start at; an orphan's last token (by what ``unparsed`` says): a place
    # said with no action is given one by a task said after it, in its sentence too ("sheep in the left half so
    # a quick pass over the left half")
    task_starts: list[tuple[frozenset[tuple[int, int]], int]] = field(default_factory=list)
    orphan_ends: dict[str, int] = field(default_factory=dict)
    orphan_starts: dict[str, int] = field(default_factory=dict)  # ... and its first token
    inside: frozenset[tuple[int, int]] = frozenset()  # "stay inside X": X is named (not "the rest")
    # the places an obstacle word is said after ("skip row 3, it is full of wires"): region item starts
    obstacle_after: dict[int, str] = field(default_factory=dict)
    # the cells excepted from each avoid ("avoid the south half except the corner, which is our landing pad")
    avoid_excepts: list[frozenset[tuple[int, int]]] = field(default_factory=list)

    def src(self, p: _Phrase) -> str:
        """The phrase's words as the operator wrote them."""
        if not p.items:
            return ""
        a, b = p.items[0].start, p.items[-1].end
        return self.clean[self.toks[a].start:self.toks[b - 1].end]


def _check_shapes_read(r: _Reading, resolved: list[Directive], unknown: list[Item], items: list[Item]) -> None:
    """In a sentence that forbids a place, every word that shapes a region must have been read: "y = 5 and
    above is off-limits" read as row 5 alone, or "two cells deep" dropped from an edge, leaves
    part of the forbidden place flyable. Unknown nouns ("a radio mast") do not count; a lone compass letter
    listed with a side does ("avoid w n e halves": the west half dropped)."""
    if not any(d.kind is DirectiveKind.AVOID for d in resolved):
        return
    seps = [i for i, t in enumerate(r.toks) if t.text in _SEPARATORS]
    forbidding = _forbidding_sentences(r, resolved, items, seps)
    shaping = [it for it in unknown if (str(it.value).isdigit() or str(it.value) in SHAPE_WORDS
                                        or listed_with_a_side(r.toks, it.start))
               and sum(i < it.start for i in seps) in forbidding and not _compound_noun(r.toks, it)
               and not _pronoun_one(r.toks, it) and not _placed_identifier(r.clean, r.toks, it, items)
               and not _list_marker(r.toks, it)]
    if shaping:
        words = ", ".join(f"'{r.clean[r.toks[it.start].start:r.toks[it.end - 1].end]}'" for it in shaping)
        raise UnreadShapeError(
            f"a place is forbidden, but {words} was not understood and may change which cells; "
            "say the region plainly, e.g. 'avoid rows 5 to 9'"
        )


def _forbidding_sentences(r: _Reading, resolved: list[Directive], items: list[Item], seps: list[int]) -> set[int]:
    """The sentences whose shape words must be read: those that gave an avoid, those that name an avoided place
    with no task of their own ("Avoid the pylon at (5,5). Clearance 2 of (5,5)."), and those right after one that
    name no place and no task ("... Give it a clearance of 2.", "... The buffer is 1 cell."): a size said of the
    hazard in a sentence of its own was dropped, the place alone avoided (R2 s21)."""
    out = set(r.avoid_sentences)
    avoided = frozenset().union(*(d.cells for d in resolved if d.kind is DirectiveKind.AVOID))
    tasked = {sentence for _, sentence in r.tasks_at}
    # only where a word of size is said: "Rescue One Two Two is working the western half. Keep out of it." names none
    words = [t.text.lower() for t in r.toks]
    sized = {sum(i < k for i in seps) for k, t in enumerate(r.toks) if words[k] in _SIZE_NOUNS}
    # a count said as a distance ("Keep off it, 2 either side."): of the hazard even where its sentence has a task
    distanced = {sum(i < k for i in seps) for k, t in enumerate(r.toks) if counted_distance(words, k, _num(t) is not None)}
    out |= {sentence for _, cells, _, sentence, _ in r.orphans if cells & avoided and sentence in sized - tasked}
    placed = {sum(i < it.start for i in seps) for it in items if it.kind is It.REGION}
    for sentence in range(len(seps) + 1):
        if sentence - 1 in out and sentence in (sized - placed - tasked) | (distanced - placed):
            out.add(sentence)
    return out


_COPULAS = {"is", "are", "was", "were", "seems", "looks", "remains", "stays", "gets", "got", "became", "becomes",
            "has", "have", "had", "contains", "holds"}  # "row 9 has a mast": said to hold a thing we do not know
_COPULA_GLUE = {"very", "now", "currently", "still", "quite", "really", "totally", "completely", "all", "so", "too",
                "a", "an", "the", "being", "been", "likely", "probably", "possibly", "partly", "heavily"}


# what may stand before an order to stay ("please stay in row 3", "and then remain within ...", "you must keep to")
_STAY_LEADS = {"please", "pls", "plz", "kindly", "always", "just", "only", "simply", "strictly", "also", "and", "or",
               "then", "so", "but", "now", "first", "next", "finally", "otherwise", "must", "should", "shall", "will",
               "to", "do", "you", "we", "i", "you'll", "we'll", "you'd", "it", "ok", "okay", "drone", "aircraft", "uav",
               "uas", "quadcopter", "copter", "yourself", "thereafter", "afterwards", "meanwhile", "hence", "therefore"}
_STAY_VERBS = {"stay", "stays", "remain", "remains", "keep", "keeps", "stick", "sticks"}


def _check_stay_subjects(r: _Reading, items: list[Item]) -> None:
    """"The sheep stay in row 3": a thing said to stay somewhere is where it is, no geofence (it was read as one:
    everything outside row 3 avoided). The thing may be a hazard to spare or the very one we search for ("the
    hiker stays within the east half"), so neither avoid nor search is guessed: refused, the operator says which
    (R2 s21). An order to stay ("stay in row 3", "you must remain within ...", "the drone stays in ...") is one."""
    for it in items:
        if it.kind is not It.CUE or it.value is not Cat.STAY or r.toks[it.start].text.lower() not in _STAY_VERBS:
            continue
        before = r.toks[it.start - 1].text.lower() if it.start else ""
        if before.isalpha() and before not in _STAY_LEADS:
            said = r.clean[r.toks[max(it.start - 2, 0)].start:r.toks[it.end - 1].end]
            raise InstructionError(f"'{said} ...' says where something stays, not where to fly; say what to do "
                                   "there, e.g. 'avoid row 3' or 'search row 3'")


def _check_unread_predicates(r: _Reading, resolved: list[Directive], items: list[Item]) -> None:
    """"quadrant 2 is contaminated": a region said to be something we do not know may be a hazard
    the vocabulary lacks; unless the reading avoids it, the reading is refused, never flown."""
    _check_stay_subjects(r, items)
    avoided = frozenset().union(*(d.cells for d in resolved if d.kind is DirectiveKind.AVOID))
    for i, it in enumerate(items):
        if it.kind is not It.REGION or not isinstance(it.value, Region) or it.value.cells <= avoided:
            continue
        k = it.end
        if k >= len(r.toks) or r.toks[k].text not in _COPULAS:
            continue
        k += 1
        while k < len(r.toks) and r.toks[k].text in _COPULA_GLUE:
            k += 1
        nxt = next((x for x in items[i + 1:] if x.start >= k), None)
        later = [x for x in items[i + 1:] if x.start > k]
        end = next((j for j, x in enumerate(later) if x.kind is It.SEP), len(later))
        told = any(x.kind in (It.CUE, It.PRONOUN) for x in later[:end])  # "..., so search it thoroughly"
        sentence = sum(x.kind is It.SEP for x in items[:i])
        # "The last column is a road; skip it.": the place is given its action in a later sentence
        told |= any(c == it.value.cells and at > sentence for c, at in r.tasks_at)
        if nxt is not None and nxt.start == k and nxt.kind is It.UNKNOWN and not told:
            shown = r.clean[r.toks[it.start].start:r.toks[nxt.end - 1].end]
            raise InstructionError(f"'{shown}': '{nxt.value}' was not understood and may forbid the place; "
                                   "say what to do there, e.g. 'avoid row 3' or 'search row 3'")
    _check_unread_subjects(r, resolved, items)
    check_unlocated_things(r.toks, r.clean, resolved, items)  # "Avoid the barn and row 3": never row 3 alone


def _check_unread_subjects(r: _Reading, resolved: list[Directive], items: list[Item]) -> None:
    """"A tower crane swings over the left half, search the field quickly": the place is what words not read
    say something of (they stand right before it, its clause has no cue before it), and the cue after the
    comma has a region of its own. Read region first ("row 3, search"), the crane's half was searched: a
    hazard the vocabulary lacks, flown. Unless the reading avoids or skips the place, it is refused."""
    kept = frozenset().union(*(d.cells for d in resolved if d.kind in (DirectiveKind.AVOID, DirectiveKind.SKIP)))
    for i, it in enumerate(items):
        if it.kind is not It.REGION or not isinstance(it.value, Region) or it.value.cells <= kept:
            continue
        if i == 0 or items[i - 1].kind is not It.UNKNOWN or i + 3 >= len(items):
            continue
        start = max((j + 1 for j in range(i) if items[j].kind in (It.SEP, It.CONN)), default=0)
        if any(x.kind in (It.CUE, It.NEG, It.PRONOUN, It.ONLY, It.ORDER) for x in items[start:i]):
            continue  # "search the area where the dogs barked, row 3": the clause's own task
        after = items[i + 1:i + 4]
        if (after[0].kind is It.CONN and after[0].value == "," and after[1].kind is It.CUE
                and after[2].kind is It.REGION and not _given_later(r, it.value.cells, after[2].start)):
            # (the place read as an orphan, as it should have been: refused as _drop_avoided_orphans refuses one)
            said = r.clean[r.toks[items[start].start].start:r.toks[it.end - 1].end]
            raise InstructionError(f"'{said}': cannot tell what '{items[i - 1].value}' says of the place; "
                                   "say what to do there, e.g. 'avoid row 3' or 'search row 3'")


# "avoid around (5, 5)": a verb, then "around" (not "anywhere near": the sets read that as the place)
_AROUND_AFTER_VERB = {"avoid", "off", "clear", "out", "away", "from", "enter", "overfly", "cross", "over", "skip",
                      "go", "fly", "flying", "stay", "entering", "crossing", "of", "", ",", ":", "."}  # nothing said there


# what a thing's name and number are said to do before the place that locates it ("Turbine 3 stands at x=14 y=6")
_PLACING = {"at", "is", "are", "stands", "standing", "sits", "sitting", "lies", "covers", "covering", "occupies",
            "spans", "of", "block", "area", "zone", "located", "situated", "runs"}
_NAME_GLUE = {"the", "a", "an", "its", "which", "that", "is", "at", "from", "are", "now", "currently", "located",
              "situated", "everything", "all", "of"}


def _placed_identifier(clean: str, toks: list[Token], it: Item, items: list[Item]) -> bool:
    """"Turbine 3 stands at x=14 y=6", "Pier 3 of the viaduct is at (6, 2)", "Restricted area R-7 covers everything
    west of column 4": a number right after a name we do not know, then a placing word and, in the same clause,
    the place that locates the thing. The number names the thing; the place says its cells. Never before a unit
    or an offset ("the tree 2 in from the edge": "in" is no placing word), nor across a comma or an "and".
    A size has the same words ("the pylon at (5,5) with clearance 2 of (5,5)": read as a name, the size was
    dropped; review V1 item 1), so the name must be one the operator capitalised, and the place it stands at
    one not said before it (a size repeats its hazard's place; a name is where its thing is first placed), and never
    with the place right after an "at" / "of" after the number ("Clearance 2 at (5,5), avoid it": a size; a name
    stands, sits, covers or "is at" its place)."""
    k = it.start
    if not str(it.value).isdigit() and str(it.value) not in _NUMBER_WORDS or k == 0 or it.end >= len(toks):
        return False
    at = k - 2 if toks[k - 1].text == "-" and k >= 2 and len(toks[k - 2].text) == 1 else k - 1
    name = toks[at].text
    if not name.isalpha() or name in VOCABULARY or name in SHAPE_WORDS or toks[it.end].text not in _PLACING:
        return False
    if not clean[toks[at].start:toks[at].start + 1].isupper():  # "clearance 2", "setback 2": no name
        return False
    after = next((x for x in items if x.start >= it.end and x.kind is not It.UNKNOWN), None)
    if after is None or after.kind is not It.REGION or after.start - it.end > 6 or _said_before(after, items, k):
        return False
    if toks[it.end].text in ("at", "of") and after.start == it.end + 1:
        return False
    return all(t.text in _PLACING or t.text in _NAME_GLUE or t.text.isalpha() and t.text not in VOCABULARY
               for t in toks[it.end:after.start])


def _said_before(place: Item, items: list[Item], before: int) -> bool:
    """Some cell of the place was named by a region said before token ``before``."""
    if not isinstance(place.value, Region):
        return False
    cells = place.value.cells
    return any(x.kind is It.REGION and isinstance(x.value, Region) and x.value.cells & cells
               for x in items if x.start < before)


def _list_marker(toks: list[Token], it: Item) -> bool:
    """"Mission orders: 1 - rapid transit over the east half. 2 - keep out of column 15": a number that opens a
    clause, then a dash / bracket / stop and a word, numbers the orders; it counts no cells."""
    k = it.start
    opens = k == 0 or toks[k - 1].text in _SEPARATORS or toks[k - 1].text in (":", "\n")
    return (str(it.value).isdigit() and opens and it.end + 1 < len(toks) and toks[it.end].text in (",", ")", ".", "-")
            and toks[it.end + 1].text.isalpha())


_NUMBER_WORDS = {"one", "two", "three", "four", "five", "six", "seven", "eight", "nine", "ten"}
_ONE_AFTER = {"another", "other", "this", "that", "each", "which", "every", "any", "same"}


def _pronoun_one(toks: list[Token], it: Item) -> bool:
    """"a hoist at 3,9 and another one at 8,9": "one" after "another" / "the other" / "that" ... and before no
    noun of a place stands for a thing said before, it counts nothing."""
    after = toks[it.end].text if it.end < len(toks) else ""
    return (str(it.value) == "one" and it.start > 0 and toks[it.start - 1].text in _ONE_AFTER
            and after not in SHAPE_WORDS and not after.isdigit())


def _compound_noun(toks: list[Token], it: Item) -> bool:
    """"a cliff edge there", "the river border": an edge word after a noun we do not know names
    the hazard (the reason), not the shape of a region; "around" after no area noun is "at"."""
    before = toks[it.start - 1].text if it.start > 0 else ""
    after = toks[it.end].text if it.end < len(toks) else ""
    if str(it.value) in ("border", "borders") and after in ("the", "on", "onto") and (
        before.isdigit() or before in ("row", "rows", "column", "columns", "half", "quadrant", "strip", "edge", "cells",
                                       "they", "it", "which", "that")
    ):
        return True  # "rows 8 and 9 border the airfield": a verb, not the field's border
    if str(it.value) in ("around", "surrounding", "near", "nearby", "adjacent", "beside", "alongside", "next to",
                         "neighbouring", "neighboring", "close"):  # "a gas leak around (6, 3)" is where; "the area around" is more
        return before not in ("area", "zone", "region", "space", "everything", "anything", "cells", "airspace", "part") and (
            before not in _AROUND_AFTER_VERB)  # "avoid around (5, 5)": the area around it, how far not said (R3)
    if str(it.value) in ("border", "boundary", "perimeter") and after.isalpha() and after not in VOCABULARY:
        return True  # "the boundary fence": the fence, named by where it stands
    return str(it.value) in ("edge", "edges", "border", "boundary") and before.isalpha() and before not in VOCABULARY


def _check_understood(r: _Reading, resolved: list[Directive], strict: bool, seen: bool) -> None:
    """Gibberish (nothing read at all) is an error; so is any unread part when ``strict``.
    ``seen``: some region or action word was read (then it is no NotUnderstoodError: a model
    may still read "zigzag over quadrant 2")."""
    if not resolved and r.start is None and r.end is None and not r.home:
        if not any("always avoided" in n or "restricts nothing" in n for n in r.notes):  # "avoid the no-fly zone" is a valid no-op
            clean = r.clean
            shown = clean if len(clean) <= 80 else clean[:77] + "..."
            raise (InstructionError if seen else NotUnderstoodError)(
                f"could not understand '{shown}': no region and action recognised "
                "(try e.g. 'search quadrant II carefully, pass the top-left quickly, avoid (3, 4)')"
            )
    if strict and r.unparsed:
        raise InstructionError("did not understand: " + "; ".join(f"'{u}'" for u in r.unparsed))


def _listed_on(r: _Reading, end: int) -> bool:
    """The place ending at ``end`` is joined by "and" to what follows ("Column 5, and the site east of it, is
    a no-fly zone"): one item of a list, so no mere anchor of the region after it (S1, V1's F3: dropped as
    one, column 5 was flown)."""
    words = [t.text for t in r.toks[max(end, 0):end + 2]] if end >= 0 else []
    return words[:1] == ["and"] or words == [",", "and"]


def _drop_avoided_orphans(r: _Reading, resolved: list[Directive], anchors: set[frozenset[tuple[int, int]]]) -> None:
    """A region named with no action whose every cell the reading avoids says nothing new; nor
    does one a later range is read beside (``anchors``: "the hedge runs along x = 12; everything
    east of it ...": where the range starts, region_anchor)."""
    avoided = frozenset().union(*(d.cells for d in resolved if d.kind is DirectiveKind.AVOID))
    for said, cells, unread, sentence, before in r.orphans:
        if cells <= avoided and said in r.unparsed:
            r.unparsed.remove(said)
        elif any(c == cells for c, _ in r.tasks_at[:before]) and said in r.unparsed:
            r.unparsed.remove(said)  # as "skip row 3, it's a road" always was: a reason, its words unread
        elif any(c == cells and at > sentence for c, at in r.tasks_at) and said in r.unparsed:
            # "The kids were playing near the centre. Comb the centre.": the place is given its action
            # by name in a later sentence (a place said after its task stays refused: it may be a warning)
            r.unparsed.remove(said)
        elif _given_later(r, cells, r.orphan_ends.get(said, -1)) and said in r.unparsed:
            r.unparsed.remove(said)
            r.notes.append(f"'{said.split(' (no action given for ')[0]}': said before the task that names it, "
                           "read as its reason")
        elif said.endswith("(no action given for the whole field)") and resolved and said in r.unparsed and not (
                _EXCEPTING & set(said.lower().split())):
            # "I'm the site manager", "I've been staring at the map": the field itself said with no action is where
            # every task is, the setting; it cannot be a place to avoid beside a task that flies it
            r.unparsed.remove(said)
            r.notes.append(f"'{said.split(' (no action given for ')[0]}': the field itself, read as the setting")
        elif cells in anchors and said in r.unparsed and not _listed_on(r, r.orphan_ends.get(said, -1)):
            r.unparsed.remove(said)
            r.notes.append(f"'{said.split(' (no action given for ')[0]}': the place the region after it is read from")
        elif _listed_after_an_avoid(r, resolved, said) and said in r.unparsed:
            r.unparsed.remove(said)
            words, names = said.split(" (no action given for ", 1)
            resolved.append(Directive(DirectiveKind.AVOID, Region(names.rstrip(")"), cells), None, 1, words))
            r.notes.append(f"'{words}': listed after a place to avoid, avoided too")
        elif unread and resolved:
            # "cover the field; row 3 is toxic": a place said with words not read and no action may be
            # a hazard the vocabulary lacks; flying the rest of the reading over it is never guessed
            place = said.split(" (no action given for ")[0] or said.split(" (no action given for ")[-1].rstrip(")")
            raise InstructionError(f"'{place}' names a place with words not understood and "
                                   "no action; say what to do there, e.g. 'avoid row 3' or 'search row 3'")


_THING_GLUE = {"the", "a", "an", "at", "in", "on", "by", "near", "of", "cell", "square", "its", "their", "our", "his", "her"}


def _listed_after_an_avoid(r: _Reading, resolved: list[Directive], said: str) -> bool:
    """"avoid the shed at 11,0 and the fuel tank at 10,0", "must not enter that cell, nor (7,6) beside it": the
    place is listed (and / or / nor, then only words not read naming a thing) right after the place of the task
    before it in its sentence, an avoid, and nothing not read follows it in its clause. It can only add an avoid:
    the place is never flown by the change (read as a task, the list would have been a contradiction or a hazard
    flown; a list after a search stays refused: "search (5,5) and the crane at (6,5)")."""
    start, end = r.orphan_starts.get(said, -1), r.orphan_ends.get(said, -1)
    if start <= 0 or end < 0:
        return False
    k = start - 1
    while k >= 0 and (r.toks[k].text in _THING_GLUE or r.toks[k].is_word and r.toks[k].text not in VOCABULARY):
        k -= 1
    if k < 1 or r.toks[k].text not in ("and", "or", "nor"):
        return False
    before = [(c, at) for c, at in r.task_starts if at < k]
    if not before or any(t.text in _SEPARATORS for t in r.toks[before[-1][1]:end]) and not _pronoun_object(r, k):
        return False  # the task before it is in another sentence
    cells = before[-1][0]
    avoided = any(d.kind is DirectiveKind.AVOID and d.cells == cells for d in resolved)
    tail = [t for t in r.toks[end:] if t.text not in ("\n",)]
    stop = next((i for i, t in enumerate(tail) if t.text in _SEPARATORS or t.text == ","), len(tail))
    return avoided and all(not t.is_word or t.text in VOCABULARY for t in tail[:stop])


_OBJECT_PRONOUNS = {"it", "that", "this", "them", "those", "these", "there"}


def _pronoun_object(r: _Reading, k: int) -> bool:
    """The sentence of token ``k`` (an "and" / "nor") says, before it, a pronoun for a place said before: "Hornets at
    (3,3). Keep off that cell and (4,3) next to it." (the avoid's task starts with its place, in the sentence before:
    the pronoun merged it there) (R2 s21)."""
    start = max((i + 1 for i in range(k) if r.toks[i].text in _SEPARATORS), default=0)
    return any(t.text.lower() in _OBJECT_PRONOUNS for t in r.toks[start:k])


_EXCEPTING = {"except", "apart", "excluding", "bar", "besides", "but", "outside"}  # "everything except X" is no setting


def _given_later(r: _Reading, cells: frozenset[tuple[int, int]], end: int) -> bool:
    """A task said after the place (``end``: its last token), in its own sentence too, names the place's cells
    again: "sheep in the left half so a quick pass over the left half". The operator put the place's action in
    words. A task over a wider region gives it none: the whole field, a half, and also the block around it
    ("There's a mast at (5,5). Search the 3x3 block centred on it": the mast's cell is no search), so a place
    with words not read under it stays refused ("the crane swings over row 3, search the field")."""
    return end >= 0 and bool(cells) and any(start >= end and c == cells for c, start in r.task_starts)
