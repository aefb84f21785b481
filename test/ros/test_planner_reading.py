"""The planner node reads instructions off its callbacks (issue 22 item 5, issue 23 items 2-3):
while a model reads, poses are taken, /diagnostics is published and a plain plan request is
answered; a hung reader neither blocks plan requests nor holds the process at SIGINT; the spec
is said back in one line (``said``) on mission_spec."""

from __future__ import annotations

import json
import os
import signal
import socket
import subprocess
import sys
import threading
import time
from pathlib import Path

import pytest
from diagnostic_msgs.msg import DiagnosticArray
from geometry_msgs.msg import PoseWithCovarianceStamped
from rclpy.parameter import Parameter
from skypilot_common.qos import LATCHED, RELIABLE
from skypilot_msgs.srv import PlanPath
from skypilot_planner.conversions import cell_pose_msg
from skypilot_planner.plan_worker import ReadWorker
from skypilot_planner.planner_node import PlannerNode
from std_msgs.msg import String

from skypilot.grid import load_map
from skypilot.instruction import parse_instruction

pytestmark = pytest.mark.ros

REPO = Path(__file__).resolve().parents[2]
LIB = REPO / "install" / "skypilot_planner" / "lib" / "skypilot_planner"


class SlowReader:
    """Reads with the rule parser once ``release`` is set: a read provably in progress until
    the test ends it, at any machine load."""

    def __init__(self) -> None:
        self.release = threading.Event()
        self.active = 0

    def __call__(self, text, width, height):
        self.active += 1
        try:
            self.release.wait(30.0)  # bounded: a node that reads in its callback fails, not hangs
            return parse_instruction(text, width, height)
        finally:
            self.active -= 1


def test_poses_diagnostics_and_plan_requests_flow_while_a_slow_read_is_in_progress(graph, sample_map):
    planner = graph.add(PlannerNode(context=graph.context, parameter_overrides=[
        Parameter("planner", value="mission"), Parameter("instruction_min_interval_s", value=0.0),
        Parameter("operator_nodes", value=["/reading_probe"])]))
    slow = SlowReader()
    planner.session.instruction_reader = slow  # a model reader, as instruction_parser llm builds one
    planner.reading = ReadWorker(planner._read)
    grid = load_map(sample_map)
    planner.session.set_map(grid)
    probe = graph.node("reading_probe")
    specs: list[dict] = []
    diags: list[DiagnosticArray] = []
    probe.create_subscription(String, "/skypilot/mission_spec", lambda m: specs.append(json.loads(m.data)), LATCHED)
    probe.create_subscription(DiagnosticArray, "/diagnostics", diags.append, 10)
    instruction = probe.create_publisher(String, "/skypilot/instruction", RELIABLE)
    pose = probe.create_publisher(PoseWithCovarianceStamped, "/skypilot/pose", RELIABLE)
    client = probe.create_client(PlanPath, "/skypilot/plan")
    assert graph.wait_for(lambda: planner.session.pose == (0, 0), step=lambda: pose.publish(cell_pose_msg(grid, (0, 0))))

    assert graph.wait_for(lambda: slow.active == 1, timeout_s=10.0,
                          step=lambda: instruction.publish(String(data="search quadrant IV carefully, avoid (3, 4)")))
    # The read cannot end before `release`: everything below happens while it is in progress.
    n_diag = len(diags)
    assert graph.wait_for(lambda: planner.session.pose == (1, 0), timeout_s=10.0,
                          step=lambda: pose.publish(cell_pose_msg(grid, (1, 0))))
    assert graph.wait_for(lambda: len(diags) > n_diag, timeout_s=10.0)
    response = graph.call(client, PlanPath.Request(horizon=0), timeout_s=20.0)
    assert response.success, response.message
    assert slow.active == 1 and not specs  # still reading; nothing adopted yet
    slow.release.set()

    assert graph.wait_for(lambda: bool(specs), timeout_s=20.0)
    spec = specs[-1]
    assert any(d["kind"] == "avoid" and [3, 4] in d["cells"] for d in spec["directives"])
    assert spec["said"].startswith("focus quadrant IV") and "avoid cell (3, 4) (1 cell)" in spec["said"]


def test_a_read_worker_keeps_order_coalesces_topic_texts_and_stops_without_waiting():
    started, release = threading.Event(), threading.Event()
    seen: list[str] = []

    def read(text):
        seen.append(text)
        started.set()
        release.wait(10.0)
        return text.upper()

    w = ReadWorker(read)
    first = w.submit("a", coalesce=True)
    assert started.wait(10.0)
    stale, latest, asked = w.submit("b", coalesce=True), w.submit("c", coalesce=True), w.submit("d")
    assert stale.cancelled() and w.superseded == 1  # replaced by the newer topic text before being read
    release.set()
    assert first.result(10.0) == "A" and latest.result(10.0) == "C" and asked.result(10.0) == "D"
    assert seen == ["a", "c", "d"]
    release.clear()
    started.clear()
    hung = w.submit("e")
    assert started.wait(10.0)  # "e" is being read
    pending = w.submit("f")
    t0 = time.monotonic()
    w.stop()  # a read in progress ("e") is not waited for
    assert pending.cancelled() and not hung.done()
    assert time.monotonic() - t0 < 5.0
    release.set()


def test_an_instruction_adopted_without_the_worker_supersedes_the_topic_reads_said_before_it():
    """ReadWorker.supersede (V1 session 20 item 4): the queued topic reads are cancelled, the one in
    progress is marked stale (its Future completes; its adopter drops it), a service read is kept."""
    started, release = threading.Event(), threading.Event()

    def read(text):
        started.set()
        release.wait(10.0)
        return text

    w = ReadWorker(read)
    reading = w.submit("a", coalesce=True)
    assert started.wait(10.0)
    queued, asked = w.submit("b", coalesce=True), w.submit("c")
    assert w.supersede() == 2 and queued.cancelled() and not asked.cancelled()
    release.set()
    assert reading.result(10.0) == "a" and asked.result(10.0) == "c"
    assert w.stale(reading) and not w.stale(reading) and not w.stale(asked)
    assert w.supersede() == 0  # nothing left to supersede
    w.stop()


