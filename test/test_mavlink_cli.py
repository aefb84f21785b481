"""``skypilot mavlink upload`` and ``skypilot sim vehicle`` through the real CLI entry point."""

import json
import threading

import pytest

from skypilot.cli import main
from skypilot.commands.mavlink import load_plan_cells
from skypilot.errors import RefusedInputError
from skypilot.mavlink.frames import FieldFrame, GeoPoint
from skypilot.mavlink.mission import MissionItem

from test_mavlink_support import lawnmower, start_sim

ORIGIN = "47.397742,8.545594"


def _plan(tmp_path, cells, form="list"):
    path = tmp_path / "plan.json"
    if form == "list":
        data = [list(c) for c in cells]
    else:
        data = {"plan_id": 3, "cells": [{"x": x, "y": y} for x, y in cells]}
    path.write_text(json.dumps(data))
    return path


def test_upload_plan_file_to_sim(tmp_path, capsys):
    sim = start_sim()
    try:
        path = _plan(tmp_path, lawnmower(10, 2), form="pathplan")
        rc = main(["mavlink", "upload", "--url", sim.url_for_client, "--origin", ORIGIN,
                   "--plan", str(path), "--connect-timeout", "5"])
        out = capsys.readouterr().out
        assert rc == 0, out
        # DO_CHANGE_SPEED, the first two cells, then one item at each straight run's end:
        # (9, 0), (9, 1), (0, 1) (mission_straight_legs, the default); the 16 m run to (9, 0), the
        # plan's edge, turns there: split at (6, 0), its last 6 m slowed (mission_speed: a
        # DO_CHANGE_SPEED before (9, 0), one back to cruise after it)
        assert "uploaded (9 items" in out and "verified" in out
        mission = sim.snapshot()["mission"]
        assert len(mission) == 9 and all(isinstance(i, MissionItem) for i in mission)
        assert [i.command for i in mission] == [178, 16, 16, 16, 178, 16, 178, 16, 16]
        # item 1 is cell (0, 0): its centre, 1 m east and 1 m north of the given origin
        lat, lon = FieldFrame(GeoPoint(47.397742, 8.545594)).cell_to_geo((0, 0))
        assert (mission[1].x, mission[1].y) == (round(lat * 1e7), round(lon * 1e7))
        assert mission[1].x > 473977420 and mission[1].y > 85455940
    finally:
        sim.stop()


def test_upload_rejects_plan_outside_field_without_connecting(tmp_path, capsys):
    sim = start_sim()
    try:
        path = _plan(tmp_path, [(0, 0), (1, 0), (1, -1)])
        rc = main(["mavlink", "upload", "--url", sim.url_for_client, "--origin", ORIGIN,
                   "--plan", str(path)])
        assert rc == 1
        assert "outside the geofence" in capsys.readouterr().out
        assert sim.received["HEARTBEAT"] == 0  # the link was never even opened
    finally:
        sim.stop()


def test_user_errors_exit_2(tmp_path, capsys):
    path = _plan(tmp_path, [(0, 0)])
    assert main(["mavlink", "upload", "--url", "udpout:127.0.0.1:9", "--origin", "north",
                 "--plan", str(path)]) == 2
    assert main(["mavlink", "upload", "--url", "tcp:x:1", "--origin", ORIGIN, "--plan", str(path)]) == 2
    assert main(["mavlink", "upload", "--url", "udpout:127.0.0.1:9", "--origin", ORIGIN,
                 "--plan", str(tmp_path / "missing.json")]) == 2
    bad = tmp_path / "bad.json"
    bad.write_text('[[0, 0.5]]')
    assert main(["mavlink", "upload", "--url", "udpout:127.0.0.1:9", "--origin", ORIGIN,
                 "--plan", str(bad)]) == 2
    assert "error" in capsys.readouterr().err


def test_upload_reports_no_autopilot(tmp_path, capsys):
    path = _plan(tmp_path, [(0, 0)])
    rc = main(["mavlink", "upload", "--url", "udpin:127.0.0.1:0", "--origin", ORIGIN,
               "--plan", str(path), "--connect-timeout", "0.5"])
    assert rc == 1 and "no autopilot heard" in capsys.readouterr().out


def test_load_plan_forms(tmp_path):
    assert load_plan_cells(_plan(tmp_path, [(1, 2), (2, 2)])) == [(1, 2), (2, 2)]
    assert load_plan_cells(_plan(tmp_path, [(1, 2)], form="pathplan")) == [(1, 2)]
    (tmp_path / "x.json").write_text('{"nope": 1}')
    with pytest.raises(RefusedInputError):
        load_plan_cells(tmp_path / "x.json")


def test_sim_vehicle_command_runs_and_stops(capsys):
    rc = {}
    t = threading.Thread(target=lambda: rc.setdefault("rc", main(
        ["sim", "vehicle", "--url", "udpin:127.0.0.1:0", "--duration", "0.5"])))
    t.start()
    t.join(timeout=5)
    assert rc.get("rc") == 0
    out = capsys.readouterr().out
    assert "sim vehicle 1/1" in out and "AUTO.LOITER" in out
    assert main(["sim", "vehicle", "--speed", "-1", "--duration", "0.1"]) == 2
