"""``skypilot bag recover``: make a bag whole again after its recorder died.

What an interrupted recording leaves: a folder with storage files and no ``metadata.yaml``
(``ros2 bag record`` killed), or a ``metadata.yaml`` still marked in progress (``BagWriter``
killed), an MCAP without its end, a sqlite3 file with a hot journal. ``recover_bag`` reads
every message that survived (``storage``: an MCAP up to its last complete record, a sqlite3
file as of its last commit) and writes them to a new, valid bag beside the old one; nothing of
the old one is changed. Asked to (``in_place``), it repairs the old folder instead: a damaged
MCAP is rewritten whole (what survived, through a temporary file replaced at once), a hot
sqlite3 journal is rolled back, and ``metadata.yaml`` is rebuilt from the storage, as
``ros2 bag reindex`` does; a whole bag is refused (nothing to repair).
"""

from __future__ import annotations

import shutil
import sqlite3
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import yaml

from skypilot.bags.layout import RECORDING_KEY, BagLayout, read_layout, storage_files_in
from skypilot.bags.messages import BagError, BagMessage
from skypilot.bags.storage import inspect_storage, read_storage, scan
from skypilot.bags.writer import BagWriter

RECOVERED_KEY = "skypilot.recovered_from"


@dataclass
class Recovery:
    out: Path                    # the new bag, or the old folder (in place)
    messages: int
    topics: dict[str, tuple[str, int]]
    start_ns: int
    end_ns: int
    lost: list[str] = field(default_factory=list)  # one line per damaged file: what was lost

    def summary(self) -> str:
        span = (self.end_ns - self.start_ns) * 1e-9 if self.messages else 0.0
        return f"{self.messages} messages on {len(self.topics)} topics over {span:.2f} s"


def _sources(src: Path) -> tuple[list[Path], dict[str, str], BagLayout | None]:
    """The storage files to read and the custom data to keep (from metadata.yaml when usable)."""
    try:
        layout = read_layout(src)
        return layout.files, dict(layout.custom), layout
    except BagError:
        files = storage_files_in(src)
        if not files:
            raise BagError(f"{src}: nothing to recover (no metadata.yaml and no .mcap or .db3 file)") from None
        return files, {}, None


def _collect(files: list[Path]) -> tuple[list[BagMessage], dict[str, tuple[str, int]], list[str]]:
    messages: list[BagMessage] = []
    topics: dict[str, tuple[str, int]] = {}
    notes: list[str] = []
    for f in files:
        info = inspect_storage(f)
        notes += info.notes
        for topic, (msgtype, count) in info.topics.items():
            topics[topic] = (msgtype, topics.get(topic, (msgtype, 0))[1] + count)
        messages += read_storage(f)
    messages.sort(key=lambda m: m.timestamp_ns)
    return messages, topics, notes


def _reindex(src: Path, files: list[Path], messages: list[BagMessage], topics: dict[str, tuple[str, int]],
             custom: dict[str, str]) -> None:
    start = messages[0].timestamp_ns if messages else 0
    duration = messages[-1].timestamp_ns - start if messages else 0
    storage = "sqlite3" if all(f.suffix == ".db3" for f in files) else "mcap"
    doc: dict[str, Any] = {"rosbag2_bagfile_information": {
        "version": 9, "storage_identifier": storage, "relative_file_paths": [f.name for f in files],
        "duration": {"nanoseconds": duration}, "starting_time": {"nanoseconds_since_epoch": start},
        "message_count": len(messages),
        "topics_with_message_count": [
            {"topic_metadata": {"name": t, "type": ty, "serialization_format": "cdr", "offered_qos_profiles": [],
                                "type_description_hash": ""}, "message_count": n}
            for t, (ty, n) in sorted(topics.items())],
        "compression_format": "", "compression_mode": "",
        "custom_data": {k: v for k, v in custom.items() if k != RECORDING_KEY} or None, "ros_distro": "rosbags"}}
    tmp = src / ".metadata.yaml.tmp"
    tmp.write_text(yaml.safe_dump(doc, sort_keys=False))
    tmp.replace(src / "metadata.yaml")


def _repair_files(files: list[Path]) -> None:
    """In place, asked for: each damaged MCAP rewritten whole, each hot journal rolled back."""
    for f in files:
        journal = f.with_name(f.name + "-journal")
        if f.suffix == ".db3" and journal.is_file() and journal.stat().st_size:
            con = sqlite3.connect(f)
            con.execute("SELECT count(*) FROM sqlite_master").fetchall()  # rolls the journal back
            con.close()
        elif f.suffix == ".mcap" and not scan(f).ends_whole:
            tmp = f.parent / f".{f.stem}.recovering"
            if tmp.exists():
                shutil.rmtree(tmp)  # a repair of ours interrupted before
            with BagWriter(tmp, "mcap") as bag:
                for m in read_storage(f):
                    bag.write(m.topic, m.msgtype, m.timestamp_ns, m.raw, m.sequence)
            (tmp / f"{tmp.name}.mcap").replace(f)
            shutil.rmtree(tmp)


def recover_bag(src: str | Path, out: str | Path | None = None, in_place: bool = False) -> Recovery:
    """Read what survived of ``src``; write it to ``out`` (default ``SRC.recovered`` beside
    it, which must not exist), or with ``in_place`` rebuild only ``src``'s metadata.yaml."""
    src = Path(src)
    if not src.is_dir():
        raise BagError(f"{src} is not a bag folder")
    files, custom, layout = _sources(src)
    messages, topics, lost = _collect(files)
    if in_place:
        if layout is not None and not layout.in_progress and not lost:
            raise BagError(f"{src} is whole (not an interrupted recording, no damaged file); nothing to repair in "
                           "place (without --in-place a recovered copy is written)")
        _repair_files(files)
        _reindex(src, files, messages, topics, custom)
        dst = src
    else:
        dst = Path(out) if out else src.with_name(src.name + ".recovered")
        storage = "sqlite3" if all(f.suffix == ".db3" for f in files) else "mcap"
        with BagWriter(dst, storage) as bag:
            for key, value in custom.items():
                if key != RECORDING_KEY:
                    bag.set_custom(key, value)
            bag.set_custom(RECOVERED_KEY, str(src))
            for m in messages:
                bag.write(m.topic, m.msgtype, m.timestamp_ns, m.raw, m.sequence)
    return Recovery(dst, len(messages), topics, messages[0].timestamp_ns if messages else 0,
                    messages[-1].timestamp_ns if messages else 0, lost)
