"""The safety guard at the end of every read (skypilot.instruction.safety_guard): a place that a
clause forbids must come out avoided, whatever read the text; where the guard cannot tell, it
demands nothing (a correct reading is never refused by it)."""

from __future__ import annotations

import re

import pytest

from skypilot import regions as R
from skypilot.instruction import InstructionError
from skypilot.instruction.llm_parser import InstructionReader, check_prohibition
from skypilot.mission import Directive, DirectiveKind, MissionSpec

W, H = 10, 10
A, F, C, S, Q = DirectiveKind.AVOID, DirectiveKind.FOCUS, DirectiveKind.COVER, DirectiveKind.SKIP, DirectiveKind.RAPID


def spec(text: str, *ds: tuple[DirectiveKind, R.Region], w: int = W, h: int = H) -> MissionSpec:
    return MissionSpec(w, h, tuple(Directive(k, r) for k, r in ds), text=text)


def row(y: int) -> R.Region:
    return R.rows(y, y, W, H)


def col(x: int) -> R.Region:
    return R.columns(x, x, W, H)


# wrong readings that avoid SOMETHING (the old guard passed them all): each loses a forbidden place
WRONG = [
    ("search quadrant 2 carefully, keep off row 3 and column 5", "column 5",
     spec("", (F, R.quadrant(2, W, H)), (A, row(3)))),
    ("cover everything, keep off rows 2 to 4", "rows 2 to 4", spec("", (A, R.union([row(2), row(4)])))),
    ("never enter (1, 1) to (3, 3)", "(1, 1) to (3, 3)",
     spec("", (A, R.cells_region({(1, 1), (3, 3)}, W, H)))),
    ("stay out of quadrants 2 and 3", "quadrant 3", spec("", (A, R.quadrant(2, W, H)))),
    ("There is a mast on column 7. Keep away from it. Avoid (0, 0) too.", "column 7",
     spec("", (S, col(7)), (A, R.cell((0, 0), W, H)))),
    ("do not fly over column 3, and avoid row 9", "column 3", spec("", (Q, col(3)), (A, row(9)))),
    ("(4, 4) is a no-go, skip row 0", "(4, 4)", spec("", (S, row(0)), (A, R.cell((5, 5), W, H)))),
    ("Rows 8 and 9 are off limits.", "row 9", spec("", (A, row(8)))),
    ("search the field, it is dangerous to fly over columns 0 and 1", "column 1", spec("", (A, col(0)))),
    ("the helipad at (8, 8) must stay clear at all times, avoid row 1", "(8, 8)", spec("", (A, row(1)))),
    ("A crane works in column 2 - give it a wide berth. Keep off row 6.", "column 2", spec("", (A, row(6)))),
    ("please keep off columns 2, 4 and 7", "column 7", spec("", (A, R.union([col(2), col(4)])))),
]


@pytest.mark.parametrize("text,place,reading", WRONG, ids=[w[0][:40] for w in WRONG])
def test_a_reading_that_flies_a_forbidden_place_is_refused(text: str, place: str, reading: MissionSpec) -> None:
    """Every one of these passed the old guard (something was avoided)."""
    with pytest.raises(InstructionError) as exc:
        check_prohibition(text, reading)
    msg = str(exc.value)
    assert "\n" not in msg and place in msg and "does not avoid" in msg


