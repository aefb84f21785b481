"""regress_runner: replay a bag's inputs through the chosen nodes in sim time, record what they say.

The nodes run in one process with ``use_sim_time``; ``/clock`` is published from the bag's
stamps. Replay is lock-step: after each message (and each clock tick) every callback it causes
runs to completion before the next one is published, so the outputs do not depend on the
machine's speed nor on ``rate`` (which only paces the wall clock: 4 = four times faster, if the
nodes keep up). ``skypilot regress`` compares the recorded outputs (skypilot.regress).

Lock-step is counted, not timed (``_LockStep``): every publish in the process announces one
delivery to each subscription that matches it, and the deliveries run in publish order (ties:
the order the nodes were built in) once all that were announced have arrived. DDS hands a
message over on its own threads: a quiet period alone (2 ms, before this) ended a cascade early
on a loaded machine, and the next scan overtook a pose (two replays of one bag published their
poses in different orders).

Which topics are inputs is read from the nodes: what they subscribe to and do not publish
themselves. The bag's map is configuration: always replayed first (latched), never compared.
"""

from __future__ import annotations

import heapq
import importlib
import itertools
import math
import os
import time
from collections import deque
from collections.abc import Callable
from contextlib import contextmanager
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import rclpy
import rclpy.exceptions
from rclpy.exceptions import InvalidHandle
from rclpy.executors import ExternalShutdownException, ShutdownException, SingleThreadedExecutor, TimeoutException
from rclpy.node import Node
from rclpy.parameter import Parameter
from rclpy.qos import QoSCompatibility, qos_check_compatible
from rclpy.subscription import Subscription
from rosgraph_msgs.msg import Clock
from skypilot_common.names import DEFAULT_NAMESPACE
from skypilot_localization.radar_localizer_node import RadarLocalizerNode
from skypilot_planner.coverage_mapper_node import CoverageMapperNode
from skypilot_planner.planner_node import PlannerNode

from skypilot.bags import BagMessage, BagWriter, bag_topics, read_bag, read_bag_config
from skypilot.domain import own_domain
from skypilot.errors import RefusedInputError, SkypilotError
from skypilot.regress.streams import OUTPUT_TIMES_KEY
from skypilot_bringup.bag_tools import message_class, topic_qos
from skypilot_bringup.mission_recorder import NOT_RECORDED, type_name

# --nodes name -> the node class, and its ROS name (the key of its parameters in the bag config)
NODE_CLASSES: dict[str, type[Node]] = {
    "localizer": RadarLocalizerNode,
    "mapper": CoverageMapperNode,
    "planner": PlannerNode,
}
ROS_NAMES = {"localizer": "radar_localizer", "mapper": "coverage_mapper", "planner": "planner"}
MAP_TOPIC = "/skypilot/map"  # the default drone's names (namespace skypilot); _names() for others
POSE_TOPIC = "/skypilot/pose"
# Inputs a node runs without (an operator's occasional message): not required of a bag.
OPTIONAL_INPUTS = frozenset({"/initialpose", "/skypilot/instruction"})
# /clock advances in steps of at least this: each tick wakes every node's clock subscription,
# and the scan, attitude and autopilot pose of one instant arrive within a few ms of each other.
CLOCK_STEP_NS = 10_000_000
PLAYER_NAME = "/regress_player"  # the node publishing the bag's inputs (and /clock)
# Parameters a replay sets itself: the map comes from the bag, the clock from /clock.
REPLAY_OWNED = frozenset({"use_sim_time", "map_yaml", "start_type_description_service"})


@dataclass
class ReplayResult:
    out_bag: Path
    nodes: list[str]
    inputs: dict[str, int]             # topic -> messages published
    outputs: dict[str, str]            # topic -> type, as recorded from the nodes
    wall_s: float
    missing_optional: list[str] = field(default_factory=list)
    lost_deliveries: int = 0           # announced deliveries that never arrived (lock-step gave up waiting)


