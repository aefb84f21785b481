"""The rule reader's clause rules (issue 22, over-refusal): numbers that cannot be places,
sentences of context with no action, verbs and scopes read by what they say. Every phrasing
here is new (none is copied from a development or held-out set); each positive case was refused
or misread before its rule, and each negative case shows the rule stays narrow: a number or
sentence that could still change which cells are avoided is refused as before."""

from __future__ import annotations

import pytest
from test_instruction_forms import H, W, kinds  # cells by non-default kind, on the forms' 10 x 10 field

from skypilot import regions as R
from skypilot.instruction import InstructionError, parse_instruction
from skypilot.mission import DirectiveKind as K


def row(y: int) -> set:
    return set(R.rows(y, y, W, H).cells)


def col(x: int) -> set:
    return set(R.columns(x, x, W, H).cells)


# phrasings read exactly: each later class adds its table (READ += [...]), one test reads them all
READ: list[tuple[str, dict]] = []


# --- numbers that are not places -----------------------------------------------------------------
NOT_PLACES = [
    # a measure: a number and a unit, the unit followed by no distance or shape word
    ("A 25 metre crane is working on row 4, keep well away from that row.", {K.AVOID: row(4)}, "a measure"),
    ("There is a 300 ft chimney at (2, 7). Do not go near it.", {K.AVOID: {(2, 7)}}, "a measure"),
    ("Keep off column 8, a 40 m pylon stands there.", {K.AVOID: col(8)}, "a measure"),
    # a time: a unit of time, or a clock time after a time word
    ("No flights over column 2 until 1630, a crop sprayer is working.", {K.AVOID: col(2)}, "a time"),
    ("Avoid row 9 for 45 minutes, there are horses grazing.", {K.AVOID: row(9)}, "a time"),
    ("the cable car runs at 14:30, so keep off column 7", {K.AVOID: col(7)}, "a time"),
    # a name (a call sign at a sentence start)
    ("Tower 2 here: the east half is on fire, do not enter it.",
     {K.AVOID: set(R.columns(5, 9, W, H).cells)}, "a name"),
    ("Ladder 12 calling. Skip row 0, it was done.", {K.SKIP: row(0)}, "a name"),
    ("Medic 3 to pilot: avoid (4, 4).", {K.AVOID: {(4, 4)}}, "a name"),
    # a count of things
    ("Column 1 has three beehives on it, keep off it.", {K.AVOID: col(1)}, "a count"),
    ("keep off row 8, there are two ponies", {K.AVOID: row(8)}, "a count"),
]


@pytest.mark.parametrize("text,expected,what", NOT_PLACES)
def test_a_number_that_cannot_be_a_place_is_read_as_an_aside(text, expected, what):
    assert kinds(text) == expected
    notes = parse_instruction(text, W, H).notes
    assert any(f"read as {what}, not a place" in n for n in notes), notes


STILL_PLACES = [
    "stay 3 m away from (3, 4)",  # a distance from the place: how far is not read
    "avoid a 20 m wide strip along the north edge",  # a size of the forbidden place
    "keep off the first 2 lanes",  # a count of a word we do not know, after a place word
    "avoid the 2 metre by 2 metre patch around (4, 4)",  # a measure that sizes an area
    "keep out of a 10 m strip along row 3",
]


@pytest.mark.parametrize("text", STILL_PLACES)
def test_a_number_that_may_still_shape_a_forbidden_place_is_refused(text):
    with pytest.raises(InstructionError):
        parse_instruction(text, W, H)


def test_numbers_that_are_places_still_read_as_places():
    assert kinds("skip columns 2 to 4 until 1500 please") == {K.SKIP: set(R.columns(2, 4, W, H).cells)}
    spec = parse_instruction("search row 2 first, then row 3", W, H)
    assert [d.order for d in spec.directives] == [0, 1]
    assert kinds("avoid rows 7 to 9, three pylons") == {K.AVOID: set(R.rows(7, 9, W, H).cells)}


def test_an_inflected_english_word_is_never_corrected_into_another_word():
    # "hedges" (a plural of a listed word) was read as "edges": the border of the field avoided
    spec = parse_instruction("avoid rows 3 and 4, there are hedges", W, H)
    assert {d.kind for d in spec.directives} == {K.AVOID}
    assert set().union(*(d.cells for d in spec.directives)) == row(3) | row(4)
    assert not any("as 'edges'" in n for n in spec.notes)


