"""A reading the model made alone (the rules refused the text) is used only where its avoids are
bound to the places the text leaves alone.

Where the rules refuse a text softly ("which row?", "a place with words not understood"), the
``rules_then_llm`` reader hands it to the model and, with no prohibition word in it
(``llm_parser.FORBIDS``), uses the model's reading alone. A text that asks for one place to be
*left alone* ("the west half with the car park left alone entirely, because of the crowds", "spare
the north half", "give the barn in quadrant 3 a miss") carries no such word, and the 135M model reads
those with their kinds swapped (the hazard half focused, the other avoided), as a skip, or on the
wrong half: 24 of 34 fresh phrasings that reached it alone flew part of the place to leave alone
(docs/instruction_safety.md, session 20 (S1)).

So: every leave-alone or prohibition cue of the text is bound to the place it governs, read by the
safety guard's own place reader (:func:`~skypilot.instruction.safety_places.runs`: halves,
quadrants, rows, columns, cells ...; independent of the rule parser and of the model): the place
inside the cue's words ("leave the west half alone", "give X a miss"), after a leading verb
("spare the north half"), else the last said before it ("the west half ... left alone"). That
place must be avoided, every cell, in the model's reading; a cue bound to no place the guard can
read ("leave the barn alone") refuses the reading, naming the cue ("rephrase"). It refuses rather
than adds the avoid: adding it would have made 5 more of 37 fresh readings right, but where the
binding is wrong (the other place) the added avoid leaves the hazard flown; the refusal never does.
"""

from __future__ import annotations

from collections.abc import Collection
from dataclasses import dataclass

from skypilot.instruction.errors import InstructionError
from skypilot.instruction.parser import parse_instruction
from skypilot.instruction.safety_places import Place, runs
from skypilot.instruction.safety_text import Tok, clauses, sentences, tokens
from skypilot.mission import MissionSpec

# verbs that take their place between them and a closing word: "leave the west half alone"
_LEAVE = {"leave", "leaves", "left", "leaving", "let", "lets"}
# "left to itself"; not "leave X out": with no hazard that is a skip (the sets' convention), which the model may read right
_LEAVE_END = {"alone", "be", "itself", "themselves"}
_GIVE = {"give", "gives", "given", "giving", "gave"}
# one word that leaves the place before it alone ("the west half spared"), or after it ("spare row 3")
_SINGLE = {"spare", "spared", "spares", "sparing", "untouched", "exclude", "excluded", "excluding", "avoid", "avoided",
           "berth", "unsafe", "dangerous", "hazardous", "restricted"}
# "keep / stay ... off / out / away / clear", "free of the drone"
_KEEP = {"keep", "kept", "keeping", "stay", "staying", "steer"}
_KEEP_END = {"off", "out", "away", "clear"}
_REACH = 14  # tokens from a verb to its closing word ("leave the west half, where the car park is, alone")


@dataclass(frozen=True)
class Cue:
    """A leave-alone cue: its tokens ``start .. end - 1`` in its sentence; ``leads``: a verb whose
    place comes after it ("spare the west half"); otherwise its place is said before it ("the west
    half left alone", "leave it be"), or between its words (``object_inside``)."""

    text: str
    start: int
    end: int
    leads: bool
    object_inside: bool = False  # "leave the barn alone": its object is what it says between its words


_PRONOUN = {"it", "them", "that", "this", "there"}


def _closing(sent: list[Tok], i: int, ends: set[str], said: Collection[int]) -> int | None:
    for k in range(i + 1, min(len(sent), i + 1 + _REACH)):
        # "be" closes "leave it be" / "left be" / "leave the west half be", not "left to be searched"
        if sent[k].text in ends and (sent[k].text != "be" or sent[k - 1].text in _PRONOUN | _LEAVE or k - 1 in said):
            return k
    return None


