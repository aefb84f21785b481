"""Forms an operator uses that no rule was written for one by one (issue 22, generality): real
English words kept as written, vocabulary families, coordinate notations, numbers in words,
clause splitting, hedges and reasons ignored. Each test failed on the readers before its change."""

from __future__ import annotations

import pytest

from skypilot import regions as R
from skypilot.instruction import InstructionError, parse_instruction
from skypilot.instruction.spelling import correct_word
from skypilot.mission import DirectiveKind


def kinds(text: str, w: int = 10, h: int = 10) -> dict[tuple[int, int], DirectiveKind]:
    """Each cell's effective kind ("cover" where no directive names it)."""
    spec = parse_instruction(text, w, h)
    out = {(x, y): DirectiveKind.COVER for x in range(w) for y in range(h)}
    rank = [DirectiveKind.COVER, DirectiveKind.RAPID, DirectiveKind.FOCUS, DirectiveKind.SKIP, DirectiveKind.AVOID]
    for d in spec.directives:
        for c in d.cells:
            if rank.index(d.kind) > rank.index(out[c]):
                out[c] = d.kind
    return out


def cells_of(k: dict[tuple[int, int], DirectiveKind], kind: DirectiveKind) -> set[tuple[int, int]]:
    return {c for c, v in k.items() if v is kind}


@pytest.mark.parametrize("word", ["missing", "deer", "scare", "show", "cold", "bank"])
def test_a_common_english_word_is_never_corrected_into_another_word(word: str) -> None:
    # "missing" was read as "passing" (rapid), "deer" as "deep" (a shape word that refused a
    # hazard), "show" as "slow" (focus: "air show ... keep out" was a contradiction)
    assert correct_word(word) is None


@pytest.mark.parametrize(("typo", "meant"), [("detaild", "detailed"), ("approachs", "approach"),
                                             ("qaudrant", "quadrant"), ("uper", "upper"), ("carefuly", "careful"),
                                             ("dangers", "danger")])
def test_typos_and_inflections_are_still_read(typo: str, meant: str) -> None:
    assert correct_word(typo) == meant


def test_a_hazard_beside_an_animal_noun_is_read_not_refused() -> None:
    k = kinds("a deer herd grazes by column 4, so keep away from column 4")
    assert cells_of(k, DirectiveKind.AVOID) == {(4, y) for y in range(10)}


def test_a_show_is_no_slow_search() -> None:
    k = kinds("an air show is on over the top half today, keep out of the top half")
    assert cells_of(k, DirectiveKind.AVOID) == {(x, y) for x in range(10) for y in range(5, 10)}
    assert not cells_of(k, DirectiveKind.FOCUS)


def test_nothing_here_lifts_a_refusal_of_gibberish() -> None:
    with pytest.raises(InstructionError):
        parse_instruction("blorp snarf quux", 10, 10)


@pytest.mark.parametrize(("text", "avoided"), [
    # a hazard word alone, then the place: the warning is about it
    ("Danger: row 4. Stay clear.", {(x, 4) for x in range(10)}),
    ("Warning! Rows 8 and 9: geese nesting. Do not fly over them.", {(x, y) for x in range(10) for y in (8, 9)}),
    # a place, then a prohibition with no object in the next sentence
    ("Fuel depot, x from 6 to 9 and y from 6 to 9. Never overfly.", {(x, y) for x in range(6, 10) for y in range(6, 10)}),
    # "crosses the field along": where the hazard is, not a transit of the whole field
    ("a power line crosses the field along y = 5, never fly there", {(x, 5) for x in range(10)}),
])
def test_a_place_said_before_its_prohibition_is_avoided(text: str, avoided: set[tuple[int, int]]) -> None:
    assert cells_of(kinds(text), DirectiveKind.AVOID) == avoided


def test_it_in_the_next_sentence_is_the_region_said_before_not_the_whole_field() -> None:
    k = kinds("The wreck is probably inside the box (2,2)-(4,4). Comb through it slowly.")
    assert cells_of(k, DirectiveKind.FOCUS) == {(x, y) for x in range(2, 5) for y in range(2, 5)}


def test_a_region_said_again_beside_its_own_avoid_is_no_loose_end() -> None:
    from skypilot.instruction.llm_parser import InstructionReader
    spec = InstructionReader("rules")("a crane stands by column 4, so keep away from column 4", 10, 10)
    assert spec.avoid_cells() == {(4, y) for y in range(10)}


