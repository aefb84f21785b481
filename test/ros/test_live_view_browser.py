"""The console page in headless Chromium (Debian's chromium + chromium-driver, driven by
selenium) during a real mission_demo: the drone drawn moving where the vehicle is, covered
cells growing, an instruction typed, read back and re-planned; a screenshot under out/."""

from __future__ import annotations

import json
import math
import os
import re
import signal
import subprocess
import time
import urllib.request
from pathlib import Path

import pytest
from PIL import Image

pytestmark = pytest.mark.ros  # about 16 s (a mission_demo and Chromium): the fast tier

REPO = Path(__file__).resolve().parents[2]
CHROMIUM, DRIVER = Path("/usr/bin/chromium"), Path("/usr/bin/chromedriver")
NO_FLY = "cover the whole field, never enter the no-fly zone at (9, 9)"
COVERED = (129, 199, 132)  # skypilot.view.picture.COLOURS[COVERED]
DRONE = (255, 204, 0)

webdriver = pytest.importorskip("selenium.webdriver", reason="selenium is not installed (requirements/core.txt)")
if not (CHROMIUM.exists() and DRIVER.exists()):
    pytest.skip("Debian chromium / chromium-driver not installed (scripts/setup_browser.sh needs root and apt)",
                allow_module_level=True)

# JavaScript run in the page: covered cells as drawn (the canvas's pixels, one per cell)
COUNT_COVERED = """
const v = window.skypilotView, f = v.snap && v.snap.field, t = v.transform;
if (!f || !t) return -1;
const ctx = document.getElementById('field').getContext('2d');
let n = 0;
for (let y = 0; y < f.height; y++) for (let x = 0; x < f.width; x++) {
  // a cell's inner top-left corner: the plan, the track and the sweeps run through its middle
  const d = ctx.getImageData(t.margin + x * t.cell + 3, t.margin + (f.height - 1 - y) * t.cell + 3, 1, 1).data;
  if (Math.abs(d[0] - arguments[0]) < 8 && Math.abs(d[1] - arguments[1]) < 8 && Math.abs(d[2] - arguments[2]) < 8) n++;
}
return n;
"""
DRONE_PIXEL = """
const v = window.skypilotView; if (!v.drone) return null;
// half a radius behind the drone's centre (the heading tick runs ahead of it)
const back = Math.max(5, v.transform.cell / 4) / 2, yaw = v.snap.pose.yaw;
const d = document.getElementById('field').getContext('2d')
  .getImageData(v.drone.px - Math.cos(yaw) * back, v.drone.py + Math.sin(yaw) * back, 1, 1).data;
return {drawn: v.drone, pose: v.snap.pose, rgb: [d[0], d[1], d[2]], resolution: v.snap.field.resolution};
"""


@pytest.fixture(scope="module")
def demo(tmp_path_factory):
    out = tmp_path_factory.mktemp("demo")
    env = {**os.environ, "SKYPILOT_VIEW_PORT": "0", "SKYPILOT_FOXGLOVE_PORT": "0"}
    proc = subprocess.Popen(
        ["install/skypilot_bringup/lib/skypilot_bringup/mission_demo", "--map", "config/maps/sample_field.yaml",
         "--start", "0,0", "--instruction", "cover the whole field", "--time-scale", "1", "--out", str(out),
         "--record", "none", "--view", "--view-hold"],
        cwd=REPO, env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, start_new_session=True)
    url = None
    deadline = time.monotonic() + 120
    while url is None and time.monotonic() < deadline and proc.poll() is None:
        line = proc.stdout.readline()
        if m := re.search(r"live view: console (http://\S+)", line):
            url = m.group(1)
    assert url, "mission_demo printed no console URL"
    try:
        yield url
    finally:
        os.killpg(proc.pid, signal.SIGINT)  # Ctrl-C: the demo lands the vehicle and stops
        try:
            proc.wait(timeout=60)
        except subprocess.TimeoutExpired:
            os.killpg(proc.pid, signal.SIGKILL)
            proc.wait()
        proc.stdout.close()


@pytest.fixture(scope="module")
def browser():
    options = webdriver.ChromeOptions()
    options.binary_location = str(CHROMIUM)
    for arg in ("--headless=new", "--no-sandbox", "--disable-gpu", "--disable-dev-shm-usage", "--window-size=1200,900"):
        options.add_argument(arg)
    driver = webdriver.Chrome(service=webdriver.ChromeService(str(DRIVER)), options=options)
    try:
        yield driver
    finally:
        driver.quit()


def _wait(condition, timeout_s: float = 60.0, what: str = ""):
    deadline = time.monotonic() + timeout_s
    while time.monotonic() < deadline:
        value = condition()
        if value:
            return value
        time.sleep(0.1)
    raise AssertionError(f"timed out after {timeout_s:.0f} s waiting for {what}")