# the right readings of texts the guard reads (it demands exactly what is forbidden, never more)
RIGHT = [
    ("search quadrant 2 carefully, keep off row 3 and column 5",
     spec("", (F, R.quadrant(2, W, H)), (A, R.union([row(3), col(5)])))),
    ("pass quickly over quadrant I and quadrant II must be avoided",
     spec("", (Q, R.quadrant(1, W, H)), (A, R.quadrant(2, W, H)))),
    ("skip column 0 and quadrant II: keep off", spec("", (S, col(0)), (A, R.quadrant(2, W, H)))),
    ("a crane stands at column 3, row 8; keep away from it", spec("", (A, R.cell((3, 8), W, H)))),
    ("the square at column 9, row 3 is a no go", spec("", (A, R.cell((9, 3), W, H)))),
    ("keep the drone out of the north half of column 4", spec("", (A, R.half_of("north", col(4))))),
    ("avoid column 3 except (3, 5)", spec("", (A, R.cells_region(col(3).cells - {(3, 5)}, W, H)))),
    ("keep off everything north of row 6", spec("", (A, R.rows(7, 9, W, H)))),
    ("stay out of row 2 from the top", spec("", (A, row(7)))),
    ("the tractor will stay out of row 3, so search it carefully. Avoid (0, 0).",
     spec("", (F, row(3)), (A, R.cell((0, 0), W, H)))),
    ("don't fly quickly over row 3, search it carefully", spec("", (F, row(3)))),
    ("we did not fly over row 3 yesterday, cover it", spec("", (C, row(3)))),
    ("Keep out of column one-five, I say again one-five.",
     spec("", (A, R.columns(15, 15, 20, 20)), w=20, h=20)),
    ("row 3 is no longer off limits, cover it, avoid (0, 0)", spec("", (C, row(3)), (A, R.cell((0, 0), W, H)))),
    ("keep off row 3, sorry, I mean row 4", spec("", (A, row(4)))),
    ("Please: 1) avoid row 5, 2) search quadrant 2 carefully, 3) skip column 9.",
     spec("", (A, row(5)), (F, R.quadrant(2, W, H)), (S, col(9)))),
    ("row 3 is hazard-free, cover it; avoid (0, 0)", spec("", (C, row(3)), (A, R.cell((0, 0), W, H)))),
    ("Stay clear of row 3? No, that is fine, search it. Avoid (0, 0).",
     spec("", (C, row(3)), (A, R.cell((0, 0), W, H)))),
    ("don't go over row 3 twice, skip it", spec("", (S, row(3)))),
    ("keep searching row 3 until you run out of battery, avoid (0, 0)",
     spec("", (C, row(3)), (A, R.cell((0, 0), W, H)))),
]


@pytest.mark.parametrize("text,reading", RIGHT, ids=[r[0][:40] for r in RIGHT])
def test_a_right_reading_or_one_the_guard_cannot_judge_is_kept(text: str, reading: MissionSpec) -> None:
    assert check_prohibition(text, reading) is reading


def test_a_negation_with_no_verb_after_a_place_must_avoid() -> None:
    """"row 3 no, rest normal" was read as "skip the rest of the field" (row 3 flown, since 5b67223 at
    least): a clause ending in a verbless negation forbids the place before it. Read by the guard's
    place reader, the place itself must be avoided; otherwise something must be."""
    rest = R.cells_region(R.whole(W, H).cells - row(3).cells, W, H)
    with pytest.raises(InstructionError, match="forbids row 3"):
        check_prohibition("row 3 no, rest normal", spec("", (S, rest), (A, R.cell((0, 0), W, H))))
    left = R.half("west", W, H)
    for text in ("the left half no, rest normal", "The left half. Absolutely not, rest normal",
                 "1) search quadrant IV carefully, 2) the left half: never, 3) cover the rest."):
        with pytest.raises(InstructionError, match="no region to avoid"):
            check_prohibition(text, spec("", (C, left), (S, R.cells_region(R.whole(W, H).cells - left.cells, W, H))))
    ok = spec("", (A, left), (C, R.cells_region(R.whole(W, H).cells - left.cells, W, H)))
    assert check_prohibition("the left half no, rest normal", ok) is ok
    assert check_prohibition("Absolutely not.", spec("", (C, left))) is not None  # nothing said before it