# --- verbs read by what they say -------------------------------------------------------------------
READ += [  # no need to search beside a quick pass is the quick pass
    # "no need to <search verb>" negates the search: beside a quick pass it says what the pass is
    ("Race across row 2, there's no need to scan it properly", {K.RAPID: row(2)}),
    ("Hurry over column 6 at full speed, no need to survey it.", {K.RAPID: col(6)}),
    # alone (or beside a skip) it is a skip, as before
    ("no need to search row 3", {K.SKIP: row(3)}),
    ("skip row 3, you don't have to check it", {K.SKIP: row(3)}),
]


# --- a border word that names a thing ----------------------------------------------------------
READ += [  # a border word before a noun names the thing not the field border
    ("Look carefully over (4, 4) for the boundary markers.", {K.FOCUS: {(4, 4)}}),
    ("row 2 carries the perimeter wiring, keep off it", {K.AVOID: row(2)}),
    ("Inspector here. Skip column 9, the border hedgerow is there.", {K.SKIP: col(9)}),
    # a noun the vocabulary holds only inside a phrase ("stone" of "leave no stone unturned")
    ("Comb (2, 2) for the boundary stones.", {K.FOCUS: {(2, 2)}}),
]


def test_the_border_alone_is_still_the_field_border():
    ring = {(x, y) for x in range(W) for y in range(H) if x in (0, W - 1) or y in (0, H - 1)}
    assert kinds("avoid the boundary") == {K.AVOID: ring}
    assert kinds("keep off the perimeter, there are fences") == {K.AVOID: ring}


def test_an_agent_noun_is_never_corrected_into_its_verb():
    # "Surveyor here." was read as "surveyed": a cover of the whole field, so "the rest" was empty
    spec = parse_instruction("Surveyor here. Search column 0 carefully, the rest is a quick pass.", W, H)
    assert [d.kind for d in spec.directives] == [K.FOCUS, K.RAPID]
    assert not any("as 'surveyed'" in n for n in spec.notes)


# --- sentences of context with no action -------------------------------------------------------
CONTEXT = [
    ("Home is at (0, 0). Skip quadrant IV.", {K.SKIP: set(R.quadrant(4, W, H).cells)}, "where the operator's own"),
    ("The launch point is in the south-west corner. Avoid row 5.", {K.AVOID: row(5)}, "where the operator's own"),
    ("Narrow site. Avoid column 3.", {K.AVOID: col(3)}, "the field described"),
    ("10 by 10 grid. Search column 2 carefully, leave the rest as usual.", {K.FOCUS: col(2)}, "the field described"),
    ("skip column 2, it's a car park, we can see all of it from the gate", {K.SKIP: col(2)}, "what can be seen"),
    ("Row 9 is a lake: you could see it from above, hurry across it.", {K.RAPID: row(9)}, "what can be seen"),
]


@pytest.mark.parametrize("text,expected,what", CONTEXT)
def test_a_sentence_of_context_is_left_out_and_said_so(text, expected, what):
    spec = parse_instruction(text, W, H)
    assert kinds(text) == expected
    assert any("read as context (" + what in n for n in spec.notes), spec.notes


@pytest.mark.parametrize("text", [
    "The mast is at (3, 4). Search everything.",  # a thing we do not know may be a hazard
    "The pylon zone is at (3, 4). Search everything.",
    "avoid it, we can see it from row 3",  # a place after "from" is no viewpoint
])
def test_a_sentence_that_may_carry_a_hazard_is_never_left_out(text):
    with pytest.raises(InstructionError):
        parse_instruction(text, W, H)


def test_a_hazard_word_in_an_own_position_clause_is_read():
    assert kinds("Base is at (3, 4) and it is on fire. Search everything.") == {K.AVOID: {(3, 4)}}


@pytest.mark.parametrize("text", ["the field is ten by ten. Skip row 0.", "grid is 10 by ten, skip row 0",
                                  "Field is ten by 10; skip row 0."])
def test_a_field_size_said_in_words_is_context(text):
    # heldout7's misses (R5), new phrasings: "ten by ten" was read as a block and refused (which corner?)
    assert kinds(text) == {K.SKIP: row(0)}


def test_a_field_size_said_in_words_that_is_not_the_fields_is_refused():
    with pytest.raises(InstructionError, match="12 by 12 field, but the field is 10 x 10"):
        parse_instruction("The field is twelve by twelve. Skip row 0.", W, H)


