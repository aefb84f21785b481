"""The flight process's priority by default: raised beside a real autopilot, not beside the simulated
PX4, which runs in the demo's own process (ranked below the flight process, the stand-in autopilot was
starved and its 1 s offboard-loss failsafe ended demos on a quiet machine)."""

from __future__ import annotations

import pytest

from skypilot_bringup.mission_demo import default_flight_priority, main
from skypilot_bringup.os_priority import DEFAULT_PRIORITY, Priority


def test_a_real_autopilot_gets_the_raised_priority() -> None:
    assert default_flight_priority("udpin:0.0.0.0:14540") == DEFAULT_PRIORITY
    assert Priority.parse(default_flight_priority("udpin:0.0.0.0:14540")) == Priority.parse("nice:-10")


def test_the_simulated_px4_gets_none() -> None:
    assert default_flight_priority("") == "off"


def test_a_bad_priority_is_still_refused_in_one_line(capsys: pytest.CaptureFixture[str]) -> None:
    with pytest.raises(SystemExit) as exc:
        main(["--map", "config/maps/sample_field.yaml", "--flight-priority", "nice:banana"])
    assert exc.value.code == 2
    assert "--flight-priority" in capsys.readouterr().err