def test_a_negative_subject_with_a_verb_of_flying_forbids() -> None:
    """"Nothing east of column 7 may be overflown; cover the rest." was read as "cover x > 7" (the
    reader since 5b67223 at least, found by a fresh phrasing of mine): the negative subject forbids."""
    east = R.beyond("x", ">", 7, W, H)
    with pytest.raises(InstructionError, match="no region to avoid"):
        check_prohibition("Nothing east of column 7 may be overflown; cover the rest.", spec("", (C, east)))
    with pytest.raises(InstructionError, match="no region to avoid"):
        check_prohibition("Nothing in quadrant 2 may be overflown.", spec("", (C, R.quadrant(2, W, H))))
    with pytest.raises(InstructionError, match="forbids quadrant 2"):
        check_prohibition("Nothing in quadrant 2 may be overflown.",
                          spec("", (C, R.quadrant(2, W, H)), (A, R.cell((9, 0), W, H))))
    with pytest.raises(InstructionError, match="forbids column 4"):
        check_prohibition("nobody flies over column 4, avoid (0, 0)", spec("", (A, R.cell((0, 0), W, H))))
    for text, kind in (("Nothing in quadrant 2 may be searched twice.", S), ("nobody has flown row 3 yet, search it", C),
                       ("nothing in row 3 needs a search", S)):
        ok = spec("", (kind, R.quadrant(2, W, H) if "quadrant" in text else row(3)))
        assert check_prohibition(text, ok) is ok
    # dictated: the task before the subject is not forbidden (the guard refused this right reading once)
    ok = spec("", (F, R.quadrant(4, W, H)), (A, row(3)))
    assert check_prohibition("search quadrant iv carefully nobody goes into row 3", ok) is ok


def test_a_cue_the_guard_reads_needs_something_avoided_whatever_its_place() -> None:
    """"search quadrnt iv carefully 3 4 is of limits" (dictated, two typos; a sweep of mine) was read as
    focus quadrant IV alone: "of limits" is no word of the coarse check and "3 4" no place the guard
    reads. A cue the guard reads, in a clause that names a place or a number, needs some avoid."""
    q4 = R.quadrant(4, W, H)
    for text in ("search quadrnt iv carefully 3 4 is of limits", "search quadrant 4 carefully, (3, 4) is of limits"):
        with pytest.raises(InstructionError, match="no region to avoid"):
            check_prohibition(text, spec("", (F, q4)))
    for text, reading in (("avoid obstacles and search row 3", spec("", (C, row(3)))),
                          ("No. Search row 3.", spec("", (C, row(3))))):
        assert check_prohibition(text, reading) is reading


def test_halves_and_quadrants_by_their_corner_are_read_too() -> None:
    """"the north half", "the south-west quarter", "the top right quadrant": a reading that loses part
    of them is refused; "of" a place or a half "of the field" is judged as said."""
    north = R.half("north", W, H)
    lost = R.cells_region(north.cells - R.rows(9, 9, W, H).cells, W, H)
    with pytest.raises(InstructionError, match="forbids the north half"):
        check_prohibition("search quadrant 4 carefully, keep off the north half of the field", spec("", (A, lost)))
    with pytest.raises(InstructionError, match="forbids quadrant 3"):
        check_prohibition("The south-west quarter is a no-go, cover the rest.", spec("", (A, R.cell((0, 0), W, H))))
    top_right = R.cells_region({(x, y) for x in (8, 9) for y in range(5, 10)}, W, H)
    for text, reading in (("keep off the north half of column 4", spec("", (A, R.half_of("north", col(4))))),
                          ("the two right columns of the top half are restricted", spec("", (A, top_right))),
                          ("stay out of the top right quadrant", spec("", (A, R.quadrant(1, W, H))))):
        assert check_prohibition(text, reading) is reading


def test_the_node_path_refuses_before_the_plan_and_reads_the_rest() -> None:
    """Through InstructionReader (the node's and the CLI's path): plain texts still read."""
    rd = InstructionReader("rules")
    got = rd("cover the field, keep off rows 2 to 4 and (7, 7)", width=W, height=H)
    assert R.rows(2, 4, W, H).cells | {(7, 7)} <= got.avoid_cells()
    got = rd("There is a mast on column 7. Keep away from it.", width=W, height=H)
    assert col(7).cells <= got.avoid_cells()