def cues(sent: list[Tok], said: Collection[int] = ()) -> list[Cue]:
    """The leave-alone cues of one sentence, in order; ``said``: the indices of tokens that end a
    place (a "left" inside a place, "the left half", is no verb)."""
    out: list[Cue] = []
    i = 0
    while i < len(sent):
        w = sent[i].text
        k = None
        if w in _LEAVE and not _in_place(sent, i):
            k = _closing(sent, i, _LEAVE_END, said)
        elif w in _GIVE:
            k = _closing(sent, i, {"miss", "berth", "space", "room"}, said)
        elif w in _KEEP:
            k = _closing(sent, i, _KEEP_END, said)
        elif (w == "free" and i + 1 < len(sent) and sent[i + 1].text == "of") or (
                w == "hands" and i + 1 < len(sent) and sent[i + 1].text == "off"):
            k = i + 1
        if k is not None:
            out.append(Cue(" ".join(t.text for t in sent[i:k + 1]), i, k + 1, leads=w == "hands",
                           object_inside=_has_object(sent[i + 1:k], w in _GIVE)))
            i = k + 1
            continue
        if w in _SINGLE:
            out.append(Cue(w, i, i + 1, leads=w in ("spare", "spares", "sparing", "exclude", "excluding", "avoid")))
        i += 1
    return out


_DETERMINER = {"the", "a", "an", "this", "that", "these", "those", "our", "your", "my", "their", "its", "his", "her"}


def _has_object(between: list[Tok], give: bool) -> bool:
    """Whether the words between a verb and its closing word are its object ("leave the barn
    alone", "give the west half a miss"), not adverbs ("left completely alone") or the closing
    noun's own article ("given a wide berth")."""
    if give:  # the closing noun's article: "give X a miss", "given a wide berth"
        last = max((k for k, t in enumerate(between) if t.text in ("a", "an")), default=len(between))
        between = between[:last]
    return any(t.text in _DETERMINER or t.kind in ("num", "cell", "grid") for t in between)


_PLACE_NEXT = {"half", "side", "hand", "column", "columns", "col", "cols", "quadrant", "quarter", "corner", "edge", "third",
               "part", "end", "strip", "bit", "area", "of", "most", "border", "margin"}


def _in_place(sent: list[Tok], i: int) -> bool:
    """"left" as a side: "the left half", "top left quadrant", "left-hand column", "left of column 3"."""
    return sent[i].text == "left" and i + 1 < len(sent) and sent[i + 1].text in _PLACE_NEXT


def _bound(sent: list[Tok], cue: Cue, places: list[tuple[int, int, Place]]) -> list[Place]:
    """The places ``cue`` governs: those said inside its span ("leave the west half alone"); else,
    for a leading verb, the first said after it before the next cue word or the sentence's end
    ("spare the north half"); else the last said before it ("the west half ... left alone")."""
    inside = [p for s, e, p in places if cue.start <= s and e <= cue.end]
    if inside or cue.object_inside:
        return inside  # "leave the barn alone": the barn, which no place reader reads
    if cue.leads:
        after = [(s, p) for s, _, p in places if s >= cue.end]
        if after:
            first = after[0][0]
            return [p for s, p in after if s == first]
    before = [(s, e, p) for s, e, p in places if e <= cue.start]
    if not before:
        return []
    last = max(e for _, e, _ in before)
    if _subject_after_break(sent[last:cue.start]):
        return []  # "..., the roof left alone": the roof may stand on a place said earlier; none can be told
    start = min(s for s, e, _ in before if e == last)
    out = [p for _, e, p in before if e == last]
    for s, e, p in sorted(before, key=lambda x: -x[1]):
        # "the west half rather than / unlike the east half ... left alone": a contrast or a list said
        # right before the cue's place; either may be the one meant, so both must be avoided
        between = {t.text for t in sent[e:start]}
        if e < start and between <= _CONTRAST_GLUE and between & _CONTRAST:
            out.append(p)
            start = s
    return out


_BREAKS = {",", ";", ":", "and", "but", "while", "whereas", "then"}


def _subject_after_break(between: list[Tok]) -> bool:
    """Whether the words from the last place to a trailing cue hold a clause break and, after it, a noun phrase
    of its own ("the west half, and we want ... swept, the roof left alone"): the cue's subject is then that
    thing, not the place (a thing joined to its place with no break, "the west half with the car park left
    alone", still binds the place). Session 21 (M1): the kinds-swapped reading of two halves named by what
    stands on them passed the binding this way."""
    breaks = [k for k, t in enumerate(between) if t.text in _BREAKS]
    if not breaks:
        return False
    tail = between[breaks[-1] + 1:]
    return any(t.text in _DETERMINER and k + 1 < len(tail) and tail[k + 1].kind == "word" for k, t in enumerate(tail))