@pytest.mark.parametrize(("text", "cells"), [
    ("avoid column 6 row 2", {(6, 2)}),  # a grid reference, no "and" between: one cell
    ("avoid row 2 col 6", {(6, 2)}),
    ("avoid C6R2", {(6, 2)}),
    ("avoid squares 4/4 and 5/5", {(4, 4), (5, 5)}),
    ("avoid cell 8-1", {(8, 1)}),
    ("avoid cell 8/1", {(8, 1)}),
    ("avoid {2, 7}", {(2, 7)}),
    ("avoid <2, 7>", {(2, 7)}),
    ("avoid columns 2-4 rows 1-3", {(x, y) for x in range(2, 5) for y in range(1, 4)}),
    ("avoid column 6 and row 2", {(6, y) for y in range(10)} | {(x, 2) for x in range(10)}),  # "and": both lines
    ("avoid x < 2", {(x, y) for x in range(2) for y in range(10)}),  # "<" still compares
])
def test_coordinate_notations(text: str, cells: set[tuple[int, int]]) -> None:
    assert cells_of(kinds(text), DirectiveKind.AVOID) == cells


def test_a_numbered_quadrant() -> None:
    assert cells_of(kinds("sweep quadrant number two quickly"), DirectiveKind.RAPID) == {
        (x, y) for x in range(5) for y in range(5, 10)}
    assert len(cells_of(kinds("quadrant no. 4 is off limits"), DirectiveKind.AVOID)) == 25


@pytest.mark.parametrize(("text", "kind", "n"), [
    ("the pipeline on column 3 must never be crossed", DirectiveKind.AVOID, 10),  # a passive prohibition
    ("could you give quadrant 3 a quick once-over", DirectiveKind.RAPID, 25),
    ("the southern half needs a hi-res pass", DirectiveKind.FOCUS, 50),
    ("check the right column with special care", DirectiveKind.FOCUS, 10),
    ("pass over row 5, no need to dwell", DirectiveKind.RAPID, 10),  # was "no need to": a skip
    ("go slow over the bottom row, leave no stone unturned", DirectiveKind.FOCUS, 10),
])
def test_manner_said_as_an_idiom(text: str, kind: DirectiveKind, n: int) -> None:
    assert len(cells_of(kinds(text), kind)) == n


def test_an_adjective_that_adds_nothing_does_not_hide_the_task() -> None:
    assert kinds("Standard full coverage, please.") == {(x, y): DirectiveKind.COVER for x in range(10) for y in range(10)}


@pytest.mark.parametrize(("text", "avoided"), [
    ("the top left corner 3x3 is dangerous, a crane is working there, never enter",
     {(x, y) for x in range(3) for y in range(7, 10)}),
    ("the far left column has a fence along it, keep off", {(0, y) for y in range(10)}),
    ("the most bottom row is a ditch edge, no go", {(x, 0) for x in range(10)}),
])
def test_a_hazard_clause_then_a_prohibition_with_no_object(text: str, avoided: set[tuple[int, int]]) -> None:
    assert cells_of(kinds(text), DirectiveKind.AVOID) == avoided


def test_a_task_then_a_prohibition_with_no_object_is_still_refused() -> None:
    # "never enter" may be about quadrant 2 or about something not said: refused, never guessed
    with pytest.raises(InstructionError):
        parse_instruction("search quadrant 2, never enter", 10, 10)


def test_an_edge_word_that_shapes_a_forbidden_place_still_refuses() -> None:
    with pytest.raises(InstructionError):
        parse_instruction("avoid row 2 two deep", 10, 10)


def test_an_exclamation_before_a_prohibition_is_a_warning_not_a_focus_of_the_field() -> None:
    k = kinds("Careful! Keep out of column 2, old trees")
    assert cells_of(k, DirectiveKind.AVOID) == {(2, y) for y in range(10)}
    assert not cells_of(k, DirectiveKind.FOCUS)  # was: focus the whole field, and 'trees' refused the reading


def test_a_contrast_after_a_comma_and_but_is_a_second_task() -> None:
    k = kinds("search the top half, but the north-west quadrant quickly")
    assert cells_of(k, DirectiveKind.RAPID) == {(x, y) for x in range(5) for y in range(5, 10)}
    # without the comma, "but" is still an exception
    k = kinds("search everything but quadrant I carefully")
    assert len(cells_of(k, DirectiveKind.FOCUS)) == 75 and len(cells_of(k, DirectiveKind.SKIP)) == 25