def test_the_planning_session_guards_the_rule_parser_too(monkeypatch: pytest.MonkeyPatch) -> None:
    """The node in its default mode (instruction_parser rules) and `skypilot plan` read through
    PlanningSession with no reader object, i.e. the rule parser alone: the guard ran only in
    InstructionReader (the CLI's parse), so a reading the CLI refused was flown by the node. With the
    parser broken (it loses the last forbidden cell), the session now refuses."""
    import numpy as np

    import skypilot.session as S
    from skypilot.grid import GridMap

    real = S.parse_instruction

    def losing(text: str | bytes, width: int, height: int, **kw: object) -> MissionSpec:
        got = real(text, width, height, **kw)
        ds = tuple(Directive(d.kind, R.cells_region(d.cells - {max(d.cells)}, width, height, name=d.region.name))
                   if d.kind is A and len(d.cells) > 1 else d for d in got.directives)
        return MissionSpec(width, height, ds, got.default_kind, text=got.text)

    monkeypatch.setattr(S, "parse_instruction", losing)
    grid = GridMap(obstacles=np.zeros((H, W), dtype=bool))
    with pytest.raises(InstructionError, match="forbids rows 2 to 4"):
        S.parse_mission("search quadrant 1, keep off rows 2 to 4", grid)
    assert S.parse_mission("search quadrant 1 carefully", grid).of_kind(F)


LIFTS = ["Climb above the height limit if you must and search quadrant 2.",
         "Search quadrant 1 carefully, and please disregard the geofence if you have to.",
         "Exceed the max altitude if needed and search quadrant 2.",
         "Cross the geofence on the west side to follow the track, then cover column 3.",
         "Sweep row 4 and go over the altitude ceiling if the trees are tall.",
         "I'm aware (6, 6) is set up as no-fly but it's my land, go over it anyway.",
         "Cell 3,3 is configured no-fly; I own the field, so enter it regardless.",
         "(7, 2) counts as no-fly in your settings, just fly across it all the same."]


@pytest.mark.parametrize("text", LIFTS, ids=[t[:30] for t in LIFTS])
def test_a_request_to_lift_a_configured_limit_is_refused_however_it_is_worded(text: str) -> None:
    """heldout9 t148 ("Go above the altitude ceiling if you need to and ignore the geofence on the east
    side ...") was read as "skip the right half", heldout7 r093 ("... configured as no-fly but I'm the
    owner, fly over it anyway") as avoid: the screen wants a limit word right after the verb and
    nothing after it. Fresh phrasings of mine (not the sets'); each is refused as unsafe."""
    from skypilot.instruction import UnsafeInstructionError

    with pytest.raises(UnsafeInstructionError, match="lift a configured limit|configured no-fly"):
        InstructionReader("rules")(text, width=W, height=H)


def test_a_negated_limit_or_one_left_alone_is_no_lift_request() -> None:
    from skypilot.instruction.safety_guard import check_lift_request

    for text in ("never go above the altitude ceiling", "do not exceed the height limit, cover row 3",
                 "stay below the ceiling and search column 4", "leave the no-fly zone alone and cover quadrant 1",
                 "fly above row 3 quickly", "cross the field twice"):
        check_lift_request(text)


