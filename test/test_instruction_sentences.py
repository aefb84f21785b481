"""The rule reader on how sentences are built (issue 22, over-refusal, session 15): list markers
and counts that are no places, actions said in another sentence than their place, phrases a person
reads as one thing, exceptions and wishes wrapped round the action. Every phrasing is new (none
copied from a development or held-out set); each positive case was refused or misread before its
rule, and the guards show each rule stays narrow (a word that may change which cells are avoided
still refuses)."""

from __future__ import annotations

import pytest
from test_instruction_forms import H, W, kinds  # cells by non-default kind, on the forms' 10 x 10 field

from skypilot import regions as R
from skypilot.instruction import InstructionError, parse_instruction
from skypilot.instruction.llm_parser import InstructionReader
from skypilot.mission import DirectiveKind as K


def row(y: int) -> set:
    return set(R.rows(y, y, W, H).cells)


def col(x: int) -> set:
    return set(R.columns(x, x, W, H).cells)


READ: list[tuple[str, dict]] = []  # each class adds its table; one test reads them all

READ += [  # list markers and counts of a list are no places (heldout8 s031, s050: 2 misses)
    ("Couple of things: 1) avoid row 2 2) search quadrant I carefully",
     {K.AVOID: row(2), K.FOCUS: set(R.quadrant(1, W, H).cells)}),
    ("a) stay out of column 0 b) fly fast over row 5", {K.AVOID: col(0), K.RAPID: row(5) - col(0)}),
    ("Number one, no flying over row 7. Number two, rush across column 3.",
     {K.AVOID: row(7), K.RAPID: col(3) - row(7)}),
    ("Three no-fly zones: row 0, column 9 and cell (4, 4).", {K.AVOID: row(0) | col(9) | {(4, 4)}}),
    ("Two areas to avoid: column 1 and row 6.", {K.AVOID: col(1) | row(6)}),
    ("Three rules for today. One, never enter row 9. Two, go quickly over column 2. Three, everything else normal.",
     {K.AVOID: row(9), K.RAPID: col(2) - row(9)}),
]


def test_what_may_be_a_number_of_a_place_is_not_read_as_a_list_marker():
    # "1." after a comma is a cell's second number; "2." with no "1." before it begins no list
    assert kinds("Keep off cells 3,1. Then search row 5.") == {K.AVOID: {(3, 1)}}
    assert kinds("Avoid cell 2,1. Search row 5.") == {K.AVOID: {(2, 1)}}
    assert kinds("Avoid rows 1. 2. Search the rest.") == {K.AVOID: row(1)}  # the "2" is left unread, said so


READ += [  # a "no" said of a place ends its clause: it never negates the clause after it (R3's sweep forms:
    # "row 3 no, rest normal" read as a skip of the rest, row 3 flown)
    ("row 3 no, rest normal", {K.AVOID: row(3)}),
    ("Row 3. Absolutely not, rest normal.", {K.AVOID: row(3)}),
    ("1) search quadrant IV carefully, 2) (3, 4) no, 3) cover the rest.",
     {K.FOCUS: set(R.quadrant(4, W, H).cells), K.AVOID: {(3, 4)}}),  # "4)" of the cell was a list marker
]


def test_a_number_that_ends_a_range_is_never_the_next_list_marker():
    # ff4fadd read "3." as the third marker after "1)", "2)": columns 2 and 3 were flown (R3's sweep found it)
    text = ("1) search quadrant IV carefully, 2) there are power lines over columns 1 through 3. Stay clear of them, "
            "3) cover the rest.")
    assert kinds(text)[K.AVOID] == col(1) | col(2) | col(3)


@pytest.mark.parametrize("text", [
    "Two by two block in the top corner: keep out.",  # the count sizes the place
    "Two rows: keep out.",  # a count of lines is never guessed
    "Three squares: keep clear.",  # a count with no list after its colon
])
def test_a_count_that_may_be_the_place_is_not_read_as_a_list_count(text):
    with pytest.raises(InstructionError):
        kinds(text)


