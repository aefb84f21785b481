"""The live view's core (skypilot.view): cell classes, the command gate, the console server's
token check from a non-loopback client, and mission.png's track and sweeps read back in pixels."""

from __future__ import annotations

import json
import socket
import urllib.error
import urllib.request
from pathlib import Path

import pytest
from PIL import Image

from skypilot.errors import RefusedInputError
from skypilot.grid import load_map
from skypilot.render import SWEEP_COLOUR, TRACK_COLOUR, plot_mission
from skypilot.view.console import ConsoleServer
from skypilot.view.guard import CommandGate, RateLimiter, Refused, check_bind, client_message
from skypilot.view.picture import CellClass, classify, rgb_north_up
from skypilot.view.state import Field, ViewState, focus_sweeps

STATIC = Path(__file__).resolve().parents[1] / "skypilot_view" / "skypilot_view" / "static"


def test_cells_are_classified_detected_obstacle_no_fly_covered_free():
    obstacles = [False, True, True, False, False, False]
    prior = [False, True, False, False, False, False]
    visits = [1, 0, 0, 0, 2, 0]
    classes = classify(3, 2, obstacles, visits, prior, no_fly={(0, 1)})
    assert classes == [CellClass.COVERED, CellClass.OBSTACLE, CellClass.DETECTED,
                       CellClass.NO_FLY, CellClass.COVERED, CellClass.FREE]
    image = rgb_north_up(3, 2, classes, scale=2)
    assert len(image) == 3 * 2 * 2 * 2 * 3
    assert image[:3] == bytes((239, 83, 80))  # top-left pixel: cell (0, 1), the north row, no-fly
    with pytest.raises(RefusedInputError, match="needs 6 cells"):
        classify(3, 2, obstacles[:5], visits)


def test_rate_limiter_allows_a_burst_then_the_rate():
    now = [0.0]
    limiter = RateLimiter(rate_hz=1.0, burst=3, clock=lambda: now[0])
    assert [limiter.allow("a") for _ in range(5)] == [True, True, True, False, False]
    assert limiter.allow("b")  # each client its own bucket
    now[0] += 1.0
    assert limiter.allow("a") and not limiter.allow("a")


def test_gate_checks_token_rate_and_text_and_counts_each_refusal():
    gate = CommandGate(token="s3cret", limiter=RateLimiter(rate_hz=0.001, burst=2))
    with pytest.raises(Refused, match="token"):
        gate.instruction("c", None, "cover the whole field")
    with pytest.raises(Refused, match="token"):
        gate.command("c", "wrong", "land")
    assert gate.instruction("c", "s3cret", "  cover   the whole field ") == "cover the whole field"
    with pytest.raises(Refused, match="too long"):
        gate.instruction("c", "s3cret", "x" * 5000)
    with pytest.raises(Refused, match="too many"):
        gate.command("c", "s3cret", "land")
    assert gate.counters.values() == {"instructions": 1, "refused_rate": 1, "refused_text": 1, "refused_token": 2}
    with pytest.raises(Refused, match="JSON object"):
        client_message(gate, b"\xff\xfe")
    assert client_message(gate, b'{"data": "hi", "token": "t"}') == ("hi", "t")


def test_bind_policy_loopback_open_network_needs_allow_remote_and_token():
    check_bind("127.0.0.1", False, "")
    check_bind("::1", False, "")
    with pytest.raises(RefusedInputError, match="allow_remote"):
        check_bind("0.0.0.0", False, "tok")
    with pytest.raises(RefusedInputError, match="token"):
        check_bind("0.0.0.0", True, "")
    check_bind("0.0.0.0", True, "tok")


def test_focus_sweeps_are_the_waypoint_runs_off_the_cell_centres():
    fld = Field(4, 1, 2.0, (0.0, 0.0), [False] * 4, [0] * 4)
    centre = [fld.centre((0, 0)), fld.centre((1, 0))]
    sweep = [(4.5, 0.5), (5.5, 0.5), (5.5, 1.5), (4.5, 1.5)]
    assert focus_sweeps(fld, [*centre, *sweep, fld.centre((3, 0))]) == [sweep]


def _own_address() -> str:
    """This machine's address on its network (not loopback), as a remote client would reach it."""
    with socket.socket(socket.AF_INET, socket.SOCK_DGRAM) as s:
        try:
            s.connect(("192.0.2.1", 9))  # no packet is sent: only the route is looked up
            addr = s.getsockname()[0]
        except OSError:
            addr = "127.0.0.1"
    if addr.startswith("127."):
        pytest.skip("this machine has no non-loopback IPv4 address to test a remote client from")
    return addr


