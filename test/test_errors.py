"""The error family: kinds, codes, and that no project error is a ValueError."""

from __future__ import annotations

import pytest

from skypilot.errors import (
    EXIT_ERROR,
    EXIT_FAULT,
    ErrorKind,
    InfeasibleError,
    RefusedInputError,
    SkypilotError,
    UnavailableError,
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


def test_the_kinds_are_three():
    assert [k.value for k in ErrorKind] == ["REFUSED_INPUT", "INFEASIBLE", "UNAVAILABLE"]


# --- the CLI: the family is one line and exit 2; anything else is a fault with its traceback ----

def _broken_planner(monkeypatch, exc: BaseException) -> None:
    """The lawnmower planner's plan() raises ``exc``: a bug inside a planner, not an input."""
    from skypilot.planners import make_planner

    def plan(self, *args, **kwargs):
        raise exc

    monkeypatch.setattr(type(make_planner("lawnmower")), "plan", plan)


@pytest.mark.parametrize("bug", [
    ValueError("operands could not be broadcast together with shapes (3,) (4,)"),  # numpy-like, a ValueError
    KeyError("visits"),
    TypeError("unsupported operand type(s) for +: 'int' and 'NoneType'"),
])
def test_a_planner_bug_is_a_fault_with_its_traceback_not_a_refusal(monkeypatch, capsys, sample_map, bug):
    from skypilot import cli

    _broken_planner(monkeypatch, bug)
    rc = cli.main(["plan", "--map", str(sample_map), "--start", "0,0", "--planner", "lawnmower"])
    err = capsys.readouterr().err
    assert rc == EXIT_FAULT == 70
    assert "Traceback (most recent call last)" in err and f"{type(bug).__name__}: " in err
    assert "in plan\n" in err  # the frame that raised is shown
    assert "internal error (a bug, not your input)" in err.splitlines()[-1]


def test_a_refusal_inside_a_planner_stays_one_line_exit_2(monkeypatch, capsys, sample_map):
    from skypilot import cli

    _broken_planner(monkeypatch, InfeasibleError("2 free cells are walled in"))
    rc = cli.main(["plan", "--map", str(sample_map), "--start", "0,0", "--planner", "lawnmower"])
    err = capsys.readouterr().err
    assert rc == EXIT_ERROR == 2
    assert len(err.splitlines()) == 1 and err.startswith("skypilot plan: error: ")
    assert "2 free cells are walled in" in err and "Traceback" not in err


def test_walled_in_cells_are_infeasible_and_still_a_map_error():
    from skypilot.grid import GridError, GridMap
    from skypilot.planners.problem import check_reachable

    grid = GridMap.from_text("..#.\n..#.")  # column 3 is walled off from the start
    with pytest.raises(InfeasibleError, match=r"2 free cell\(s\) unreachable from start \(0, 0\)") as info:
        check_reachable(grid, (0, 0))
    assert isinstance(info.value, GridError) and info.value.code == "INFEASIBLE"


# --- a node: the bridge's configure (a lifecycle transition) -----------------------------------

def _bridge_harness(monkeypatch, url: str, bug: BaseException | None):
    pytest.importorskip("rclpy", reason="needs rclpy")
    pytest.importorskip("skypilot_msgs", reason="needs the built workspace (make setup)")
    from skypilot_bridge import mavlink_bridge_node as bn
    from test_bridge_node import Harness

    if bug is not None:
        def check_field(self, bridge):
            raise bug
        monkeypatch.setattr(bn.MavlinkBridgeNode, "_check_field", check_field)
    return Harness({"url": url, "autostart": False, "configure_timeout_s": 0.5})


def test_a_bug_in_the_bridge_configure_is_logged_with_its_traceback_and_counted(monkeypatch, capfd):
    from rclpy.lifecycle import TransitionCallbackReturn

    h = _bridge_harness(monkeypatch, "udpin:127.0.0.1:0", KeyError("field_geometry"))
    try:
        assert h.node.on_configure(None) == TransitionCallbackReturn.FAILURE
        assert h.node.faults.values() == {"faults": 1, "faults_configure": 1}
        assert h.node.health.values["faults"] == "1"
        assert h.node._closed_message == "configure failed: internal error in configure: KeyError: 'field_geometry'"
        err = capfd.readouterr().err
        assert "Traceback (most recent call last)" in err and "in check_field" in err
    finally:
        h.close()


def test_a_link_that_cannot_open_is_a_refusal_not_a_fault(monkeypatch):
    from rclpy.lifecycle import TransitionCallbackReturn

    h = _bridge_harness(monkeypatch, "udpout:nohost.invalid:14540", None)
    try:
        assert h.node.on_configure(None) == TransitionCallbackReturn.FAILURE
        assert h.node.faults.total == 0 and "faults" not in h.node.health.values
        assert h.node._closed_message == "configure failed: cannot open udpout:nohost.invalid:14540: unknown host 'nohost.invalid'"
    finally:
        h.close()