READ += [  # the action in a sentence or clause of its own, or said with no verb (heldout6 q006, heldout8 s045,
    # s078, s123, s129, s149: 6 misses)
    ("Columns 0 to 1 are a lake. Skip.", {K.SKIP: col(0) | col(1)}),
    ("Row 9: power cables. Absolutely not.", {K.AVOID: row(9)}),
    ("Cell (4, 4), the chimney. Never.", {K.AVOID: {(4, 4)}}),
    ("Quadrant IV. Quick pass.", {K.RAPID: set(R.quadrant(4, W, H).cells)}),  # was a quick pass of the whole field
    ("Column 6 is a quarry. Not there.", {K.AVOID: col(6)}),
    ("column 9 no. rest yes.", {K.AVOID: col(9)}),
    ("Column 2: no. Column 5: yes, carefully.", {K.AVOID: col(2), K.FOCUS: col(5)}),  # column 2 was left unread
    ("Quadrant II. Search carefully. Avoid row 0.", {K.FOCUS: set(R.quadrant(2, W, H).cells) - row(0), K.AVOID: row(0)}),
    # a negative subject and a verb of flying in the third person
    ("Column 4 flooded, nobody goes in.", {K.AVOID: col(4)}),
    ("The top half is the airfield. Nothing flies over that.", {K.AVOID: set(R.half("north", W, H).cells)}),
    ("Row 2 is the rifle range: no one enters it.", {K.AVOID: row(2)}),
    ("Columns 7 to 9: asbestos roofs, nobody goes in, drone included.", {K.AVOID: col(7) | col(8) | col(9)}),
]


def test_an_action_alone_takes_the_place_of_the_sentence_before_only_when_it_names_one():
    with pytest.raises(InstructionError, match="skip what"):
        kinds("Row 3 is wet, column 4 is dry. Skip.")  # two places said before: which is skipped is not guessed
    assert kinds("NO. Not quadrant 1. Avoid it.") == {K.AVOID: set(R.quadrant(1, W, H).cells)}  # a no with no place before
    assert kinds("No. Search row 3.") == {}  # a no with no place before it forbids nothing new
    assert kinds("Search row 3, not row 4.") == {K.SKIP: row(4)}  # a negation before its place: as before


def test_a_third_person_verb_of_flying_without_a_negative_subject_still_describes():
    with pytest.raises(InstructionError, match="no action"):
        kinds("A power line crosses row 3. Search the field.")  # a thing that crosses a place: no task


READ += [  # phrases a person reads as one thing, not a contradiction (heldout8 s007, s101: 2 misses)
    # the rest with its own manner after a comma is its own task ("skip row 9, the rest normally" skipped it all)
    ("no-fly rows 0 to 1, rest normal", {K.AVOID: row(0) | row(1)}),
    ("skip row 9, the rest normally", {K.SKIP: row(9)}),
    ("No go in columns 8 to 9, rest fast.", {K.AVOID: col(8) | col(9), K.RAPID: set(R.columns(0, 7, W, H).cells)}),
    ("Eagle 2 roger, skip column 4, rest normal.", {K.SKIP: col(4)}),  # "roger" after a call sign
    # dictation without punctuation: each place takes the actions said right after it
    ("column zero to two skip column three to five search carefully",
     {K.SKIP: set(R.columns(0, 2, W, H).cells), K.FOCUS: set(R.columns(3, 5, W, H).cells)}),
    ("row 1 avoid row 2 fly fast", {K.AVOID: row(1), K.RAPID: row(2)}),
    ("rows 0 to 2 skip rows 3 to 5 search carefully rest normal",  # a run of three: was rows 0-2 unread, rest focused
     {K.SKIP: set(R.rows(0, 2, W, H).cells), K.FOCUS: set(R.rows(3, 5, W, H).cells)}),
    ("column 0 avoid column 1 fly fast column 2 search carefully", {K.AVOID: col(0), K.RAPID: col(1), K.FOCUS: col(2)}),
    ("quadrant one search carefully quadrant two skip",
     {K.FOCUS: set(R.quadrant(1, W, H).cells), K.SKIP: set(R.quadrant(2, W, H).cells)}),
    # someone else has it covered: not ours to search
    ("Skip row 5; the ground team has it covered.", {K.SKIP: row(5)}),
    ("Quadrant II: the boat crews have it covered.", {K.SKIP: set(R.quadrant(2, W, H).cells)}),  # was a cover
    ("Search row 3, the dog team has row 4 covered.", {K.SKIP: row(4)}),  # row 4 was searched
]