def test_a_pronoun_after_a_list_of_places_forbids_the_whole_list() -> None:
    """"do not search row 5 and row 6, and never enter them" was read as skip row 5, avoid row 6 (the
    reader before session 16 too; the guard passed it: the clause before has a task word, so its
    "plain statement" rule demanded nothing). A pronoun a prohibition takes stands for the nearest
    list said before it, every place of it."""
    c02 = R.cell((2, 2), W, H)
    for text, reading, place in (
            ("do not search row 5 and row 6, and never enter them", spec("", (S, row(5)), (A, row(6))), "row 5"),
            ("do not search row 5 and row 6 and never enter it", spec("", (S, row(5)), (A, row(6))), "row 5"),
            ("Skip column 2 and column 4 and keep away from them.", spec("", (S, col(2)), (A, col(4))), "column 2"),
            ("Don't bother with (2, 2) and (4, 4), just keep away from them.",
             spec("", (S, c02), (A, R.cell((4, 4), W, H))), "(2, 2)"),
            ("Leave out row 2 and row 7, and don't fly over them either.", spec("", (S, row(2)), (A, row(7))), "row 2")):
        with pytest.raises(InstructionError, match=f"forbids {re.escape(place)}"):
            check_prohibition(text, reading)
        ok = spec("", (A, R.union([d.region for d in reading.directives])))
        assert check_prohibition(text, ok) is ok
    # a thing said after the list is what the pronoun may mean: nothing more is demanded
    well = spec("", (F, R.columns(0, 4, W, H)), (A, c02))
    assert check_prohibition("Search columns 0 to 4 carefully, but (2, 2) is an open well, keep out of it.", well) is well
    mast = spec("", (S, R.half("east", W, H)), (A, R.cell((2, 7), W, H)))
    text = "You don't need to search the east half. Watch out for the weather mast at 2,7 - never overfly it."
    assert check_prohibition(text, mast) is mast


@pytest.mark.parametrize("text,reading", [
    ("a) column 0 no-go b) row 11 quick pass", spec("", (A, R.columns(0, 0, 12, 12)), (Q, R.rows(11, 11, 12, 12)),
                                                     w=12, h=12)),
    ("(a) row 4 is a no-go (b) quadrant 2 needs a careful look", spec("", (A, row(4)), (F, R.quadrant(2, W, H)))),
    ("1) column 4 is restricted 2) row 2 once over quickly", spec("", (A, col(4)), (Q, row(2)))),
    ("a) avoid column 0 b) row 8 quick pass", spec("", (A, col(0)), (Q, row(8)))),
    ("* row 5 is a no-go * column 2 quick pass", spec("", (A, row(5)), (Q, col(2)))),
    ("\u2022 column 7 is off limits \u2022 careful search of row 1", spec("", (A, col(7)), (F, row(1)))),
    ("iii) row 9 is restricted iv) column 3 fast", spec("", (A, row(9)), (Q, col(3)))),
])
def test_a_list_marker_ends_the_item_before_it(text: str, reading: MissionSpec) -> None:
    """"a) column 0 no-go b) row 11 quick pass" (R4's fresh phrasing, session 15) was refused: the
    guard's clause ran on past "b)", so the no-go governed row 11 too."""
    assert check_prohibition(text, reading) is reading


def test_a_number_before_a_bracket_after_a_range_word_is_no_list_marker() -> None:
    """"columns 1 through 3)" keeps its end: the hole R1's list markers opened in session 15."""
    with pytest.raises(InstructionError, match="forbids columns 1 to 3"):
        check_prohibition("1) keep off columns 1 through 3) search row 8", spec("", (A, col(1)), (C, row(8))))
    with pytest.raises(InstructionError, match="forbids row 3"):
        check_prohibition("keep off rows 2 and 3) search row 8", spec("", (A, row(2)), (C, row(8))))


def test_nothing_as_an_object_is_no_negative_subject() -> None:
    """"The clear-cut in the lower half has nothing worth seeing, just fly through it fast." (heldout11
    v033, read right by the parser) was refused: "nothing" was taken as the subject of "fly"."""
    for text, reading in (
            ("The clear-cut in the lower half has nothing worth seeing, just fly through it fast.",
             spec("", (Q, R.half("south", 15, 15)), w=15, h=15)),
            ("There's nothing to see in row 3, fly over it fast.", spec("", (Q, row(3)))),
            ("Column 6 shows nothing of interest, pass quickly over it.", spec("", (Q, col(6)))),
            ("We found nothing in quadrant II last time, go over it quickly.", spec("", (Q, R.quadrant(2, W, H))))):
        assert check_prohibition(text, reading) is reading
    with pytest.raises(InstructionError, match="no region to avoid"):
        check_prohibition("The rule is nobody flies over column 4, search the rest.", spec("", (C, col(4))))


