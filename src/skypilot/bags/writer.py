"""Writing bags that survive the writer being killed (SIGKILL, power loss, out of memory).

rosbags writes an MCAP's chunks only when 1 MiB is full and its ``metadata.yaml`` only on
close; a sqlite3 bag is one transaction committed on close. A recorder killed mid-flight left
an empty MCAP file, or a db3 whose journal rolls everything back, and no ``metadata.yaml``.

``BagWriter`` flushes instead every ``flush_every_s`` seconds (wall clock, checked on each
write and by ``flush_if_due``) or ``flush_every_messages`` messages: an MCAP chunk is closed
and written through to the disk, a sqlite3 transaction committed; and ``metadata.yaml`` is
written when the bag opens and rewritten at each flush, marked in progress
(``custom_data["skypilot.recording"]``) until the bag is closed. A killed recording then
holds every message up to its last flush, and ``skypilot bag info`` reads it as it is (the
MCAP's missing end is read past with a note, ``storage``).
"""

from __future__ import annotations

import json
import os
import sqlite3
import time
from io import BytesIO
from pathlib import Path
from typing import Any

import yaml
from rosbags.interfaces import ConnectionExtRosbag2
from rosbags.rosbag2 import StoragePlugin, Writer
from rosbags.rosbag2.metadata import dump_qos_v9
from rosbags.rosbag2.storage_mcap import McapWriter, write_record, write_uint16, write_uint32, write_uint64
from rosbags.rosbag2.storage_sqlite3 import Sqlite3Writer

from skypilot.bags.layout import CONFIG_KEY, RECORDING_KEY
from skypilot.bags.messages import BagError, skypilot_typestore


class _McapStorage(McapWriter):
    """rosbags' MCAP writer, with the publisher's sequence number per message and ``flush``
    (``write`` follows rosbags 0.11.9's, the version requirements/core.txt pins)."""

    def write(self, connection: Any, timestamp: int, data: bytes | memoryview, sequence: int = 0) -> None:
        self.message_start_time = min(timestamp, self.message_start_time)
        self.message_end_time = max(timestamp, self.message_end_time)
        self.channel_stats[connection.id] += 1
        self.chunk.message_start_time = min(timestamp, self.chunk.message_start_time)
        self.chunk.message_end_time = max(timestamp, self.chunk.message_end_time)
        self.chunk.msgs[connection.id].append((timestamp, self.chunk.bio.tell()))
        rec = BytesIO()
        write_uint16(rec, connection.id)
        write_uint32(rec, sequence & 0xFFFFFFFF)
        write_uint64(rec, timestamp)
        write_uint64(rec, timestamp)
        rec.write(data)
        write_record(self.chunk.bio, 0x05, rec)
        if self.chunk.bio.tell() > 2**20:
            self.close_chunk()

    def flush(self) -> None:
        """The pending chunk to the file and the file to the disk."""
        if self.chunk.msgs:
            self.close_chunk()
        self.bio.flush()
        os.fsync(self.bio.fileno())


class _SqliteStorage(Sqlite3Writer):
    """rosbags' sqlite3 writer, committed on ``flush``; usable from any one thread at a time
    (an executor's callbacks run on several; the caller serialises them)."""

    def __init__(self, path: Path, compression: Any) -> None:
        self.path = path / f"{path.name}.db3"
        self.conn = sqlite3.connect(f"file:{self.path}", uri=True, check_same_thread=False)
        self.conn.executescript(self.SQLITE_SCHEMA)
        self.cursor = self.conn.cursor()

    def write(self, connection: Any, timestamp: int, data: bytes | memoryview, sequence: int = 0) -> None:
        super().write(connection, timestamp, data)  # a row has no field for the sequence number

    def flush(self) -> None:
        self.conn.commit()