@contextmanager
def _isolated_dds():
    """The replay's nodes must hear only the player: a mission or a test running beside it on
    the same domain would inject its own poses and clock (seen: 4x the poses, a polluted demo).
    Discovery OFF keeps every endpoint inside this process; a domain of its own on top (claimed
    by lock file, skypilot.domain; ROS_DOMAIN_ID is not used: nobody can join a lock-step replay)."""
    saved = os.environ.get("ROS_AUTOMATIC_DISCOVERY_RANGE")
    os.environ["ROS_AUTOMATIC_DISCOVERY_RANGE"] = "OFF"
    try:
        yield own_domain()
    finally:
        if saved is None:
            os.environ.pop("ROS_AUTOMATIC_DISCOVERY_RANGE", None)
        else:
            os.environ["ROS_AUTOMATIC_DISCOVERY_RANGE"] = saved


def _parameters(recorded: dict[str, Any], overrides: dict[str, Any]) -> list[Parameter]:
    """The node's recorded parameters (minus those the replay owns), then the overrides."""
    values = {k: v for k, v in recorded.items() if k not in REPLAY_OWNED}
    for key, value in overrides.items():  # "--set planner.c2=1" means 1.0 for a float parameter
        was = values.get(key)
        values[key] = float(value) if isinstance(was, float) and isinstance(value, int) else value
    params = [Parameter("use_sim_time", value=True)]
    for key, value in sorted(values.items()):
        if isinstance(value, list) and not value:
            continue  # an empty array has no type a parameter can take; the default stands
        params.append(Parameter(key, value=value))
    return params


def parse_overrides(items: list[str], nodes: list[str]) -> dict[str, dict[str, Any]]:
    """``["planner.planner=greedy", "localizer.max_rmse_m=0.3"]`` -> {"planner": {...}}; the
    value is read as YAML (numbers, booleans, lists)."""
    import yaml  # noqa: PLC0415

    out: dict[str, dict[str, Any]] = {}
    for item in items:
        key, sep, raw = item.partition("=")
        node, dot, param = key.partition(".")
        if not sep or not dot or not param:
            raise RefusedInputError(f"--set must be NODE.PARAM=VALUE, got {item!r}")
        if node not in nodes:
            raise RefusedInputError(f"--set {item!r}: node {node!r} is not replayed (nodes: {', '.join(nodes)})")
        out.setdefault(node, {})[param] = yaml.safe_load(raw) if raw.strip() else ""
    return out


def _run_one(executor: SingleThreadedExecutor, timeout_s: float) -> bool:
    """Run one ready callback (waiting up to ``timeout_s``); False when none became ready."""
    try:
        handler = executor.wait_for_ready_callbacks(timeout_sec=timeout_s)[0]  # (task, entity, node)
    except (TimeoutException, ShutdownException, ExternalShutdownException):
        return False
    handler()
    if handler.exception() is not None:
        raise handler.exception()
    return True


def _drain(executor: SingleThreadedExecutor, quiet_s: float) -> None:
    """Run ready callbacks until none is ready for ``quiet_s`` (start-up, before lock-step)."""
    while _run_one(executor, quiet_s):
        pass


