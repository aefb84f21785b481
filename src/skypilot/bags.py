"""rosbag2 bags without ROS: read and write them with ``rosbags`` (sqlite3 or MCAP).

``ros2 bag`` is not installable on every machine that runs our tests, and flight logs are
regression data: the core reads and writes bags itself. Message types are the ROS 2 Jazzy
standard set plus skypilot_msgs, registered from the ``.msg`` files in this repository (or a
``share/skypilot_msgs/msg`` folder of an install), so no ROS installation is needed.
"""

from __future__ import annotations

import heapq
import json
from collections.abc import Iterable, Iterator
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import yaml
from rosbags.rosbag2 import Reader, StoragePlugin, Writer
from rosbags.typesys import Stores, get_types_from_msg, get_typestore

_REPO_MSGS = Path(__file__).resolve().parents[2] / "skypilot_msgs"


class BagError(ValueError):
    """A bag that cannot be read or written (missing, corrupt, unknown type)."""


@dataclass(frozen=True)
class BagMessage:
    topic: str
    msgtype: str          # e.g. sensor_msgs/msg/LaserScan
    timestamp_ns: int
    raw: bytes            # CDR, as a rclpy publisher takes it

    def decode(self, typestore: Any | None = None) -> Any:
        return (typestore or skypilot_typestore()).deserialize_cdr(self.raw, self.msgtype)


_STORE: Any = None


def skypilot_typestore(msgs_dir: Path | None = None) -> Any:
    """Jazzy's types plus skypilot_msgs (from ``msgs_dir`` or this repository)."""
    global _STORE
    if _STORE is not None and msgs_dir is None:
        return _STORE
    store = get_typestore(Stores.ROS2_JAZZY)
    root = msgs_dir or _REPO_MSGS
    types: dict[str, Any] = {}
    for path in sorted((root / "msg").glob("*.msg")) if (root / "msg").is_dir() else []:
        types.update(get_types_from_msg(path.read_text(), f"skypilot_msgs/msg/{path.stem}"))
    store.register(types)
    if msgs_dir is None:
        _STORE = store
    return store


def _storage_files(path: Path) -> list[Path]:
    """The bag's storage files as metadata.yaml lists them: each inside the bag folder (a
    listed ``../x.db3`` or ``/etc/x`` is refused, not read) and each once (a file listed twice
    would be counted and replayed twice)."""
    meta = path / "metadata.yaml"
    if not meta.is_file():
        raise BagError(f"{path} is not a rosbag2 bag (no metadata.yaml)")
    try:
        info = yaml.safe_load(meta.read_text())["rosbag2_bagfile_information"]
        rels = info["relative_file_paths"]
        if not isinstance(rels, list) or not all(isinstance(r, str) and r for r in rels):
            raise TypeError(f"relative_file_paths must be a list of file names, got {rels!r:.80}")
    except (yaml.YAMLError, KeyError, TypeError, UnicodeDecodeError, RecursionError) as exc:
        raise BagError(f"{meta} is not rosbag2 metadata: {' '.join(str(exc).split())[:160]}") from None
    root = path.resolve()
    files: list[Path] = []
    for rel in rels:
        file = (path / rel).resolve()
        if not file.is_relative_to(root) or file == root:
            raise BagError(f"{meta}: storage path {rel!r} leads outside the bag folder; refused")
        if file in files:
            raise BagError(f"{meta}: storage file {rel!r} is listed twice")
        files.append(file)
    missing = [str(f) for f in files if not f.is_file()]
    if missing:
        raise BagError(f"{path}: storage files missing: {', '.join(missing)}")
    return files


def _check_topics(file: Path, reader: Any) -> None:
    """Every message of the file belongs to a topic it defines. A message whose topic_id (a
    channel id in MCAP) points nowhere would otherwise vanish from counts and replays."""
    listed = sum(c.msgcount for c in reader.connections)
    if reader.message_count != listed:
        lost = reader.message_count - listed
        raise BagError(f"{file.name}: {lost} of {reader.message_count} messages name a topic the file "
                       "does not define (topic_id points nowhere); the bag is corrupt")


def _read_storage(file: Path, wanted: set[str] | None) -> Iterator[BagMessage]:
    with Reader(file) as reader:
        _check_topics(file, reader)
        conns = [c for c in reader.connections if wanted is None or c.topic in wanted]
        if conns:
            for conn, stamp, raw in reader.messages(connections=conns):
                yield BagMessage(conn.topic, conn.msgtype, int(stamp), bytes(raw))