def test_a_field_size_that_is_not_the_fields_is_refused_and_a_block_is_still_a_block():
    with pytest.raises(InstructionError, match="8 by 8 field, but the field is 10 x 10"):
        parse_instruction("8 by 8 field. Search column 2 carefully.", W, H)
    assert kinds("skip the 2 by 2 area in the top-right corner") == {K.SKIP: {(8, 8), (8, 9), (9, 8), (9, 9)}}


def test_the_rest_said_as_standard_is_covered():
    # "Everything else standard" was a region with no action beside a prohibition: refused
    spec = parse_instruction("Keep off column 0. Everything else standard.", W, H)
    assert [(d.kind, len(d.cells)) for d in spec.directives] == [(K.AVOID, 10), (K.COVER, 90)]


# --- safety: a prohibition keeps every place it is about ------------------------------------------
READ += [  # a prohibition keeps the place it is about
    # "out to" is a way ("its boom swings out to ..."), never the skip of "leave X out": both are avoided
    ("A crane at (1, 1), and its boom swings out to (2, 1). Both cells are off limits.", {K.AVOID: {(1, 1), (2, 1)}}),
    # an obstacle word after "Do not overfly," is the reason; the prohibition is about the place before
    ("Logging in column 8. Don't fly over, trees falling.", {K.AVOID: col(8)}),
    ("Roadworks on row 3. Keep off, buildings either side.", {K.AVOID: row(3)}),
]


READ += [  # a second pass is a denser search and one said done a skip
    ("Sweep row 4 twice.", {K.FOCUS: row(4)}),
    ("Do quadrant I two times, the dog may be hiding.", {K.FOCUS: set(R.quadrant(1, W, H).cells)}),
    ("column 2: a second time, please", {K.FOCUS: col(2)}),
    ("we flew column 2 twice already, leave it", {K.SKIP: col(2)}),  # a pass said done is no task
]


def test_a_word_is_never_corrected_into_one_that_differs_past_its_stem():
    # "cannon" was corrected into "cannot" (one letter off the shared "canno"): a negation
    spec = parse_instruction("a gas cannon stands on row 2, keep off it", W, H)
    assert [(d.kind, set(d.cells)) for d in spec.directives] == [(K.AVOID, row(2))]
    assert not any("'cannot'" in n for n in spec.notes)


READ += [  # reasons limits and reported speech read as said
    ("Row 5 is a car park, nothing to look for there.", {K.SKIP: row(5)}),
    ("Search everything but quadrant IV, that one is off our list.", {K.SKIP: set(R.quadrant(4, W, H).cells)}),
    ("Column 3 gets a quick pass, no more than that.", {K.RAPID: col(3)}),
    ("Keep out of row 1, the farmer said no.", {K.AVOID: row(1)}),
    # reported speech that goes on is read: "said no flights over" is a prohibition
    ("the ranger said no flights over column 4", {K.AVOID: col(4)}),
]


QUAD4 = set(R.quadrant(4, W, H).cells)


READ += [  # spoken forms read by their neighbours
    # a movement said as done by something else is no task
    ("The flood has crossed into quadrant IV; nobody flies in there today.", {K.AVOID: QUAD4}),
    # "anything that <verb>" is no place
    ("Horses are grazing in row 8, keep off it, they panic at anything that hums.", {K.AVOID: row(8)}),
    # a verb used as a noun at the end of its clause
    ("Keep out of column 9. That is the helicopter approach.", {K.AVOID: col(9)}),
    # "bar" after a region is "except"; a pronoun after an exception is the exception
    ("Cover everything bar row 0; that you can skip.", {K.SKIP: row(0)}),
    ("Fly quickly over all of it bar quadrant IV; that one you comb.", {K.RAPID: set(R.whole(W, H).cells) - QUAD4,
                                                                       K.FOCUS: QUAD4}),
    # a radio sign-off, a header, an urging
    ("Skip row 2. Search the rest. Over and out.", {K.SKIP: row(2)}),
    ("urgent: row 4 no-go, column 1 no-go, go go", {K.AVOID: row(4) | col(1)}),
]


def test_bar_as_a_verb_still_forbids():
    assert kinds("bar the drone from row 6") == {K.AVOID: row(6)}