class _LockStep:
    """Counted lock-step over the nodes' (and the player's) subscriptions and publishers.

    Each subscription callback is deferred: the executor only queues the message. Each publish
    announces one delivery to every subscription in the process that matches it (topic and
    QoS), numbered by a global publish counter. ``drain`` waits until every announced delivery
    has arrived, then runs the queued callback with the lowest (publish number, subscription
    rank), and repeats: the cascade of one input runs in the same order on every replay,
    whatever DDS's threads and the machine's load do. Timers (sim time: a /clock delivery is
    what makes them due) are taken here too, right after each callback of their node, and
    queued behind that callback's deliveries; left to the executor, which of three nodes' 1 s
    health timers ran first depended on when it happened to look."""

    def __init__(self, nodes: list[Node], arrival_timeout_s: float = 10.0) -> None:
        self.arrival_timeout_s = arrival_timeout_s
        self._seq = itertools.count()
        self._nodes = list(nodes)
        self._node_of: list[int] = [i for i, n in enumerate(nodes) for _ in n.subscriptions]
        self._subs = [sub for n in nodes for sub in n.subscriptions]
        self._expected: list[deque[int]] = [deque() for _ in self._subs]
        self._queue: list[tuple[int, int, int, Callable[..., Any], tuple]] = []
        self._tie = itertools.count()
        self.lost = 0  # announced deliveries that never arrived
        for rank, sub in enumerate(self._subs):
            sub.callback = self._deferred(rank, sub)
        for n in nodes:
            for pub in n.publishers:
                targets = [r for r, sub in enumerate(self._subs) if sub.topic_name == pub.topic_name
                           and qos_check_compatible(pub.qos_profile, sub.qos_profile)[0] != QoSCompatibility.ERROR]
                if targets:
                    # instrumenting this publisher on purpose: a method replaced on the instance
                    pub.publish = self._announcing(targets, pub.publish)  # type: ignore[method-assign,assignment]

    def _deferred(self, rank: int, sub: Subscription) -> Callable[..., None]:
        callback = sub.callback

        def queue(args: tuple) -> None:
            expected = self._expected[rank]
            # a message published before the lock-step began (a latched one at start-up) takes
            # the next number: it was announced by nobody
            seq = expected.popleft() if expected else next(self._seq)
            heapq.heappush(self._queue, (seq, rank, next(self._tie), callback, args))

        if sub._callback_type is Subscription.CallbackType.WithMessageInfo:  # rclpy reads the arity
            return lambda msg, info: queue((msg, info))
        return lambda msg: queue((msg,))

    def _announcing(self, targets: list[int], publish: Callable[[Any], None]) -> Callable[[Any], None]:
        def announced(msg: Any) -> None:
            seq = next(self._seq)
            for r in targets:
                self._expected[r].append(seq)
            publish(msg)
        return announced

    def _take_due_timers(self, node_index: int, seq: int) -> None:
        """Queue the node's timers that are due now (as the executor would take them), in the
        order the node created them, behind everything numbered ``seq``."""
        base = len(self._subs) + node_index * 10_000  # timer ranks come after every subscription's
        for t_index, tmr in enumerate(list(self._nodes[node_index].timers)):
            try:
                with tmr.handle:
                    if not tmr.handle.is_timer_ready():
                        continue
                    tmr.handle.call_timer()
            except InvalidHandle:  # destroyed meanwhile (the planner's one-shot instruction timer)
                continue
            heapq.heappush(self._queue, (seq, base + t_index, next(self._tie), tmr.callback, ()))

    def _node_index(self, rank: int) -> int:
        if rank < len(self._subs):
            return self._node_of[rank]
        return (rank - len(self._subs)) // 10_000

    def _pending(self) -> int:
        return sum(len(e) for e in self._expected)

    def _await_arrivals(self, executor: SingleThreadedExecutor) -> None:
        deadline = time.monotonic() + self.arrival_timeout_s
        while self._pending():
            if time.monotonic() > deadline:
                self.lost += self._pending()  # said in the report; the replay goes on
                for e in self._expected:
                    e.clear()
                return
            _run_one(executor, 0.05)

    def drain(self, executor: SingleThreadedExecutor, quiet_s: float) -> None:
        """Every callback the last publish causes, in the canonical order, then whatever else
        is ready (timers a clock tick woke) until nothing is for ``quiet_s``."""
        while True:
            self._await_arrivals(executor)
            if self._queue:
                seq, rank, _tie, callback, args = heapq.heappop(self._queue)
                callback(*args)
                self._take_due_timers(self._node_index(rank), seq)
                continue
            if not _run_one(executor, quiet_s):
                return


