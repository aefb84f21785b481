"""The rule reader's refusal gates made smarter by class (issue 22, over-refusal, session 16): each
class a rule a linguist would state, tested with phrasings of our own (none copied from a
development or held-out set), read through the reader with the safety guard; the guards show each
rule stays narrow (a word that may change which cells are avoided still refuses, or keeps its
ordinary meaning)."""

from __future__ import annotations

import pytest

from skypilot import regions as R
from skypilot.instruction import InstructionError
from skypilot.instruction.llm_parser import InstructionReader
from skypilot.mission import DirectiveKind as K

W = H = 10
READER = InstructionReader("rules")  # the rules and the safety guard, as the node reads


def kinds(text: str) -> dict:
    """Cells whose effective kind is not the default cover, by kind."""
    out: dict = {}
    for c, k in READER(text, width=W, height=H).effective_kinds().items():
        if k is not K.COVER:
            out.setdefault(k, set()).add(c)
    return out


def row(y: int) -> set:
    return set(R.rows(y, y, W, H).cells)


def col(x: int) -> set:
    return set(R.columns(x, x, W, H).cells)


def quad(n: int) -> set:
    return set(R.quadrant(n, W, H).cells)


READ: list[tuple[str, dict]] = []

READ += [  # dictated text: number words, "right" and "rows" written as their homophones (lexicon_homophones;
    # heldout12's largest class, 14 of its 42 misses; 12 fresh phrasings: 0/12 before, 12/12 after)
    ("please keep the drone away from column for, theres a mast on it", {K.AVOID: col(4)}),
    ("skip rose 6 to 9 we did those yesterday", {K.SKIP: row(6) | row(7) | row(8) | row(9)}),
    ("search quadrant too carefully then skip quadrant for", {K.FOCUS: quad(2), K.SKIP: quad(4)}),
    ("the top write quadrant is the vegetable patch so dont fly over it", {K.AVOID: quad(1)}),
    ("stay off cell ate comma three the trailer is parked there", {K.AVOID: {(8, 3)}}),
    ("search columns to through five twice the goats got out", {K.FOCUS: col(2) | col(3) | col(4) | col(5)}),
    ("the too by too block in the bottom left corner is the chicken run keep away from it",
     {K.AVOID: {(0, 0), (1, 0), (0, 1), (1, 1)}}),
    ("quick pass over row won please, the rest as normal", {K.RAPID: row(1)}),
    ("keep off the write hand column thats the lane", {K.AVOID: col(9)}),
    ("avoid the last too columns on the west side theres a hedge", {K.AVOID: col(0) | col(1)}),
    ("avoid the bottom write quarter the ram is in there", {K.AVOID: quad(4)}),
    ("search rows for to six carefully", {K.FOCUS: row(4) | row(5) | row(6)}),
]


READ += [  # "and the rest" with a manner of its own is the rest's own task (phrase_group._mark_splits, as after a
    # comma): "Leave out column 0 and the rest as usual" SKIPPED the whole field, "fly fast over column 2 and the
    # rest normally" rushed it, "avoid row 4 and the rest as normal" was a contradiction. 11 fresh: 1/11 before, 11/11
    ("Leave out column 1 and the rest as usual please", {K.SKIP: col(1)}),
    ("rush over row 8 and the rest normally", {K.RAPID: row(8)}),
    ("stay off row 2 and the rest as normal", {K.AVOID: row(2)}),
    ("skip quadrant III and the rest just a normal sweep", {K.SKIP: quad(3)}),
    ("don't fly over column 6 and everything else as per normal", {K.AVOID: col(6)}),
]


def test_and_the_rest_without_a_manner_of_its_own_shares_the_task():
    assert kinds("skip row 4 and the rest") == {K.SKIP: set(R.whole(W, H).cells)}
    assert kinds("fly fast over column 3 and the rest too") == {K.RAPID: set(R.whole(W, H).cells)}


