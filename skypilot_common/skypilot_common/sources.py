"""A node's single-source inputs over rclpy: who publishes them, judged by ``skypilot.sources``.

``SourceWatch(node, health, values)`` (``values``: the node's declared parameters, with
:func:`source_specs` among its PARAMETERS) gives ``subscribe(...)``, which creates the
subscription with a callback that takes message info, so each message passes
:meth:`skypilot.sources.SourceGuard.admit` first. The publishers of every guarded topic are read
from the ROS graph (``get_publishers_info_by_topic``) at each /diagnostics publish (the node's
1 s health timer, so a lock-step replay stays lock-step) and on a message when the last look is
older than a second. A conflict is an ERROR on /diagnostics at once, naming every publisher
(``source_conflict`` key), and stays so while it lasts; a sole unexpected source is a warning
key (``source_warning``), the level untouched. :class:`ConflictWatch` reads the conflicts of
the drone's other nodes from /diagnostics (the bridge refuses takeoff and start while any).
"""

from __future__ import annotations

import threading
import time
import uuid
import weakref
from collections.abc import Callable, Mapping
from typing import Any

from diagnostic_msgs.msg import DiagnosticArray
from rclpy.node import Node
from std_msgs.msg import Empty

from skypilot.sources import ANY, POLICIES, Endpoint, InputSpec, InputState, SourceGuard, Verdict
from skypilot_common import parameters as P
from skypilot_common.diagnostics import ERROR, Health
from skypilot_common.names import status_prefix

CHECK_PERIOD_S = 1.0
CONFLICT_KEY, WARNING_KEY = "source_conflict", "source_warning"
# Operators: the demo's scripted ground station, rviz's pose tool, the bag tools, the live view
# (skypilot_view: the console page and Foxglove clients, after its own checks). The
# coverage_executive sends instructions through the planner's plan service, not the topic.
DEFAULT_OPERATORS = ["demo_operator", "/rviz2", "/rviz", "/regress_player", "/bag_play", "live_view"]


def source_specs(inputs: Mapping[str, list[str]], operators: bool = False) -> tuple[P.ParamSpec, ...]:
    """The parameters of a node's guarded inputs: ``source_policy``, one ``<input>_sources``
    per single-source input (its default: ``inputs[input]``), ``operator_nodes`` if it has
    operator inputs."""
    specs = [P.ParamSpec("source_policy", "ignore", "a single-source input with a second publisher (ERROR on "
                         "/diagnostics): ignore the messages that do not continue its source's stream, or merge them; "
                         "strict: as ignore, and a sole publisher that is not the expected node is refused too",
                         choices=POLICIES)]
    specs += [P.ParamSpec(f"{name}_sources", list(default), f"nodes expected to publish {name} (fnmatch "
                          "patterns of node names; relative = in this node's namespace; * = any); a second "
                          "publisher is a conflict") for name, default in inputs.items()]
    if operators:
        specs.append(P.ParamSpec("operator_nodes", list(DEFAULT_OPERATORS), "the nodes whose /initialpose and "
                                 "instructions are taken (fnmatch patterns; relative = in this node's namespace; "
                                 "* = any node)"))
    return tuple(specs)


def _participant_of(node: Node) -> bytes:
    """This process context's DDS participant: the GUID prefix of a publisher on a topic of its
    own (two graphs' nodes share names; their participants differ). One per context."""
    prefix = _PARTICIPANTS.get(node.context)
    if prefix is None:
        topic = f"/_skypilot_source_guard_{uuid.uuid4().hex}"
        pub = node.create_publisher(Empty, topic, 1)
        infos = node.get_publishers_info_by_topic(topic)
        node.destroy_publisher(pub)
        prefix = _PARTICIPANTS[node.context] = bytes(infos[0].endpoint_gid)[:12] if infos else b""
    return prefix


_PARTICIPANTS: weakref.WeakKeyDictionary[Any, bytes] = weakref.WeakKeyDictionary()  # context -> prefix


