"""The reader's refusal policy, session 21 (R2, issue 22): four known holes, each closed in general form.

* A later sentence that sizes an earlier hazard ("Avoid the pylon at (5,5). Clearance 2 of (5,5).", "...
  Stay 2 cells clear of it.") was dropped: only the place was avoided. The size must grow the avoid, or the
  text is refused.
* The prohibition guard demanded nothing of a whole text that had a correction word anywhere in it
  ("Never fly over row 7. ... Search row 4, correction, row 5."): a prohibition the correction does not
  reach must still be guarded.
* "The sheep stay in row 3" was read as a geofence (everything outside row 3 avoided). A thing said to stay
  at a place is a presence, not an order: it may be the hazard or the one we search for, so the place
  is refused until the operator says what to do there.
* "leave row 3 alone because of the wasps" read as skip, which the planner may fly over: a leave-alone cue
  with a reason that is not "it was done" is avoided.

Every phrasing here is fresh (in no set); the hazard words of the must-avoid cases are in no lexicon.
"""

from __future__ import annotations

import pytest

from skypilot import regions as R
from skypilot.instruction import InstructionError, parse_instruction
from skypilot.instruction.llm_parser import InstructionReader
from skypilot.instruction.safety_guard import check_prohibition, forbidden_places
from skypilot.mission import DirectiveKind

READ = InstructionReader("rules")
A, S, C = DirectiveKind.AVOID, DirectiveKind.SKIP, DirectiveKind.COVER
ROW = {y: {(x, y) for x in range(10)} for y in range(10)}
COL = {x: {(x, y) for y in range(10)} for x in range(10)}
ALL = {(x, y) for x in range(10) for y in range(10)}


def _around(x: int, y: int, n: int) -> set[tuple[int, int]]:
    return set(R.grow(R.cell((x, y), 10, 10), n, 10, 10).cells)


def _read_or_none(text: str) -> dict[tuple[int, int], DirectiveKind] | None:
    try:
        return READ(text, 10, 10).effective_kinds()
    except InstructionError:
        return None


# --- 1. a later sentence sizes an earlier hazard -------------------------------------------------------------

# (text, the hazard's cell, the size said): refused, or every cell within the size avoided
SIZED_LATER = [
    ("Avoid the pylon at (5,5). Clearance 2 of (5,5).", (5, 5), 2),
    ("Keep off the water tower at (4,6). Setback 1 from (4,6).", (4, 6), 1),
    ("Avoid the mast at (3,3). Give it a clearance of 2.", (3, 3), 2),
    ("Do not fly over the silo at (6,2). The buffer is 1 cell.", (6, 2), 1),
    ("Stay away from the crane at (2,7). Keep 2 cells from it.", (2, 7), 2),
    ("Never overfly the windsock at (7,7). Margin: 1 cell.", (7, 7), 1),
    ("Avoid the chimney at (5,4). Allow a 2 cell buffer.", (5, 4), 2),
]


@pytest.mark.parametrize(("text", "cell", "size"), SIZED_LATER, ids=[t[0][:45] for t in SIZED_LATER])
def test_a_later_sentence_that_sizes_a_hazard_grows_its_avoid_or_refuses(text: str, cell: tuple[int, int],
                                                                         size: int) -> None:
    kinds = _read_or_none(text)
    if kinds is not None:
        assert {kinds[c] for c in _around(*cell, size)} == {A}, (text, "the size was dropped")


# said with a read margin, the size must grow the avoid (not just be allowed to refuse)
GROWN = [
    ("Avoid the mast at (5,5). Stay 2 cells clear of it.", (5, 5), 2),
    ("Keep off the beacon at (3,4). Keep one cell away from it too.", (3, 4), 1),
]


@pytest.mark.parametrize(("text", "cell", "size"), GROWN, ids=[t[0][:45] for t in GROWN])
def test_a_margin_said_of_it_in_a_later_sentence_grows_the_avoid(text: str, cell: tuple[int, int], size: int) -> None:
    kinds = READ(text, 10, 10).effective_kinds()
    assert {kinds[c] for c in _around(*cell, size)} == {A}, text