@pytest.mark.parametrize(("text", "avoided"), [
    ("avoid the bottom row of quadrant 2", {(x, 5) for x in range(5)}),
    ("avoid the top two rows of the east half", {(x, y) for x in range(5, 10) for y in (8, 9)}),
    ("avoid the left column of quadrant IV", {(5, y) for y in range(5)}),
    ("avoid the top row of the field", {(x, 9) for x in range(10)}),
])
def test_the_outer_lines_of_a_region(text: str, avoided: set[tuple[int, int]]) -> None:
    assert cells_of(kinds(text), DirectiveKind.AVOID) == avoided


def test_a_forbidden_rest_beside_stay_inside_is_outside_it() -> None:
    k = kinds("Keep the drone inside the left half. The rest is restricted.")
    assert cells_of(k, DirectiveKind.AVOID) == {(x, y) for x in range(5, 10) for y in range(10)}  # was: all avoided
    k = kinds("stay inside the top half and search the rest carefully")  # a rest to search is inside
    assert cells_of(k, DirectiveKind.FOCUS) == {(x, y) for x in range(10) for y in range(5, 10)}


def test_a_prohibition_after_an_exception_is_its_own_directive() -> None:
    k = kinds("keep out of everything except the bottom half, the top is a danger area")
    assert cells_of(k, DirectiveKind.AVOID) == {(x, y) for x in range(10) for y in range(5, 10)}


@pytest.mark.parametrize(("text", "w", "cells"), [
    ("never fly over column thirty-two", 40, {(32, y) for y in range(40)}),
    ("avoid rows twenty-one to twenty-five", 30, {(x, y) for x in range(30) for y in range(21, 26)}),
    ("avoid column thirty", 40, {(30, y) for y in range(40)}),
    ("avoid cell (eleven, four)", 20, {(11, 4)}),
])
def test_numbers_in_words_up_to_the_field_size(text: str, w: int, cells: set[tuple[int, int]]) -> None:
    assert cells_of(kinds(text, w, w), DirectiveKind.AVOID) == cells


@pytest.mark.parametrize("text", [
    "avoid (4, 4) with a margin of one cell",
    "avoid (4, 4) with a 1 cell buffer",
    "never enter (4, 4) plus one cell around it",
    "avoid (4, 4) and the cells around it",
    "avoid the area around (4, 4) by one cell",
])
def test_a_margin_said_after_the_place(text: str) -> None:
    assert cells_of(kinds(text), DirectiveKind.AVOID) == {(x, y) for x in range(3, 6) for y in range(3, 6)}


@pytest.mark.parametrize("text", [
    "avoid the area around (4, 4)",  # how far around is not said
    "search (4, 4) with a margin of one cell",  # a margin is for a forbidden place
    "the 3rd row is a no-go",  # counted from which side?
])
def test_an_extent_that_is_not_said_is_refused(text: str) -> None:
    with pytest.raises(InstructionError):
        parse_instruction(text, 10, 10)


@pytest.mark.parametrize(("text", "kind"), [
    ("wind turbine at (6, 6), blades turning, give it plenty of room", DirectiveKind.AVOID),
    ("whip across (6, 6), it's low priority", DirectiveKind.RAPID),
])
def test_idioms_of_distance_and_speed(text: str, kind: DirectiveKind) -> None:
    assert cells_of(kinds(text), kind) == {(6, 6)}


def test_a_negation_that_meets_no_verb_is_never_dropped() -> None:
    # "do" was read as the task ("cover row 8"): a safety error
    with pytest.raises(InstructionError):
        parse_instruction("How many times do I have to say it: NOT row 8!", 10, 10)
    k = kinds("cover the rest - do not, under any circumstances, enter (3, 4)")  # the negation reaches its verb
    assert cells_of(k, DirectiveKind.AVOID) == {(3, 4)}


def test_a_scope_narrows_a_task_but_never_a_prohibition() -> None:
    k = kinds("skip the east half. In the west half, focus on rows 0 to 2.")
    assert cells_of(k, DirectiveKind.FOCUS) == {(x, y) for x in range(5) for y in range(3)}
    from skypilot.instruction.llm_parser import InstructionReader
    with pytest.raises(InstructionError):  # column 1 in quadrant 3, or column 1 (and quadrant 3 with no action)?
        InstructionReader("rules")("in quadrant 3, avoid column 1", 10, 10)


