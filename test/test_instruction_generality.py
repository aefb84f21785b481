"""Forms an operator uses that no rule was written for one by one (issue 22, generality): real
English words kept as written, vocabulary families, coordinate notations, numbers in words,
clause splitting, hedges and reasons ignored. Each test failed on the readers before its change."""

from __future__ import annotations

import pytest

from skypilot.instruction import InstructionError, parse_instruction
from skypilot.instruction.lexicon import correct_word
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


@pytest.mark.parametrize(("typo", "meant"), [("detaild", "detailed"), ("approached", "approach"),
                                             ("qaudrant", "quadrant"), ("uper", "upper"), ("carefuly", "careful")])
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