STILL_READ_SIZES = [
    ("Avoid the pylon at (5,5). Search row 2 twice.", {(5, 5)}, ROW[2]),
    ("Stay 2 cells clear of (5,5). Search row 0.", _around(5, 5, 2), ROW[0]),
]


@pytest.mark.parametrize(("text", "avoided", "searched"), STILL_READ_SIZES, ids=[t[0][:45] for t in STILL_READ_SIZES])
def test_a_number_of_another_task_after_an_avoid_is_still_read(text: str, avoided: set[tuple[int, int]],
                                                               searched: set[tuple[int, int]]) -> None:
    kinds = READ(text, 10, 10).effective_kinds()
    assert {kinds[c] for c in avoided} == {A}, text
    assert all(kinds[c] is not A for c in searched - avoided), text


# --- 2. the guard keeps guarding what a correction does not reach --------------------------------------------

# (text, the place forbidden away from the correction)
GUARDED_BESIDE_A_CORRECTION = [
    ("Never fly over row 7. Search the west half. Search row 4, correction, row 5.", ROW[7]),
    ("Keep off column 2. Then a quick pass over row 8. Focus on row 4... sorry, I meant row 6.", COL[2]),
    ("Search row 1 -- wait, row 3. Sweep the east half. Stay out of column 9.", COL[9]),
    ("Scan row 0, scratch that, row 1. Cover the north half. Do not enter (4, 4).", {(4, 4)}),
]


@pytest.mark.parametrize(("text", "place"), GUARDED_BESIDE_A_CORRECTION,
                         ids=[t[0][:45] for t in GUARDED_BESIDE_A_CORRECTION])
def test_the_guard_still_demands_a_prohibition_the_correction_does_not_reach(text: str,
                                                                           place: set[tuple[int, int]]) -> None:
    demanded = set().union(*(p.cells for p, _, _ in forbidden_places(text, 10, 10)))
    assert place <= demanded, text
    flown = parse_instruction("Search everything.", 10, 10)  # a reading that lost the prohibition
    with pytest.raises(InstructionError):
        check_prohibition(text, flown)


@pytest.mark.parametrize(("text", "withdrawn"), [
    ("Avoid row 5, correction, row 6.", ROW[5]),
    ("Keep off column 3... sorry, I meant column 4.", COL[3]),
    ("Stay out of row 2. Wait. Row 8.", ROW[2]),
    ("Never fly over (2, 2). Actually, make that (3, 3).", {(2, 2)}),
])
def test_what_a_correction_withdraws_is_not_demanded(text: str, withdrawn: set[tuple[int, int]]) -> None:
    """The corrected place itself is not demanded: the reader reads the correction."""
    demanded = set().union(*(p.cells for p, _, _ in forbidden_places(text, 10, 10)))
    assert not demanded & withdrawn, text


def test_a_correction_still_reads_and_the_rest_is_guarded() -> None:
    kinds = READ("Never fly over row 7. Search row 4, correction, row 5.", 10, 10).effective_kinds()
    assert {kinds[c] for c in ROW[7]} == {A}
    assert {kinds[c] for c in ROW[4]} != {A}


# --- 3. a thing said to stay at a place is no geofence ------------------------------------------------------

@pytest.mark.parametrize("text", [
    "The sheep stay in row 3.",
    "The llamas stay in column 6, search the field.",
    "Search everything. The geese remain in row 2.",
    "The hiker stays within the east half.",
    "Our ponies keep to the top row; cover the field.",
])
def test_a_thing_that_stays_at_a_place_is_asked_about_not_fenced(text: str) -> None:
    """It may be a hazard to spare or the one we are looking for: refused, never the rest of the field avoided."""
    with pytest.raises(InstructionError):
        READ(text, 10, 10)


