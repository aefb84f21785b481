"""A reading the model made alone is used only where each leave-alone cue's place is avoided in it
(skypilot.instruction.model_binding, issue 22, session 20 S1).

The class: two or three places named by region words and by what stands on them, one left alone
for a hazard ("left alone entirely, because of the crowds", "spared", "given a miss", "kept free of
the drone", "leave it be"), the others searched; both sentence and clause orders. The model's
answers below are the region-language answers the built-in 135M reader gave such texts (kinds
swapped, skip for avoid, the wrong half), fed through the same ``parse_with_reader`` path.
"""

from __future__ import annotations

import pytest

from skypilot.instruction import InstructionError
from skypilot.instruction.llm_parser import InstructionReader, parse_with_reader
from skypilot.instruction.model_binding import check_model_binding, left_alone
from skypilot.mission import DirectiveKind

# (text, width, height, the place the cue leaves alone)
CLASS = [
    ("The east half with the roof should be searched normally and the west half with the car park left alone "
     "entirely, because of the crowds.", 10, 10, "the west half"),
    ("Leave the west half, where the car park is, alone entirely because of the crowds, and search the east half "
     "with the roof normally.", 10, 10, "the west half"),
    ("Because of the crowds the car park in the west half is to be left alone, while the roof in the east half is "
     "searched normally.", 10, 10, "the west half"),
    ("Spare the north half because of the glass and search the south half with the orchard carefully.", 12, 8,
     "the north half"),
    ("The greenhouses in the south half must be left alone because of the glass; the orchard in the north half "
     "gets a careful search.", 12, 8, "the south half"),
    ("Give the pasture in the east half a normal sweep and give the barn in the west half a miss, the owls are "
     "nesting.", 10, 10, "the west half"),
    ("I'd like the roof in the north half covered as usual and the school in the south half left be because of "
     "the crowds.", 16, 16, "the south half"),
    ("Could the north half by the greenhouses be kept free of the drone on account of the fumes and the south half "
     "by the solar panels be checked thoroughly, thanks.", 8, 12, "the north half"),
    ("Quadrant 1 with the silos gets a quick pass, quadrant 3 with the slurry pit is to be left completely alone "
     "due to the fumes, and quadrant 2 is searched normally.", 16, 16, "quadrant 3"),
    ("The top half, where the school is, should be swept normally; the bottom half, where the quarry is blasting "
     "today, we leave alone.", 10, 10, "the bottom half"),
    ("The left half with the stables is to be searched and the right half with the horses given a wide berth.",
     10, 10, "the right half"),
    # lines, three places, a pronoun, two sentences
    ("Rows 0 to 2 with the pond should be left alone because of the swans, and rows 3 to 9 searched normally.",
     10, 10, "rows 0 to 2"),
    ("Columns 0 to 3 have the stables and get a quick pass, columns 4 to 6 with the foals are to be left well alone, "
     "and columns 7 to 9 are searched carefully.", 10, 10, "columns 4 to 6"),
    ("Leave quadrant 2, where the hives are, alone, and search quadrants 1 and 4 normally.", 10, 10, "quadrant 2"),
    ("Hands off the west half, the bull is in there, and search the east half.", 10, 10, "the west half"),
    ("Give the stables in the south half plenty of space, the horses spook, and sweep the north half.", 10, 10,
     "the south half"),
    ("The north half with the wedding marquee: leave it be, the guests are outside. The south half with the car "
     "park: search it carefully.", 10, 10, "the north half"),
]


@pytest.mark.parametrize(("text", "w", "h", "place"), CLASS)
def test_each_cue_is_bound_to_the_place_it_leaves_alone(text: str, w: int, h: int, place: str) -> None:
    bound = left_alone(text, w, h)
    assert bound, text
    assert {p.text for _, ps in bound for p in ps} == {place}


def _model(text: str, w: int, h: int, answer: str):  # the model's reading, as rules_then_llm takes it
    return parse_with_reader(text, w, h, lambda _: answer)


# the model's answers that fly the place to leave alone: kinds swapped, skip for avoid, the wrong half
UNSAFE = [
    (CLASS[0], "focus half west ; avoid half east", False),  # the closed set's class: focus / avoid swapped
    (CLASS[0], "avoid half east ; cover half west", True),
    (CLASS[1], "skip half west ; cover half east", True),   # "left alone" as a skip: may be overflown
    (CLASS[4], "avoid half north ; focus half south", True),
    (CLASS[5], "avoid half south", True),                    # the wrong half
    (CLASS[7], "avoid half south ; focus half north", True),
    (CLASS[8], "rapid q 1 ; avoid q 2 ; cover q 3", True),
]


