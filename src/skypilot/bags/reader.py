"""Reading a bag folder: its messages in time order, its topics, and what was damaged.

Each storage file is read on its own: rosbags' directory reader matches a file's topics to
metadata.yaml by their QoS text as well, and bags written by rosbag2 itself often differ
there (the talker bags in shared/data/real read as empty that way).
"""

from __future__ import annotations

import heapq
from collections.abc import Iterable, Iterator
from pathlib import Path

from skypilot.bags.layout import read_layout
from skypilot.bags.messages import BagError, BagMessage
from skypilot.bags.storage import inspect_storage, read_storage


def read_bag(path: str | Path, topics: Iterable[str] | None = None, order: str = "time") -> Iterator[BagMessage]:
    """Messages in log-time order (``order="storage"``: file by file, as each was written),
    optionally only those ``topics``. A damaged file is read as far as it goes
    (``bag_damage`` says what was lost)."""
    wanted = set(topics) if topics is not None else None
    files = read_layout(path).files
    if order == "storage":
        for f in files:
            yield from read_storage(f, wanted, "storage")
        return
    yield from heapq.merge(*(read_storage(f, wanted) for f in files), key=lambda m: m.timestamp_ns)


def bag_topics(path: str | Path) -> dict[str, tuple[str, int]]:
    """topic -> (type, message count), summed over the bag's storage files."""
    topics: dict[str, tuple[str, int]] = {}
    for file in read_layout(path).files:
        for topic, (msgtype, count) in inspect_storage(file).topics.items():
            topics[topic] = (msgtype, topics.get(topic, (msgtype, 0))[1] + count)
    return topics


def bag_damage(path: str | Path) -> list[str]:
    """One line per damaged storage file (what was read, what was lost); [] for an intact bag.
    A recording the recorder never closed (killed) says so too."""
    layout = read_layout(path)
    notes = [n for f in layout.files for n in inspect_storage(f).notes]
    if layout.in_progress:
        notes.insert(0, f"{layout.path}: the recorder did not close this bag (killed, or still recording); "
                        "its metadata.yaml is the last one it wrote")
    return notes


__all__ = ["BagError", "bag_damage", "bag_topics", "read_bag"]