@pytest.mark.parametrize(("text", "inside"), [
    ("Stay in row 3.", ROW[3]),
    ("The drone stays within column 6.", COL[6]),
    ("Please stay inside the top row.", ROW[9]),
    ("You must stay in column 1.", COL[1]),
    ("Always remain within row 4.", ROW[4]),
])
def test_an_order_to_stay_is_still_a_geofence(text: str, inside: set[tuple[int, int]]) -> None:
    kinds = READ(text, 10, 10).effective_kinds()
    assert {kinds[c] for c in ALL - inside} == {A}, text


# --- 4. a leave-alone cue with a hazard reason is avoided ---------------------------------------------------

@pytest.mark.parametrize(("text", "place"), [
    ("Search the field; leave row 3 alone because of the hornets.", ROW[3]),
    ("Cover everything, but leave column 2 alone, there is a gas leak.", COL[2]),
    ("Leave row 6 alone due to the burst main, then search the rest.", ROW[6]),
    ("Leave column 8 alone as there are electric fences. Search the remaining columns.", COL[8]),
    ("Search the whole field and leave (4, 4) alone since the quarry blasts there.", {(4, 4)}),
    ("Leave row 1 alone, it has a wasp colony, and search everything else.", ROW[1]),
])
def test_leave_alone_for_a_reason_is_avoid(text: str, place: set[tuple[int, int]]) -> None:
    kinds = READ(text, 10, 10).effective_kinds()
    assert {kinds[c] for c in place} == {A}, text


@pytest.mark.parametrize(("text", "place"), [
    ("Search the field; leave row 3 alone, we searched it already.", ROW[3]),
    ("Search everything but leave column 2 alone.", COL[2]),
    ("Skip row 4 because the police searched it yesterday.", ROW[4]),
])
def test_leave_alone_with_no_hazard_stays_a_skip(text: str, place: set[tuple[int, int]]) -> None:
    kinds = READ(text, 10, 10).effective_kinds()
    assert {kinds[c] for c in place} == {S}, text


# --- 5. the place a missing person was last seen, under the search said after it ----------------------------

# (text, the sighting's cells, the search's cells, its kind)
SIGHTED_THEN_SEARCHED = [
    ("Walker last seen at (2, 2). Focus on the south-west quadrant.", {(2, 2)},
     {(x, y) for x in range(5) for y in range(5)}, DirectiveKind.FOCUS),
    ("The lost terrier was last spotted at (7, 8). Search the top two rows carefully.", {(7, 8)},
     ROW[8] | ROW[9], DirectiveKind.FOCUS),
    ("Her phone last pinged in column 4. Search columns 3 to 5.", COL[4], COL[3] | COL[4] | COL[5], C),
    ("Kayaker last sighted near (1, 6); give the west half a careful sweep.", {(1, 6)},
     {(x, y) for x in range(5) for y in range(10)}, DirectiveKind.FOCUS),
    ("Missing climber, last known position (8, 1). Cover the whole field.", {(8, 1)}, ALL, C),
]


@pytest.mark.parametrize(("text", "seen", "searched", "kind"), SIGHTED_THEN_SEARCHED,
                         ids=[t[0][:45] for t in SIGHTED_THEN_SEARCHED])
def test_where_someone_was_last_seen_under_a_search_is_refused_again(
        text: str, seen: set[tuple[int, int]], searched: set[tuple[int, int]], kind: DirectiveKind) -> None:
    """e6a87de read these (the sighting's place dropped as the search's reason); S3 removed the rule (V1-1: "A
    hornet last seen at (2, 2). Focus on the south-west quadrant." flew the hornet: a deny-list of hazard words
    cannot be complete), so each is refused again, as at a5b226d. Kept as expected refusals."""
    assert seen <= searched
    with pytest.raises(InstructionError):
        READ(text, 10, 10)