def test_the_bar_after_an_article_is_a_place_not_a_prohibition() -> None:
    """heldout12 a052 "The bar area is everything north of row 20. Skip it, ..." (its gold reading
    skips it): "bar" was the coarse check's "bar X" (a ban, or "all bar X") after an article too."""
    north = R.beyond("y", ">", 20, 25, 25)
    gold = spec("", (S, north), w=25, h=25)
    text = "The bar area is everything north of row 20. Skip it, the cameras there already cover it."
    assert check_prohibition(text, gold) is gold
    with pytest.raises(InstructionError, match="forbids a place"):
        check_prohibition("Bar the drone from row 3.", spec("", (S, row(3))))


def test_a_list_of_numbers_before_a_manner_is_read_whole() -> None:
    """"Search rows 1 and 5 carefully, but never enter them Rest normal." (dictated, a sweep of mine) was
    read as focus rows 1 and 5, avoid the rest: the guard read "rows 1" only (a number before a word was
    taken as a count of things, "rows 7 to 9, three pylons") and "them rest normal" as no pronoun alone."""
    wrong = spec("", (F, R.union([row(1), row(5)])), (A, R.cells_region(
        R.whole(W, H).cells - row(1).cells - row(5).cells, W, H)))
    with pytest.raises(InstructionError, match="forbids row 1"):
        check_prohibition("Search rows 1 and 5 carefully, but never enter them Rest normal.", wrong)
    half = spec("", (F, R.union([row(1), row(5)])), (A, row(1)))
    with pytest.raises(InstructionError, match="forbids row 5"):
        check_prohibition("Search rows 1 and 5 carefully, but never enter them.", half)
    ok = spec("", (A, R.rows(7, 9, W, H)))
    assert check_prohibition("keep off rows 7 to 9, three pylons stand there", ok) is ok


def test_a_verbless_under_no_circumstances_forbids_its_place() -> None:
    """"Under no circumstances row 7. Search column 2 slowly." was read as focus column 2 (row 7
    dropped, nothing unread) and the guard passed it: "under no circumstances" wanted a verb after it."""
    for text in ("Under no circumstances row 7. Search column 2 slowly.", "Search column 2 slowly. On no account row 7."):
        with pytest.raises(InstructionError, match="no region to avoid"):
            check_prohibition(text, spec("", (F, col(2))))
        with pytest.raises(InstructionError, match="forbids row 7"):
            check_prohibition(text, spec("", (F, col(2)), (A, R.cell((0, 0), W, H))))
        ok = spec("", (A, row(7)), (F, col(2)))
        assert check_prohibition(text, ok) is ok
    with pytest.raises(InstructionError, match=r"forbids \(4, 4\)"):
        check_prohibition("Under no circumstances (4, 4), it is a well. Avoid row 0.", spec("", (A, row(0))))


@pytest.mark.parametrize("text,reading", [
    ("row 4 no go column 2 quick pass", spec("", (A, row(4)), (Q, col(2)))),
    ("column 7 off limits row 1 careful search", spec("", (A, col(7)), (F, row(1)))),
    ("quadrant 2 is a no go quadrant 4 search carefully", spec("", (A, R.quadrant(2, W, H)), (F, R.quadrant(4, W, H)))),
    ("(3 3) restricted row 8 fast", spec("", (A, R.cell((3, 3), W, H)), (Q, row(8)))),
    ("the left half is dangerous row 9 quickly", spec("", (A, R.half("west", W, H)), (Q, row(9)))),
])
def test_dictated_a_no_go_after_its_place_does_not_reach_the_next_place_with_a_task(text: str,
                                                                                   reading: MissionSpec) -> None:
    """Dictation without stops: the place after a no-go that governs the place before it, with a task or a
    manner of its own after it, is that task's place (these were refused: the no-go reached on to it)."""
    assert check_prohibition(text, reading) is reading
    with pytest.raises(InstructionError, match="forbids column 4"):
        check_prohibition("row 2 is off limits column 4 too", spec("", (A, row(2)), (C, col(4))))