class _Writer(Writer):
    STORAGE_PLUGINS = {StoragePlugin.SQLITE3: _SqliteStorage, StoragePlugin.MCAP: _McapStorage}

    def write_seq(self, connection: Any, timestamp: int, data: bytes, sequence: int) -> None:
        if not self.storage:
            raise BagError(f"{self.path}: the bag is not open")
        self.storage.write(connection, timestamp, data, sequence)  # type: ignore[call-arg]
        self.counts[connection.id] += 1
        self.min_timestamp = min(timestamp, self.min_timestamp)
        self.max_timestamp = max(timestamp, self.max_timestamp)

    def flush(self) -> None:
        if self.storage:
            self.storage.flush()  # type: ignore[attr-defined]

    def interim_metadata(self) -> dict[str, Any]:
        """metadata.yaml as ``close`` would write it now, marked in progress."""
        assert self.storage
        count = sum(self.counts.values())
        start = self.min_timestamp if count else 0
        duration = max(0, self.max_timestamp - self.min_timestamp) if count else 0
        name = self.storage.path.name
        return {"rosbag2_bagfile_information": {
            "version": self.version, "storage_identifier": self.storage_plugin.name.lower(),
            "relative_file_paths": [name], "duration": {"nanoseconds": duration},
            "starting_time": {"nanoseconds_since_epoch": start}, "message_count": count,
            "topics_with_message_count": [
                {"topic_metadata": {"name": c.topic, "type": c.msgtype,
                                    "serialization_format": c.ext.serialization_format,
                                    "offered_qos_profiles": dump_qos_v9(c.ext.offered_qos_profiles),
                                    "type_description_hash": c.digest},
                 "message_count": self.counts[c.id]}
                for c in self.connections if isinstance(c.ext, ConnectionExtRosbag2)],
            "compression_format": "", "compression_mode": "",
            "files": [{"path": name, "starting_time": {"nanoseconds_since_epoch": start},
                       "duration": {"nanoseconds": duration}, "message_count": count}],
            "custom_data": {**self.custom_data, RECORDING_KEY: "in progress"}, "ros_distro": "rosbags"}}


class BagWriter:
    """Write messages (objects of the typestore, or raw CDR) to a new MCAP or sqlite3 bag that
    a kill loses at most ``flush_every_s`` of (see the module). ``config`` (JSON-serialisable)
    is stored in metadata.yaml's custom_data, so the bag says what produced it
    (``read_bag_config``)."""

    def __init__(self, path: str | Path, storage: str = "mcap", config: dict[str, Any] | None = None,
                 flush_every_s: float = 1.0, flush_every_messages: int = 1000) -> None:
        plugins = {"mcap": StoragePlugin.MCAP, "sqlite3": StoragePlugin.SQLITE3}
        if storage not in plugins:
            raise BagError(f"storage must be mcap or sqlite3, got {storage!r}")
        self.path = Path(path)
        if self.path.exists():
            raise BagError(f"{self.path} exists; a bag is never overwritten")
        self.store = skypilot_typestore()
        self._writer = _Writer(self.path, version=9, storage_plugin=plugins[storage])
        self._conns: dict[str, Any] = {}
        self.flush_every_s, self.flush_every_messages = flush_every_s, flush_every_messages
        self._pending = 0
        self._pending_since = 0.0
        if config is not None:
            self.set_config(config)

    def set_config(self, config: dict[str, Any]) -> None:
        """Store (or replace) the configuration (in metadata.yaml from the next flush on)."""
        self.set_custom(CONFIG_KEY, json.dumps(config, sort_keys=True))

    def set_custom(self, key: str, value: str) -> None:
        self._writer.set_custom_data(key, value)

    def __enter__(self) -> BagWriter:
        self._writer.open()
        self._writer.flush()  # the MCAP header on disk: a bag killed before its first message is still an MCAP
        self._write_metadata()
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()

    def close(self) -> None:
        """The last chunk, the MCAP index and the final metadata.yaml (no longer in progress)."""
        if self._writer.storage is None:
            return
        self._writer.custom_data.pop(RECORDING_KEY, None)
        self._writer.close()

    def write(self, topic: str, msgtype: str, timestamp_ns: int, msg: Any, sequence: int = 0) -> None:
        """One message; ``sequence``: the publisher's sequence number (MCAP keeps it)."""
        conn = self._conns.get(topic)
        if conn is None:
            conn = self._conns[topic] = self._writer.add_connection(topic, msgtype, typestore=self.store)
        raw = msg if isinstance(msg, (bytes, bytearray, memoryview)) else self.store.serialize_cdr(msg, msgtype)
        self._writer.write_seq(conn, int(timestamp_ns), bytes(raw), int(sequence))
        if not self._pending:
            self._pending_since = time.monotonic()
        self._pending += 1
        self.flush_if_due()

    def flush_if_due(self) -> bool:
        """Flush when the oldest unflushed message is ``flush_every_s`` old or enough are
        waiting; True when it flushed. Call it now and then while no message comes."""
        if not self._pending or self._writer.storage is None:
            return False
        if self._pending < self.flush_every_messages and time.monotonic() - self._pending_since < self.flush_every_s:
            return False
        self.flush()
        return True

    def flush(self) -> None:
        """Everything written so far to the disk, and metadata.yaml to match."""
        if self._writer.storage is None:
            return
        self._writer.flush()
        self._pending = 0
        self._write_metadata()

    def _write_metadata(self) -> None:
        meta = self.path / "metadata.yaml"
        tmp = meta.with_name(".metadata.yaml.tmp")
        tmp.write_text(yaml.safe_dump(self._writer.interim_metadata(), sort_keys=False))
        tmp.replace(meta)