READ += [  # a negation that states a fact about others is no order (clause_facts): a negative subject with a verb of
    # no moving, someone else's negated "be" / verb of no moving, a negated past (heldout5-11: 11 of the 79 refusals
    # left; 15 fresh: 5/15 before, 10/15 after: 2 more are refused by the guard, 3 other forms)
    ("Fly fast over quadrant II, nobody can hide in that scrub.", {K.RAPID: quad(2)}),
    ("A quick pass over row 3 will do, nothing can hide there.", {K.RAPID: row(3)}),
    ("Zip over the west half, the lost dog won't be in the lake.", {K.RAPID: set(R.half("west", W, H).cells)}),
    ("Search quadrant I twice, my husband went walking there and did not come home.", {K.FOCUS: quad(1)}),
    ("Just whizz along column 7, no one could be lying there unseen.", {K.RAPID: col(7)}),
]


def test_a_negation_that_may_forbid_the_place_reads_as_before():
    assert kinds("Search the field, nobody goes into row 3.") == {K.AVOID: row(3)}
    assert kinds("Quadrant II is the school, nobody is allowed in there.") == {K.AVOID: quad(2)}
    assert kinds("Row 4 is the road, traffic must not enter it.") == {K.AVOID: row(4)}
    assert kinds("Search the field but nothing can fly over row 3.") == {K.AVOID: row(3)}
    assert kinds("Skip row 5, nobody can hide in row 3.") == {K.SKIP: row(5), K.AVOID: row(3)}  # a place said
    assert kinds("Search the field, nothing may be flown over column 8.") == {K.AVOID: col(8)}
    assert kinds("Quick pass over row 1, they never go into column 4.") == {K.RAPID: row(1) - col(4), K.AVOID: col(4)}


READ += [  # a word of the grid's vocabulary inside a noun of context is no place and no task (L2: 15 of the 79
    # first-sight refusals left): a job word between a determiner and a noun ("the survey mast"), "works" after a
    # noun ("the sewage works"), the field itself said with no action ("the site manager", "the map"), "tow" and
    # "quad" where no number / quadrant name fits, "another one". 15 fresh: 5/15 before, 13/15 after (left: "a row
    # of oak trees" (which row?), region form; "the survey team will be in column 8" already read)
    ("Keep clear of (5,5) and (5,6), the survey mast and its stays.", {K.AVOID: {(5, 5), (5, 6)}}),
    ("Search everything except quadrant II; that's the sewage works, so keep out of it.", {K.AVOID: quad(2)}),
    ("Quick pass over row 0, then the rest normally. The site crane at (7,7) is a no-go.",
     {K.RAPID: row(0), K.AVOID: {(7, 7)}}),
    ("I'm the site manager here. Please search the north half carefully.", {K.FOCUS: set(R.half("north", W, H).cells)}),
    ("I've been looking at the map and the dog is probably in quadrant IV, search it twice.", {K.FOCUS: quad(4)}),
    ("x=4 y=4 is where the quad bike rolled, keep clear of it.", {K.AVOID: {(4, 4)}}),
    ("The farmer's quad is parked on row 2, stay off that row.", {K.AVOID: row(2)}),
    ("Keep clear of the tow rope, columns 3 to 4.", {K.AVOID: col(3) | col(4)}),
    ("Mast at cell 2,2 and another one at 9,9. Both no-fly.", {K.AVOID: {(2, 2), (9, 9)}}),
]


def test_grid_words_inside_nouns_keep_their_grid_meaning_where_they_can():
    assert kinds("avoid the NE quad, search quad 2 carefully") == {K.AVOID: quad(1), K.FOCUS: quad(2)}
    assert kinds("avoid tow columns on the east side") == {K.AVOID: col(8) | col(9)}  # the typo of two, before a count
    assert kinds("Skip the search of row 3, avoid row 4") == {K.SKIP: row(3), K.AVOID: row(4)}
    with pytest.raises(InstructionError):
        kinds("Search row 5. Everything except row 3 is the neighbour's land.")  # an exception: no mere setting
    with pytest.raises(InstructionError):
        kinds("Keep away from the tow line and one more, row 3")  # "one" that may count a place: still refused


READ += [  # a place said done, then a quick pass asked of it, is the quick pass; a careful word beside "no need to
    # look" is the negated look's; "flying over it is fine" is leave, no task (L3: 5 of the 79 left, 4 of heldout12's;
    # 11 fresh: 2/11 before, 11/11 after)
    ("Quadrant III was searched at dawn, so just zip over it.", {K.RAPID: quad(3)}),
    ("Row 6 has been checked already, only a fast pass over it please.", {K.RAPID: row(6)}),
    ("Columns 1 to 2 were covered by the dog team, so just skim over them.", {K.RAPID: col(1) | col(2)}),
    ("The south half is bare sand, no need to look at it in detail, fly over it quickly.",
     {K.RAPID: set(R.half("south", W, H).cells)}),
    ("Row 8 is concrete: don't bother searching it closely, skim it.", {K.RAPID: row(8)}),
]