def read_bag(path: str | Path, topics: Iterable[str] | None = None) -> Iterator[BagMessage]:
    """Messages in time order, optionally only those ``topics``.

    Each storage file is read on its own: rosbags' directory reader matches a file's topics to
    metadata.yaml by their QoS text as well, and bags written by rosbag2 itself often differ
    there (the talker bags in shared/data/real read as empty that way)."""
    path = Path(path)
    wanted = set(topics) if topics is not None else None
    try:
        streams = [_read_storage(f, wanted) for f in _storage_files(path)]
        yield from heapq.merge(*streams, key=lambda m: m.timestamp_ns)
    except BagError:
        raise
    except Exception as exc:  # rosbags raises its own error types (ReaderError, ...)
        raise BagError(f"cannot read {path}: {exc}") from exc


def bag_topics(path: str | Path) -> dict[str, tuple[str, int]]:
    """topic -> (type, message count), summed over the bag's storage files."""
    topics: dict[str, tuple[str, int]] = {}
    try:
        for file in _storage_files(Path(path)):
            with Reader(file) as reader:
                _check_topics(file, reader)
                for c in reader.connections:
                    count = topics.get(c.topic, (c.msgtype, 0))[1]
                    topics[c.topic] = (c.msgtype, count + sum(1 for _ in reader.messages(connections=[c])))
    except BagError:
        raise
    except Exception as exc:
        raise BagError(f"cannot read {path}: {exc}") from exc
    return topics


CONFIG_KEY = "skypilot.config"  # metadata.yaml custom_data key of the configuration (JSON)


def read_bag_config(path: str | Path) -> dict[str, Any] | None:
    """The configuration a Skypilot recording stored in its metadata (map, node parameters,
    mission), or None for a bag recorded elsewhere (``ros2 bag record``, golden flight bags)."""
    meta = Path(path) / "metadata.yaml"
    _storage_files(Path(path))  # the same checks (and errors) as reading the bag
    info = yaml.safe_load(meta.read_text())["rosbag2_bagfile_information"]
    custom = info.get("custom_data") or {}
    text = custom.get(CONFIG_KEY) if isinstance(custom, dict) else None
    if text is None:
        return None
    try:
        config = json.loads(text)
    except (TypeError, ValueError) as exc:
        raise BagError(f"{meta}: custom_data {CONFIG_KEY} is not JSON: {exc}") from None
    if not isinstance(config, dict):
        raise BagError(f"{meta}: custom_data {CONFIG_KEY} must be a JSON object")
    return config


class BagWriter:
    """Write messages (objects of the typestore, or raw CDR) to a new MCAP or sqlite3 bag.
    ``config`` (JSON-serialisable) is stored in metadata.yaml's custom_data, so the bag says
    what produced it (``read_bag_config``)."""

    def __init__(self, path: str | Path, storage: str = "mcap", config: dict[str, Any] | None = None) -> None:
        plugins = {"mcap": StoragePlugin.MCAP, "sqlite3": StoragePlugin.SQLITE3}
        if storage not in plugins:
            raise BagError(f"storage must be mcap or sqlite3, got {storage!r}")
        self.path = Path(path)
        if self.path.exists():
            raise BagError(f"{self.path} exists; a bag is never overwritten")
        self.store = skypilot_typestore()
        self._writer = Writer(self.path, version=9, storage_plugin=plugins[storage])
        self._conns: dict[str, Any] = {}
        if config is not None:
            self.set_config(config)

    def set_config(self, config: dict[str, Any]) -> None:
        """Store (or replace) the configuration; written when the bag is closed."""
        self._writer.set_custom_data(CONFIG_KEY, json.dumps(config, sort_keys=True))

    def __enter__(self) -> BagWriter:
        self._writer.open()
        return self

    def __exit__(self, *exc: object) -> None:
        self._writer.close()

    def write(self, topic: str, msgtype: str, timestamp_ns: int, msg: Any) -> None:
        conn = self._conns.get(topic)
        if conn is None:
            conn = self._conns[topic] = self._writer.add_connection(topic, msgtype, typestore=self.store)
        raw = msg if isinstance(msg, (bytes, bytearray, memoryview)) else self.store.serialize_cdr(msg, msgtype)
        self._writer.write(conn, int(timestamp_ns), bytes(raw))


def slice_bag(src: str | Path, dst: str | Path, end_s: float | None = None, drop: Iterable[str] = (),
              storage: str = "mcap") -> int:
    """Copy ``src`` to a new bag ``dst``: messages up to ``end_s`` seconds after its first one,
    without the ``drop`` topics, the stored configuration kept. Returns the messages copied.
    (A short piece of a long recording makes a quick regression test.)"""
    dropped = set(drop)
    messages = [m for m in read_bag(src) if m.topic not in dropped]
    t0 = messages[0].timestamp_ns if messages else 0
    limit = None if end_s is None else t0 + int(end_s * 1e9)
    kept = [m for m in messages if limit is None or m.timestamp_ns <= limit]
    with BagWriter(dst, storage, config=read_bag_config(src)) as bag:
        for m in kept:
            bag.write(m.topic, m.msgtype, m.timestamp_ns, m.raw)
    return len(kept)
