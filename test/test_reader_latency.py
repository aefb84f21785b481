"""The reader latency bench's arithmetic and its timing of refusals (skypilot.bench.reader_latency)."""

from __future__ import annotations

import time

import pytest

from skypilot.bench.reader_latency import _timed, percentiles
from skypilot.instruction import InstructionError
from skypilot.instruction.llm_parser import InstructionReader
from skypilot.mission import MissionSpec


def test_percentiles_are_the_median_the_95th_and_the_max() -> None:
    assert percentiles([]) == {}
    assert percentiles([3.0, 1.0, 2.0]) == {"p50": 2.0, "p95": 3.0, "max": 3.0}
    values = [float(i) for i in range(1, 101)]
    assert percentiles(values) == {"p50": 50.5, "p95": 95.0, "max": 100.0}


def test_a_refusal_is_timed_like_a_reading() -> None:
    """The bench times what the operator waits for: a refusal after the model's read counts the model's
    time (here a fake model taking 0.3 s whose answer the checks refuse), not zero; a reading is timed
    the same; anything but a refusal is a bug of the reader and is not swallowed."""
    def slow(_: str) -> str:
        time.sleep(0.3)
        return "skip rows 1 1"  # no skip asked, no row said: refused (model_checks)

    reader = InstructionReader("rules_then_llm", local=slow, model_on_unread=False)
    with pytest.raises(InstructionError):
        reader("search row carefully", 10, 10)
    refused = _timed(reader, "search row carefully", 10, 10)  # refused: timed, not raised
    assert reader.llm_calls == 2 and 0.3 <= refused < 5.0
    rules = _timed(InstructionReader("rules"), "search row 3", 10, 10)
    assert 0.0 < rules < refused

    class Broken(InstructionReader):
        def __call__(self, text: str, width: int, height: int) -> MissionSpec:
            raise RuntimeError("a reader bug")

    with pytest.raises(RuntimeError):
        _timed(Broken("rules"), "search row 3", 10, 10)
