"""The error family: kinds, codes, and that no project error is a ValueError."""

from __future__ import annotations

import pytest

from skypilot.errors import (
    EXIT_CODES,
    ErrorKind,
    InfeasibleError,
    RefusedInputError,
    SkypilotError,
    UnavailableError,
    refused_on_value_error,
)


@pytest.mark.parametrize(("cls", "code"), [
    (RefusedInputError, "REFUSED_INPUT"), (InfeasibleError, "INFEASIBLE"), (UnavailableError, "UNAVAILABLE"),
])
def test_each_kind_has_a_stable_code_and_is_no_value_error(cls, code):
    exc = cls("  two\n lines ")
    assert isinstance(exc, SkypilotError)
    assert not isinstance(exc, ValueError)
    assert exc.code == code == exc.kind.value
    assert exc.one_line() == "two lines"
    assert EXIT_CODES[exc.kind] not in (0, 1, 70)


def test_exit_codes_are_distinct_per_kind():
    assert len(set(EXIT_CODES.values())) == len(ErrorKind) == 3


def test_refused_on_value_error_wraps_a_library_value_error_only():
    with pytest.raises(RefusedInputError, match="--horizon: could not convert") as info:
        with refused_on_value_error("--horizon"):
            float("x")
    assert isinstance(info.value.__cause__, ValueError)
    with pytest.raises(InfeasibleError):  # the family passes through unchanged
        with refused_on_value_error("x"):
            raise InfeasibleError("nothing to plan")
    with pytest.raises(KeyError):  # other exceptions are not input errors
        with refused_on_value_error("x"):
            raise KeyError("bug")