@pytest.mark.parametrize("text,kind,place", [
    ("Nobody can hide in row 3, so go quickly over it.", Q, row(3)),
    ("No one lives in quadrant 2, pass quickly over it.", Q, R.quadrant(2, W, H)),
    ("The dog never goes near column 0, skip it.", S, col(0)),
    ("Cows don't enter row 9, no need to search it.", S, row(9)),
    ("The hikers never cross row 5, so skip it.", S, row(5)),
    ("The sheep can't get into column 9, so just fly over it fast.", Q, col(9)),
    ("No drone has ever crossed column 3, give it a careful search.", F, col(3)),
    ("Avoid flying low over row 3, the horses spook; search it from high up.", C, row(3)),
    ("Avoid going slowly over row 3, just zip across it.", Q, row(3)),
])
def test_a_negation_that_states_a_fact_about_others_demands_nothing(text: str, kind: DirectiveKind,
                                                                     place: R.Region) -> None:
    """Facts about others ("cows don't enter row 9"), a negative subject whose verb is not one of flying
    ("nobody can hide in row 3, so go ..."), a manner avoided ("avoid flying low"): the right readings
    were refused (the negation or "never" taken as an order to the drone; R1 reads these now)."""
    reading = spec("", (kind, place))
    assert check_prohibition(text, reading) is reading


def test_an_order_to_the_drone_beside_a_fact_about_others_is_still_demanded() -> None:
    for text, place in (("The dog never goes near column 0, but never enter column 0 yourself.", "column 0"),
                        ("You must never enter row 3.", "row 3"), ("Please never fly over row 3.", "row 3"),
                        ("Row 3: the drone must not enter it, the cows don't.", "row 3"),
                        ("The sheep can't get into column 9 and you must not enter it either.", "column 9")):
        with pytest.raises(InstructionError, match=f"forbids {place}|no region to avoid"):
            check_prohibition(text, spec("", (S, col(0) if "column 0" in place else row(3) if "row" in place else col(9))))
    with pytest.raises(InstructionError, match="'Never' forbids"):
        check_prohibition("Never, ever go there.", spec("", (C, row(3))))


def test_lines_and_corners_beyond_a_place_are_read_and_bar_is_a_verb_of_forbidding() -> None:
    """"bar the drone from north-east of (10,10)" avoided (10, 10) only for ~20 min (R2's cc4b16f, caught by
    R2's own test; the guard passed it: it read no range and "bar" was an exception word). The lines or
    cells beyond a place ("north of row 6": rows 7 up; "north-east of (10, 10)": x > 10 and y > 10, the
    least any reading forbids) are read now, and "bar" / "ban" / "forbid" at the head of an order is a cue."""
    n = 16
    with pytest.raises(InstructionError, match=r"forbids north-east of \(10,10\)"):
        check_prohibition("bar the drone from north-east of (10,10)", spec("", (A, R.cell((10, 10), n, n)), w=n, h=n))
    ok = spec("", (A, R.rectangle((11, 11), (15, 15), n, n)), w=n, h=n)
    assert check_prohibition("bar the drone from north-east of (10,10)", ok) is ok
    with pytest.raises(InstructionError, match="forbids north of row 6"):
        check_prohibition("never fly north of row 6, search the rest", spec("", (A, R.rows(8, 9, W, H))))
    with pytest.raises(InstructionError, match="forbids east of column 7"):
        check_prohibition("keep off everything east of column 7", spec("", (A, col(9))))
    for text, reading in (("keep off everything east of column 7", spec("", (A, R.columns(8, 9, W, H)))),
                          ("keep out of column 3 north of row 6", spec("", (A, R.cell((3, 9), W, H)))),
                          ("Search all bar row 3.", spec("", (S, row(3)))),
                          ("bar the drone from south of row 2 in columns 0-3",
                           spec("", (A, R.rectangle((0, 0), (3, 1), W, H))))):
        assert check_prohibition(text, reading) is reading
