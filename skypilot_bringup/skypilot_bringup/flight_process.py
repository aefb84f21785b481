"""The demo's flight-critical chain in a process of its own: radar_sim, radar_localizer, (with
vision) sih_truth and, when asked, mavlink_bridge, with a probe of what PX4 flies on; on their
own rclpy context, executor and interpreter lock.

PX4 on external vision takes each localizer pose as of its arrival. In one process with the
planner, the mapper, the executive, the recorder and the live view, a loaded 2-core machine
kept the scans, the fixes and the bridge's ODOMETRY waiting for the interpreter (SIH, s16: the
pose 0.4-0.55 s late p50, PX4 left vision). Here the chain shares nothing with the rest of the
graph but DDS, as the launch file runs every node.

``FlightProcess.start`` spawns the child and waits until its nodes are up (it says what they
publish, subscribe to and run with, for the mission's bag); ``check`` raises
``FlightProcessError`` once the child has died; ``stop`` takes its records and waits for it to
exit. The child ignores Ctrl-C and SIGTERM (a terminal's or a launcher's signal to the whole
process group): the demo lands the vehicle through it and then stops it (with the bridge here,
the bridge lands a vehicle still flying as it goes down, as before); it also ends when the
demo's end of the pipe closes (the demo died). Its log goes to the demo's stdout / stderr.
Before it starts a thread the child asks the OS for the spec's ``priority`` (``os_priority``:
PX4 drops vision poses that come late); what it got is in ``graph.priority``.
The child is spawned (a fresh interpreter), so a script that calls ``run_mission`` at its top
level must guard it with ``if __name__ == "__main__":`` (else the child runs the script again and
dies at start-up, said as such).
"""

from __future__ import annotations

import multiprocessing
import signal
import threading
from dataclasses import dataclass, field
from multiprocessing.connection import Connection
from typing import Any

from skypilot.errors import UnavailableError
from skypilot_bringup.os_priority import Outcome, Priority, apply

Overrides = tuple[tuple[str, Any], ...]  # (parameter name, value): picklable, unlike rclpy's Parameter
Sample = tuple[int, int, float, float]  # (arrival ns, stamp ns, x, y), as VisionProbe keeps them


class FlightProcessError(UnavailableError):
    """The flight process did not start, or died; the message says which and how."""


@dataclass(frozen=True)
class FlightSpec:
    """What the child runs: each node's parameter overrides; None = that node is not run."""

    namespace: str
    radar_sim: Overrides
    localizer: Overrides
    truth: Overrides | None = None
    bridge: Overrides | None = None
    priority: Priority = Priority("off")  # asked of the OS for the whole child (os_priority)

    @property
    def names(self) -> str:
        return "radar_sim, radar_localizer" + (", sih_truth" if self.truth is not None else "") + \
            (", mavlink_bridge" if self.bridge is not None else "")


@dataclass(frozen=True)
class FlightRecords:
    """What the child kept, handed over at ``stop``: (stamp ns, x, y) of each scan's cast pose
    and of each fix; (stamp ns, x, y, z) of SIH's truth as published; every localizer pose and
    PX4 estimate as they arrived in the bridge's process (VisionProbe)."""

    cast_poses: list[tuple[int, float, float]] = field(default_factory=list)
    fix_log: list[tuple[int, float, float]] = field(default_factory=list)
    truth_track: list[tuple[int, float, float, float]] = field(default_factory=list)
    fixes: list[Sample] = field(default_factory=list)
    estimates: list[Sample] = field(default_factory=list)
    # the bridge's vision stream: whether it sent PX4 the localizer's pose, why, and how many
    vision: dict[str, Any] = field(default_factory=dict)


@dataclass(frozen=True)
class FlightGraph:
    """The child's nodes as the mission's bag records them: topic -> type, node -> parameters."""

    topics: dict[str, str]
    parameters: dict[str, dict[str, Any]]
    priority: Outcome | None = None  # what the OS granted the child


class FlightProcess:
    def __init__(self, spec: FlightSpec, process: multiprocessing.process.BaseProcess, conn: Connection,
                 graph: FlightGraph) -> None:
        self.spec, self.process, self.graph = spec, process, graph
        self._conn = conn

    @classmethod
    def start(cls, spec: FlightSpec, ready_timeout_s: float = 60.0) -> FlightProcess:
        """Spawn the child (a fresh interpreter: no rclpy state of this one) and wait, bounded,
        for its nodes to be up."""
        ctx = multiprocessing.get_context("spawn")
        ours, theirs = ctx.Pipe()
        process = ctx.Process(target=serve, args=(spec, theirs), name="skypilot-flight", daemon=True)
        process.start()
        theirs.close()
        if not ours.poll(ready_timeout_s):
            process.kill()
            raise FlightProcessError(f"the flight process ({spec.names}) did not start within {ready_timeout_s:g} s")
        try:
            kind, body = ours.recv()
        except EOFError:
            process.join(5.0)
            raise FlightProcessError(f"the flight process ({spec.names}) died at start-up "
                                     f"(exit code {process.exitcode}); its log is above") from None
        if kind != "ready":
            process.join(5.0)
            raise FlightProcessError(f"the flight process ({spec.names}) refused to start: {body}")
        return cls(spec, process, ours, body)

    def check(self) -> None:
        """Raise ``FlightProcessError`` if the child is no longer running."""
        if not self.process.is_alive():
            raise FlightProcessError(f"the flight process ({self.spec.names}) died (exit code "
                                     f"{self.process.exitcode}): no scans, no radar fixes from now on; its log is above")

    def stop(self, timeout_s: float = 30.0) -> FlightRecords:
        """Stop the child and take its records (empty ones if it had died)."""
        records = FlightRecords()
        try:
            self._conn.send(("stop", None))
            if self._conn.poll(timeout_s):
                records = self._conn.recv()
        except (OSError, EOFError):  # died before: nothing to hand over
            pass
        self.process.join(timeout_s)
        if self.process.is_alive():
            self.process.kill()
            self.process.join(5.0)
        self._conn.close()
        return records