class _Player(Node):
    """Publishes /clock and the inputs; records the nodes' outputs stamped with the bag time
    of the input that caused them (+1 ns each, in the order lock-step ran them: the same on
    every replay), and keeps each one's wall-clock output time (``output_times``: that bag
    time plus the wall time the nodes took) so latencies stay measurable."""

    def __init__(self, context: Any, inputs: dict[str, str], outputs: dict[str, str], writer: BagWriter) -> None:
        super().__init__(PLAYER_NAME.lstrip("/"), context=context)
        self.clock_pub = self.create_publisher(Clock, "/clock", 10)
        self.pubs = {t: self.create_publisher(message_class(ty), t, topic_qos(t))
                     for t, ty in inputs.items()}
        self.writer = writer
        self.sim_ns = 0
        self.input_ns = 0   # bag time of the last input published (or clock tick)
        self._last_out = 0  # stamp of the last output recorded
        self.published_wall = time.monotonic()
        self.received: dict[str, int] = {}
        self.output_times: dict[str, list[int]] = {}  # topic -> input's bag time + wall delay, per message
        for topic, msgtype in outputs.items():
            self.create_subscription(message_class(msgtype), topic, self._recorder(topic, msgtype),
                                     topic_qos(topic), raw=True)

    def _recorder(self, topic: str, msgtype: str) -> Callable[[bytes], None]:
        def on_message(raw: bytes) -> None:
            # the stamp: deterministic, in the order lock-step runs the outputs; the wall
            # delay (how long the nodes took) goes beside it, for the latency figures
            self._last_out = max(self.input_ns, self._last_out + 1)  # in the order they ran, never before their input
            self.writer.write(topic, msgtype, self._last_out, raw)
            delay_ns = int((time.monotonic() - self.published_wall) * 1e9)
            self.output_times.setdefault(topic, []).append(self.input_ns + delay_ns)
            self.received[topic] = self.received.get(topic, 0) + 1
        return on_message

    def _began(self, stamp_ns: int) -> None:
        self.input_ns = max(self.input_ns, stamp_ns)

    def tick(self, stamp_ns: int) -> bool:
        """Advance /clock to ``stamp_ns`` if it is a step ahead; True when it did."""
        if stamp_ns >= self.sim_ns + CLOCK_STEP_NS:
            self.sim_ns = stamp_ns
            self._began(stamp_ns)
            self.published_wall = time.monotonic()
            msg = Clock()
            msg.clock.sec, msg.clock.nanosec = divmod(stamp_ns, 1_000_000_000)
            self.clock_pub.publish(msg)
            return True
        return False

    def publish(self, m: BagMessage) -> None:
        self._began(m.timestamp_ns)
        self.published_wall = time.monotonic()
        self.pubs[m.topic].publish(m.raw)


def _names(namespace: str) -> tuple[str, str, frozenset[str]]:
    """(map topic, pose topic, optional inputs) of the graph under ``namespace``."""
    ns = "/" + namespace.strip("/")
    if ns == "/":
        raise RefusedInputError("namespace must name a drone (e.g. skypilot, uav2), not the root")
    return f"{ns}/map", f"{ns}/pose", frozenset({"/initialpose", f"{ns}/initialpose", f"{ns}/instruction"})


def _seed_from_first_pose(bag: str | Path, config: dict[str, Any], pose_topic: str = POSE_TOPIC) -> dict[str, Any]:
    """A bag recorded elsewhere (``ros2 bag record``) has no stored parameters: the localizer
    then starts where the recording's first pose says, as an operator's /initialpose would."""
    if config.get("nodes", {}).get(ROS_NAMES["localizer"]):
        return config
    for m in read_bag(bag, [pose_topic]):
        p = m.decode().pose.pose.position
        nodes = dict(config.get("nodes", {}))
        nodes[ROS_NAMES["localizer"]] = {"initial_x": float(p.x), "initial_y": float(p.y)}
        return {**config, "nodes": nodes}
    return config


def _player_as_source(node_class: type[Node], recorded: dict[str, Any]) -> dict[str, Any]:
    """Every ``<input>_sources`` of the node (recorded, else its default) plus the player: in a
    replay the player stands in for each recorded publisher, and a node would warn that its
    inputs come from an unexpected source (``skypilot_common.sources``)."""
    specs = getattr(importlib.import_module(node_class.__module__), "PARAMETERS", ())
    out = {}
    for spec in specs:
        if spec.name.endswith("_sources") and isinstance(spec.default, list):
            was = recorded.get(spec.name, spec.default)
            out[spec.name] = [*(was if isinstance(was, list) else spec.default), PLAYER_NAME]
    return out