@pytest.fixture
def silent_server():
    """A TCP port that accepts and never answers: an LLM endpoint that hangs."""
    srv = socket.socket()
    srv.bind(("127.0.0.1", 0))
    srv.listen(8)
    conns: list[socket.socket] = []
    stop = threading.Event()

    def accept():
        srv.settimeout(0.2)
        while not stop.is_set():
            try:
                conns.append(srv.accept()[0])
            except OSError:
                continue

    t = threading.Thread(target=accept, daemon=True)
    t.start()
    yield srv.getsockname()[1], conns
    stop.set()
    for c in conns:
        c.close()
    srv.close()


def _mapper_and_llm_planner(sample_map, port: int, timeout_s: float, operator: str):
    """A coverage mapper and a planner whose instruction reader is the model behind ``port``."""
    exe = LIB / "planner"
    assert exe.is_file(), f"{exe} missing: is the workspace built (make setup)?"
    mapper = subprocess.Popen([sys.executable, str(LIB / "coverage_mapper"), "--ros-args", "-p", f"map_yaml:={sample_map}"],
                              env=dict(os.environ), stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    planner = subprocess.Popen(
        [sys.executable, str(exe), "--ros-args", "-p", "instruction_parser:=llm", "-p", "llm_backend:=openai",
         "-p", f"llm_base_url:=http://127.0.0.1:{port}/v1", "-p", f"llm_timeout_s:={timeout_s}", "-p", "llm_retries:=0",
         "-p", f"operator_nodes:=['{operator}']"],
        env=dict(os.environ), stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    return mapper, planner


def test_a_hung_reader_blocks_no_plan_request_and_sigint_ends_the_node(graph, sample_map, silent_server):
    port, conns = silent_server
    mapper, planner = _mapper_and_llm_planner(sample_map, port, timeout_s=120.0, operator="/hung_probe")
    try:
        grid = load_map(sample_map)
        probe = graph.node("hung_probe")
        instruction = probe.create_publisher(String, "/skypilot/instruction", RELIABLE)
        pose = probe.create_publisher(PoseWithCovarianceStamped, "/skypilot/pose", RELIABLE)
        client = probe.create_client(PlanPath, "/skypilot/plan")
        assert graph.wait_for(lambda: bool(conns), timeout_s=60.0,
                              step=lambda: (pose.publish(cell_pose_msg(grid, (0, 0))),
                                            instruction.publish(String(data="search quadrant IV carefully"))))
        # the model's read now hangs (no byte will ever come); a plain plan request is answered
        response = graph.call(client, PlanPath.Request(horizon=0), timeout_s=30.0)
        assert response.success, response.message
        planner.send_signal(signal.SIGINT)
        t0 = time.monotonic()
        planner.wait(timeout=30.0)  # before: the read held the callback and the process for llm_timeout_s
        took = time.monotonic() - t0
        print(f"planner exited {took:.2f} s after SIGINT")
        # a quarter of the llm_timeout_s (120 s) the old node held the process for; no speed bound
        # (was < 5 s: 6.0 s on the loaded 2-core box, stress run 3)
        assert took < 30.0, f"planner took {took:.1f} s to exit on SIGINT"
    finally:
        for p in (planner, mapper):
            if p.poll() is None:
                p.kill()
            p.wait(timeout=10)


def test_a_hung_reader_is_refused_at_its_deadline_and_plan_requests_still_answer(graph, sample_map, silent_server):
    """Issue 23 items 2/3: the model's endpoint never answers; with llm_timeout_s 2 the read is
    refused (counted on /diagnostics) once its one deadline passes, while a plain plan request is
    answered meanwhile, and SIGINT still ends the node."""
    port, conns = silent_server
    mapper, planner = _mapper_and_llm_planner(sample_map, port, timeout_s=2.0, operator="/deadline_probe")
    try:
        grid = load_map(sample_map)
        probe = graph.node("deadline_probe")
        statuses: list[DiagnosticArray] = []
        probe.create_subscription(DiagnosticArray, "/diagnostics", statuses.append, 10)
        instruction = probe.create_publisher(String, "/skypilot/instruction", RELIABLE)
        pose = probe.create_publisher(PoseWithCovarianceStamped, "/skypilot/pose", RELIABLE)
        client = probe.create_client(PlanPath, "/skypilot/plan")
        assert graph.wait_for(lambda: bool(conns), timeout_s=60.0,
                              step=lambda: (pose.publish(cell_pose_msg(grid, (0, 0))),
                                            instruction.publish(String(data="search quadrant IV carefully"))))
        response = graph.call(client, PlanPath.Request(horizon=0), timeout_s=30.0)
        assert response.success, response.message

        def refused() -> bool:
            for array in statuses:
                for st in array.status:
                    text = " ".join([st.message] + [f"{kv.key}={kv.value}" for kv in st.values])
                    if "planner" in st.name and "instruction" in text and ("LLMTimeout" in text or "deadline" in text):
                        print("refusal on /diagnostics:", text[:300])
                        return True
            return False

        assert graph.wait_for(refused, timeout_s=60.0), "the hung read was never refused on /diagnostics"
        planner.send_signal(signal.SIGINT)
        planner.wait(timeout=30.0)
    finally:
        for p in (planner, mapper):
            if p.poll() is None:
                p.kill()
            p.wait(timeout=10)
