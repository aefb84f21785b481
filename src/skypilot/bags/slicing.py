"""Copying part of a bag: a short piece of a long recording makes a quick regression test."""

from __future__ import annotations

from collections.abc import Iterable
from pathlib import Path

from skypilot.bags.layout import read_bag_config
from skypilot.bags.reader import read_bag
from skypilot.bags.writer import BagWriter


def slice_bag(src: str | Path, dst: str | Path, end_s: float | None = None, drop: Iterable[str] = (),
              storage: str = "mcap") -> int:
    """Copy ``src`` to a new bag ``dst``: messages up to ``end_s`` seconds after its first one,
    without the ``drop`` topics, the stored configuration kept. Returns the messages copied."""
    dropped = set(drop)
    messages = [m for m in read_bag(src) if m.topic not in dropped]
    t0 = messages[0].timestamp_ns if messages else 0
    limit = None if end_s is None else t0 + int(end_s * 1e9)
    kept = [m for m in messages if limit is None or m.timestamp_ns <= limit]
    with BagWriter(dst, storage, config=read_bag_config(src)) as bag:
        for m in kept:
            bag.write(m.topic, m.msgtype, m.timestamp_ns, m.raw, m.sequence)
    return len(kept)