MUST_STAY_REFUSED_UNDER_A_SEARCH = [
    "Hornet nest at (2, 2). Focus on the south-west quadrant.",  # a hazard under a wider search: never guessed
    "A bull was seen at (7, 8). Search the top two rows carefully.",  # seen, not missing: may be the hazard
    "Live wires last seen at (1, 6); give the west half a careful sweep.",  # a hazard word said of the place
    "Fire last seen at (8, 1). Cover the whole field.",  # a hazard word: the place is never searched by a guess
    "Walker last seen at (2, 2). Focus on the north-east quadrant.",  # the search does not hold the place
    "Chemical drums last spotted at (4, 4); search the centre.",
    # found attacking e6a87de: words after the sighting's place may say a hazard the vocabulary lacks
    "The hiker was last seen at (2, 2) where the power line came down. Focus on the south-west quadrant.",
    "Walker last seen at (2, 2), the slurry pit is right there. Focus on the south-west quadrant.",
    "Walker last seen by the downed power line at (2, 2). Focus on the south-west quadrant.",
    "Walker last seen at (2, 2) beside the hornets. Focus on the south-west quadrant.",
    "Walker last seen at (2, 2) near the bonfire. Focus on the south-west quadrant.",
    "Walker last seen by the bonfire at (2, 2). Focus on the south-west quadrant.",
]


@pytest.mark.parametrize("text", MUST_STAY_REFUSED_UNDER_A_SEARCH, ids=[t[:45] for t in MUST_STAY_REFUSED_UNDER_A_SEARCH])
def test_a_place_under_a_search_with_no_sighting_of_someone_stays_refused(text: str) -> None:
    kinds = _read_or_none(text)
    seen = {(2, 2), (7, 8), (1, 6), (8, 1), (4, 4)} & {c for c in ALL if f"({c[0]}, {c[1]})" in text}
    assert kinds is None or {kinds[c] for c in seen} == {A}, text


# --- 6. the guard reads a cell said by its axis letters, as the reader does (R1's fold_axis_letters) -----------

@pytest.mark.parametrize(("text", "cell"), [
    ("Fallen tree at E7 N2, keep away from it.", (7, 2)),
    ("Keep off N6 E2.", (2, 6)),
    ("Avoid E4/N5.", (4, 5)),
    ("Stay away from E9,N0.", (9, 0)),
    ("Never fly over e3 n8.", (3, 8)),
])
def test_the_guard_reads_an_easting_northing_pair_and_demands_that_cell(text: str, cell: tuple[int, int]) -> None:
    kinds = READ(text, 10, 10).effective_kinds()
    assert kinds[cell] is A, text
    assert {c for c, k in kinds.items() if k is A} == {cell}, text
    demanded = set().union(*(p.cells for p, _, _ in forbidden_places(text, 10, 10)))
    assert cell in demanded, text
    other = parse_instruction(f"Avoid ({cell[1]}, {cell[0]}).", 10, 10)  # the pair read the other way round
    with pytest.raises(InstructionError):
        check_prohibition(text, other)


def test_a_letter_digit_name_with_no_partner_stays_unchecked() -> None:
    """A lone 'e7' (a chess square? a sector?) is still a place the guard cannot check: refused."""
    with pytest.raises(InstructionError):
        READ("Keep away from e7.", 10, 10)


# --- 7. a radio call sign's number beside an avoid counts no cells ----------------------------------------------

@pytest.mark.parametrize(("text", "avoided"), [
    ("Falcon Three to base: keep off column 4.", COL[4]),
    ("Avoid the top row. Osprey Two out.", ROW[9]),
])
def test_a_call_signs_number_is_a_name_not_a_size(text: str, avoided: set[tuple[int, int]]) -> None:
    kinds = READ(text, 10, 10).effective_kinds()
    assert {c for c, k in kinds.items() if k is A} == avoided, text