def _pose(url: str) -> dict:
    with urllib.request.urlopen(url + "api/state", timeout=5) as r:
        return json.load(r)["pose"]


def _drawn_near_the_latest(browser, demo: str) -> dict | None:
    """The drone's drawing when the view's pose read right after it lies within a cell of it."""
    d = browser.execute_script(DRONE_PIXEL)
    if not d:
        return None
    fresh = _pose(demo)
    return d if math.dist((d["drawn"]["x"], d["drawn"]["y"]), (fresh["x"], fresh["y"])) < d["resolution"] else None


def test_console_shows_the_mission_live_and_takes_an_instruction(demo, browser):
    browser.get(demo)
    # drawn where the vehicle is: the drawing's own pose to the pixel, and the view's latest pose
    # (read right after it) within a cell. Waited for, not asserted once: at a load of 12-18 one
    # drawing lagged the vehicle by 2.8 m (session 17); a page stuck on an old pose never matches
    first = _wait(lambda: _drawn_near_the_latest(browser, demo), what="the drone drawn within a cell of its pose")
    assert math.dist((first["drawn"]["x"], first["drawn"]["y"]), (first["pose"]["x"], first["pose"]["y"])) < 0.05
    assert all(abs(a - b) < 30 for a, b in zip(first["rgb"], DRONE)), first["rgb"]

    covered0 = browser.execute_script(COUNT_COVERED, *COVERED)
    _wait(lambda: (d := browser.execute_script(DRONE_PIXEL)) and math.dist(
        (d["drawn"]["x"], d["drawn"]["y"]), (first["drawn"]["x"], first["drawn"]["y"])) > 3.0 and d,
        what="the drone drawn 3 m further")
    _wait(lambda: _drawn_near_the_latest(browser, demo), what="the moved drone drawn within a cell of its pose")
    _wait(lambda: browser.execute_script(COUNT_COVERED, *COVERED) > covered0 + 1, what="more covered cells drawn")

    plan_before = browser.execute_script("return window.skypilotView.snap.plan.plan_id")
    box = browser.find_element("id", "instruction")
    box.clear()
    box.send_keys(NO_FLY)
    browser.find_element("id", "send").click()
    understood = _wait(lambda: (t := browser.find_element("id", "understood").text) and "(9, 9)" in t and t,
                       what="the instruction read back")
    assert "avoid" in understood
    _wait(lambda: browser.execute_script("return window.skypilotView.snap.plan.plan_id") > plan_before,
          what="a new plan")
    assert "#" in browser.find_element("id", "plan").text
    assert browser.find_element("id", "link").text.startswith("live")

    shot = REPO / "out" / "live_view" / "console.png"
    shot.parent.mkdir(parents=True, exist_ok=True)
    browser.save_screenshot(str(shot))
    img = Image.open(shot).convert("RGB")
    raw = img.tobytes()
    greens = sum(1 for i in range(0, len(raw), 3) if all(abs(raw[i + k] - COVERED[k]) < 8 for k in range(3)))
    assert greens > 2000, f"the screenshot shows {greens} covered-cell pixels"


def test_page_reconnects_after_a_link_drop_and_says_when_its_data_is_stale(browser):
    """The console server alone (skypilot.view.console): stopped, the page says offline; back on
    the same port, it reconnects by itself; a pose that stopped coming is called stale."""
    from skypilot.view.console import ConsoleServer
    from skypilot.view.guard import CommandGate
    from skypilot.view.state import Field, ViewState

    state = ViewState()
    state.set_field(Field(4, 4, 2.0, (0.0, 0.0), [False] * 16, [1] + [0] * 15))
    state.set_pose(1.0, 1.0, 0.0)
    static = REPO / "skypilot_view" / "skypilot_view" / "static"

    def serve(port: int) -> ConsoleServer:
        return ConsoleServer("127.0.0.1", port, static, state, CommandGate(), dict, dict).start()

    server = serve(0)
    port = server.port
    badge = lambda: browser.find_element("id", "link").text  # noqa: E731
    browser.get(f"http://127.0.0.1:{port}/")
    # the pose kept fresh while the page loads: a load slower than the page's stale limit (the
    # base run of session 17, load 8-14) showed "stale" and never "live"
    _wait(lambda: state.set_pose(1.0, 1.0, 0.0) or badge() == "live", 60, "the badge live")
    server.stop()
    _wait(lambda: badge().startswith("offline"), 20, "the badge offline")
    server = serve(port)
    try:
        # back, and the pose set above is older than 2 s by now: the data is stale
        _wait(lambda: badge().startswith("stale: no vehicle pose"), 20, "the badge stale after the reconnect")
        state.set_pose(3.0, 3.0, 0.0)
        _wait(lambda: badge() == "live", 20, "the badge live with a fresh pose")
    finally:
        server.stop()
