"""What a bag holds, as plain data: a message, the error a bad bag raises, the typestore."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Any

from rosbags.typesys import Stores, get_types_from_msg, get_typestore

from skypilot import resources
from skypilot.errors import RefusedInputError

_REPO_MSGS = resources.path("skypilot_msgs")


class BagError(RefusedInputError):
    """A bag that cannot be read or written (missing, corrupt, unknown type): one line naming
    the file and the problem."""


@dataclass(frozen=True)
class BagMessage:
    topic: str
    msgtype: str          # e.g. sensor_msgs/msg/LaserScan
    timestamp_ns: int     # log time: when the recorder received it
    raw: bytes            # CDR, as a rclpy publisher takes it
    sequence: int = 0     # the publisher's sequence number where the storage holds one (MCAP), else 0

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