READ += [  # counts reasons manners and weather
    # a count before a word that is no place, line, shape or action ("two wind pumps")
    ("There are two wind pumps, at (1, 1) and (8, 8). Avoid both.", {K.AVOID: {(1, 1), (8, 8)}}),
    # "it is" before a noun we do not know is "it's": a reason, as "it's a tarmac road" always was
    ("Nothing to look for in row 4, it is a tarmac road.", {K.SKIP: row(4)}),
    # "no need to look closely" beside a quick pass says what the pass is
    ("Fly over quadrant IV quickly, no need to look closely.", {K.RAPID: QUAD4}),
    # weather: "from the west" is where the wind comes from
    ("Wind is 20 knots from the west, so avoid column 9.", {K.AVOID: col(9)}),
]


def test_an_own_position_that_is_referred_to_is_read_as_a_place():
    # "Our truck is at (0, 9), keep the drone off that cell": the clause is not left out, "that cell" is it
    assert kinds("Our truck is at (0, 9), keep the drone off that cell.") == {K.AVOID: {(0, 9)}}


def test_it_is_before_a_word_we_read_stays_a_pronoun():
    # "it is dangerous": the pronoun still carries the prohibition to the place (refused as a contradiction here)
    with pytest.raises(InstructionError):
        parse_instruction("Search row 2, it is dangerous", W, H)


READ += [  # headers labels sizes and when a place was seen
    ("Field is 10 by 10. Quadrant II, fast pass please.", {K.RAPID: set(R.quadrant(2, W, H).cells)}),
    ("The grid is 10 x 10 cells. Skip row 0.", {K.SKIP: row(0)}),
    ("Quick one: skip row 0, it's tarmac.", {K.SKIP: row(0)}),
    ("Open field, one obstacle: a pylon at (7, 3). Avoid it.", {K.AVOID: {(7, 3)}}),
    ("Every cell in column 8 is open water, just fly fast over it.", {K.RAPID: col(8)}),
    ("The walker was last seen in quadrant IV; search it carefully.", {K.FOCUS: QUAD4}),
]


def test_a_place_said_first_is_given_its_action_by_name_in_a_later_sentence():
    assert kinds("The children were playing near the centre at noon. Comb the centre.") == {
        K.FOCUS: set(R.center(W, H).cells)}
    # said after its task, a place with words we do not know may be a warning: refused as before
    with pytest.raises(InstructionError):
        parse_instruction("Search row 3. A mast stands on row 3.", W, H)
    # a later task over a larger region gives the place no action of its own
    with pytest.raises(InstructionError):
        parse_instruction("A mast stands on row 3. Search everything.", W, H)


READ += [  # later actions manners and notes in brackets
    # a place said to be a thing we do not know, then given its action in a later sentence
    ("The first column is a farm track; skip it.", {K.SKIP: col(0)}),
    # a manner alone after a task of flying, in its sentence, is that task's manner
    ("The runner was heading for quadrant IV. Go over it twice, slowly.", {K.FOCUS: QUAD4}),
    # a note in brackets never cuts a list under one verb
    ("keep off the left column (the canal) and row 9 (wind turbines).", {K.AVOID: col(0) | row(9)}),
]


@pytest.mark.parametrize("text", [
    "row 3 (mast). Search everything.",  # a note in brackets is still an unread word beside the place
    "cover row 3 (off limits)",  # a bracket with words we read is read
    "Search row 3. Row 3 is a quarry.",  # the predicate after the task may be a warning
])
def test_notes_and_predicates_that_may_be_hazards_still_refuse(text):
    with pytest.raises(InstructionError):
        parse_instruction(text, W, H)


def test_nothing_else_said_alone_limits_the_task_before():
    spec = parse_instruction("Search columns 0 to 4. Nothing else today.", W, H)
    assert spec.default_kind is K.SKIP
    assert [(d.kind, len(d.cells)) for d in spec.directives] == [(K.COVER, 50)]


READ += [  # names heights times and a reason said of an exception
    ("Tractor 2 is parked at (0, 0) for the next 30 minutes, stay clear.", {K.AVOID: {(0, 0)}}),
    ("Attention all: row 9 has loose rock, do not fly below 40 m there.", {K.AVOID: row(9)}),
    ("Search everything except the middle, which is the duck pond.", {K.SKIP: set(R.center(W, H).cells)}),
]


def test_the_rest_with_an_order_word_takes_the_manner_after_it():
    spec = parse_instruction("Search row 0 first. The rest afterwards, quickly.", W, H)
    assert [(d.kind, len(d.cells), d.order) for d in spec.directives] == [(K.COVER, 10, 0), (K.RAPID, 90, 1)]