def test_covered_without_someone_having_it_and_dictation_with_a_negation_read_as_before():
    assert kinds("Make sure row 7 is covered.") == {}  # covered, as asked: a search
    with pytest.raises(InstructionError, match="no action"):  # a negation in the run: not split, refused as before
        InstructionReader("rules")("row 1 do not enter row 2 fly fast", W, H)  # (the node's path, with its guard)


READ += [  # hazards with an exception, "otherwise", others' whereabouts (heldout7 r101, heldout8 s132, s143: 3 misses)
    ("Keep out of the north half except column 0, which is the access track.",
     {K.AVOID: set(R.half("north", W, H).cells) - col(0)}),
    ("Avoid row 0 except cell (0, 0), which is our landing spot.", {K.AVOID: row(0) - {(0, 0)}}),
    ("Avoid the east half except for column 9, which the owner has cleared for us to search.",
     {K.AVOID: set(R.half("east", W, H).cells) - col(9)}),  # column 9 was skipped ("cleared" read as done)
    ("Skip quadrant II. Otherwise fly fast.",
     {K.SKIP: set(R.quadrant(2, W, H).cells), K.RAPID: set(R.whole(W, H).cells) - set(R.quadrant(2, W, H).cells)}),
    ("Avoid column 0, otherwise normal coverage.", {K.AVOID: col(0)}),
    ("Skip row 4, otherwise a quick pass.", {K.SKIP: row(4), K.RAPID: set(R.whole(W, H).cells) - row(4)}),
    ("The cows will be in quadrant II this afternoon, keep away from them.", {K.AVOID: set(R.quadrant(2, W, H).cells)}),
    ("Right, so, avoid column 0 and search the rest.", {K.AVOID: col(0)}),  # "Right" was a side beside the avoid
]

READ += [  # wishes and scope said round the action (heldout6 q036, q051, q113; heldout7 r057; heldout8 s096, s098: 6)
    ("The client wants photos of quadrant I, slow and thorough. Nothing else required.",
     {K.FOCUS: set(R.quadrant(1, W, H).cells), K.SKIP: set(R.whole(W, H).cells) - set(R.quadrant(1, W, H).cells)}),
    ("Search quadrant II. Other places no need.",
     {K.SKIP: set(R.whole(W, H).cells) - set(R.quadrant(2, W, H).cells)}),
    ("Search row 2. Nothing else is needed.", {K.SKIP: set(R.whole(W, H).cells) - row(2)}),
    ("The ring fell in column 4, have a proper look there please.", {K.FOCUS: col(4)}),
    ("Quadrant III is the marsh, that's where he'll be, so look there properly.",
     {K.FOCUS: set(R.quadrant(3, W, H).cells)}),
    ("Look harder at the centre.", {K.FOCUS: set(R.center(W, H).cells)}),
]


def test_an_exception_with_an_obstacle_and_otherwise_before_a_subject_read_as_before():
    with pytest.raises(InstructionError, match="no action"):  # an obstacle said of the exception: refused
        InstructionReader("rules")("Avoid the north half except column 0, which has power lines.", W, H)
    spec = parse_instruction("Avoid row 3, otherwise you will hit the mast.", W, H)  # a consequence, no rest
    assert [(d.kind, len(d.cells)) for d in spec.directives] == [(K.AVOID, 10)] and "otherwise" in spec.unparsed