def serve(spec: FlightSpec, conn: Connection) -> None:
    """The child: build the nodes, say ready, spin until told to stop (or the demo is gone)."""
    for signum in (signal.SIGINT, signal.SIGTERM):  # the demo lands through us, then stops us
        signal.signal(signum, signal.SIG_IGN)
    priority = apply(spec.priority)  # first: every thread started from here on inherits it
    import rclpy
    from rclpy.signals import SignalHandlerOptions

    from skypilot_bringup.graph_executor import DrainingExecutor
    from skypilot_bringup.mission_recorder import graph_topics, node_parameters

    rclpy.init(signal_handler_options=SignalHandlerOptions.NO)  # rclpy's own would shut us down on Ctrl-C
    try:
        nodes = _nodes(spec)
    except Exception as exc:  # noqa: BLE001 - a bad parameter or port: said to the demo in one line
        conn.send(("error", f"{type(exc).__name__}: {exc}"))
        rclpy.try_shutdown()
        return
    # two executors: the sensor chain never waits in the bridge's queue (its services block for
    # seconds in a take-off) nor pays for the bridge's many entities in each wait
    executors = [DrainingExecutor(num_threads=2), DrainingExecutor(num_threads=3)]
    for name, node in nodes.items():
        executors[name == "mavlink_bridge"].add_node(node)
    spinners = [threading.Thread(target=e.spin, daemon=True) for e in executors]
    for spinner in spinners:
        spinner.start()
    recorded = [n for name, n in nodes.items() if name in ("radar_sim", "radar_localizer", "mavlink_bridge")]
    conn.send(("ready", FlightGraph(graph_topics(recorded), {n.get_name(): node_parameters(n) for n in recorded},
                                    priority)))
    try:
        conn.recv()  # "stop"
    except EOFError:  # the demo is gone
        pass
    for executor, spinner in zip(executors, spinners, strict=True):
        executor.shutdown(timeout_sec=5.0)
        spinner.join(timeout=5.0)
    records = _records(nodes)
    for node in nodes.values():
        node.destroy_node()
    rclpy.try_shutdown()
    try:
        conn.send(records)
    except OSError:
        pass


def _nodes(spec: FlightSpec) -> dict[str, Any]:
    """The child's nodes by name, created on the default context (this process's own)."""
    from rclpy.parameter import Parameter
    from skypilot_localization.radar_localizer_node import RadarLocalizerNode
    from skypilot_localization.radar_sim_node import RadarSimNode
    from skypilot_localization.sih_truth_node import SihTruthNode

    from skypilot_bringup.vision_probe import VisionProbe

    def params(overrides: Overrides) -> list[Parameter]:
        return [Parameter(name, value=value) for name, value in overrides]
    ns = spec.namespace
    nodes: dict[str, Any] = {
        "radar_sim": RadarSimNode(namespace=ns, parameter_overrides=params(spec.radar_sim)),
        "radar_localizer": RadarLocalizerNode(namespace=ns, parameter_overrides=params(spec.localizer)),
        "vision_probe": VisionProbe(namespace=ns)}
    if spec.truth is not None:
        nodes["sih_truth"] = SihTruthNode(namespace=ns, parameter_overrides=params(spec.truth))
    if spec.bridge is not None:
        from skypilot_bridge.mavlink_bridge_node import MavlinkBridgeNode
        nodes["mavlink_bridge"] = MavlinkBridgeNode(namespace=ns, parameter_overrides=params(spec.bridge))
    return nodes


def _records(nodes: dict[str, Any]) -> FlightRecords:
    truth, probe = nodes.get("sih_truth"), nodes["vision_probe"]
    link = getattr(nodes.get("mavlink_bridge"), "bridge", None)  # None: no bridge here, or its link closed
    stream = getattr(link, "vision", None)
    vision = {} if stream is None else {"wanted": bool(stream.wanted), "reason": str(stream.reason),
                                        "sent": int(stream.sent), "refused": int(stream.refused)}
    return FlightRecords(list(nodes["radar_sim"].cast_poses), list(nodes["radar_localizer"].fix_log),
                         list(truth.track) if truth is not None else [], list(probe.fixes), list(probe.estimates),
                         vision)
