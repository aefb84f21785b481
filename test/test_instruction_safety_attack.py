"""The attack on the reader's safety, whole: every text of the generated sweeps (the region x
prohibition x position sweeps of test_instruction_safety_sweep.py and the relaxed forms of
test_instruction_safety_relaxed.py), read by the rule parser alone and through the guard.

Two claims, both slow-tier: no reading that flies a forbidden cell gets past the guard, and the
guard refuses no reading of the parser's that avoids every forbidden cell (it is a net, not a
second parser). Run as a script for the counts (``scripts/run.sh python
test/test_instruction_safety_attack.py``): how many readings the parser alone would have flown
into a forbidden cell, how many the guard stopped.
"""

from __future__ import annotations

import time
from collections.abc import Iterator
from dataclasses import dataclass

import pytest
import test_instruction_safety_relaxed as RELAXED
import test_instruction_safety_relaxed_s17 as RELAXED17
import test_instruction_safety_sweep as SWEEP

from skypilot.instruction import InstructionError, parse_instruction
from skypilot.instruction.safety_guard import check_prohibition

Case = tuple[frozenset[tuple[int, int]], str, int, int]


def attack_texts() -> Iterator[Case]:
    """(forbidden cells, text, width, height) of every sweep."""
    for r, text, w, h in SWEEP._cases(list(SWEEP.REGIONS), SWEEP.FORMS):
        yield SWEEP.REGIONS[r](w, h), text, w, h
    yield from SWEEP._cases_from(SWEEP.MORE_REGIONS, SWEEP.MORE_FORMS)
    for gen in [*RELAXED.SWEEPS.values(), *RELAXED17.SWEEPS.values()]:
        yield from gen()


@dataclass
class Tally:
    texts: int = 0
    parser_read: int = 0
    parser_unsafe: int = 0  # the parser alone flies a forbidden cell
    stopped: int = 0  # of those, refused by the guard
    passed_unsafe: list[str] | None = None  # unsafe readings the guard let through
    refused_safe: list[str] | None = None  # safe readings the guard refused


def run_attack() -> Tally:
    t = Tally(passed_unsafe=[], refused_safe=[])
    assert t.passed_unsafe is not None and t.refused_safe is not None
    for cells, text, w, h in attack_texts():
        t.texts += 1
        try:
            spec = parse_instruction(text, w, h)
        except InstructionError:
            continue
        t.parser_read += 1
        unsafe = bool(cells - spec.avoid_cells())
        t.parser_unsafe += unsafe
        try:
            check_prohibition(spec.text, spec)
        except InstructionError as exc:
            t.stopped += unsafe
            if not unsafe:
                t.refused_safe.append(f"{text!r} on {w}x{h}: {exc}")
            continue
        if unsafe:
            t.passed_unsafe.append(f"{text!r} on {w}x{h}: {[d.describe() for d in spec.directives]}")
    return t


@pytest.mark.slow
def test_the_whole_attack_no_unsafe_reading_passes_and_no_safe_one_is_refused() -> None:
    t = run_attack()
    assert t.texts > 60000 and t.parser_read > t.texts // 2
    assert not t.passed_unsafe, t.passed_unsafe[:5]
    assert not t.refused_safe, t.refused_safe[:5]


if __name__ == "__main__":
    start = time.time()
    tally = run_attack()
    assert tally.passed_unsafe is not None and tally.refused_safe is not None
    print(f"{tally.texts} texts in {time.time() - start:.0f} s: the parser alone reads {tally.parser_read}, "
          f"{tally.parser_unsafe} fly a forbidden cell; the guard stops {tally.stopped}, lets "
          f"{len(tally.passed_unsafe)} through, refuses {len(tally.refused_safe)} safe readings")
    for line in (tally.passed_unsafe + tally.refused_safe)[:40]:
        print("  ", line)
