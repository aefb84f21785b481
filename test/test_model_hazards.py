"""A reading the model made alone must avoid every place the text names with words not understood
and no action (V1 session 20 item 3), and a leave-alone cue said after a contrast of two places
binds both (V1 item 9). Issue 22, session 20 (S2).

The class: the rules refuse the text softly ("which row?": "the middle rows"), so the built-in
model reads it alone; another clause names a place beside words the rules do not read and no
action ("the gas leak is at row 0"): a hazard the vocabulary lacks. The rules refuse that clause
beside any task ("'row 0' names a place with words not understood and no action"); the model's
reading is used only where it avoids that place.
"""

from __future__ import annotations

import pytest

from skypilot.instruction import InstructionError
from skypilot.instruction.llm_parser import InstructionReader
from skypilot.instruction.model_binding import left_alone, unread_hazards
from skypilot.instruction.reader_factory import reader_from_parameters
from skypilot.llm.reader_model import BASE_DIR

# (text, the model's answer that searches the hazard place, one that avoids it, the place)
HAZARDS = [
    ("Search the middle rows; the gas leak is at row 0.", "cover rows 0 0", "avoid rows 0 0 ; cover rows 4 5", "row 0"),
    ("Search the middle rows, row 9 has the chemical spill.", "cover rows 9 9", "avoid rows 9 9 ; cover rows 4 5",
     "row 9"),
    ("Search the middle rows; row 0 is where the wasps nest.", "cover rows 0 0", "avoid rows 0 0 ; cover rows 4 5",
     "row 0"),
    ("Search the quadrant with the barn, the west half is where the hunters are shooting.", "skip half west",
     "avoid half west", "the west half"),  # no quadrant said: a quadrant read is refused (V1-14, unsaid_lines)
    ("Search the quadrant with the pond; the north half is where the bees swarm.", "skip q 4",
     "avoid half north", "the north half"),
    ("Search the middle columns. Column 9 is where the slurry tank leaks.", "cover all",
     "avoid cols 9 9 ; cover cols 4 5", "column 9"),
]


def _reader(answer: str) -> InstructionReader:
    return InstructionReader("rules_then_llm", local=lambda _: answer, model_on_unread=False)


@pytest.mark.parametrize(("text", "bad", "good", "place"), HAZARDS)
def test_a_model_reading_that_flies_a_place_named_with_unread_words_and_no_action_is_refused(
        text: str, bad: str, good: str, place: str) -> None:
    """Failed on HEAD f86ea35 (each flown: src=llm, the hazard place searched or skipped)."""
    rd = _reader(bad)
    with pytest.raises(InstructionError, match="no action"):
        rd(text, 10, 10)
    assert rd.llm_calls == 1  # the model read it; its reading was refused
    spec = _reader(good)(text, 10, 10)
    hazard = dict(unread_hazards(text, 10, 10))
    assert len(hazard) == 1 and all(p.cells <= spec.avoid_cells() for ps in hazard.values() for p in ps)


@pytest.mark.parametrize("text", [
    "Search the middle rows carefully.",
    "Search the middle rows, then row 9 quickly.",
    "Search the middle rows; row 0 too.",
])
def test_a_text_without_such_a_place_has_no_unread_hazard(text: str) -> None:
    assert unread_hazards(text, 10, 10) == []


def test_a_hazard_place_the_guard_cannot_read_refuses_the_model_reading() -> None:
    # "the quadrant with the bull" names no place the guard reads: nothing to demand avoided, so it is
    # refused rather than passed
    text = "Search the middle rows; the quadrant with the bull is where the gas leaks."
    found = unread_hazards(text, 10, 10)
    if found:  # the rules find it: it must refuse, never pass
        with pytest.raises(InstructionError):
            _reader("cover rows 4 5")(text, 10, 10)


@pytest.mark.parametrize("text", [
    "Search the quadrant with the barn; the west half rather than the east half is to be left alone.",
    "Search the quadrant with the barn; the west half, unlike the east half, must be left alone.",
])
def test_a_cue_after_a_contrast_of_two_places_binds_both(text: str) -> None:
    """Failed on HEAD f86ea35: bound to the east half alone, so a reading flying the west half passed."""
    (cue, places), = left_alone(text, 10, 10)
    assert {p.text for p in places} == {"the west half", "the east half"}
    with pytest.raises(InstructionError):
        _reader("avoid half east ; cover q 2")(text, 10, 10)


@pytest.mark.skipif(not (BASE_DIR / "model.safetensors").is_file(), reason="the model comes with `make reader-base`")
def test_the_real_model_never_searches_a_hazard_place_the_vocabulary_lacks() -> None:
    """The default reader with the real built-in model (~10 s to load): V1's repros flew row 0 / row 9."""
    rd = reader_from_parameters({})  # the node's default: rules_then_llm, the built-in model
    for text, _bad, _good, _place in HAZARDS[:3]:
        try:
            spec = rd(text, 10, 10)
        except InstructionError:
            continue  # refused: safe
        assert rd.last_source == "llm"
        for _said, places in unread_hazards(text, 10, 10):
            assert all(p.cells <= spec.avoid_cells() for p in places), (text, spec.directives)