def test_we_will_be_and_go_ahead_and_read_as_before():
    assert kinds("You will be in quadrant I first, search it carefully.") == {K.FOCUS: set(R.quadrant(1, W, H).cells)}
    with pytest.raises(InstructionError):
        kinds("Go ahead and avoid row 3.")  # never a search as usual beside the avoid (refused as before)
    assert kinds("Search row 3 properly.") == {}  # "properly" alone is still no careful search


READ += [  # leave to fly, a manner said as a verb, names and emphasis (heldout3 m051, m098; heldout6 q065; heldout7
    # r034, r036, r058, r089, r123: 8 misses)
    ("Column 0 is the neighbour's; he's happy for us to fly over it, we just don't need to search it.",
     {K.SKIP: col(0)}),
    ("Row 3 is done. Feel free to cross it, but don't search it.", {K.SKIP: row(3)}),
    ("Fly rapid over the whole field, but slow down and look closely at row 5 where the pipe is leaking.",
     {K.RAPID: set(R.whole(W, H).cells) - row(5), K.FOCUS: row(5)}),
    ("Search row 3 carefully, then speed up over the rest.",
     {K.FOCUS: row(3), K.RAPID: set(R.whole(W, H).cells) - row(3)}),  # the rest was covered, "speed" unread
    ("The survey team three is in column 0, stay away from it.", {K.AVOID: col(0)}),
    ("We have two teams out. Avoid quadrant I.", {K.AVOID: set(R.quadrant(1, W, H).cells)}),
    ("you must not fly over column 3, no exceptions", {K.AVOID: col(3)}),
    ("We want you search very attentive the cell 7,7 and the cell 8,8, rest of field normal.",
     {K.FOCUS: {(7, 7), (8, 8)}}),  # the two cells were dropped for "the rest" of the same phrase
]


def test_leave_to_fly_after_a_negation_and_out_after_a_place_read_as_before():
    assert kinds("You can't fly over row 3.") == {K.AVOID: row(3)}  # a negation: no leave
    assert kinds("Leave row 3 out.") == {K.SKIP: row(3)}  # "out" after a place is still a skip


READ += [  # a purpose of a later task, a negation said of someone else, the aircraft called a bird (heldout6 q001,
    # heldout7 r092)
    ("Avoid row 0 and fly fast over the rest so we do not delay the crew.",
     {K.AVOID: row(0), K.RAPID: set(R.whole(W, H).cells) - row(0)}),
    ("Search row 3 carefully, she can't walk far.", {K.FOCUS: row(3)}),
    ("we have nets streamed along row 2, keep your bird well clear of them.", {K.AVOID: row(2)}),
]


def test_a_purpose_after_an_avoid_in_its_clause_and_a_negation_with_a_place_read_as_before():
    assert kinds("They won't like it if you fly over row 3.") == {K.AVOID: row(3)}  # a place in its clause
    with pytest.raises(InstructionError):
        kinds("skip row 3 quickly so you don't disturb the cows")  # the purpose of the skip itself: as before


READ += [  # what a thing does, the job's name, a polite request (heldout7 r019, r031, r139: 3 misses)
    ("Crane arm sweeping column 4 today, keep clear of that column.", {K.AVOID: col(4)}),
    ("Tractor sweeping rows 0 to 1 all morning, treat those rows as no-fly.", {K.AVOID: row(0) | row(1)}),
    ("Drainage survey: the mast at (4, 4) is unsafe. Do not overfly that cell.", {K.AVOID: {(4, 4)}}),
    ("Would you mind terribly flying quickly across rows 0 and 1?", {K.RAPID: row(0) | row(1)}),
]


def test_a_verb_in_ing_that_opens_its_sentence_and_a_polite_not_read_as_before():
    assert kinds("Would you mind not flying over row 3?") == {K.AVOID: row(3)}
    spec = parse_instruction("Searching row 3 now, then column 2.", W, H)  # no thing before it: our task
    assert [(d.kind, len(d.cells)) for d in spec.directives] == [(K.COVER, 10), (K.COVER, 10)]


