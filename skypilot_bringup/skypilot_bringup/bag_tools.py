"""bag_play / bag_record: rosbag2 replay and recording where ``ros2 bag`` is not installed.

Bags are read and written by ``skypilot.bags`` (rosbags, sqlite3 or MCAP); messages cross DDS
as the CDR bytes stored in the bag (rclpy publishes and receives serialized messages as they
are), so replay is byte-exact and needs no per-type code. On a full ROS install ``ros2 bag``
does the same; these exist for machines with rclpy from PyPI, and for tests.

    bag_play BAG [--rate 2.0] [--topics /skypilot/scan /skypilot/attitude] [--remap /a:=/b]
    bag_record OUT --topics /skypilot/path_plan /skypilot/coverage_map [--duration 30]
    bag_record OUT --all [--map-yaml MAP] [--params node.yaml ...]   # what the launch file runs

A recording survives its recorder being killed (``skypilot.bags.writer``: a chunk or commit
every second, metadata.yaml kept current); each message keeps its publisher's sequence number
(MCAP), and the publishers seen on each topic go into the metadata
(``custom_data["skypilot.publishers"]``), so ``skypilot bag info`` can tell a second source
of a topic from the bag alone. Ctrl-C (SIGINT) or SIGTERM ends a recording cleanly: exit 0
and one line saying what was written.
"""

from __future__ import annotations

import argparse
import importlib
import json
import signal
import sys
import threading
import time
from collections.abc import Callable, Iterable
from typing import Any, Protocol, overload

import rclpy
from rclpy.executors import ExternalShutdownException
from rclpy.node import Node
from rclpy.publisher import Publisher
from rclpy.qos import QoSProfile, ReliabilityPolicy
from rclpy.signals import SignalHandlerOptions
from skypilot_common.qos import LATCHED, RELIABLE, SENSOR

from skypilot.bags import PUBLISHERS_KEY, BagMessage, BagWriter, read_bag
from skypilot.errors import RefusedInputError, SkypilotError

# Graph plumbing, never recorded by --all.
PLUMBING = frozenset({"/rosout", "/parameter_events", "/clock"})

# Topics whose publishers in the graph use a non-default QoS; replay offers the same. Keyed by
# the name inside the drone's namespace: /skypilot/map and /uav2/map are both latched.
QOS_BY_NAME: dict[str, QoSProfile] = {
    "scan": SENSOR,
    "attitude": SENSOR,
    "vehicle_pose": SENSOR,
    "sim_truth_pose": SENSOR,  # sih_truth's: a recorder up before it is discovered must not guess RELIABLE
    "map": LATCHED,
    "coverage_map": LATCHED,
    "coverage_grid": LATCHED,
    "path_plan": LATCHED,
    "path": LATCHED,
    "waypoint": LATCHED,
    "mission_spec": LATCHED,
}
# the default drone's full names (as the committed bags hold them)
TOPIC_QOS: dict[str, QoSProfile] = {f"/skypilot/{name}": qos for name, qos in QOS_BY_NAME.items()}


@overload
def topic_qos(topic: str) -> QoSProfile: ...
@overload
def topic_qos(topic: str, default: None) -> QoSProfile | None: ...
def topic_qos(topic: str, default: QoSProfile | None = RELIABLE) -> QoSProfile | None:
    """The graph's QoS for ``topic`` in any drone's namespace (``/NS/name``); else ``default``
    (RELIABLE unless given)."""
    ns, _, name = topic.rpartition("/")
    return QOS_BY_NAME.get(name, default) if ns else default


def message_class(msgtype: str) -> type:
    """``sensor_msgs/msg/LaserScan`` -> the rclpy message class (the package must be built)."""
    try:
        package, kind, name = msgtype.split("/")
        return getattr(importlib.import_module(f"{package}.{kind}"), name)
    except (ValueError, ImportError, AttributeError) as exc:
        raise RefusedInputError(f"message type {msgtype!r} is not available to rclpy: {exc}") from None