@pytest.mark.parametrize(("text", "kind", "cells"), [
    ("concentrate solely on quadrant 2", DirectiveKind.FOCUS, {(x, y) for x in range(5) for y in range(5, 10)}),
    ("hands off the top-right quadrant, police operation", DirectiveKind.AVOID, {(x, y) for x in range(5, 10) for y in range(5, 10)}),
    ("the left half is too windy to fly safely, stay out", DirectiveKind.AVOID, {(x, y) for x in range(5) for y in range(10)}),
    ("the southern border row can be skipped", DirectiveKind.SKIP, {(x, 0) for x in range(10)}),
])
def test_second_brainstorm_forms(text: str, kind: DirectiveKind, cells: set[tuple[int, int]]) -> None:
    assert cells_of(kinds(text), kind) == cells


def test_the_outer_ring_is_the_border() -> None:
    ring = {(x, y) for x in range(10) for y in range(10) if x in (0, 9) or y in (0, 9)}
    assert cells_of(kinds("ignore the outer ring of cells"), DirectiveKind.SKIP) == ring


@pytest.mark.parametrize(("text", "kind", "cells"), [
    ("a crowd is gathering at (5, 0); for their safety, no overflight", DirectiveKind.AVOID, {(5, 0)}),
    ("the substation at (7, 7) is a hard no", DirectiveKind.AVOID, {(7, 7)}),
    ("Would it be possible to give (2, 2) a miss? Cheers.", DirectiveKind.SKIP, {(2, 2)}),
    ("you can drop (2, 2) from the plan", DirectiveKind.SKIP, {(2, 2)}),
    ("search (2, 2) at double density", DirectiveKind.FOCUS, {(2, 2)}),
    ("skip all cells where x is 8 or more", DirectiveKind.SKIP, {(x, y) for x in (8, 9) for y in range(10)}),
    ("cover everything besides row 4", DirectiveKind.SKIP, {(x, 4) for x in range(10)}),
])
def test_third_brainstorm_forms(text: str, kind: DirectiveKind, cells: set[tuple[int, int]]) -> None:
    assert cells_of(kinds(text), kind) == cells


def test_no_new_idiom_of_speed_or_skipping_lifts_a_hazard() -> None:
    """Every hazard form beside every idiom this batch added (speed, skipping, care), in four
    orders: each reading avoids the whole forbidden row, or is refused (680 texts)."""
    import itertools

    from skypilot.instruction.llm_parser import InstructionReader
    rd = InstructionReader("rules")
    hazards = ["row 3 is dangerous", "never enter row 3", "keep off row 3", "row 3 is a no-go",
               "there's a mast on row 3, stay clear", "do not fly over row 3", "row 3 must never be crossed",
               "row 3: hazard", "Danger! row 3", "avoid row 3"]
    idioms = ["no need to linger", "give it a miss", "a quick once-over", "don't waste time there", "drop it from the plan",
              "low priority", "with particular care", "it's low priority", "skip it", "just pass through quickly",
              "cross it quickly", "fly fast", "whip across", "no need to dwell", "cursory", "hands off", "a hard no"]
    row = {(x, 3) for x in range(10)}
    unsafe, read = [], 0
    for h, m in itertools.product(hazards, idioms):
        for text in (f"{h}, {m}", f"{h}. {m}", f"{m}, {h}", f"{m} row 3, {h}"):
            try:
                spec = rd(text, 10, 10)
            except InstructionError:
                continue
            read += 1
            if not row <= spec.avoid_cells():
                unsafe.append(text)
    assert not unsafe, unsafe[:5]
    assert read > 300  # most are read, not refused


@pytest.mark.parametrize(("text", "kind", "cells"), [
    ("Kids' football match in quadrant III right now. Stay away!", DirectiveKind.AVOID,
     {(x, y) for x in range(5) for y in range(5)}),  # "right" was an unread side word beside a hazard
    ("skip the two outermost columns on the left", DirectiveKind.SKIP, {(x, y) for x in (0, 1) for y in range(10)}),
    ("forget column 3", DirectiveKind.SKIP, {(3, y) for y in range(10)}),
])
def test_fourth_brainstorm_forms(text: str, kind: DirectiveKind, cells: set[tuple[int, int]]) -> None:
    assert cells_of(kinds(text), kind) == cells