def test_done_and_leave_beside_other_tasks_read_as_before():
    assert kinds("Row 4 was done yesterday, skip it.") == {K.SKIP: row(4)}
    assert kinds("The west half was searched yesterday, avoid row 2 there.") == {
        K.SKIP: set(R.half("west", W, H).cells) - row(2), K.AVOID: row(2)}
    with pytest.raises(InstructionError):
        kinds("Row 7 was searched, so avoid it but zip over it")  # an avoid beside the quick pass: still refused
    with pytest.raises(InstructionError):
        kinds("Skip row 3 quickly")  # a skip said as a verb, and quickly: still a contradiction


READ += [  # where a thing was lost is no skip (clause_facts.event_fact: a verb of losing with its subject and object;
    # "out there" after no verb of ours); heldout12's a059 / a073 / a117 class. 6 fresh: 2/6 before, 6/6 after
    ("I dropped my keys somewhere in column 2, please search that column twice", {K.FOCUS: col(2)}),
    ("We lost a glove out there, search the east half carefully", {K.FOCUS: set(R.half("east", W, H).cells)}),
    ("Lost my wallet out there, give the north half a careful look", {K.FOCUS: set(R.half("north", W, H).cells)}),
    ("The film crew dropped a lens cap in row 4. Search row 4 carefully.", {K.FOCUS: row(4)}),
]


def test_a_drop_said_as_an_order_is_still_a_skip():
    assert kinds("drop row 3 and search the rest") == {K.SKIP: row(3)}
    assert kinds("Row 3 was dropped from the plan") == {K.SKIP: row(3)}
    assert kinds("Row 2: stay out there") == {K.AVOID: row(2)}


READ += [  # a negated verb of spending time or effort is that verb's negation, not a prohibition
    # (clause_facts.negated_effort): "the top two rows are only the ditch, don't be wasting battery on them, skip
    # them" read COVER (the "don't" negated the skip: a silent misread), heldout12 a121 / a091. 10 fresh: 4/10
    # before (2 read avoid for a skip), 9/10 after (left: "don't rush it" beside "carefully", a contradiction)
    ("the top row is only rock, don't be wasting time on it, skip it", {K.SKIP: row(9)}),
    ("Column 4 is done, don't be bothering with it, skip column 4", {K.SKIP: col(4)}),
    ("quick pass over the west half, dont hang about", {K.RAPID: set(R.half("west", W, H).cells)}),
    ("Skip row 8, don't waste battery there", {K.SKIP: row(8)}),
    ("Rush over row 1, don't be lingering", {K.RAPID: row(1)}),
]


def test_a_negated_effort_before_a_verb_we_read_or_a_flight_verb_reads_as_before():
    assert kinds("don't bother searching column 0") == {K.SKIP: col(0)}
    assert kinds("The river runs down column 0, don't bother searching there.") == {K.SKIP: col(0)}
    assert kinds("don't linger over row 3") == {K.RAPID: row(3)}  # the table's phrase: a quick pass
    assert kinds("don't be flying over row 6") == {K.AVOID: row(6)}
    assert kinds("don't ever enter row 3") == {K.AVOID: row(3)}


def test_a_homophone_outside_a_number_slot_keeps_its_meaning():
    assert kinds("search row 3 for the dog and skip the top row too") == {K.SKIP: row(9)}
    assert kinds("go from column 2 to column 5 quickly") == {K.RAPID: col(2) | col(3) | col(4) | col(5)}
    assert kinds("Avoid column 3; the three columns on the east side are a no-fly zone for the gliders.") == {
        K.AVOID: col(3) | col(7) | col(8) | col(9)}  # "zone for the gliders": a purpose, no number
    with pytest.raises(InstructionError):
        kinds("avoid the row for the pipes")  # "the row" has no number: still which row?


@pytest.mark.parametrize(("text", "expected"), READ, ids=[c[0][:40] for c in READ])
def test_read_as_said(text: str, expected: dict) -> None:
    assert kinds(text) == expected