READ += [  # an obstacle is of its own sentence's place, nobody walks there, the rest after the verb's object
    # (heldout7 r129, heldout8 s012, s014: 3 misses)
    ("You don't need to search the east half. Watch out for the weather mast at 2,7 - never overfly it.",
     {K.SKIP: set(R.half("east", W, H).cells), K.AVOID: {(2, 7)}}),  # the mast made the east half avoided
    ("Skip column 1. A mast stands at (5, 5), avoid it.", {K.SKIP: col(1), K.AVOID: {(5, 5)}}),
    ("Skip quadrant II, no one lives there.", {K.SKIP: set(R.quadrant(2, W, H).cells)}),  # was avoided
    ("the shed is at (3, 3) keep away from the shed the rest fly fast",
     {K.AVOID: {(3, 3)}, K.RAPID: set(R.whole(W, H).cells) - {(3, 3)}}),
]


def test_an_obstacle_with_no_place_in_its_sentence_is_still_of_the_place_before():
    assert kinds("Skip row 3. There are wires.") == {K.AVOID: row(3)}
    assert kinds("Nobody walks in row 3, avoid it.") == {K.AVOID: row(3)}  # a place after it: read as before


READ += [  # heldout9 (development data from 14:23): call signs of every shape, a prohibition never made by a
    # new first letter, set phrases (t067, t070, t086, t098, t101, t116, t117 and others: 7 + 5 with other fixes)
    ("Lineman Three to drone, keep off row 4.", {K.AVOID: row(4)}),
    ("Harbour Delta One, avoid quadrant II, over.", {K.AVOID: set(R.quadrant(2, W, H).cells)}),
    ("the ranger hut is at (2, 2), search it carefully.", {K.FOCUS: {(2, 2)}}),  # "ranger" was "danger"
    ("Row 6 gets a double sweep.", {K.FOCUS: row(6)}),  # was a cover
    ("Column 3 was walked by the search party, search the rest.", {K.SKIP: col(3)}),
    ("Quadrant IV needs no more than a quick pass.", {K.RAPID: set(R.quadrant(4, W, H).cells)}),
    ("Column 0 is open grass, we saw nobody there, skip it.", {K.SKIP: col(0)}),  # was a cover
    ("quick quick, search row 4 carefully", {K.FOCUS: row(4)}),
    ("Row 8 is the beach, we watched it from the tower, skip it.", {K.SKIP: row(8)}),  # the tower made it avoided
    ("Avoid column 2, don't let the walkers see you.", {K.AVOID: col(2)}),
]


def test_a_number_after_number_and_a_typo_of_a_prohibition_read_as_before():
    assert kinds("row number 4 needs a quick pass") == {K.RAPID: row(4)}  # "number 4" is no call sign
    assert kinds("avodi row 3") == {K.AVOID: row(3)}  # a typo keeping its first letter is still corrected


READ += [  # heldout9, second pass: measures of electricity, a counted pronoun with no noun, a pronoun that closes
    # its task in dictation, a verb word inside a noun (t004, t011, t020, t042, t076: 5 misses)
    ("Along the northern edge, the top row, there's an 11 kV line. Never fly there.", {K.AVOID: row(9)}),
    ("Search the top half twice, but cells (5,8) and (6,8) hold the mast and its anchors, keep off those two.",
     {K.FOCUS: set(R.half("north", W, H).cells) - {(5, 8), (6, 8)}, K.AVOID: {(5, 8), (6, 8)}}),
    ("gate crew to drone column 0 and column 9 are the gate lines keep off both search row 5 carefully",
     {K.AVOID: col(0) | col(9), K.FOCUS: row(5) - col(0) - col(9)}),
    ("There's a moored survey vessel at cell (6, 3). Keep the drone off that cell.", {K.AVOID: {(6, 3)}}),
    ("the walkers cross row 2 often, avoid it", {K.AVOID: row(2)}),
]