_CONTRAST = {"rather", "than", "unlike", "instead", "versus", "vs", "not", "and", "or", "nor", "plus", "like", "besides",
             "well"}
_CONTRAST_GLUE = _CONTRAST | {",", "the", "a", "as", "of", "but", "just", "also", "too", "with", "together", "along"}


def _places(sent: list[Tok], width: int, height: int) -> list[tuple[int, int, Place]]:
    out: list[tuple[int, int, Place]] = []
    for run, _plain in runs(sent, width, height):
        out.extend((run.start, run.end, p) for p in run.places)
    return out


def left_alone(text: str, width: int, height: int) -> list[tuple[Cue, list[Place]]]:
    """Each leave-alone cue of ``text`` with the places it governs ([]: none the guard reads)."""
    out: list[tuple[Cue, list[Place]]] = []
    for sent in sentences(tokens(text)):
        places = _places(sent, width, height)
        out.extend((cue, _bound(sent, cue, places)) for cue in cues(sent, {e - 1 for _, e, _ in places}))
    return out


_NO_ACTION = "names a place with words not understood and no action"


def unread_hazards(text: str, width: int, height: int) -> list[tuple[str, list[Place]]]:
    """Each clause of ``text`` that names a place with words not understood and no action ("the
    gas leak is at row 0"), with the places the guard reads in it. The rules' own finding, asked of
    the clause alone beside a task: they refuse such a clause (a hazard the vocabulary may lack),
    but a text they refuse earlier ("which row?") never reaches that check, and the model alone
    searched such a place (V1 session 20: "Search the middle rows; the gas leak is at row 0." ->
    cover row 0)."""
    out: list[tuple[str, list[Place]]] = []
    for sent in sentences(tokens(text)):
        for clause in clauses(sent):
            said = " ".join(t.text for t in clause)
            try:
                parse_instruction(f"Search the whole field. {said}.", width, height)
            except InstructionError as exc:
                if _NO_ACTION in str(exc):
                    # the place the rules name ("'row 0' names a place ..."), read by the guard's place
                    # reader; the whole clause's where the guard reads none in it
                    named = str(exc).split("' " + _NO_ACTION)[0].lstrip("'")
                    places = [p for run, _ in runs(tokens(named), width, height) for p in run.places]
                    out.append((said, places or [p for run, _ in runs(clause, width, height) for p in run.places]))
    return out


def check_model_binding(spec: MissionSpec) -> MissionSpec:
    """``spec``, a reading the model made alone of ``spec.text``, if every place a leave-alone cue
    of the text governs, and every place it names with words not understood and no action
    (:func:`unread_hazards`), is avoided in it; else an InstructionError naming the cue or the
    clause and the place. It refuses rather than adds the avoid, as for a cue."""
    avoided = spec.avoid_cells()
    for cue, places in left_alone(spec.text, spec.width, spec.height):
        if not places or not all(p.checkable for p in places):
            raise InstructionError(
                f"the model's reading could not be checked against '{cue.text}' (no place it leaves alone could "
                "be read); rephrase, e.g. 'avoid the west half'")
        for p in places:
            missing = p.cells - avoided
            if missing:
                raise InstructionError(
                    f"the model's reading flies {len(missing)} of the {len(p.cells)} cell(s) of {p.text}, which "
                    f"'{cue.text}' leaves alone; rephrase, e.g. 'avoid {p.text}'")
    for said, places in unread_hazards(spec.text, spec.width, spec.height):
        if not places or not all(p.checkable for p in places):
            raise InstructionError(f"'{said}' {_NO_ACTION}, which the model's reading could not be checked "
                                   "against; say what to do there, e.g. 'avoid row 3'")
        for p in places:
            if p.cells - avoided:
                raise InstructionError(f"'{said}' {_NO_ACTION}, and the model's reading flies "
                                       f"{len(p.cells - avoided)} of its {len(p.cells)} cell(s); say what to do "
                                       f"there, e.g. 'avoid {p.text}'")
    return spec


__all__ = ["Cue", "check_model_binding", "cues", "left_alone", "unread_hazards"]