class SourceWatch:
    """The guard of one node's inputs, its subscriptions and its /diagnostics overlay."""

    def __init__(self, node: Node, health: Health, values: Mapping[str, Any]) -> None:
        self.node, self.health, self.values = node, health, values
        self._lock = threading.Lock()
        ns = node.get_namespace().rstrip("/")
        self.guard = SourceGuard((), values["source_policy"], own_nodes={f"{ns}/{node.get_name()}"},
                                 own_participant=_participant_of(node))
        self._checked = -1e18
        self._own: dict[str, int] = {}  # this node's own publishers on each guarded topic
        health.add_check(self.overlay)

    def _patterns(self, raw: list[str]) -> tuple[str, ...]:
        ns = self.node.get_namespace().rstrip("/")
        return tuple(p if p == ANY or p.startswith("/") else f"{ns}/{p}" for p in raw)

    def subscribe(self, name: str, msg_type: Any, topic: str, callback: Callable[[Any], None], qos: Any,
                  operators: bool = False, **kwargs: Any) -> Any:
        """A subscription whose messages pass the guard; ``name`` picks ``<name>_sources``
        (or ``operator_nodes`` for an operator input)."""
        raw = self.values["operator_nodes" if operators else f"{name}_sources"]
        spec = InputSpec(name, self.node.resolve_topic_name(topic), self._patterns(list(raw)), operators)
        with self._lock:
            self.guard.specs[name] = spec
            self.guard.states.setdefault(name, InputState())

        def guarded(msg: Any, info: Any) -> None:
            if self.admit(name, info):
                callback(msg)

        # rclpy 7.1 types the callback as taking the message alone; it passes the MessageInfo
        # too to a two-argument callback (rclpy.subscription checks the signature)
        return self.node.create_subscription(msg_type, topic, guarded, qos, **kwargs)  # type: ignore[arg-type]

    def admit(self, name: str, info: Any) -> bool:
        seq = info.get("publication_sequence_number") if isinstance(info, dict) else None
        with self._lock:
            state, topic = self.guard.states[name], self.guard.specs[name].topic
            known = len(state.publishers) if state.checked else -1
        # a publisher came or went since the last look (the graph lists it once DDS matched it,
        # so before its first message): look again now, not at the next period
        if known < 0 or self.node.count_publishers(topic) != known + self._own_count(name) \
                or time.monotonic() - self._checked > CHECK_PERIOD_S:
            self.check(force=True)
        with self._lock:
            return self.guard.admit(name, seq)

    def _own_count(self, name: str) -> int:
        return self._own.get(name, 0)

    def check(self, force: bool = False, publish: bool = True) -> None:
        """Read every guarded topic's publishers; a new conflict is reported at once."""
        if not force and time.monotonic() - self._checked < CHECK_PERIOD_S / 2:
            return
        self._checked = time.monotonic()
        news = []
        for name, spec in list(self.guard.specs.items()):
            infos = self.node.get_publishers_info_by_topic(spec.topic)
            endpoints = [Endpoint(f"{i.node_namespace.rstrip('/')}/{i.node_name}", bytes(i.endpoint_gid))
                         for i in infos]
            with self._lock:
                self._own[name] = len(endpoints) - len([e for e in endpoints if not self.guard.is_own(e)])
                if self.guard.observe(name, endpoints):
                    state = self.guard.states[name]
                    news.append((state.verdict, state.message))
        for verdict, message in news:
            if verdict is Verdict.CONFLICT:
                self.node.get_logger().error(f"source conflict: {message}")
            elif verdict is Verdict.SUBSTITUTE:
                self.node.get_logger().warning(f"unexpected source: {message}")
        if publish and any(v is Verdict.CONFLICT for v, _ in news):
            self.health.publish()

    def conflicts(self) -> dict[str, str]:
        with self._lock:
            return self.guard.conflicts()

    def overlay(self) -> tuple[bytes | None, str, dict[str, object]]:
        """For Health.publish: ERROR and the conflicts while any; the warning and counts as keys."""
        self.check(publish=False)
        with self._lock:
            conflicts, warnings, counts = self.guard.conflicts(), self.guard.warnings(), self.guard.counts()
        values: dict[str, object] = dict(counts)
        if conflicts:
            values[CONFLICT_KEY] = "; ".join(conflicts.values())
        if warnings:
            values[WARNING_KEY] = "; ".join(warnings.values())
        if conflicts:
            return ERROR, "source conflict: " + "; ".join(conflicts.values()), values
        return None, "", values


class ConflictWatch:
    """The source conflicts the drone's nodes report on /diagnostics (statuses named
    ``<namespace>: <node>`` with a non-empty ``source_conflict``), as seen in the last
    ``horizon_s``; a node that stopped reporting one drops out."""

    def __init__(self, node: Node, horizon_s: float = 3.0, **kwargs: Any) -> None:
        self.prefix = status_prefix(node.get_namespace()) + ": "
        self.own = self.prefix + node.get_name()  # its own conflicts it knows
        self.horizon_s = horizon_s
        self._seen: dict[tuple[str, str], tuple[float, str]] = {}  # (status name, hardware id) -> (when, conflict)
        self._lock = threading.Lock()
        node.create_subscription(DiagnosticArray, "/diagnostics", self._on_diagnostics, 50, **kwargs)

    def _on_diagnostics(self, msg: DiagnosticArray) -> None:
        now = time.monotonic()
        with self._lock:
            for status in msg.status:
                if status.name.startswith(self.prefix) and status.name != self.own:
                    text = next((kv.value for kv in status.values if kv.key == CONFLICT_KEY), "")
                    self._seen[(status.name, status.hardware_id)] = (now, text)

    def conflicts(self) -> list[str]:
        """``<status name>: <conflict>`` for every node of the drone reporting one now."""
        now = time.monotonic()
        with self._lock:
            return sorted(f"{name}: {text}" for (name, _hw), (when, text) in self._seen.items()
                          if text and now - when <= self.horizon_s)