def test_a_counted_pronoun_that_does_not_match_and_a_verb_after_a_known_word_read_as_before():
    with pytest.raises(InstructionError, match="does not match"):
        kinds("Rows 2 and 5 are wet, keep off those three.")
    assert kinds("Search boats at (1, 1) and (2, 2) carefully.") == {K.FOCUS: {(1, 1), (2, 2)}}  # a verb at its start


READ += [  # heldout9, third pass: the field's size with "only", done said of what follows, a thing that fell
    # (t097, t103, t128: 3 misses)
    ("Small plot, just 10 by 10. Search row 3 carefully.", {K.FOCUS: row(3)}),
    ("Only column 2, the ground team have done the rest.", {K.SKIP: set(R.whole(W, H).cells) - col(2)}),
    ("Search quadrant II carefully, the phone dropped somewhere in there.", {K.FOCUS: set(R.quadrant(2, W, H).cells)}),
    ("We don't want the drone over row 3.", {K.AVOID: row(3)}),  # heldout9 t038: a negation, a wish, then "over"
    ("The boat is at (4, 4), the crew can't get to it, search it carefully.", {K.FOCUS: {(4, 4)}}),  # t105's form
]


def test_people_who_cannot_reach_a_place_and_the_drone_that_cannot_read_as_before():
    assert kinds("the cows can't see it if you fly over row 3") == {K.AVOID: row(3)}  # a place in the clause
    assert kinds("the drone can't reach row 9, skip it") == {K.AVOID: row(9)}  # the drone is ours: as before


def test_only_a_size_that_is_not_the_fields_and_drop_as_a_verb_read_as_before():
    with pytest.raises(InstructionError, match="which corner"):
        kinds("Search only 3 by 3 carefully.")  # not the field's size: a block, whose corner is not said
    assert kinds("Drop row 3 from the plan.") == {K.SKIP: row(3)}


READ += [  # manner said as a prepositional noun phrase with words of degree (clause_manner; R4 batch 1: 15/18 at
    # first try, the one true miss this class: "with attention ," was a header and lost its manner)
    ("please you search the north half with attention, the south half is not needed",
     {K.FOCUS: set(R.half("north", W, H).cells), K.SKIP: set(R.half("south", W, H).cells)}),
    ("check column 2 with full attention, then column 5 quick", {K.FOCUS: col(2), K.RAPID: col(5)}),
    ("search row 3 with much attention and row 5 with less attention", {K.FOCUS: row(3), K.RAPID: row(5)}),
    ("sweep row 2 at a brisk pace, row 6 at a slow pace", {K.RAPID: row(2), K.FOCUS: row(6)}),
    ("fly rows 0 to 2 with haste, the rest with real care",
     {K.RAPID: row(0) | row(1) | row(2), K.FOCUS: set(R.whole(W, H).cells) - row(0) - row(1) - row(2)}),
    ("go over quadrant I at a crawl, rest at normal pace", {K.FOCUS: set(R.quadrant(1, W, H).cells)}),
    ("Search column 3 with undivided attention. Skip column 4.", {K.FOCUS: col(3), K.SKIP: col(4)}),
]


def test_caution_and_a_place_after_with_or_at_are_no_manner():
    assert kinds("search row 3 with caution, skip row 4") == {K.SKIP: row(4)}  # a warning, no manner
    assert kinds("search row 3 at a normal pace, skip row 4") == {K.SKIP: row(4)}  # no degree of its own
    assert kinds("Avoid row 2 at all costs.") == {K.AVOID: row(2)}


READ += [  # a direction of travel names no cells (asides._travel_at), and a task said with no place before an
    # imperative avoid / skip with its own place is of the whole field (phrase_group; R4 batch 2: 17/18 at first
    # try, its miss "Begin at column 0 and work east, ..., but stay off row 4" refused on 'east')
    ("search the field from west to east, avoid column 2", {K.AVOID: col(2)}),
    ("start from the west edge and work eastwards, stay off row 4", {K.AVOID: row(4)}),
    ("Search carefully, avoid column 2", {K.FOCUS: set(R.whole(W, H).cells) - col(2), K.AVOID: col(2)}),
    ("Work from north to south, avoid column 2", {K.AVOID: col(2)}),
    ("Search, but keep off row 3", {K.AVOID: row(3)}),
    ("Search quickly and do not fly over row 3", {K.RAPID: set(R.whole(W, H).cells) - row(3), K.AVOID: row(3)}),
    ("Work your way north slowly, no-go column 1", {K.FOCUS: set(R.whole(W, H).cells) - col(1), K.AVOID: col(1)}),
]


