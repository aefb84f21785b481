"""Reading one storage file of a bag (MCAP or sqlite3), whole or damaged.

* An intact file is read by rosbags (its index).
* An MCAP whose end is missing (no footer or summary: a recorder killed, a copy cut short) is
  read from its data section up to the last complete record (``mcap_scan``), with a note saying
  how much was lost.
* A sqlite3 file beside a non-empty ``-journal`` (a write transaction interrupted) is read as of
  its last commit: the journal is rolled back in a copy, never in the bag itself.

Problems are one line naming the file (``BagError``), never a Python error.
"""

from __future__ import annotations

import shutil
import sqlite3
import tempfile
from collections.abc import Iterator
from contextlib import contextmanager
from dataclasses import dataclass, field
from functools import lru_cache
from pathlib import Path
from typing import Any

from rosbags.rosbag2 import Reader

from skypilot.bags.mcap_scan import McapScan, scan_mcap
from skypilot.bags.messages import BagError, BagMessage


@dataclass(frozen=True)
class StorageInfo:
    """What one storage file holds: topic -> (type, messages), and what was damaged."""

    file: Path
    topics: dict[str, tuple[str, int]]
    notes: tuple[str, ...] = ()
    scanned: bool = False  # read record by record (the file's index unusable)


@dataclass
class _Opened:
    reader: Any = None           # a rosbags Reader, or None when the file was scanned
    scan: McapScan | None = None
    notes: list[str] = field(default_factory=list)


def _journal(file: Path) -> Path | None:
    journal = file.with_name(file.name + "-journal")
    return journal if journal.is_file() and journal.stat().st_size > 0 else None


@contextmanager
def _committed(file: Path, notes: list[str]) -> Iterator[Path]:
    """``file`` as of its last commit: itself, or a rolled-back copy when a journal is hot."""
    journal = _journal(file)
    if journal is None:
        yield file
        return
    with tempfile.TemporaryDirectory(prefix="skypilot-bag-") as tmp:
        copy = Path(tmp) / file.name
        shutil.copyfile(file, copy)
        shutil.copyfile(journal, Path(tmp) / journal.name)
        try:
            con = sqlite3.connect(copy)
            con.execute("SELECT count(*) FROM sqlite_master").fetchall()  # a reader rolls a hot journal back
            con.close()
        except sqlite3.Error as exc:
            raise BagError(f"cannot read {file}: its journal {journal.name} does not roll back ({exc})") from None
        notes.append(f"{file.name}: a write was interrupted ({journal.name} present): read as of its last commit "
                     "(rolled back in a copy; the bag is not changed)")
        yield copy


@lru_cache(maxsize=32)
def _scan_cached(file: str, size: int, mtime_ns: int) -> McapScan:
    return scan_mcap(Path(file))


def scan(file: Path) -> McapScan:
    """``scan_mcap``, once per file version (a bag is often read several times by a command)."""
    st = file.stat()
    return _scan_cached(str(file), st.st_size, st.st_mtime_ns)


def _check_topics(file: Path, reader: Any) -> None:
    """Every message of the file belongs to a topic it defines. A message whose topic_id (a
    channel id in MCAP) points nowhere would otherwise vanish from counts and replays."""
    listed = sum(c.msgcount for c in reader.connections)
    if reader.message_count != listed:
        lost = reader.message_count - listed
        raise BagError(f"{file.name}: {lost} of {reader.message_count} messages name a topic the file "
                       "does not define (topic_id points nowhere); the bag is corrupt")


def _scan_fallback(file: Path, why: str, notes: list[str]) -> McapScan:
    found = scan(file)
    if found.complete:
        notes.append(f"{file.name}: truncated MCAP (no footer): its data section is whole: all "
                     f"{len(found.messages)} messages read; only its summary (the index after byte "
                     f"{found.read_to}) is cut short" if not found.ends_whole else
                     f"{file.name}: its index is unreadable ({why}); all {len(found.messages)} messages read "
                     "from its data section")
    elif not found.messages and found.lost_bytes:
        raise BagError(f"cannot read {file}: truncated MCAP with no complete chunk ({found.size} bytes; {why})")
    else:
        notes.append(found.loss_note())
    if any(found.topic_of(m.channel_id) is None for m in found.messages):
        raise BagError(f"{file.name}: messages name a channel the file does not define; the bag is corrupt")
    return found


@contextmanager
def open_storage(file: Path) -> Iterator[_Opened]:
    """The file opened for reading: rosbags' reader, or the scan of a damaged MCAP."""
    opened = _Opened()
    with _committed(file, opened.notes) if file.suffix == ".db3" else _nullpath(file) as readable:
        try:
            reader = Reader(readable)
            reader.open()
        except Exception as exc:  # noqa: BLE001 - rosbags raises its own types and a few of Python's
            if file.suffix != ".mcap":
                raise BagError(f"cannot read {file}: {_say(exc)}") from None
            opened.scan = _scan_fallback(file, _say(exc), opened.notes)
            yield opened
            return
        try:
            _check_topics(file, reader)
            opened.reader = reader
            yield opened
        finally:
            reader.close()


