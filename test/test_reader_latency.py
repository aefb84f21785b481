"""The reader latency bench's arithmetic and its timing of refusals (skypilot.bench.reader_latency)."""

from __future__ import annotations

from skypilot.bench.reader_latency import _timed, percentiles
from skypilot.instruction.llm_parser import InstructionReader


def test_percentiles_are_the_median_the_95th_and_the_max() -> None:
    assert percentiles([]) == {}
    assert percentiles([3.0, 1.0, 2.0]) == {"p50": 2.0, "p95": 3.0, "max": 3.0}
    values = [float(i) for i in range(1, 101)]
    assert percentiles(values) == {"p50": 50.5, "p95": 95.0, "max": 100.0}


def test_a_refusal_is_timed_like_a_reading() -> None:
    rules = InstructionReader("rules")
    assert _timed(rules, "search row 3", 10, 10) >= 0.0
    assert _timed(rules, "asdf qwerty", 10, 10) >= 0.0  # refused: timed, not raised
