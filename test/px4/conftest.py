"""The PX4 tier: real PX4 SITL (SIH quadrotor) started per test by scripts/px4_sitl.sh.

Runs where PX4_SITL_DIR names a PX4 SITL build (``make test-px4``, docs/px4.md); elsewhere
every test here is skipped with one line saying so (CI has no PX4). Each test gets a fresh PX4
(no saved parameters, home at a cell centre of the sample field) on instance
PX4_TEST_INSTANCE (default 3) plus the pytest-xdist worker's index, so instances 0-2 stay free
for people and two workers never share ports; it is stopped after the test.
"""

from __future__ import annotations

import os
import subprocess
import time
from dataclasses import dataclass
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[2]
SCRIPT = REPO / "scripts" / "px4_sitl.sh"
# the demo's field origin; cell (c, r) has its centre at ENU (2c + 1, 2r + 1) m from it
ORIGIN = (47.397742, 8.545594)
START_TIMEOUT_S = 60


def _build() -> Path | None:
    value = os.environ.get("PX4_SITL_DIR", "")
    return Path(value) if value else None


def _skip_reason() -> str:
    build = _build()
    if build is None:
        return "PX4_SITL_DIR is not set: no PX4 SITL build (make test-px4, docs/px4.md)"
    if not (build / "bin" / "px4").is_file():
        return f"PX4_SITL_DIR={build} holds no bin/px4 (scripts/px4_sitl.sh build)"
    return ""


def home_e7(cell: tuple[int, int]) -> tuple[int, int]:
    """PX4_HOME_LAT / PX4_HOME_LON (1e-7 degrees) of a cell centre of the sample field."""
    from skypilot.mavlink import LocalProjection  # noqa: PLC0415
    from skypilot.mavlink.frames import GeoPoint  # noqa: PLC0415
    proj = LocalProjection(GeoPoint(ORIGIN[0], ORIGIN[1], 0.0))
    lat, lon = proj.reproject(2.0 * cell[1] + 1.0, 2.0 * cell[0] + 1.0)  # north, east
    return round(lat * 1e7), round(lon * 1e7)


@dataclass
class Px4:
    instance: int
    started: float          # time.monotonic() when PX4 answered on its MAVLink port
    home_cell: tuple[int, int]

    @property
    def port(self) -> int:
        return 14540 + self.instance

    @property
    def url(self) -> str:
        return f"udpin:0.0.0.0:{self.port}"

    @property
    def sysid(self) -> int:
        return self.instance + 1

    @property
    def log(self) -> Path:
        return Path(os.environ.get("PX4_STATE_DIR", "/tmp/skypilot-px4")) / str(self.instance) / "px4.log"

    def command(self, module: str, *args: str) -> str:
        """A PX4 shell command (``px4-<module> --instance N ...``, PX4's own client)."""
        client = _build() / "bin" / f"px4-{module}"  # type: ignore[operator]
        done = subprocess.run([str(client), "--instance", str(self.instance), *args],
                              check=True, capture_output=True, text=True, timeout=20)
        return done.stdout

    def param(self, name: str, value: float) -> None:
        """Set a parameter at run time."""
        self.command("param", "set", name, str(value))


def _instance() -> int:
    worker = os.environ.get("PYTEST_XDIST_WORKER", "")
    index = int(worker[2:]) if worker.startswith("gw") and worker[2:].isdigit() else 0
    return int(os.environ.get("PX4_TEST_INSTANCE", "3")) + index


@pytest.fixture
def px4_factory():
    """``start(*params, home_cell=(1, 1), range_height=True, vision=False)``: a fresh PX4 (``vision``:
    ``px4_sitl.sh run --vision``, EKF2 on the companion's pose, GPS off); stopped after the test."""
    reason = _skip_reason()
    if reason:
        pytest.skip(reason)
    n = _instance()
    running: list[int] = []

    def start(*params: str, home_cell: tuple[int, int] = (1, 1), range_height: bool = True,
              vision: bool = False) -> Px4:
        lat, lon = home_e7(home_cell)
        args = [str(SCRIPT), "run", "-i", str(n), "--timeout", str(START_TIMEOUT_S)]
        args += ["--range-height"] if range_height else []
        args += ["--vision"] if vision else []
        for p in params:
            args += ["-p", p]
        env = {**os.environ, "PX4_HOME_LAT": str(lat), "PX4_HOME_LON": str(lon)}
        subprocess.run([str(SCRIPT), "stop", "-i", str(n)], check=True, capture_output=True, env=env)
        done = subprocess.run(args, capture_output=True, text=True, env=env,
                              timeout=START_TIMEOUT_S + 30)
        assert done.returncode == 0, f"PX4 did not start: {done.stderr.strip()}"
        running.append(n)
        return Px4(n, time.monotonic(), home_cell)

    yield start
    for i in running[-1:]:
        subprocess.run([str(SCRIPT), "stop", "-i", str(i)], capture_output=True, timeout=30)


@dataclass
class VisionFlight:
    """A PX4 on external vision (GPS off) with the bridge streaming SIH's truth + noise as the
    localizer's pose (test/fixtures/px4/truth_feeder.py), PX4 ready: what both vision tests fly."""

    px4: Px4
    bridge: object       # skypilot.mavlink.VehicleBridge
    feeder: object       # truth_feeder.TruthFeeder
    since: float         # wall clock before the bridge opened (the flight log after it)
    closed: bool = False

    def close(self) -> None:
        if not self.closed:
            self.closed = True
            self.feeder.close()  # type: ignore[attr-defined]
            self.bridge.close()  # type: ignore[attr-defined]


@pytest.fixture
def vision_flight(px4_factory):
    """``start(link_mode)``: PX4 (--vision, home (1, 1)), the bridge (vision on, 2 m/s, 1.5 m,
    origin the field's) and the truth feeder, waited until PX4 has a position from the poses;
    closed after the test (``close`` may come earlier: it is the test's to call first)."""
    import importlib.util  # noqa: PLC0415
    import sys  # noqa: PLC0415

    from skypilot.mavlink import BridgeConfig, LinkConfig, SafetyLimits, VehicleBridge  # noqa: PLC0415
    from skypilot.mavlink.vision import VisionConfig  # noqa: PLC0415
    spec = importlib.util.spec_from_file_location("truth_feeder", REPO / "test" / "fixtures" / "px4" / "truth_feeder.py")
    feeders = sys.modules.setdefault("truth_feeder", importlib.util.module_from_spec(spec))
    spec.loader.exec_module(feeders)
    flights: list[VisionFlight] = []

    def start(link_mode: str) -> VisionFlight:
        px4 = px4_factory(home_cell=(1, 1), vision=True)
        cfg = BridgeConfig(link=LinkConfig(url=px4.url, gcs_heartbeat=True), link_mode=link_mode,
                           origin_lat=ORIGIN[0], origin_lon=ORIGIN[1], limits=SafetyLimits(max_speed_m_s=2.0),
                           altitude_m=1.5, arm_timeout_s=90.0, vision=VisionConfig("on"))
        since = time.time()
        bridge = VehicleBridge(cfg).open()
        deadline = time.monotonic() + 30.0
        while not bridge.vision.wanted and time.monotonic() < deadline:
            time.sleep(0.1)
        assert bridge.vision.wanted, bridge.status().vision
        flight = VisionFlight(px4, bridge, feeders.TruthFeeder(bridge, px4.instance), since)
        flights.append(flight)
        assert bridge.wait_ready(60.0), f"PX4 has no position on vision: {bridge.status().vision} (log {px4.log})"
        return flight

    yield start
    for flight in flights:
        flight.close()
