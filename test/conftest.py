"""Shared fixtures. ROS tests get a DDS domain of their own so parallel runs never cross-talk."""

from __future__ import annotations

import contextlib
import gc
import os
import socket
import tempfile
import warnings
from collections.abc import Iterator
from pathlib import Path

import pytest
from hypothesis import HealthCheck, settings

REPO = Path(__file__).resolve().parents[1]
SAMPLE_MAP = REPO / "config" / "maps" / "sample_field.yaml"


def real_data_dir() -> Path:
    """Outside data (real rosbag2 bags, a real lidar log): $SKYPILOT_REAL_DATA when set, else
    shared/data/real beside the repository (the workspace layout). Nothing else is guessed: a
    clone elsewhere sets the variable, or the tests that need the data skip and say why."""
    env = os.environ.get("SKYPILOT_REAL_DATA", "")
    return Path(env) if env else REPO.parent / "shared" / "data" / "real"


REAL_DATA = real_data_dir()


DOMAIN_SLOT = 4  # domains a run may use: one per xdist worker (make test runs 3)


def _claim_domain_base(seed: int) -> int:
    """A block of DOMAIN_SLOT domains no other Skypilot run on this host holds (demos,
    replays and test runs share one pool of lock files: skypilot.domain), locked while the
    controller lives. All held: one of them anyway (cross-talk possible, very unlikely)."""
    from skypilot.domain import claim_free  # noqa: PLC0415

    return claim_free(DOMAIN_SLOT, seed)[0]


def ros_domain_id() -> int:
    """One DDS domain per pytest process. The first pytest process of a run (a plain run, or
    pytest-xdist's controller: ``make test`` runs workers gw0, gw1, ...) claims a slot of
    domains, or takes ROS_DOMAIN_ID when the caller set one, and leaves its base in the
    environment its workers inherit; each worker adds its index, so two workers never share a
    domain (one worker's nodes would hear the other's)."""
    worker = os.environ.get("PYTEST_XDIST_WORKER", "")
    index = int(worker[2:]) if worker.startswith("gw") and worker[2:].isdigit() else 0
    if "SKYPILOT_TEST_DOMAIN_BASE" not in os.environ:
        given = os.environ.get("ROS_DOMAIN_ID", "")
        run = os.getppid() if worker else os.getpid()  # a worker's parent is the run's controller
        base = int(given) if given.isdigit() else _claim_domain_base(run)
        os.environ["SKYPILOT_TEST_DOMAIN_BASE"] = str(base)
    base = int(os.environ["SKYPILOT_TEST_DOMAIN_BASE"])
    return (base + index) % 102  # 0-101: the domains whose DDS ports fit beside Linux's ephemeral range


# Property tests: no per-example deadline and no too-slow health check (a loaded CI box is slower;
# the examples' counts, not their speed, are what the tests fix)
settings.register_profile("skypilot", deadline=None, suppress_health_check=[HealthCheck.too_slow])
settings.load_profile("skypilot")


# Set before any rclpy.init(); discovery kept on this host.
os.environ["ROS_DOMAIN_ID"] = str(ros_domain_id())
os.environ.setdefault("ROS_AUTOMATIC_DISCOVERY_RANGE", "LOCALHOST")


def _bypass_proxy_for_this_host() -> None:
    """The servers tests talk to are on this host (the live view's console and Foxglove, a loopback
    OpenAI server), and urllib, httpx and websockets route through a CI's http(s)_proxy unless
    no_proxy names the host (with a dead proxy set, test_live_view_core's client failed: "No route
    to host"). Other hosts (pip in the slow tier) keep the proxy."""
    names = ["127.0.0.1", "localhost", "::1"]
    with socket.socket(socket.AF_INET, socket.SOCK_DGRAM) as s:
        with contextlib.suppress(OSError):
            s.connect(("192.0.2.1", 9))  # only a route lookup: this host's address on its network
            names.append(s.getsockname()[0])
    for key in ("no_proxy", "NO_PROXY"):
        given = [n for n in os.environ.get(key, "").split(",") if n.strip()]
        os.environ[key] = ",".join(given + [n for n in names if n not in given])


_bypass_proxy_for_this_host()