def _remap(remaps: Iterable[str]) -> dict[str, str]:
    table = {}
    for item in remaps:
        if ":=" not in item:
            raise RefusedInputError(f"remap must be FROM:=TO, got {item!r}")
        a, b = item.split(":=", 1)
        table[a] = b
    return table


class BagPlayer:
    """Publishes a bag's messages with their recorded spacing divided by ``rate``."""

    def __init__(self, node: Node, messages: list[BagMessage], rate: float = 1.0,
                 remap: dict[str, str] | None = None) -> None:
        if rate <= 0:
            raise RefusedInputError("rate must be positive")
        self.node, self.messages, self.rate = node, messages, rate
        self.remap = remap or {}
        self.publishers: dict[str, Publisher] = {}
        for m in messages:
            topic = self.remap.get(m.topic, m.topic)
            if topic not in self.publishers:
                self.publishers[topic] = node.create_publisher(
                    message_class(m.msgtype), topic, topic_qos(topic))
        self.sent = 0

    def play(self, spin: Callable[[float], None] | None = None) -> int:
        """Publish all; ``spin(seconds)`` is called while waiting (defaults to sleeping)."""
        if not self.messages:
            return 0
        t_bag0, t_wall0 = self.messages[0].timestamp_ns, time.monotonic()
        for m in self.messages:
            due = t_wall0 + (m.timestamp_ns - t_bag0) * 1e-9 / self.rate
            while (wait := due - time.monotonic()) > 0:
                (spin or time.sleep)(min(wait, 0.01))
            self.publishers[self.remap.get(m.topic, m.topic)].publish(m.raw)
            self.sent += 1
        return self.sent


class BagSink(Protocol):
    """Where a BagRecorder writes: a ``BagWriter``, or a recorder that guards one (MissionRecorder)."""

    def write(self, topic: str, msgtype: str, timestamp_ns: int, msg: Any, sequence: int = 0) -> None: ...

    def set_custom(self, key: str, value: str) -> None: ...


class BagRecorder:
    """Subscribes to ``topics`` (their types given) and writes every message, as received,
    with its publisher's sequence number; ``note_publishers`` stores who publishes each."""

    def __init__(self, node: Node, writer: BagSink, topics: dict[str, str]) -> None:
        self.node, self.writer, self.count = node, writer, 0
        self.topics: dict[str, str] = {}
        self.counts: dict[str, int] = {}  # topic -> messages written
        self.publishers: dict[str, dict[str, str]] = {}  # topic -> endpoint gid -> node name, every one seen
        for topic, msgtype in topics.items():
            self.add(topic, msgtype)

    def note_publishers(self) -> bool:
        """Add the publishers now on the graph to each recorded topic's; when one is new, store
        them all in the bag's metadata. True when one was new."""
        new = False
        for topic in self.topics:
            seen = self.publishers.setdefault(topic, {})
            for info in self.node.get_publishers_info_by_topic(topic):
                gid = bytes(info.endpoint_gid).hex()
                if gid not in seen and "_UNKNOWN_" not in info.node_name:  # named once discovery knows it
                    seen[gid] = f"{info.node_namespace.rstrip('/')}/{info.node_name}"
                    new = True
        if new:
            stored = {t: sorted(names.values()) for t, names in sorted(self.publishers.items()) if names}
            self.writer.set_custom(PUBLISHERS_KEY, json.dumps(stored, sort_keys=True))
        return new

    def add(self, topic: str, msgtype: str) -> None:
        """Record one more topic; its QoS: the graph's table, else what its publishers offer."""
        if topic in self.topics:
            return
        qos = topic_qos(topic, None)
        if qos is None:
            offered = self.node.get_publishers_info_by_topic(topic)
            best_effort = any(i.qos_profile.reliability == ReliabilityPolicy.BEST_EFFORT for i in offered)
            qos = SENSOR if best_effort else RELIABLE
        self.node.create_subscription(message_class(msgtype), topic, self._callback(topic, msgtype), qos, raw=True)
        self.topics[topic] = msgtype

    def discover(self) -> None:
        """Add every topic now on the graph (``--all``): nodes that gain inputs are recorded too."""
        for topic, types in self.node.get_topic_names_and_types():
            if topic not in PLUMBING and types and topic not in self.topics:
                try:
                    self.add(topic, types[0])
                except SkypilotError:  # a type this install cannot load: not recorded, said once
                    self.node.get_logger().warn(f"not recording {topic}: {types[0]} is not available")
                    self.topics[topic] = types[0]

    def _callback(self, topic: str, msgtype: str):
        def on_message(raw: bytes, info: Any) -> None:
            sequence = int(info.get("publication_sequence_number", 0) or 0) if isinstance(info, dict) else 0
            self.writer.write(topic, msgtype, self.node.get_clock().now().nanoseconds, raw, sequence)
            self.count += 1
            self.counts[topic] = self.counts.get(topic, 0) + 1
        return on_message