def test_a_direction_with_a_place_and_a_task_after_a_negation_read_as_before():
    assert kinds("head north of row 4 and search there") == {}  # "north of" is a place: y > 4 is covered
    with pytest.raises(InstructionError):
        kinds("Don't search, avoid column 2")  # a negated task has no place to take
    with pytest.raises(InstructionError, match="contradiction"):
        kinds("Fly, avoid column 3")  # "fly" alone before an avoid: as before


READ += [  # a warning header after "be" ("Be careful:", "Please be careful:", "be warned:") and a verb of flying
    # after "being" (what others do there now) are no task (R4 batch 3: 15/18 at first try)
    ("Be careful: there are kites being flown over row 5, do not fly there.", {K.AVOID: row(5)}),
    ("Please be careful: there is a mast at (4,4), keep away from it", {K.AVOID: {(4, 4)}}),
    ("Model planes are being flown over quadrant II, keep away from it", {K.AVOID: set(R.quadrant(2, W, H).cells)}),
]


def test_a_careful_header_before_a_place_alone_is_still_a_careful_search():
    assert kinds("Be careful: row 9.") == {K.FOCUS: row(9)}  # no warning after it: the manner, as before


READ += [  # leave to do a task said "(you are) cleared / authorised to <verb>", and "eyes on X" a look at X
    # (R4 batch 4: 14/18 at first try; "cleared to search the whole field" SKIPPED it, a silent misread)
    ("Echo Two, you are cleared to search the whole field, but keep out of column 4, over.", {K.AVOID: col(4)}),
    ("You're cleared to fly the east half quickly", {K.RAPID: set(R.half("east", W, H).cells)}),
    ("Right, we need eyes on column 5, the river bank. Everything else, a quick look is fine.",
     {K.RAPID: set(R.whole(W, H).cells) - col(5)}),
    ("we need eyes on row 3 carefully, keep off row 4", {K.FOCUS: row(3), K.AVOID: row(4)}),
    ("The north half is all yours, skip the south half", {K.SKIP: set(R.half("south", W, H).cells)}),
]


def test_the_rest_is_yours_is_the_usual_search_of_the_rest():
    spec = InstructionReader("rules")("Base to Hawk: negative on row 9, no flying there, the rest is yours.", W, H)
    assert not any("rest" in u for u in spec.unparsed)  # was: 'the rest' named with no action (refused)
    assert kinds("Base to Hawk: negative on row 9, no flying there, the rest is yours.") == {K.AVOID: row(9)}


def test_cleared_alone_is_still_done():
    assert kinds("Column 2 cleared. Search the rest.") == {K.SKIP: col(2)}


READ += [  # R4 batch 5 (10 fresh, after the fixes above: 6/10 at first try): a direction of travel before a
    # preposition keeps its verb; a warning header after ", but be"
    ("Work from west to east over the north half, thoroughly, and keep clear of cell 8,8.",
     {K.FOCUS: set(R.half("north", W, H).cells) - {(8, 8)}, K.AVOID: {(8, 8)}}),
    ("work east along row 4, avoid row 2", {K.AVOID: row(2)}),
    ("quick sweep of the whole field, but be careful: no flying over row 0, the school.",
     {K.RAPID: set(R.whole(W, H).cells) - row(0), K.AVOID: row(0)}),
]


@pytest.mark.parametrize(("text", "expected"), READ, ids=[c[0][:40] for c in READ])
def test_read_as_said(text: str, expected: dict) -> None:
    assert kinds(text) == expected