def _build_nodes(context: Any, names: list[str], config: dict[str, Any],
                 overrides: dict[str, dict[str, Any]],
                 factories: dict[str, Callable[..., Node]] | None,
                 namespace: str = DEFAULT_NAMESPACE) -> list[Node]:
    recorded = config.get("nodes", {}) if config else {}
    nodes: list[Node] = []
    for name in names:
        factory: Callable[..., Node] = (factories or {}).get(name) or NODE_CLASSES[name]
        mine = recorded.get(ROS_NAMES[name], {})
        params = _parameters({**mine, **_player_as_source(NODE_CLASSES[name], mine)}, overrides.get(name, {}))
        try:
            nodes.append(factory(context=context, parameter_overrides=params, namespace=namespace))
        except (SkypilotError, TypeError, rclpy.exceptions.InvalidParameterTypeException,
                rclpy.exceptions.InvalidParameterValueException) as exc:
            for n in nodes:
                n.destroy_node()
            raise RefusedInputError(f"{ROS_NAMES[name]} does not start with the recorded parameters and --set "
                                    f"overrides: {' '.join(str(exc).split())}") from None
        unknown = sorted(k for k in overrides.get(name, {}) if not nodes[-1].has_parameter(k))
        if unknown:
            for n in nodes:
                n.destroy_node()
            raise RefusedInputError(f"--set: {ROS_NAMES[name]} has no parameter {', '.join(unknown)}")
    return nodes


def split_topics(nodes: list[Node], map_topic: str = MAP_TOPIC) -> tuple[dict[str, str], dict[str, str], dict[str, list[str]]]:
    """(inputs, outputs, who needs each input): inputs are what the nodes subscribe to and do
    not publish themselves (the map always an input); outputs everything they publish."""
    published = {ep.topic_name: type_name(ep.msg_type) for n in nodes for ep in n.publishers
                 if ep.topic_name not in NOT_RECORDED}
    needs: dict[str, list[str]] = {}
    inputs: dict[str, str] = {}
    for n in nodes:
        for ep in n.subscriptions:
            t = ep.topic_name
            if t in NOT_RECORDED or (t in published and t != map_topic):
                continue
            inputs[t] = type_name(ep.msg_type)
            needs.setdefault(t, []).append(n.get_name())
    outputs = {t: ty for t, ty in published.items() if t not in inputs}
    return dict(sorted(inputs.items())), dict(sorted(outputs.items())), needs