def play_main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="bag_play", description="replay a rosbag2 bag over DDS")
    parser.add_argument("bag")
    parser.add_argument("--rate", type=float, default=1.0)
    parser.add_argument("--topics", nargs="*", default=None)
    parser.add_argument("--remap", nargs="*", default=[], metavar="FROM:=TO")
    parser.add_argument("--wait-subscribers", type=float, default=2.0,
                        help="seconds to let subscribers match before the first message")
    args = parser.parse_args(rclpy.utilities.remove_ros_args(argv if argv is not None else sys.argv)[1:])
    messages = list(read_bag(args.bag, args.topics))
    rclpy.init()
    node = rclpy.create_node("bag_play")
    try:
        player = BagPlayer(node, messages, args.rate, _remap(args.remap))
        end = time.monotonic() + args.wait_subscribers
        while time.monotonic() < end:
            rclpy.spin_once(node, timeout_sec=0.05)
        sent = player.play(lambda s: rclpy.spin_once(node, timeout_sec=s))
        print(f"bag_play: {sent} messages on {len(player.publishers)} topics from {args.bag}")
    finally:
        node.destroy_node()
        rclpy.try_shutdown()
    return 0


def record_main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="bag_record", description="record topics to a rosbag2 bag")
    parser.add_argument("out")
    parser.add_argument("--topics", nargs="+", default=[], metavar="TOPIC[:TYPE]",
                        help="topics; the type is looked up on the graph unless given as /t:pkg/msg/T")
    parser.add_argument("--all", action="store_true", help="every topic on the graph, as it appears")
    parser.add_argument("--map-yaml", default="", help="store this map in the bag's configuration")
    parser.add_argument("--params", nargs="*", default=[], metavar="YAML",
                        help="node parameter files (ros__parameters) to store in the bag's configuration")
    parser.add_argument("--duration", type=float, default=0.0, help="seconds (0 = until Ctrl-C)")
    parser.add_argument("--storage", choices=("mcap", "sqlite3"), default="mcap")
    args = parser.parse_args(rclpy.utilities.remove_ros_args(argv if argv is not None else sys.argv)[1:])
    if not args.topics and not args.all:
        parser.error("give --topics or --all")
    config = _recorded_config(args.map_yaml, args.params)
    # rclpy's own handlers shut the context down under the spinning loop (SIGTERM: always an
    # ExternalShutdownException traceback, exit 1; SIGINT: when it won the race with the
    # KeyboardInterrupt); ours only ask the loop to stop, and the bag is closed in order
    stop = threading.Event()
    rclpy.init(signal_handler_options=SignalHandlerOptions.NO)
    previous = {sig: signal.signal(sig, lambda *_: stop.set()) for sig in (signal.SIGINT, signal.SIGTERM)}
    node = rclpy.create_node("bag_record")
    try:
        topics: dict[str, str] = {}
        deadline = time.monotonic() + 10.0
        for item in args.topics:
            topic, _, msgtype = item.partition(":")
            while not msgtype and time.monotonic() < deadline and not stop.is_set():  # discover the type
                found = dict(node.get_topic_names_and_types()).get(topic)
                msgtype = found[0] if found else ""
                if not msgtype:
                    rclpy.spin_once(node, timeout_sec=0.1)
            if stop.is_set():
                print("bag_record: interrupted before recording began; nothing written", file=sys.stderr)
                return 130
            if not msgtype:
                print(f"bag_record: error: no publisher of {topic} found within 10 s: give its type as "
                      f"{topic}:pkg/msg/Type", file=sys.stderr)
                return 2
            topics[topic] = msgtype
        with BagWriter(args.out, args.storage, config=config) as writer:
            recorder = BagRecorder(node, writer, topics)
            how = _record(node, recorder, writer, args.duration, args.all, stop)
        print(f"bag_record: {how}: {recorder.count} messages on {len(recorder.topics)} topics written to "
              f"{args.out} (closed, complete)")
    except (KeyboardInterrupt, ExternalShutdownException):
        print("bag_record: interrupted before recording began; nothing written", file=sys.stderr)
        return 130
    except SkypilotError as exc:  # a bag that exists, a bad storage name: one line
        print(f"bag_record: error: {' '.join(str(exc).split())}", file=sys.stderr)
        return 2
    finally:
        node.destroy_node()
        rclpy.try_shutdown()
        for sig, handler in previous.items():
            signal.signal(sig, handler)
    return 0