@pytest.mark.parametrize(("case", "answer", "_"), UNSAFE)
def test_a_model_reading_that_flies_the_place_left_alone_is_refused(case: tuple, answer: str, _: bool) -> None:
    text, w, h, place = case
    spec = _model(text, w, h, answer)
    with pytest.raises(InstructionError, match=f"leaves alone; rephrase, e.g. 'avoid {place}'"):
        check_model_binding(spec)


@pytest.mark.parametrize(("case", "answer"), [
    (CLASS[0], "cover half east ; avoid half west"),
    (CLASS[4], "avoid half south ; focus half north"),
    (CLASS[8], "rapid q 1 ; avoid q 3 ; cover q 2"),
    (CLASS[9], "avoid half south"),
])
def test_a_model_reading_that_avoids_it_is_used_unchanged(case: tuple, answer: str) -> None:
    text, w, h, _ = case
    spec = _model(text, w, h, answer)
    assert check_model_binding(spec) is spec


def test_a_cue_whose_place_no_reader_can_read_refuses_the_model_reading() -> None:
    # "the barn" is a thing: where it stands is the model's guess, never checked
    spec = _model("Search the left half carefully, and leave the barn alone because of the owls.", 10, 10,
                  "focus half west ; avoid half east")
    with pytest.raises(InstructionError, match="could not be checked against 'leave the barn alone'"):
        check_model_binding(spec)


def test_a_text_without_a_leave_alone_cue_is_not_checked() -> None:
    spec = _model("Search the left half with the barn carefully and the right half quickly.", 10, 10,
                  "focus half west ; rapid half east")
    assert left_alone(spec.text, 10, 10) == []
    assert check_model_binding(spec) is spec


@pytest.mark.parametrize("text", [
    "Search the left half carefully and the right half quickly.",  # "left" is a side
    "The top left quadrant has the barn, sweep it, then the left-hand column.",
    "Leave the search of row 3 to be done later.",  # "leave ... to be": no leave-alone
    "Leave out row 3, it was searched yesterday.",  # a skip, which a model may read right
])
def test_left_as_a_side_or_leave_to_be_is_no_cue(text: str) -> None:
    assert left_alone(text, 10, 10) == []


def test_rules_then_llm_refuses_a_swapped_model_reading() -> None:
    """The wiring: a text the rules refuse softly, read by the model alone with its kinds swapped."""
    text = CLASS[4][0]  # the rules refuse it ('the south half' names a place with words not understood)
    reader = InstructionReader("rules_then_llm", local=lambda _: "avoid half north ; focus half south",
                               model_on_unread=False)
    with pytest.raises(InstructionError, match="leaves alone"):
        reader(text, 12, 8)
    good = InstructionReader("rules_then_llm", local=lambda _: "avoid half south ; focus half north",
                             model_on_unread=False)
    spec = good(text, 12, 8)
    assert good.last_source == "llm"
    assert all(spec.effective_kinds()[c] is DirectiveKind.AVOID for c in spec.avoid_cells())


# Session 21 (M1): a leave-alone cue whose subject is a thing said after a break ("..., the roof left alone") is
# not bound to the last place said before that break: the thing may stand on another place (said earlier, by
# apposition), so the binding cannot tell which place is meant and the model's reading is refused.
SUBJECT_AFTER_BREAK = [  # (text, a reading that avoids the last place said and flies the thing's)
    ("The barn is on the north half, the paddock is the south half, and we want the paddock swept, the barn left "
     "alone, the owls nest there.", "avoid half south ; cover half north"),
    ("The kiln stands in the west half and the lawn is the east half; search the lawn, the kiln left alone, it is hot.",
     "avoid half east ; cover half west"),
    ("The pump house is the east half, the orchard the west half, sweep the orchard and the pump house left "
     "alone entirely.", "avoid half west ; cover half east"),
]


@pytest.mark.parametrize(("text", "bad"), SUBJECT_AFTER_BREAK)
def test_a_cue_whose_subject_is_a_thing_after_a_break_binds_no_place_and_is_refused(text: str, bad: str) -> None:
    """On a5b226d each bound the cue to the last place said (the wrong half), so a reading that flew the thing's
    half and avoided the other passed."""
    w = h = 10
    assert any(not places for _cue, places in left_alone(text, w, h))
    spec = parse_with_reader(text, w, h, lambda _: bad)  # the model's reading, as rules_then_llm would check it
    with pytest.raises(InstructionError, match="could not be checked"):
        check_model_binding(spec)


def test_a_thing_joined_to_its_place_without_a_break_still_binds_it() -> None:
    text = "Search the east half carefully, the west half with the car park left alone, because of the crowds."
    ((_cue, places),) = left_alone(text, 10, 10)
    assert [p.text for p in places] == ["the west half"]
    text = "Search the east half; the west half, it is to be left alone."
    ((_cue, places),) = left_alone(text, 10, 10)
    assert [p.text for p in places] == ["the west half"]