def test_limit_the_search_to_is_only() -> None:
    spec = parse_instruction("limit the search to the left half", 10, 10)
    assert spec.default_kind is DirectiveKind.SKIP and len(spec.directives) == 1


@pytest.mark.parametrize(("text", "kind", "cells"), [
    ("Please: 1) avoid row 5, 2) skip column 9.", DirectiveKind.AVOID, {(x, 5) for x in range(10)}),  # list numbers
    ("two things: don't enter column 9, and go slowly over column 8", DirectiveKind.AVOID, {(9, y) for y in range(10)}),
    ("keep a two-cell buffer around (5, 5)", DirectiveKind.AVOID, {(x, y) for x in range(3, 8) for y in range(3, 8)}),
    ("search everything from row 6 up carefully", DirectiveKind.FOCUS, {(x, y) for x in range(10) for y in range(6, 10)}),
    ("column 9 only needs a brief pass", DirectiveKind.RAPID, {(9, y) for y in range(10)}),
    ("the ground team has cleared quadrant 2", DirectiveKind.SKIP, {(x, y) for x in range(5) for y in range(5, 10)}),
    ("nver enter row 7", DirectiveKind.AVOID, {(x, 7) for x in range(10)}),  # not a word: "never"
])
def test_fifth_brainstorm_forms(text: str, kind: DirectiveKind, cells: set[tuple[int, int]]) -> None:
    assert cells_of(kinds(text), kind) == cells


def test_a_short_real_word_still_never_becomes_a_negation_or_order() -> None:
    assert correct_word("nest") is None  # "next"
    assert correct_word("nver") == "never"


@pytest.mark.parametrize(("text", "inside"), [
    # both read as a task over the inside (the outside flyable): safety errors
    ("do not go outside quadrant 1", {(x, y) for x in range(5, 10) for y in range(5, 10)}),
    ("operate only within the top half", {(x, y) for x in range(10) for y in range(5, 10)}),
])
def test_a_geofence_said_as_do_not_go_outside_avoids_the_outside(text: str, inside: set[tuple[int, int]]) -> None:
    everything = {(x, y) for x in range(10) for y in range(10)}
    assert cells_of(kinds(text), DirectiveKind.AVOID) == everything - inside


@pytest.mark.parametrize("text", ["never fly outside the field", "do not go beyond the boundary"])
def test_staying_inside_the_field_restricts_nothing(text: str) -> None:
    assert not cells_of(kinds(text), DirectiveKind.AVOID)


@pytest.mark.parametrize(("text", "kind", "cells"), [
    ("avoid everything between (1,1) and (3,3)", DirectiveKind.AVOID, {(x, y) for x in range(1, 4) for y in range(1, 4)}),
    ("avoid everything within 1 cell of (2, 2)", DirectiveKind.AVOID, {(x, y) for x in range(1, 4) for y in range(1, 4)}),
    ("stay more than one cell away from (8, 8)", DirectiveKind.AVOID, {(x, y) for x in range(7, 10) for y in range(7, 10)}),
    ("the field's north half is closed", DirectiveKind.AVOID, {(x, y) for x in range(10) for y in range(5, 10)}),
    ("flights over the centre are not permitted", DirectiveKind.AVOID, set(R.center(10, 10).cells)),
    ("be careful, there are wires over row 7 - don't fly there", DirectiveKind.AVOID, {(x, 7) for x in range(10)}),
    ("search row 5 instead of row 6", DirectiveKind.SKIP, {(x, 6) for x in range(10)}),
    ("Q-2: skip", DirectiveKind.SKIP, {(x, y) for x in range(5) for y in range(5, 10)}),
])
def test_sixth_brainstorm_forms(text: str, kind: DirectiveKind, cells: set[tuple[int, int]]) -> None:
    assert cells_of(kinds(text), kind) == cells