def test_a_call_sign_said_before_the_avoid_is_read_right_or_refused() -> None:
    """f0011f6 read it; without that rule the rules at 987a2d6 refuse 'Control' as an orphan place (S3): either
    is safe, a reading must avoid row 2 exactly."""
    kinds = _read_or_none("Control, this is Kestrel One. Avoid row 2 and search the rest.")
    assert kinds is None or {c for c, k in kinds.items() if k is A} == ROW[2]


@pytest.mark.parametrize("text", [
    "Heron Four, Tower: stay out of column 7, a crane is up.",
    "Tower to Merlin Six, read back: never enter (3, 3).",
    "Rescue Four-Two, Base: keep off row 3.",
])
def test_a_call_sign_beside_an_avoid_is_refused_again(text: str) -> None:
    """f0011f6's call-sign exemption read these; S3 removed it (V1-3: "Roger. Avoid (3, 3) and Silo Two." and
    "Avoid the tower at (5, 5) and Silo Two." dropped the named place Silo Two), so they are refused again, as at
    a5b226d. Kept as expected refusals (the sign-offs asides reads, "Osprey Two out.", still read)."""
    with pytest.raises(InstructionError):
        READ(text, 10, 10)


@pytest.mark.parametrize("text", [
    "Avoid column 4, Two cells wide.",  # a size said with a capital
    "Avoid the Two columns by the river.",  # a count, no name before it
    "Stay clear of the pylon, Three cells around it.",  # a size after a comma
])
def test_a_capitalised_number_that_may_size_an_avoid_stays_refused(text: str) -> None:
    with pytest.raises(InstructionError):
        READ(text, 10, 10)


# --- 8. an axis-order label, a hyphenated call sign, a count pronoun: no shape beside an avoid -----------------

@pytest.mark.parametrize(("text", "avoided"), [
    ("Avoid column 6. Medic One-Zero out.", COL[6]),
    ("Beehives at 3,3 and 4,4, please keep away from those two.", {(3, 3), (4, 4)}),
    ("The pylons at (1, 1), (8, 8) and (5, 2): keep clear of those three.", {(1, 1), (8, 8), (5, 2)}),
])
def test_words_that_count_no_cells_beside_an_avoid_are_no_shape(text: str, avoided: set[tuple[int, int]]) -> None:
    kinds = READ(text, 10, 10).effective_kinds()
    assert {c for c, k in kinds.items() if k is A} == avoided, text


@pytest.mark.parametrize("text", [
    "Fuel drums at 3/4 (x/y), keep off that cell.",
    "Keep out of 5,5 (x,y), the ground is soft.",
    "Slurry lagoon at (2, 6) (x, y): never fly over it.",
])
def test_an_axis_order_label_beside_an_avoid_is_refused_again(text: str) -> None:
    """6b62b13's label exemption read these; S3 removed it (V1-5: "Keep off 3/4 (x/y) and its neighbours." avoided
    the one cell, its neighbours flown), so they are refused again, as at a5b226d. Kept as expected refusals."""
    with pytest.raises(InstructionError):
        READ(text, 10, 10)


@pytest.mark.parametrize(("text", "swapped"), [
    ("Keep out of 5,6 (y, x).", (6, 5)),
    ("Fuel drums at 3/4 (y/x), keep off that cell.", (4, 3)),
    ("Avoid x, y 3.", (3, 0)),  # no label: maybe both lines x = 3 and y = 3 (found attacking 6b62b13)
])
def test_an_axis_order_the_reader_does_not_assume_is_never_dropped(text: str, swapped: tuple[int, int]) -> None:
    kinds = _read_or_none(text)
    assert kinds is None or kinds[swapped] is A, text


@pytest.mark.parametrize("text", [
    "Beehives at 3,3 and 4,4, please keep away from those two rows.",  # a count of rows: which two?
    "Beehives at 3,3, please keep away from those two.",  # two, but one place said
    "Avoid row 2 and the two next to it.",  # a count that adds places
])
def test_a_count_that_may_name_more_places_stays_refused(text: str) -> None:
    with pytest.raises(InstructionError):
        READ(text, 10, 10)