@contextmanager
def _nullpath(file: Path) -> Iterator[Path]:
    yield file


def _say(exc: BaseException) -> str:
    """An exception as a short line for a user: rosbags' own text, else what kind of damage."""
    text = " ".join(str(exc).split())
    if type(exc).__module__.startswith("rosbags") and text:
        return text[:200]
    return "a record does not parse (corrupt file)"


def _stamp(file: Path, value: Any) -> int:
    if not isinstance(value, int) or isinstance(value, bool):
        raise BagError(f"cannot read {file}: a message's timestamp is {value!r:.40}, not an integer (ns)")
    return value


def _scanned(file: Path, found: McapScan, wanted: set[str] | None, order: str) -> Iterator[BagMessage]:
    out = []
    for m in found.messages:
        topic, msgtype = found.topic_of(m.channel_id) or ("", "")
        if wanted is None or topic in wanted:
            out.append(BagMessage(topic, msgtype, m.log_time, m.data, m.sequence))
    if order == "time":
        out.sort(key=lambda m: m.timestamp_ns)
    yield from out


def _rosbags(file: Path, reader: Any, wanted: set[str] | None) -> Iterator[BagMessage]:
    conns = [c for c in reader.connections if wanted is None or c.topic in wanted]
    if conns:
        for conn, stamp, raw in reader.messages(connections=conns):
            yield BagMessage(conn.topic, conn.msgtype, _stamp(file, stamp), bytes(raw))


def read_storage(file: Path, wanted: set[str] | None = None, order: str = "time") -> Iterator[BagMessage]:
    """The file's messages (only ``wanted`` topics when given). ``order``: "time" (log time) or
    "storage" (as written: what a recorder received, in the order it received it; MCAP only,
    a sqlite3 file in row order)."""
    with open_storage(file) as opened:
        if opened.scan is not None:
            yield from _scanned(file, opened.scan, wanted, order)
            return
        if order == "storage" and file.suffix == ".mcap":
            yield from _scanned(file, scan(file), wanted, order)
            return
        try:
            if order == "storage":
                yield from _sqlite_rows(file, wanted)
                return
            yield from _rosbags(file, opened.reader, wanted)
        except BagError:
            raise
        except Exception as exc:  # noqa: BLE001 - damage found mid-read: say where, when the scan can
            if file.suffix == ".mcap":
                scan(file)  # a BagError naming the byte, when a record does not parse
            raise BagError(f"cannot read {file}: {_say(exc)}") from None


def _sqlite_rows(file: Path, wanted: set[str] | None) -> Iterator[BagMessage]:
    notes: list[str] = []
    with _committed(file, notes) as readable:
        con = sqlite3.connect(f"file:{readable}?mode=ro", uri=True)
        try:
            topics = {i: (n, t) for i, n, t in con.execute("SELECT id, name, type FROM topics")}
            for topic_id, stamp, data in con.execute("SELECT topic_id, timestamp, data FROM messages ORDER BY id"):
                topic, msgtype = topics.get(topic_id, ("", ""))
                if wanted is None or topic in wanted:
                    yield BagMessage(topic, msgtype, _stamp(file, stamp), bytes(data))
        finally:
            con.close()


def inspect_storage(file: Path) -> StorageInfo:
    """Topics, types and message counts of one file, and the notes on its damage."""
    try:
        with open_storage(file) as opened:
            topics: dict[str, tuple[str, int]] = {}
            if opened.scan is not None:
                for m in opened.scan.messages:
                    topic, msgtype = opened.scan.topic_of(m.channel_id) or ("", "")
                    topics[topic] = (msgtype, topics.get(topic, (msgtype, 0))[1] + 1)
                for ch_id in opened.scan.channels:
                    topic, msgtype = opened.scan.topic_of(ch_id) or ("", "")
                    topics.setdefault(topic, (msgtype, 0))
                return StorageInfo(file, topics, tuple(opened.notes), scanned=True)
            for c in opened.reader.connections:
                count = topics.get(c.topic, (c.msgtype, 0))[1]
                topics[c.topic] = (c.msgtype, count + sum(1 for _ in opened.reader.messages(connections=[c])))
            return StorageInfo(file, topics, tuple(opened.notes))
    except BagError:
        raise
    except Exception as exc:  # noqa: BLE001
        if file.suffix == ".mcap":
            scan(file)
        raise BagError(f"cannot read {file}: {_say(exc)}") from None