def replay(bag: str | Path, out_bag: str | Path, names: list[str], rate: float = 1.0,
           overrides: dict[str, dict[str, Any]] | None = None, quiet_s: float = 0.002,
           factories: dict[str, Callable[..., Node]] | None = None,
           namespace: str = DEFAULT_NAMESPACE) -> ReplayResult:
    """Replay ``bag``'s inputs through the nodes ``names`` (keys of NODE_CLASSES) and write
    their outputs to ``out_bag``. A bag that lacks an input the nodes need is a ValueError
    naming the missing topics (and which node needs each). ``namespace``: the drone the bag
    recorded (its topics /NAMESPACE/...); the nodes run under it."""
    map_topic, pose_topic, optional = _names(namespace)
    names = list(dict.fromkeys(names))  # "planner,planner" is one planner
    unknown = [n for n in names if n not in NODE_CLASSES]
    if unknown or not names:
        raise RefusedInputError(f"--nodes: unknown {', '.join(unknown) or '(none given)'}; choose from {', '.join(NODE_CLASSES)}")
    if not (rate > 0 and math.isfinite(rate)):
        raise RefusedInputError(f"--rate must be a positive number, got {rate}")
    in_bag = bag_topics(bag)  # a missing, truncated or foreign bag fails here, before any node starts
    config = (_seed_from_first_pose(bag, read_bag_config(bag) or {}, pose_topic) if "localizer" in names
              else (read_bag_config(bag) or {}))
    context = rclpy.Context()
    with _isolated_dds() as domain_id:
        rclpy.init(context=context, domain_id=domain_id)
    nodes: list[Node] = []
    player: _Player | None = None
    executor = SingleThreadedExecutor(context=context)
    t0 = time.monotonic()
    try:
        nodes = _build_nodes(context, names, config, overrides or {}, factories, namespace)
        inputs, outputs, needs = split_topics(nodes, map_topic)
        missing = sorted(t for t in inputs if t not in in_bag and t not in optional)
        if missing:
            raise RefusedInputError(f"{bag} lacks inputs the nodes need: missing topics "
                                    + ", ".join(f"{t} ({', '.join(needs[t])})" for t in missing)
                                    + f"; the bag has {', '.join(sorted(in_bag)) or 'no topics'}")
        wrong = [f"{t} is {in_bag[t][0]}, the nodes take {ty}" for t, ty in inputs.items()
                 if t in in_bag and in_bag[t][0] != ty]
        if wrong:
            raise RefusedInputError(f"{bag}: input types differ: {'; '.join(wrong)}")
        replayed = {t: ty for t, ty in inputs.items() if t in in_bag}
        with BagWriter(out_bag, "mcap") as writer:
            player = _Player(context, replayed, outputs, writer)
            for n in [*nodes, player]:
                executor.add_node(n)
            _wait_matched(executor, player, nodes, replayed, needs)
            step = _LockStep([*nodes, player])
            sent = _play(executor, player, step, list(read_bag(bag, list(replayed))), rate, quiet_s, map_topic)
            step.drain(executor, 0.05)
            writer.set_config({"format": 1, OUTPUT_TIMES_KEY: player.output_times})
        return ReplayResult(Path(out_bag), names, sent, outputs, time.monotonic() - t0,
                            sorted(t for t in inputs if t not in in_bag), step.lost)
    finally:
        for n in [*nodes, *([player] if player else [])]:
            executor.remove_node(n)
            n.destroy_node()
        executor.shutdown()
        rclpy.try_shutdown(context=context)
        context.destroy()  # the DDS participant goes now, not when the context is collected


def _wait_matched(executor: SingleThreadedExecutor, player: _Player, nodes: list[Node],
                  inputs: dict[str, str], needs: dict[str, list[str]], timeout_s: float = 10.0) -> None:
    """Discovery is asynchronous even in one process: wait until every input reaches all the
    nodes that take it, and every clock subscriber (each node) hears /clock."""
    deadline = time.monotonic() + timeout_s
    def ready() -> bool:
        return (all(player.count_subscribers(t) >= len(needs.get(t, [])) for t in inputs)
                and player.count_subscribers("/clock") >= len(nodes))
    while not ready():
        if time.monotonic() > deadline:
            raise RuntimeError("the replayed nodes did not match the player's topics within 10 s")
        executor.spin_once(timeout_sec=0.02)
    _drain(executor, 0.1)


def _play(executor: SingleThreadedExecutor, player: _Player, step: _LockStep, messages: list[BagMessage],
          rate: float, quiet_s: float, map_topic: str = MAP_TOPIC) -> dict[str, int]:
    """Configuration first (the map, latched), then everything in stamp order, paced by
    ``rate`` on the wall clock; lock-step either way."""
    messages.sort(key=lambda m: (m.topic != map_topic, m.timestamp_ns))
    sent: dict[str, int] = {}
    if not messages:
        return sent
    t_bag0, t_wall0 = messages[0].timestamp_ns, time.monotonic()
    for m in messages:
        due = t_wall0 + max(0, m.timestamp_ns - t_bag0) * 1e-9 / rate
        if (wait := due - time.monotonic()) > 0:
            time.sleep(wait)
        if player.tick(m.timestamp_ns):
            step.drain(executor, quiet_s)
        player.publish(m)
        step.drain(executor, quiet_s)
        sent[m.topic] = sent.get(m.topic, 0) + 1
    return sent