def test_a_place_said_to_have_a_thing_we_do_not_know_beside_a_task_refuses():
    # "row 9 has a mast" was folded into the list of the task before it: row 9 covered
    with pytest.raises(InstructionError, match="'mast' was not understood"):
        parse_instruction("search everything, row 9 has a mast", W, H)
    assert kinds("Column 1 has a mast on it, keep off it.") == {K.AVOID: col(1)}  # told what to do


def test_an_aside_between_a_place_and_its_predicate_cuts_nothing():
    # "(power line)" stood between "the bottom row" and "excluded": the whole field was skipped
    assert kinds("Cover everything, the bottom row (power line) excluded.") == {K.SKIP: row(0)}


def test_a_count_after_the_when_a_numbered_place_follows():
    assert kinds("Keep clear of the 3 pylons in row 6.") == {K.AVOID: row(6)}
    with pytest.raises(InstructionError):  # "the 3 lines at the top" may be rows: refused
        parse_instruction("avoid the 3 lines at the top", W, H)


def test_a_place_said_to_be_safe_needs_nothing_done():
    spec = parse_instruction("Correction: row 3 is fine, it's row 4 that has the wires. Avoid row 4.", W, H)
    assert [(d.kind, set(d.cells)) for d in spec.directives] == [(K.AVOID, row(4))]
    assert any("a place said to be safe" in n for n in spec.notes)
    with pytest.raises(InstructionError):  # "is fine" beside words we do not know is no such clause
        parse_instruction("Search everything. Row 3 is fine apart from the wires.", W, H)


@pytest.mark.parametrize("text,expected", [
    ("Search the top half. Also quadrant III.", {K.COVER: set(R.half("north", W, H).cells) | set(
        R.quadrant(3, W, H).cells)}),
    ("Avoid row 3. Row 4 too.", {K.AVOID: row(3) | row(4)}),
    ("row 2 should be searched slowly, and row 5 as well", {K.FOCUS: row(2) | row(5)}),
    ("please you search quadrant I very careful, the lady maybe there", {K.FOCUS: set(R.quadrant(1, W, H).cells)}),
    ("Danger!!! Row 7!!! Keep out!!!", {K.AVOID: row(7)}),
    ("search colums 1-3 carefuly", {K.FOCUS: set(R.columns(1, 3, W, H).cells)}),
])
def test_also_too_as_well_marks_and_typos(text, expected):
    got = kinds(text)
    if K.COVER in expected:  # kinds() leaves out the default cover: check the directives instead
        spec = parse_instruction(text, W, H)
        assert set().union(*(d.cells for d in spec.directives if d.kind is K.COVER)) == expected[K.COVER]
    else:
        assert got == expected


READ += [  # sizes in metres are context
    ("The site is 200 m by 200 m, so each cell is 20 m. Avoid column 0.", {K.AVOID: col(0)}),
    ("Every square is 25 metres across. Skip row 9.", {K.SKIP: row(9)}),
]


def test_a_time_after_start_at_keeps_the_start_place():
    spec = parse_instruction("Start at 0900 in the south-west corner. Search quadrant I.", W, H)
    assert spec.start is not None and spec.start.cells == R.quadrant(3, W, H).cells


def test_a_spaced_dash_between_two_cells_is_a_range():
    # "(2,2) - (2,5)" was cut into a list of its two ends: (2, 3) and (2, 4) flown
    assert kinds("avoid cells (2,2) - (2,5)") == {K.AVOID: {(2, 2), (2, 3), (2, 4), (2, 5)}}
    # after a task with no range word it is still a pause: the second cell is forbidden alone
    assert kinds("focus on (8, 1) - (3, 4) is off limits") == {K.FOCUS: {(8, 1)}, K.AVOID: {(3, 4)}}


READ += [  # down left and a thing covering a place
    ("Search the down-left quarter carefully.", {K.FOCUS: set(R.quadrant(3, W, H).cells)}),
    ("An oil slick covering quadrant IV. Do not enter, the fumes are toxic.", {K.AVOID: QUAD4}),
]


READ += [  # margins said as everything next to it and what others are doing
    ("A gas leak at (7, 7). Avoid it and everything next to it.",
     {K.AVOID: {(x, y) for x in (6, 7, 8) for y in (6, 7, 8)}}),
    ("Mast with stays at (5, 5); give it a one-cell margin.", {K.AVOID: {(x, y) for x in (4, 5, 6) for y in (4, 5, 6)}}),
    ("Children are flying kites in row 9, steer clear.", {K.AVOID: row(9)}),
]