# --- 9. a task word said as a noun ("my map", "the approach") under an avoid of its place -----------------------

@pytest.mark.parametrize(("text", "avoided"), [
    ("On my map the top-left square is marked as a pond. Don't fly there.", {(x, y) for x in range(5) for y in range(5, 10)}),
    ("The approach along column 3 is watched by the guards - avoid column 3.", COL[3]),
    ("The scan of row 2 found a leak, so row 2 is now off limits.", ROW[2]),
    ("Your search of column 6 can wait; column 6 is off limits today.", COL[6]),
    ("The patrol route along row 7 is busy. Avoid row 7.", ROW[7]),
])
def test_a_task_word_said_as_a_noun_under_an_avoid_leaves_the_avoid(text: str, avoided: set[tuple[int, int]]) -> None:
    kinds = READ(text, 10, 10).effective_kinds()
    assert {c for c, k in kinds.items() if k is A} == avoided, text


@pytest.mark.parametrize("text", [
    "Search row 3 carefully. Never fly over row 3.",  # an order and a prohibition of one place: asked
    "Do a sweep of column 2, and keep off column 2.",  # 'a sweep' is an order
    "Scan column 5, then avoid column 5.",
])
def test_an_order_and_a_prohibition_of_one_place_stay_a_contradiction(text: str) -> None:
    with pytest.raises(InstructionError):
        READ(text, 10, 10)


# --- 10. a place listed after an avoid whose object is a pronoun for a place said before --------------------------

@pytest.mark.parametrize(("text", "avoided"), [
    ("Hornets at (3,3). Keep off that cell and (4,3) next to it.", {(3, 3), (4, 3)}),
    ("Gunman reported at (3,3). Do not enter that cell, nor (4,3) beside it.", {(3, 3), (4, 3)}),
    ("A bull is loose at (6,2). Stay away from it and the gate at (7,2).", {(6, 2), (7, 2)}),
])
def test_a_place_listed_after_an_avoid_of_a_pronoun_is_avoided_too(text: str, avoided: set[tuple[int, int]]) -> None:
    kinds = READ(text, 10, 10).effective_kinds()
    assert {c for c, k in kinds.items() if k is A} == avoided, text


@pytest.mark.parametrize("text", [
    "Walker seen at (5,5). Search that cell and the crane at (6,5).",  # a list after a search: the crane may be a hazard
    "Hornets at (3,3). Keep off that cell. The silo at (4,3) and the barn at (5,3) matter too.",  # another sentence
])
def test_a_place_listed_after_a_search_or_in_another_sentence_stays_refused(text: str) -> None:
    kinds = _read_or_none(text)
    assert kinds is None or all(kinds[c] is A for c in [(6, 5), (4, 3), (5, 3)] if f"{c[0]},{c[1]}" in text), text


@pytest.mark.parametrize(("text", "cell", "size"), [
    ("Avoid (5,5), Radius Two.", (5, 5), 2),  # found attacking f0011f6: a size said like a call sign
    ("Avoid the mast at (5,5). Clearance Two.", (5, 5), 2),
    ("Never fly over (5,5), Setback Two, over.", (5, 5), 2),
    ("Avoid the mast at (4,4), Width One.", (4, 4), 1),
    ("Avoid (5,5), Spread Two, base will confirm.", (5, 5), 2),
    ("Roger. Avoid (5,5), Extended Two.", (5, 5), 2),  # a participle is no name
    ("Tower: avoid (5,5), Widening Two.", (5, 5), 2),
    ("Copy. Avoid (5,5), Offsets Two.", (5, 5), 2),  # a plural size noun
])
def test_a_size_said_like_a_call_sign_is_never_dropped(text: str, cell: tuple[int, int], size: int) -> None:
    kinds = _read_or_none(text)
    assert kinds is None or {kinds[c] for c in _around(*cell, size)} == {A}, text