def _writable_ros_log_dir() -> None:
    """rclpy.init raises "failed to initialize logging" where ~/.ros/log cannot be made (HOME unset
    or read-only, as in some CI sandboxes): every ROS test failed so (checked, HOME=/proc/x). There
    the nodes' logs go to the temp directory; subprocesses inherit it."""
    if os.environ.get("ROS_LOG_DIR") or os.environ.get("ROS_HOME"):
        return
    log = Path(os.environ.get("HOME") or "/nonexistent") / ".ros" / "log"
    with contextlib.suppress(OSError):
        log.mkdir(parents=True, exist_ok=True)
    if not (log.is_dir() and os.access(log, os.W_OK | os.X_OK)):
        os.environ["ROS_LOG_DIR"] = str(Path(tempfile.gettempdir()) / f"skypilot-test-ros-log-{os.getuid()}")


_writable_ros_log_dir()

# Seconds per file in the fast tier (the summary's "heaviest files" of the last clean clone,
# session 20's cc37: `git clone` + `make test`, three workers on this 2-core machine with the PX4
# tier beside it, 15 min 22 s; cc35's list of session 19 before it).
# pytest-xdist's loadfile hands out files in collection order, and alphabetically the heaviest
# came last, so one worker ran them alone at the end; heaviest first evens the workers out (a
# simulation of the 2026-12-21 run: 276 -> 238 s). Keep it current: a stale list (the 2026-12-21
# one's heaviest, test_train.py, 70 s, had left the top 30; test_bridge_flight.py, 243 s, was not
# in it) sends a long file out late. Only the order matters; a file not listed keeps its place after these.
FILE_SECONDS = {
    "test/test_bridge_flight.py": 257, "test/test_instruction_forms.py": 118, "test/test_bridge_reanchor.py": 108,
    "test/ros/test_coverage_action.py": 99, "test/test_bridge_node.py": 73, "test/test_bridge_vision_landing.py": 71,
    "test/test_mavlink_offboard.py": 68, "test/test_bridge_races.py": 66, "test/test_land_from_a_stop.py": 61,
    "test/test_hostile_cli.py": 52, "test/test_instruction_safety_sweep.py": 51, "test/test_hostile_mavlink.py": 43,
    "test/test_mavlink_cli_fly.py": 43, "test/ros/test_bridge_lifecycle.py": 43, "test/ros/test_mission_e2e.py": 42,
    "test/test_bench_studies.py": 41, "test/test_train_distributed.py": 40, "test/ros/test_mission_unmapped.py": 39,
    "test/ros/test_live_view_browser.py": 39, "test/test_lint.py": 38, "test/ros/test_regress_replay.py": 34,
    "test/test_mission_turns.py": 34, "test/test_bridge_estimate.py": 34, "test/test_bench_table1.py": 33,
    "test/test_sim_px4.py": 31, "test/ros/test_bag_record_process.py": 31, "test/test_bridge_state.py": 30,
    "test/test_mission_resume.py": 29, "test/test_mission_legs.py": 29, "test/ros/test_planner_reading.py": 26,
}


# Seconds each file took in this run (set-up + call + teardown of its tests, reruns included),
# summed where the reports arrive (xdist's controller): the summary lists the heaviest, so a
# clean clone's log says where the minutes went and FILE_SECONDS can be kept current.
_FILE_SECONDS_RUN: dict[str, float] = {}
HEAVIEST_FILES_SHOWN = 30


def pytest_runtest_logreport(report) -> None:
    path = report.nodeid.split("::", 1)[0]
    _FILE_SECONDS_RUN[path] = _FILE_SECONDS_RUN.get(path, 0.0) + report.duration


def pytest_terminal_summary(terminalreporter, exitstatus, config) -> None:
    if os.environ.get("PYTEST_XDIST_WORKER") or len(_FILE_SECONDS_RUN) < 2:
        return
    heaviest = sorted(_FILE_SECONDS_RUN.items(), key=lambda kv: -kv[1])[:HEAVIEST_FILES_SHOWN]
    terminalreporter.write_sep("=", f"{len(heaviest)} heaviest files (s: set-up + call + teardown, summed)")
    for path, seconds in heaviest:
        terminalreporter.write_line(f"{seconds:8.1f}  {path}")


THREAD_EXCEPTIONS_FAIL = "error::pytest.PytestUnhandledThreadExceptionWarning"