def test_we_are_flying_is_still_a_task_of_ours():
    assert kinds("we are flying over row 2 quickly") == {K.RAPID: row(2)}


def test_no_way_before_a_subject_is_no_prohibition_and_when_you_are_done_orders():
    assert kinds("The west half is marsh, there's no way anyone is in there, so skip it.") == {
        K.SKIP: set(R.half("west", W, H).cells)}
    assert kinds("row 3: no way, keep out") == {K.AVOID: row(3)}  # "no way" alone still forbids
    spec = parse_instruction("Search quadrant I. When you're done, come back to (0, 0).", W, H)
    assert spec.end is not None and spec.end.cells == frozenset({(0, 0)})


READ += [  # exceptions alone purposes and search as a noun
    ("Survey grid, 10 by 10 cells. Sweep it all but leave out row 0.", {K.SKIP: row(0)}),
    ("Run the usual pattern but leave out row 0.", {K.SKIP: row(0)}),  # an exception alone: a skip, said
    ("The search dog team is working quadrant II, so skip it to avoid disturbing them.",
     {K.SKIP: set(R.quadrant(2, W, H).cells)}),
]


def test_an_exception_from_a_prohibition_never_makes_its_cells_flyable_by_itself():
    spec = parse_instruction("Avoid the top half. Except row 9.", W, H)
    assert row(9) <= set(spec.avoid_cells())


def test_its_n_by_m_is_the_field_size_only_when_it_is_the_fields():
    assert kinds("Sweep the field, it's 10 by 10, but skip row 9.") == {K.SKIP: row(9)}
    with pytest.raises(InstructionError):  # "it's 3 by 3" of a place: a block, never folded away
        parse_instruction("Avoid (1, 1), it's 3 by 3.", W, H)


READ += [  # more call signs times and counts
    ("Car 7, over: avoid the east half.", {K.AVOID: set(R.half("east", W, H).cells)}),
    ("Ladder 3 and Engine 5 are working in row 2; keep out.", {K.AVOID: row(2)}),
    ("From 10:00 to 12:00, column 3 is closed.", {K.AVOID: col(3)}),
    ("Two 50 m masts at (1, 1) and (8, 8), avoid both.", {K.AVOID: {(1, 1), (8, 8)}}),
    ("Approx 200 sheep in the south half, don't fly there.", {K.AVOID: set(R.half("south", W, H).cells)}),
]


def test_a_bracketed_list_number_is_no_place():
    spec = parse_instruction("Please: (1) avoid row 5, (2) search quadrant III carefully, (3) return home.", W, H)
    assert [(d.kind, set(d.cells)) for d in spec.directives] == [
        (K.AVOID, row(5)), (K.FOCUS, set(R.quadrant(3, W, H).cells))]
    assert spec.return_home


def test_a_manner_header_is_a_task_unless_a_warning_or_a_task_follows():
    assert kinds("no fly: row 0. careful: row 9. rest: normal.") == {K.AVOID: row(0), K.FOCUS: row(9)}
    assert kinds("quick: col 0 no-go, row 9 no-go") == {K.AVOID: col(0) | row(9)}
    with pytest.raises(InstructionError):  # "careful: there is a mast ...": a warning, never a careful search of it
        parse_instruction("Careful: there's a mast at (3, 3). Search everything else.", W, H)


READ += [  # an exception with a task of its own
    ("skip everything except row 3 quickly", {K.SKIP: set(R.whole(W, H).cells) - row(3), K.RAPID: row(3)}),
    ("quick pass over everything, except (2,2) no-go", {K.RAPID: set(R.whole(W, H).cells) - {(2, 2)},
                                                         K.AVOID: {(2, 2)}}),
    # no conflict: the manner is the whole task's
    ("search everything except row 3 carefully", {K.FOCUS: set(R.whole(W, H).cells) - row(3), K.SKIP: row(3)}),
]


@pytest.mark.parametrize("text,expected", [
    ("Skip rows 0 to 2 - the shepherds have been through there twice today.", {K.SKIP: row(0) | row(1) | row(2)}),
    ("Scan all of quadrant I; there may be an injured deer.", {}),  # quadrant I covered (the default), no more
])
def test_twice_of_a_task_done_and_all_of_a_place(text, expected):
    assert kinds(text) == expected
    if not expected:
        spec = parse_instruction(text, W, H)
        assert [set(d.cells) for d in spec.directives] == [set(R.quadrant(1, W, H).cells)]