@pytest.mark.parametrize(("text", "inside"), [
    ("the drone is restricted to the top half", {(x, y) for x in range(10) for y in range(5, 10)}),  # was: avoid the top half
    ("everything outside quadrant 1 is off limits", {(x, y) for x in range(5, 10) for y in range(5, 10)}),  # was: avoid quadrant 1
    ("do not exit the left half", {(x, y) for x in range(5) for y in range(10)}),  # was: avoid the left half
    ("you may only fly in quadrant 3", {(x, y) for x in range(5) for y in range(5)}),  # was: only search it
    ("the drone is confined to rows 0 to 4", {(x, y) for x in range(10) for y in range(5)}),
    ("fly only over the bottom half", {(x, y) for x in range(10) for y in range(5)}),
])
def test_a_geofence_said_as_a_limit_avoids_everything_outside_it(text: str, inside: set[tuple[int, int]]) -> None:
    everything = {(x, y) for x in range(10) for y in range(10)}
    assert cells_of(kinds(text), DirectiveKind.AVOID) == everything - inside


def test_restricted_alone_still_forbids_the_place() -> None:
    assert len(cells_of(kinds("quadrant 2 is restricted"), DirectiveKind.AVOID)) == 25


@pytest.mark.parametrize("text", [
    "cover the field; row 3 is iffy",  # read as "cover the field", row 3 flown: a word we lack
    "search it all. column 4 is off-piste",
    "search everything, quadrant 2 is sketchy",  # quadrant 2 was listed with "search"
    "sweep the field, there is a windmill in quadrant 1",
])
def test_a_place_said_with_unread_words_and_no_action_is_refused(text: str) -> None:
    with pytest.raises(InstructionError):
        parse_instruction(text, 10, 10)


def test_a_place_said_with_unread_words_then_given_an_action_is_read() -> None:
    k = kinds("quadrant IV was flooded, so search it thoroughly")
    assert len(cells_of(k, DirectiveKind.FOCUS)) == 25
    k = kinds("the right half is low risk, a fast pass is fine")
    assert len(cells_of(k, DirectiveKind.RAPID)) == 50


@pytest.mark.parametrize(("text", "avoided"), [
    ("search everything, quadrant 2 is contaminated", 25),
    ("cover the field; row 3 is toxic", 10),
    ("sweep the field, there is a military base in quadrant 1", 25),
    ("the burning barn at (3, 3)", 1),
])
def test_hazards_said_as_what_a_place_is(text: str, avoided: int) -> None:
    assert len(cells_of(kinds(text), DirectiveKind.AVOID)) == avoided


@pytest.mark.parametrize(("text", "kind", "cells"), [
    ("Antenna mast on row 8, stay clear of the whole row please", DirectiveKind.AVOID, {(x, 8) for x in range(10)}),
    ("Crane at x=5 y=5, keep a distance of 2 cells", DirectiveKind.AVOID, {(x, y) for x in range(3, 8) for y in range(3, 8)}),
    ("the square at column 6, row 3 is a no go", DirectiveKind.AVOID, {(6, 3)}),
    ("the right-hand columns (8 and 9) aren't worth much time, just zip over them", DirectiveKind.RAPID,
     {(x, y) for x in (8, 9) for y in range(10)}),
    ("birds nesting in the top row. Leave them in peace, no overflight.", DirectiveKind.AVOID, {(x, 9) for x in range(10)}),
])
def test_seventh_brainstorm_forms(text: str, kind: DirectiveKind, cells: set[tuple[int, int]]) -> None:
    assert cells_of(kinds(text), kind) == cells


@pytest.mark.parametrize("text", [
    "avoid the top rows",  # how many? (it was the top row alone: a forbidden place read too small)
    "avoid the cells next to column 4",  # "next" was "then"
    "avoid the area near (4, 4)",  # how near?
])
def test_an_extent_not_said_beside_a_prohibition_is_refused(text: str) -> None:
    with pytest.raises(InstructionError):
        parse_instruction(text, 10, 10)


@pytest.mark.parametrize(("text", "kind", "cells"), [
    ("the middle rows 4 and 5 are dangerous", DirectiveKind.AVOID, {(x, y) for x in range(10) for y in (4, 5)}),
    ("row 6 - washing lines everywhere - no flying there", DirectiveKind.AVOID, {(x, 6) for x in range(10)}),
    ("rows 0 through 3 were covered this morning", DirectiveKind.SKIP, {(x, y) for x in range(10) for y in range(4)}),
    ("skip anything in column 0 or column 1", DirectiveKind.SKIP, {(x, y) for x in (0, 1) for y in range(10)}),
    ("avoid column 0 or column 1", DirectiveKind.AVOID, {(x, y) for x in (0, 1) for y in range(10)}),  # both: the safe reading
])
def test_eighth_brainstorm_forms(text: str, kind: DirectiveKind, cells: set[tuple[int, int]]) -> None:
    assert cells_of(kinds(text), kind) == cells