def pytest_configure(config) -> None:
    """A thread that dies of an exception in a test's set-up or body fails it (pytest's default
    is a warning in the summary): a spinner thread ends when its executor re-raises a callback's
    error (rclpy's ``spin`` does), and the test should say so, with that traceback, not time out
    or pass with a dead graph."""
    config.addinivalue_line("filterwarnings", THREAD_EXCEPTIONS_FAIL)


@pytest.hookimpl(wrapper=True)
def pytest_runtest_teardown(item, nextitem):
    """...but one that dies while the graph is taken down stays a warning, with its traceback:
    rclpy 7.1's ``Executor.shutdown`` destroys the executor's guard condition under a thread
    still in ``spin`` (skypilot_bringup.graph_executor.DrainingExecutor too), a race of
    the shutdown, not of what the test checked."""
    with warnings.catch_warnings():
        warnings.simplefilter("default", pytest.PytestUnhandledThreadExceptionWarning)
        return (yield)


def pytest_collection_modifyitems(session, config, items) -> None:
    """Heaviest files first (a stable sort: the order inside a file, which module fixtures
    rely on, stays); the same on every worker, as xdist requires. Real-time tests retried
    (below)."""
    def weight(item) -> int:
        path = Path(str(item.path)).resolve()
        return -FILE_SECONDS.get(path.relative_to(REPO).as_posix(), 0) if path.is_relative_to(REPO) else 0

    items.sort(key=weight)
    reruns = int(os.environ.get("SKYPILOT_TEST_RERUNS", "0") or 0)
    if reruns > 0 and config.pluginmanager.hasplugin("rerunfailures"):
        for item in items:
            if _real_time(item) and item.get_closest_marker("flaky") is None:
                item.add_marker(pytest.mark.flaky(reruns=reruns))


# Names a test module holds when its tests run against the wall clock: a ROS graph over DDS,
# the simulated PX4 over UDP (test_mavlink_support), a flown mission.
_REAL_TIME_NAMES = ("start_sim", "start_bridge", "SimVehicle", "run_mission")


def _real_time(item) -> bool:
    """A test whose outcome can depend on the scheduler as well as the product: `make test`
    retries it once (SKYPILOT_TEST_RERUNS=1, pytest-rerunfailures; ROS 2's buildfarm does the
    same, colcon test --retest-until-pass). A failure twice fails; each retry is listed in the
    summary (-rR) as a defect to fix."""
    if item.get_closest_marker("ros") is not None:
        return True
    module = getattr(item, "module", None)
    return module is not None and any(name in vars(module) for name in _REAL_TIME_NAMES)


def pytest_collection_finish(session) -> None:
    """What collection built (every test module imported: torch, transformers, rclpy ... on each
    xdist worker, ~435,000 objects) lives to the end of the run: moved out of the collector's
    reach (gc.freeze) after one last collection, so each ROS test's gc.collect below, and Python's
    own full collections, walk only what the tests made since. Measured here after collecting the
    whole suite (load ~14): gc.collect 1.2-1.6 s, 0.0 s frozen."""
    gc.collect()
    gc.freeze()


_USES_ROS: dict[str, bool] = {}


def _uses_ros(request) -> bool:
    if request.node.get_closest_marker("ros") is not None:
        return True
    module = request.module
    if module.__name__ not in _USES_ROS:
        _USES_ROS[module.__name__] = any(getattr(v, "__module__", "").startswith("rclpy")
                                         or getattr(v, "__name__", "").startswith("rclpy") for v in vars(module).values())
    return _USES_ROS[module.__name__]


@pytest.fixture(autouse=True)
def _collect_ros_garbage(request) -> Iterator[None]:
    """After a ROS test, collect its garbage while its output is still its own: rclpy prints "The
    following exception was never retrieved: ..." to stderr when an executor task that failed at
    shutdown is collected, and a later collection put that line into an unrelated CLI test's
    captured stderr (a clean-clone failure of test_bag_damage's one-line check)."""
    yield
    if _uses_ros(request):
        gc.collect()


@pytest.fixture
def repo() -> Path:
    return REPO


@pytest.fixture
def sample_map() -> Path:
    return SAMPLE_MAP


@pytest.fixture(scope="session")
def real_data() -> Path:
    """The real-data directory; the test skips, naming where it looked, when it is not there."""
    if not REAL_DATA.is_dir():
        pytest.skip(f"real data not found at {REAL_DATA} (set SKYPILOT_REAL_DATA to the directory)")
    return REAL_DATA