def test_console_without_the_token_a_network_client_cannot_command(tmp_path):
    sent: list[str] = []
    gate = CommandGate(token="field-token")
    check_bind("0.0.0.0", True, gate.token)
    server = ConsoleServer("0.0.0.0", 0, STATIC, ViewState(), gate,
                           on_instruction=lambda t: (sent.append(t), {"published": t})[1],
                           on_command=lambda n: (sent.append(n), {"message": n})[1]).start()
    base = f"http://{_own_address()}:{server.port}"

    def post(path: str, body: dict, token: str | None = None, raw: bytes | None = None) -> int:
        headers = {"Content-Type": "application/json", **({"X-Skypilot-Token": token} if token else {})}
        req = urllib.request.Request(base + path, data=raw if raw is not None else json.dumps(body).encode(),
                                     headers=headers)
        try:
            with urllib.request.urlopen(req, timeout=5) as r:
                return r.status
        except urllib.error.HTTPError as exc:
            return exc.code

    try:
        with urllib.request.urlopen(base + "/api/state", timeout=5) as r:  # viewing is open
            assert json.load(r)["server"]["token_required"] is True
        with urllib.request.urlopen(base + "/", timeout=5) as r:
            assert b"<canvas" in r.read()
        assert post("/api/instruction", {"text": "cover the whole field"}) == 403
        assert post("/api/command", {"name": "land"}) == 403
        assert post("/api/command", {"name": "land", "token": "guess"}) == 403
        assert sent == []
        assert post("/api/instruction", {"text": "cover the whole field"}, token="field-token") == 200
        assert post("/api/command", {"name": "land", "token": "field-token"}) == 200
        assert post("/api/command", {"name": "selfdestruct"}, token="field-token") == 400
        assert post("/api/instruction", {}, token="field-token", raw=b"[1, 2") == 400
        assert post("/api/instruction", {}, token="field-token", raw=b"x" * 20_000) == 413
        assert sent == ["cover the whole field", "land"]
        with pytest.raises(urllib.error.HTTPError):
            urllib.request.urlopen(base + "/static/../../setup.py", timeout=5)
        counts = gate.counters.values()
        assert counts["refused_token"] == 3 and counts["refused_malformed"] == 1 and counts["refused_oversized"] == 1
    finally:
        server.stop()


def _near(rgb: tuple[int, ...], want: tuple[int, int, int], tol: int = 40) -> bool:
    return all(abs(a - b) <= tol for a, b in zip(rgb[:3], want))


def test_mission_png_draws_the_flown_track_and_the_focus_sweeps(tmp_path, sample_map):
    grid = load_map(sample_map)
    r = grid.resolution
    # a known sweep across cell (5, 0): four sub-cell rows, and a flown track along row y = 9
    sweep = [(5 * r + 0.5, 0.5), (5 * r + 1.5, 0.5), (5 * r + 1.5, 1.5), (5 * r + 0.5, 1.5)]
    track = [(0.5 + 0.1 * i, 9 * r + 1.0) for i in range(150)]
    out = tmp_path / "mission.png"
    picture = plot_mission(grid, [(0, 0), (1, 0)], out, track=track, sweeps=[sweep])
    img = Image.open(out).convert("RGB")
    assert img.size == (picture.width, picture.height)
    on_sweep = [img.getpixel(picture.to_pixel(sweep[0][0] + t * (sweep[1][0] - sweep[0][0]), 0.5))
                for t in (0.2, 0.4, 0.6, 0.8)]
    assert all(_near(p, SWEEP_COLOUR) for p in on_sweep), on_sweep
    on_track = [img.getpixel(picture.to_pixel(x, y)) for x, y in track[20:140:20] if grid.is_free((int(x // r), int(y // r)))]
    assert on_track and all(_near(p, TRACK_COLOUR, 60) for p in on_track), on_track
    # and the control: nowhere near the sweep is the picture magenta
    away = img.getpixel(picture.to_pixel(1.0, 5 * r + 1.0))
    assert not _near(away, SWEEP_COLOUR)


def test_foxglove_layout_opens_every_channel_and_publishes_instructions():
    layout = json.loads((Path(__file__).resolve().parents[1] / "config" / "foxglove" / "skypilot_live.json").read_text())

    def panels(node):
        return [node] if isinstance(node, str) else [*panels(node["first"]), *panels(node["second"])]

    shown = panels(layout["layout"])
    assert sorted(shown) == sorted(layout["configById"])  # every panel configured is laid out, and back
    text = json.dumps(layout["configById"])
    from skypilot.view.foxglove_json import CHANNELS, INSTRUCTION_TOPIC

    missing = [c.topic for c in CHANNELS if f"/skypilot/{c.topic}" not in text]
    assert missing == [], f"the layout shows no panel for {missing}"
    assert layout["configById"]["Publish!instruction"]["topicName"] == INSTRUCTION_TOPIC