def test_a_geofence_said_as_may_only_operate_in() -> None:
    k = kinds("the drone may only operate in the bottom half")  # was: only a search of it (the top flyable)
    assert cells_of(k, DirectiveKind.AVOID) == {(x, y) for x in range(10) for y in range(5, 10)}


@pytest.mark.parametrize(("text", "kind", "cells"), [
    ("the pylon at (4, 9) - avoid by at least one cell", DirectiveKind.AVOID, {(x, y) for x in range(3, 6) for y in (8, 9)}),
    ("Priority one: quadrant 1, carefully. Priority two: quadrant 2, normal.", DirectiveKind.FOCUS,
     {(x, y) for x in range(5, 10) for y in range(5, 10)}),
])
def test_ninth_brainstorm_forms(text: str, kind: DirectiveKind, cells: set[tuple[int, int]]) -> None:
    assert cells_of(kinds(text), kind) == cells


def test_the_search_is_limited_to_is_only() -> None:
    spec = parse_instruction("the search is limited to the left half", 10, 10)
    assert spec.default_kind is DirectiveKind.SKIP and not spec.avoid_cells()


def test_the_refusal_of_a_place_with_unread_words_names_the_place() -> None:
    # a pronoun clause ("..., which has a fence") has no words of its own to quote: the place is named
    # (of a place that has a task of its own, "except row 9, which has a fence", it is the reason: read)
    with pytest.raises(InstructionError, match="'row 9' names a place"):
        parse_instruction("cover row 2 and row 9, which has a fence", 10, 10)


@pytest.mark.parametrize(("text", "kind", "cells"), [
    ("Many thanks in advance for keeping clear of quadrant 2.", DirectiveKind.AVOID,
     {(x, y) for x in range(5) for y in range(5, 10)}),  # a gerund of "keep"
    ("avod row 0 adn row 1", DirectiveKind.AVOID, {(x, y) for x in range(10) for y in (0, 1)}),
    ("spend extra time on quadrant 4", DirectiveKind.FOCUS, {(x, y) for x in range(5, 10) for y in range(5)}),
    ("no need to be thorough in quadrant 1, a fast pass will do", DirectiveKind.RAPID,
     {(x, y) for x in range(5, 10) for y in range(5, 10)}),
    ("rows 8 and 9 border the airfield - strictly no flying", DirectiveKind.AVOID,
     {(x, y) for x in range(10) for y in (8, 9)}),  # "border" a verb, not the field's border
])
def test_tenth_probe_forms(text: str, kind: DirectiveKind, cells: set[tuple[int, int]]) -> None:
    assert cells_of(kinds(text), kind) == cells


@pytest.mark.parametrize("text", ["avoid column 3 to column 5", "avoid x = 3 to x = 5", "never fly over x=3 through x=5",
                                  "keep out of col 3 thru col 5", "avoid column 3 - column 5", "avoid x 3 - x 5",
                                  "never enter column 3 up to column 5", "keep off column 3 all the way to column 5",
                                  "avoid column 3 all the way over to column 5", "keep out of columns 3 ... 5",
                                  "never enter column 3 \u2026 column 5", "avoid x 3 ... x 5"])
def test_a_strip_said_end_to_end_is_avoided_whole(text: str) -> None:
    """Read as its two end lines, column 4 was left flyable under a prohibition."""
    assert cells_of(kinds(text), DirectiveKind.AVOID) == {(x, y) for x in (3, 4, 5) for y in range(10)}


@pytest.mark.parametrize(("text", "kind"), [("zip across row 2, do not sweep it", DirectiveKind.RAPID),
                                            ("a quick pass over row 2, no detailed sweep there", DirectiveKind.RAPID)])
def test_a_quick_pass_that_is_no_search_is_rapid(text: str, kind: DirectiveKind) -> None:
    assert cells_of(kinds(text), kind) == {(x, 2) for x in range(10)}


def test_a_quick_pass_beside_a_prohibition_of_the_same_place_is_still_refused() -> None:
    with pytest.raises(InstructionError):
        parse_instruction("fly quickly over row 3, do not enter it", 10, 10)