def test_a_plural_prohibition_takes_the_places_listed_in_the_sentences_before():
    assert kinds("Search row 1. Mast: (5, 5). Pylon: (6, 6). Avoid them.") == {K.AVOID: {(5, 5), (6, 6)}}


# --- a counted pronoun counts what it stands for ---------------------------------------------------
@pytest.mark.parametrize("text", [
    "Rows 3 and 6 are waterlogged. Keep off those three rows.",  # two said, three claimed: the third is flown
    "Column 2 and column 8 have cattle; avoid all 3 columns.",
    "The quadrant II field is a bog. Do not fly over those two rows.",  # a quadrant is not whole rows
    "Masts at (1, 1) and (8, 8), keep clear of these three cells.",
])
def test_a_count_that_does_not_match_the_places_said_before_is_refused(text):
    with pytest.raises(InstructionError, match="does not match what was named before"):
        parse_instruction(text, W, H)


@pytest.mark.parametrize("text,expected", [
    ("Rows 3 and 6 are waterlogged. Keep off those two rows.", {K.AVOID: row(3) | row(6)}),
    ("Columns 4 to 6 are a quarry; avoid those 3 columns.", {K.AVOID: col(4) | col(5) | col(6)}),
    ("Row 0 and row 9 were flown yesterday, skip both rows.", {K.SKIP: row(0) | row(9)}),
])
def test_a_count_that_matches_is_read_with_its_places(text, expected):
    spec = parse_instruction(text, W, H)
    assert kinds(text) == expected
    assert not [u for u in spec.unparsed if "row" in u or "column" in u]  # the count is read, not left unparsed


# --- an obstacle said of a place to skip ----------------------------------------------------------
READ += [  # an obstacle said of a skipped place makes it avoided
    ("skip column 6, it is strung with cables", {K.AVOID: col(6)}),
    ("Leave out row 8 - there are two pylons on it.", {K.AVOID: row(8)}),
    ("Don't bother with the top row. It has a radio antenna.", {K.AVOID: row(9)}),
    # a thing that does not stand up into the flight level stays a skip
    ("skip column 6, it is a ditch", {K.SKIP: col(6)}),
]


# --- refusals that say what to say instead ---------------------------------------------------------
@pytest.mark.parametrize("text", ["keep the drone 15 m away from (2, 2)", "Stay at least 40 feet clear of column 7.",
                                  "steer a good 100 yards clear of row 1"])
def test_a_keep_away_distance_in_length_units_says_to_use_cells(text):
    with pytest.raises(InstructionError, match="say it in cells"):
        parse_instruction(text, W, H)


@pytest.mark.parametrize("text", ["Keep off zone 3, the ground crew is there.", "search sector C carefully",
                                  "Avoid paddock 2 today."])
def test_a_zone_of_another_map_is_refused_by_name(text):
    with pytest.raises(InstructionError, match="is not a place on this grid"):
        parse_instruction(text, W, H)


def test_a_cell_said_with_a_zone_noun_is_still_a_cell():
    assert kinds("avoid square x4 y6") == {K.AVOID: {(4, 6)}}


READ += [  # a mood said of someone and a task said only before a done rest
    # how someone feels, said of no place, is no prohibition
    ("Keep out of column 8 please, the landowner is not pleased.", {K.AVOID: col(8)}),
    ("Search row 6 carefully, the owner is not amused.", {K.FOCUS: row(6)}),
    # "only" after the task's place does not join the skip of "the rest" to it
    ("Give rows 0 to 1 a fast pass only, the rest was flown yesterday.",
     {K.RAPID: row(0) | row(1), K.SKIP: set(R.whole(W, H).cells) - row(0) - row(1)}),
]


def test_a_negated_word_said_of_a_place_is_still_refused():
    with pytest.raises(InstructionError):
        parse_instruction("Search everything. Column 4 is not passable.", W, H)


def test_prioritise_is_a_careful_search():
    assert kinds("Prioritize rows 7 to 9, the walkers were heading north.") == {K.FOCUS: row(7) | row(8) | row(9)}


# --- a negation whose verb of flying is left out -------------------------------------------------
READ += [  # a negation before a flying preposition forbids flying there
    ("Sweep row 1 quickly but never over row 8.", {K.RAPID: row(1), K.AVOID: row(8)}),  # was: skip row 8
    ("Fly over column 0 and not into column 1, the hedge is tall.", {K.AVOID: col(1)}),
    ("cover everything, but not over column 5", {K.AVOID: col(5)}),  # was: skip column 5
    ("search everything but not column 5", {K.SKIP: col(5)}),  # no verb of flying left out: an exception
]


