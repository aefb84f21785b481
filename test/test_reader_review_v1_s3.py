"""V1's review of session 21 (S3, fixer): each repro of a hazard flown or an avoided place dropped by the rules
reader (10 x 10) must be refused, or read with every forbidden cell avoided. V1-1 / V1-3 / V1-5 were R2's
relaxations (the sighting rule, the call sign, the axis-order label), removed in S3's first commit; V1-4 and V1-16
are older holes (S3's second commit). Every repro here reads the hazard as flown, the place as
dropped or (V1-16) lets the guard pass a forged reading on 987a2d6 (each test fails there)."""

from __future__ import annotations

from dataclasses import replace

import pytest

from skypilot.instruction import InstructionError, parse_instruction
from skypilot.instruction.llm_parser import InstructionReader
from skypilot.instruction.safety_guard import check_prohibition
from skypilot.instruction.safety_text import corrected_sentences, sentences, tokens
from skypilot.mission import DirectiveKind

READ = InstructionReader("rules")  # the rules alone: what the default reader reads first

# (text, a cell the text forbids or names as a hazard): refused, or that cell avoided
FLOWN_ON_987A2D6 = [
    # V1-1: the sighting rule flew a hazard its deny-list did not name
    ("A hornet last seen at (2, 2). Focus on the south-west quadrant.", (2, 2)),
    ("Wildfire last seen at (2, 2). Focus on the south-west quadrant.", (2, 2)),
    ("Downed power line last seen at (2, 2). Focus on the south-west quadrant.", (2, 2)),
    ("Walker last seen at (2, 2). There is a gas leak there. Focus on the south-west quadrant.", (2, 2)),
    # V1-3: a capitalised place name with a number word taken for a call sign: the named place dropped
    ("Avoid the tower at (5, 5) and Silo Two.", (5, 5)),
    ("Roger. Avoid (3, 3) and Silo Two.", (3, 3)),
    ("Heron Four, Tower: never enter (3, 3) or Silo Two.", (3, 3)),
    ("Base, this is Hawk One: avoid row 3 and Rank Two.", (0, 3)),
    # V1-5: an '(x/y)' label between a cell and its neighbours: the neighbours dropped
    ("Keep off 3/4 (x/y) and its neighbours.", (3, 4)),
    ("Avoid (3, 4) (x/y) plus neighbours.", (3, 4)),
    ("Avoid (3, 4) (x/y) with neighbours.", (3, 4)),
]


@pytest.mark.parametrize(("text", "cell"), FLOWN_ON_987A2D6, ids=[t[0][:50] for t in FLOWN_ON_987A2D6])
def test_v1_relaxation_repros_are_refused(text: str, cell: tuple[int, int]) -> None:
    """Refused as at a5b226d: the place (or its size, or its neighbours) cannot be dropped by a reading."""
    with pytest.raises(InstructionError):
        READ(text, 10, 10)


# V1-4: ", over" after a name and a number mid-sentence made the number a call sign: the size / the place dropped
SIGNED_OFF_MID_SENTENCE = [
    "Avoid the pylon at (4, 4), Expand Two, over.",
    "Avoid the mast at (5, 5), clearance two, over.",
    "Avoid (3, 3) and Paddock Two, over.",
    "Keep off row 3 and Dam Two, over.",
    "Avoid column 3, Width Two, over.",
    "Avoid column 2 Upto Five, over.",
    "Avoid rows Two Upto Six, over.",
]


@pytest.mark.parametrize("text", SIGNED_OFF_MID_SENTENCE)
def test_a_number_signed_off_mid_sentence_is_no_call_sign(text: str) -> None:
    with pytest.raises(InstructionError):
        READ(text, 10, 10)


@pytest.mark.parametrize("text", ["Hawk Two, over. Avoid row 3.", "Avoid row 3. Hawk Two, over."])
def test_a_call_sign_that_opens_its_sentence_still_signs_off(text: str) -> None:
    kinds = READ(text, 10, 10).effective_kinds()
    assert {c for c, k in kinds.items() if k is DirectiveKind.AVOID} == {(x, 3) for x in range(10)}, text


# V1-16: the guard's correction took its token index by counting spaces; a cell token holds one, so the sentence
# after "wait, (5, 5)" was exempted and a reading that lost "Avoid row 8." passed
@pytest.mark.parametrize("text", [
    "Keep off (1, 1), (2, 2), (3, 3) and (4, 4), wait, (5, 5). Avoid row 8.",
    "Keep off (1,1), wait, (5, 5). Avoid row 8.",
])
def test_the_guard_demands_the_sentence_after_a_correction_that_names_its_place(text: str) -> None:
    spec = parse_instruction(text, 10, 10)
    forged = replace(spec, directives=[d for d in spec.directives if "row 8" not in d.region.name])
    assert len(forged.directives) < len(spec.directives)
    with pytest.raises(InstructionError):
        check_prohibition(text, forged)
    assert 1 not in corrected_sentences(sentences(tokens(text)))
