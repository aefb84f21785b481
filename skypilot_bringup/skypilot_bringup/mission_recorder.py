"""MissionRecorder: a mission records itself to a rosbag2 bag (inputs, outputs, configuration).

The topics are read from the nodes themselves (every topic one of them publishes or subscribes
to), so a node that gains an input is recorded without editing a list here. The map and every
node's parameters go into the bag's metadata (``skypilot.bags.read_bag_config``): the bag says
what produced it, and ``skypilot regress`` rebuilds the same nodes from it.

The bag survives the mission being killed (``skypilot.bags.writer``): a timer flushes it at
least every second and notes the publishers of each topic, so a second graph on the domain
shows in the bag (``skypilot bag info``).
"""

from __future__ import annotations

import shutil
import threading
from collections.abc import Iterable
from pathlib import Path
from typing import Any, cast

from rclpy.node import Node
from rclpy.parameter import Parameter
from rclpy.publisher import Publisher
from rclpy.subscription import Subscription

from skypilot.bags import BagError, BagWriter, read_bag_config, read_layout
from skypilot.errors import RefusedInputError
from skypilot.grid import GridMap
from skypilot_bringup.bag_tools import BagRecorder

# Graph plumbing, not mission data.
NOT_RECORDED = frozenset({"/rosout", "/parameter_events", "/clock"})


def type_name(msg_type: Any) -> str:
    """rclpy message class -> ``pkg/msg/Name`` (``sensor_msgs.msg._laser_scan`` -> sensor_msgs).
    Any: rclpy types an endpoint's ``msg_type`` as an unbound TypeVar, not as a class."""
    package = msg_type.__module__.split(".")[0]
    return f"{package}/msg/{msg_type.__name__}"


def graph_topics(nodes: Iterable[Node]) -> dict[str, str]:
    """topic -> type of everything the nodes publish or subscribe to (services excluded)."""
    topics: dict[str, str] = {}
    for node in nodes:
        endpoints: list[Publisher | Subscription] = [*node.publishers, *node.subscriptions]
        for ep in endpoints:
            name = ep.topic_name
            if name not in NOT_RECORDED:
                topics.setdefault(name, type_name(ep.msg_type))
    return dict(sorted(topics.items()))


def node_parameters(node: Node) -> dict[str, Any]:
    """The node's declared parameters as JSON values (what it ran with)."""
    # rclpy's annotation says values; it returns the Parameter objects
    params = cast("dict[str, Parameter]", node.get_parameters_by_prefix(""))
    return {name: (list(p.value) if isinstance(p.value, (list, tuple)) or hasattr(p.value, "tolist") else p.value)
            for name, p in sorted(params.items()) if name != "use_sim_time"}


def map_config(grid: GridMap, map_yaml: str) -> dict[str, Any]:
    """The field itself, rows north first ('#' obstacle), so the bag needs no map file."""
    rows = ["".join("#" if grid.obstacles[y, x] else "." for x in range(grid.width))
            for y in reversed(range(grid.height))]
    return {"yaml": map_yaml, "width": grid.width, "height": grid.height, "resolution": grid.resolution,
            "origin": [float(grid.origin[0]), float(grid.origin[1])], "rows": rows}


def _remove_previous(path: Path) -> None:
    """The previous mission's bag is a demo output like mission.png: replaced. A recording
    that was interrupted (its metadata still in progress: the mission was killed) is kept for
    ``skypilot bag recover``, and anything else at that path (someone's own bag, a file) is
    refused; neither is deleted."""
    if not path.exists():
        return
    if (path / "metadata.yaml").is_file():
        try:
            interrupted = read_layout(path).in_progress
            ours = read_bag_config(path) is not None
        except BagError:
            interrupted, ours = False, False
        if interrupted:
            raise RefusedInputError(f"{path} is an interrupted recording (its mission was killed): recover it with "
                                    f"`skypilot bag recover {path}` or move it; not overwritten")
        if ours:
            shutil.rmtree(path)
            return
    raise RefusedInputError(f"{path} exists and is not a mission recording; not overwritten")


class MissionRecorder:
    """Records ``graph_topics(nodes)`` to ``path`` from its own node; ``close`` stores the
    configuration (map, each node's parameters, ``mission``) in the bag's metadata."""

    def __init__(self, path: Path, nodes: list[Node], storage: str = "mcap", *,
                 elsewhere: tuple[dict[str, str], dict[str, dict[str, Any]]] | None = None, **node_kwargs: Any) -> None:
        """``elsewhere``: the topics and parameters of nodes in another process (the demo's
        sensor process), recorded as if they were among ``nodes``."""
        self.path = Path(path)
        _remove_previous(self.path)
        elsewhere = elsewhere or ({}, {})
        self.topics = dict(sorted((graph_topics(nodes) | elsewhere[0]).items()))
        # now: nodes die before close()
        self.parameters = {n.get_name(): node_parameters(n) for n in nodes} | elsewhere[1]
        if storage not in ("mcap", "sqlite3"):
            raise BagError(f"storage must be mcap or sqlite3, got {storage!r}")
        self.node = Node("mission_recorder", **node_kwargs)
        # Callbacks write from the executor's threads, one at a time (the lock); the sqlite3
        # writer's connection serves any thread for that.
        self.storage = storage
        # what is known now goes in at once: a mission killed before close() leaves a bag that
        # still says which parameters its nodes ran with (close() adds the map and the mission)
        self._writer = BagWriter(self.path, storage, config={"format": 1, "topics": self.topics,
                                                              "nodes": self.parameters})
        self._writer.__enter__()
        self._lock = threading.Lock()  # the executor may run the recorder beside close()
        self._closed = False
        self.recorder = BagRecorder(self.node, self, self.topics)  # a BagSink: writes under the lock
        self._timer = self.node.create_timer(0.5, self._tick)

    def _tick(self) -> None:
        """Flush a quiet recording and note the publishers of each topic."""
        self.recorder.note_publishers()
        with self._lock:
            if not self._closed:
                self._writer.flush_if_due()

    def write(self, topic: str, msgtype: str, timestamp_ns: int, msg: Any, sequence: int = 0) -> None:
        with self._lock:
            if not self._closed:  # a callback in flight after close() is dropped
                self._writer.write(topic, msgtype, timestamp_ns, msg, sequence)

    def set_custom(self, key: str, value: str) -> None:
        with self._lock:
            if not self._closed:
                self._writer.set_custom(key, value)

    def close(self, grid: GridMap, map_yaml: str, mission: dict[str, Any]) -> int:
        """Store the configuration and close the bag; returns the messages written."""
        config = {"format": 1, "map": map_config(grid, map_yaml), "mission": mission,
                  "topics": self.topics,
                  "nodes": self.parameters}
        with self._lock:
            if not self._closed:
                self._writer.set_config(config)
                self._writer.close()
                self._closed = True
        return self.recorder.count