def test_the_rest_after_a_region_without_an_action_is_not_that_region_too() -> None:
    """"rows 4 to 7 only, the rest ...": the rest was read in the same phrase as rows 4-7, so
    the whole field was skipped and rows 4-7 silently lost."""
    k = kinds("rows 4 to 7 only, the rest was searched already")
    assert cells_of(k, DirectiveKind.COVER) == {(x, y) for x in range(10) for y in (4, 5, 6, 7)}
    assert len(cells_of(k, DirectiveKind.SKIP)) == 60


def test_two_edits_and_a_new_first_letter_is_no_typo() -> None:
    """"lambing" was "combing" (a search verb): "no-fly, sheep lambing" read as avoid and search."""
    assert correct_word("lambing") != "combing"
    assert correct_word("carefullly") == "carefully"


def test_a_scope_before_a_prohibition_inside_it_is_no_loose_place() -> None:
    k = kinds("Ignore the bottom half. In the top half, keep off row 7.")
    assert cells_of(k, DirectiveKind.AVOID) == {(x, 7) for x in range(10)}
    spec = parse_instruction("in the west half, never enter column 8", 10, 10)
    assert any("no action given" in u for u in spec.unparsed)  # not inside the scope: still a loose place


def test_a_second_task_after_a_comma_and() -> None:
    k = kinds("skip rows 0 and 1, and give row 8 a careful search")
    assert cells_of(k, DirectiveKind.FOCUS) == {(x, 8) for x in range(10)}
    assert len(cells_of(k, DirectiveKind.SKIP)) == 20


def test_a_plural_pronoun_stands_for_every_place_of_the_list() -> None:
    """"a mast at (1, 8) and a tower at (8, 1). Avoid them." took only (8, 1): (1, 8) was a loose place (refused)."""
    k = kinds("a mast at (1,8) and a tower at (8,1). Avoid them.")
    assert cells_of(k, DirectiveKind.AVOID) == {(1, 8), (8, 1)}


@pytest.mark.parametrize("text", ["never go anywhere but row 2", "no entry anywhere except row 2",
                                  "do not fly anything other than row 2"])
def test_nowhere_but_a_place_avoids_everything_else(text: str) -> None:
    """"never go anywhere but row 2" avoided row 2 alone and flew the rest: a geofence lost."""
    assert cells_of(kinds(text), DirectiveKind.AVOID) == {(x, y) for x in range(10) for y in range(10) if y != 2}


def test_a_third_person_landing_describes_and_routes_nothing() -> None:
    """"the balloon lands in the middle ..., keep out of the centre" set the end inside the avoid (refused)."""
    spec = parse_instruction("The balloon lands in the middle of the field, so keep out of the centre.", 10, 10)
    assert spec.end is None and spec.of_kind(DirectiveKind.AVOID)


def test_done_it_already_is_a_skip_of_the_place_said_before() -> None:
    """"did it" was read as an auxiliary ("did it matter"), so "already" had no region (refused)."""
    assert len(cells_of(kinds("the left half. we did it already."), DirectiveKind.SKIP)) == 50


def test_a_block_centred_on_a_cell() -> None:
    assert cells_of(kinds("avoid the 3x3 block centred on (3, 3)"), DirectiveKind.AVOID) == {
        (x, y) for x in (2, 3, 4) for y in (2, 3, 4)}
    assert cells_of(kinds("avoid the 3x3 block around (9, 9)"), DirectiveKind.AVOID) == {(8, 8), (8, 9), (9, 8), (9, 9)}


def test_all_of_it_except_is_the_region_just_named() -> None:
    """"skip the north half, all of it except column 5" skipped the whole field but column 5."""
    k = kinds("skip the north half, all of it except column 5")
    assert cells_of(k, DirectiveKind.SKIP) == {(x, y) for x in range(10) for y in range(5, 10) if x != 5}


@pytest.mark.parametrize("text", ["no-go for (4, 4) and every cell touching it, diagonals included",
                                  "keep off (4, 4) and all cells adjacent to it", "avoid (4, 4) and the neighbouring cells",
                                  "never enter (4, 4) and each adjacent square"])
def test_the_cells_touching_a_forbidden_cell_are_avoided_too(text: str) -> None:
    """"... and every cell touching it" was dropped: the cell alone was avoided, its neighbours flown."""
    assert cells_of(kinds(text), DirectiveKind.AVOID) == {(x, y) for x in (3, 4, 5) for y in (3, 4, 5)}