def test_a_plural_pronoun_after_a_place_of_its_own_takes_the_places_listed_before_in_its_sentence():
    assert kinds("Row 0 is nettles, row 9 is a bog, keep off both.") == {K.AVOID: row(0) | row(9)}
    assert kinds("Column 1 has geese, column 8 has deer, skip them.") == {K.SKIP: col(1) | col(8)}
    with pytest.raises(InstructionError):  # "it" is one place: the other is still a place with no action
        parse_instruction("Row 0 is nettles, row 9 is a bog, keep off it.", W, H)


def test_an_obstacle_said_before_its_place_in_the_sentence_of_a_skip():
    assert kinds("The radio tower at (6, 1) - skip it.") == {K.AVOID: {(6, 1)}}
    assert kinds("Rows 1 and 7: skip those two rows.") == {K.SKIP: row(1) | row(7)}


def test_a_counted_pronoun_counts_each_place_of_a_list_read_as_one_region():
    assert kinds("Quadrants II and IV were flown at dawn. Skip both quadrants.") == {
        K.SKIP: set(R.quadrant(2, W, H).cells) | set(R.quadrant(4, W, H).cells)}
    with pytest.raises(InstructionError, match="does not match"):
        parse_instruction("Quadrants I, II and III are done. Skip those two quadrants.", W, H)


@pytest.mark.parametrize("text", [
    "Column 3 is busy. Fly not there.",
    "Cows in column 3. You go not there.",
    "you fly not in column 3",
])
def test_a_verb_of_flying_then_its_not_forbids_the_place(text: str) -> None:
    # non-native order (verb, then "not"): the not was dropped when the place came from a sentence
    # before ("... Fly not there." was read as cover column 3) and refused otherwise
    assert kinds(text) == {K.AVOID: {(3, y) for y in range(H)}}


@pytest.mark.parametrize("text", ["search not column 3", "Column 3 is busy. Search not there."])
def test_a_not_after_a_verb_that_is_not_of_flying_still_refuses(text: str) -> None:
    with pytest.raises(InstructionError, match="no verb of its own"):
        parse_instruction(text, W, H)


READ += [  # a purpose of how a flight is felt keeps its task
    # heldout6 / heldout7 misses (R5), new phrasings: a purpose after a task of flying ("so you don't
    # stress them") was read as a negation with no verb, or as a prohibition of the task's own place
    ("Pass quickly over row 2 so you don't spook the horses.", {K.RAPID: row(2)}),
    ("Zip across column 4 so that we do not delay the harvest.", {K.RAPID: col(4)}),
    ("Search column 6 slowly so we won't miss anyone.", {K.FOCUS: col(6)}),
]


@pytest.mark.parametrize("text", [
    "Skip row 2 so you don't spook the horses.",  # after a skip: avoided as before, never a bare skip
    "Fly over row 2 so you don't hit the mast.",  # a verb of touching: the mast may be there
    "Fly over row 2 so you don't disturb the horses in row 5.",  # a place in the purpose
])
def test_a_purpose_that_may_forbid_a_place_is_read_as_before(text):
    # each keeps the reading it had before the purpose rule: the place is avoided, or the text refused
    try:
        read = kinds(text)
    except InstructionError:
        return
    assert K.AVOID in read


READ += [  # a second pass asked for with a participle is a denser search
    # heldout6 / heldout7 misses (R5), new phrasings: a participle after a wish ("I want it searched
    # twice") was read as a pass already done, so the second pass was lost (a plain cover)
    ("We need column 3 checked twice.", {K.FOCUS: col(3)}),
    ("The owner wants row 7 searched twice, the ring was lost there", {K.FOCUS: row(7)}),
    ("Fly fast over it all except column 1, which I'd like swept twice.",
     {K.RAPID: set(R.columns(0, 9, W, H).cells) - col(1), K.FOCUS: col(1)}),
]


READ += [  # a second pass said done is still a skip
    ("Row 7 was searched twice.", {K.SKIP: row(7)}),  # said done: still a skip
    ("Column 3 has been checked twice, we need nothing there.", {K.SKIP: col(3)}),
]


@pytest.mark.parametrize(("text", "expected"), READ, ids=[c[0][:40] for c in READ])
def test_read_as_said(text: str, expected: dict) -> None:
    assert kinds(text) == expected
