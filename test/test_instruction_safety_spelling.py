"""The guard sees a misspelled prohibition as the rule reader does (issue 22, heldout18 g048: "pls
avoiid the groundsmans shed at 11,0 and the fuel tank at 10,0, thx" reached the model alone and its
"skip columns 0-11; skip cell (10, 0)" passed the guard): the prohibition words are found through
the rule reader's spelling correction (skypilot.instruction.safety_spelling)."""

from __future__ import annotations

import pytest

from skypilot import regions as R
from skypilot.instruction import InstructionError
from skypilot.instruction.llm_parser import InstructionReader, check_prohibition
from skypilot.instruction.safety_spelling import prohibitions_respelled
from skypilot.mission import Directive, DirectiveKind, MissionSpec

W, H = 10, 10
A, F, S, Q = DirectiveKind.AVOID, DirectiveKind.FOCUS, DirectiveKind.SKIP, DirectiveKind.RAPID


def spec(*ds: tuple[DirectiveKind, R.Region]) -> MissionSpec:
    return MissionSpec(W, H, tuple(Directive(k, r) for k, r in ds), text="")


def row(y: int) -> R.Region:
    return R.rows(y, y, W, H)


def col(x: int) -> R.Region:
    return R.columns(x, x, W, H)


def cell(x: int, y: int) -> R.Region:
    return R.cell((x, y), W, H)


# (text, a wrong reading that the old guard passed, the right reading); fresh phrasings of the class
CASES = [
    ("pls avoiid the shed at (3, 4)", spec((S, col(3))), spec((A, cell(3, 4)))),
    ("kepp off row 6", spec((F, row(6))), spec((A, row(6)))),
    ("nevr fly over column 2", spec((Q, col(2))), spec((A, col(2)))),
    ("stya away from (7, 7)", spec((A, cell(6, 6))), spec((A, cell(7, 7)))),
    ("row 8 is forbiden", spec((A, row(7))), spec((A, row(8)))),
    ("the helipad at (2, 2) is restrcited", spec((F, cell(2, 2))), spec((A, cell(2, 2)))),
    ("keeep clear of column 4", spec((A, col(5))), spec((A, col(4)))),
    ("avod rows 1 to 2", spec((A, row(1))), spec((A, R.rows(1, 2, W, H)))),
    ("nver enter quadrant 3", spec((A, R.quadrant(2, W, H))), spec((A, R.quadrant(3, W, H)))),
    ("prohibted area: row 0", spec((Q, row(0))), spec((A, row(0)))),
    ("hazzard: fuel tank at (9, 0), keep of it", spec((S, cell(9, 0))), spec((A, cell(9, 0)))),
    ("pls avoiid the pump house at 9,0 and the generator at 8,0 thx",
     spec((S, R.columns(0, 9, W, H)), (S, cell(8, 0))), spec((A, R.cells_region({(9, 0), (8, 0)}, W, H)))),
]


@pytest.mark.parametrize("text,wrong,right", CASES, ids=[c[0] for c in CASES])
def test_a_misspelled_prohibition_still_refuses_a_reading_that_flies_its_place(
        text: str, wrong: MissionSpec, right: MissionSpec) -> None:
    """Every wrong reading here passed the old guard; the right one passes both."""
    with pytest.raises(InstructionError) as exc:
        check_prohibition(text, wrong)
    assert "\n" not in str(exc.value) and "forbids" in str(exc.value)
    assert check_prohibition(text, right) is right


def test_only_prohibition_words_are_respelled() -> None:
    assert prohibitions_respelled("pls avoiid the shed, nevr row 3") == "pls avoid the shed, never row 3"
    assert prohibitions_respelled("serch the groundsmans shed") == "serch the groundsmans shed"  # not a prohibition


def test_a_misspelled_prohibition_the_rules_cannot_read_is_not_left_to_the_model_alone() -> None:
    asked: list[str] = []
    rd = InstructionReader("rules_then_llm", local=lambda t: asked.append(t) or "skip cells 9 0")
    with pytest.raises(InstructionError, match="not left to the model alone"):
        rd("pls avoiid the pump house at 9,0 and the generator at 8,0 thx", 12, 8)
    assert asked == []