def _record(node: Node, recorder: BagRecorder, writer: BagWriter, duration_s: float, discover: bool,
            stop: threading.Event) -> str:
    """Spin until ``duration_s`` (0: until ``stop``, set by Ctrl-C / SIGTERM); returns how it ended."""
    end = time.monotonic() + duration_s if duration_s > 0 else float("inf")
    next_look = 0.0
    try:
        while time.monotonic() < end and not stop.is_set():
            if time.monotonic() >= next_look:
                if discover:
                    recorder.discover()
                recorder.note_publishers()
                next_look = time.monotonic() + 0.5
            rclpy.spin_once(node, timeout_sec=0.1)
            writer.flush_if_due()  # a quiet topic still reaches the disk within a second
    except (KeyboardInterrupt, ExternalShutdownException):  # a context shut down by someone else
        return "interrupted"
    return "interrupted" if stop.is_set() else f"{duration_s:g} s recorded"


def _recorded_config(map_yaml: str, param_files: list[str]) -> dict | None:
    """The configuration stored in the bag (``skypilot.bags.read_bag_config``): the map and
    the nodes' parameter files, as ``skypilot regress`` reads them back."""
    if not map_yaml and not param_files:
        return None
    import yaml  # noqa: PLC0415

    from skypilot.grid import load_map  # noqa: PLC0415

    config: dict = {"format": 1, "mission": {}, "nodes": {}}
    if map_yaml:
        grid = load_map(map_yaml)
        config["map"] = {"yaml": map_yaml, "width": grid.width, "height": grid.height, "resolution": grid.resolution,
                         "origin": [float(v) for v in grid.origin],
                         "rows": ["".join("#" if grid.obstacles[y, x] else "." for x in range(grid.width))
                                  for y in reversed(range(grid.height))]}
    for path in param_files:
        with open(path) as stream:
            loaded = yaml.safe_load(stream) or {}
        for name, section in loaded.items():
            params = (section or {}).get("ros__parameters", {}) if isinstance(section, dict) else {}
            config["nodes"].setdefault(name.lstrip("/"), {}).update(params)
    return config


if __name__ == "__main__":
    sys.exit(play_main())
