"""The demo's sensing in a process of its own: radar_sim, radar_localizer and (with vision)
sih_truth, on their own rclpy context, executor and interpreter lock.

In one process with the planner, the bridge, the recorder and the live view, a loaded 2-core
machine kept the localizer waiting for the interpreter: its fixes reached PX4 late, and PX4
takes each external-vision pose as of its arrival. Here they share nothing with the rest of
the graph but DDS, as the launch file runs them.

``SensorProcess.start`` spawns the child and waits until its nodes are up (it says what they
publish, subscribe to and run with, for the mission's bag); ``check`` raises
``SensorProcessError`` once the child has died; ``stop`` takes its records (each scan's cast
pose, each fix, SIH's truth track) and waits for it to exit. The child ignores Ctrl-C: PX4 on
vision still needs its poses while the demo lands the vehicle; it ends on ``stop``, or when
the demo's end of the pipe closes (the demo died). Its log goes to the demo's stdout / stderr.
"""

from __future__ import annotations

import multiprocessing
import signal
import threading
from dataclasses import dataclass, field
from multiprocessing.connection import Connection
from typing import Any

from skypilot.errors import UnavailableError

Overrides = tuple[tuple[str, Any], ...]  # (parameter name, value): picklable, unlike rclpy's Parameter


class SensorProcessError(UnavailableError):
    """The sensor process did not start, or died; the message says which and how."""


@dataclass(frozen=True)
class SensorSpec:
    """What the child runs: each node's parameter overrides; ``truth`` None = no sih_truth."""

    namespace: str
    radar_sim: Overrides
    localizer: Overrides
    truth: Overrides | None = None

    @property
    def names(self) -> str:
        return "radar_sim, radar_localizer" + (", sih_truth" if self.truth is not None else "")


@dataclass(frozen=True)
class SensorRecords:
    """What the child kept, handed over at ``stop``: (stamp ns, x, y) of each scan's cast pose
    and of each fix; (stamp ns, x, y, z) of SIH's truth as published."""

    cast_poses: list[tuple[int, float, float]] = field(default_factory=list)
    fix_log: list[tuple[int, float, float]] = field(default_factory=list)
    truth_track: list[tuple[int, float, float, float]] = field(default_factory=list)


@dataclass(frozen=True)
class SensorGraph:
    """The child's nodes as the mission's bag records them: topic -> type, node -> parameters."""

    topics: dict[str, str]
    parameters: dict[str, dict[str, Any]]


class SensorProcess:
    def __init__(self, spec: SensorSpec, process: multiprocessing.process.BaseProcess, conn: Connection,
                 graph: SensorGraph) -> None:
        self.spec, self.process, self.graph = spec, process, graph
        self._conn = conn

    @classmethod
    def start(cls, spec: SensorSpec, ready_timeout_s: float = 60.0) -> SensorProcess:
        """Spawn the child (a fresh interpreter: no rclpy state of this one) and wait, bounded,
        for its nodes to be up."""
        ctx = multiprocessing.get_context("spawn")
        ours, theirs = ctx.Pipe()
        process = ctx.Process(target=serve, args=(spec, theirs), name="skypilot-sensors", daemon=True)
        process.start()
        theirs.close()
        if not ours.poll(ready_timeout_s):
            process.kill()
            raise SensorProcessError(f"the sensor process ({spec.names}) did not start within {ready_timeout_s:g} s")
        try:
            kind, body = ours.recv()
        except EOFError:
            process.join(5.0)
            raise SensorProcessError(f"the sensor process ({spec.names}) died at start-up "
                                     f"(exit code {process.exitcode}); its log is above") from None
        if kind != "ready":
            process.join(5.0)
            raise SensorProcessError(f"the sensor process ({spec.names}) refused to start: {body}")
        return cls(spec, process, ours, body)

    def check(self) -> None:
        """Raise ``SensorProcessError`` if the child is no longer running."""
        if not self.process.is_alive():
            raise SensorProcessError(f"the sensor process ({self.spec.names}) died (exit code {self.process.exitcode}): "
                                     "no scans, no radar fixes from now on; its log is above")

    def stop(self, timeout_s: float = 15.0) -> SensorRecords:
        """Stop the child and take its records (empty ones if it had died)."""
        records = SensorRecords()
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


def serve(spec: SensorSpec, conn: Connection) -> None:
    """The child: build the nodes, say ready, spin until told to stop (or the demo is gone)."""
    signal.signal(signal.SIGINT, signal.SIG_IGN)  # the demo stops us after its landing
    import rclpy
    from rclpy.parameter import Parameter
    from rclpy.signals import SignalHandlerOptions
    from skypilot_localization.radar_localizer_node import RadarLocalizerNode
    from skypilot_localization.radar_sim_node import RadarSimNode
    from skypilot_localization.sih_truth_node import SihTruthNode

    from skypilot_bringup.graph_executor import DrainingExecutor
    from skypilot_bringup.mission_recorder import graph_topics, node_parameters

    def params(overrides: Overrides) -> list[Parameter]:
        return [Parameter(name, value=value) for name, value in overrides]
    rclpy.init(signal_handler_options=SignalHandlerOptions.NO)  # rclpy's own would shut us down on Ctrl-C
    try:
        radar = RadarSimNode(namespace=spec.namespace, parameter_overrides=params(spec.radar_sim))
        localizer = RadarLocalizerNode(namespace=spec.namespace, parameter_overrides=params(spec.localizer))
        truth = (SihTruthNode(namespace=spec.namespace, parameter_overrides=params(spec.truth))
                 if spec.truth is not None else None)
    except Exception as exc:  # noqa: BLE001 - a bad parameter or port: said to the demo in one line
        conn.send(("error", f"{type(exc).__name__}: {exc}"))
        rclpy.try_shutdown()
        return
    nodes = [radar, localizer, *([truth] if truth is not None else [])]
    executor = DrainingExecutor(num_threads=3)
    for node in nodes:
        executor.add_node(node)
    spinner = threading.Thread(target=executor.spin, daemon=True)
    spinner.start()
    conn.send(("ready", SensorGraph(graph_topics([radar, localizer]),
                                    {n.get_name(): node_parameters(n) for n in (radar, localizer)})))
    try:
        conn.recv()  # "stop"
    except EOFError:  # the demo is gone
        pass
    executor.shutdown(timeout_sec=5.0)
    spinner.join(timeout=5.0)
    records = SensorRecords(list(radar.cast_poses), list(localizer.fix_log),
                            list(truth.track) if truth is not None else [])
    for node in nodes:
        node.destroy_node()
    rclpy.try_shutdown()
    try:
        conn.send(records)
    except OSError:
        pass
