"""A bag folder's layout: its ``metadata.yaml`` (checked field by field, so a bad one is one
line naming the field, never a Python error) and the storage files it lists.

A folder without ``metadata.yaml`` that holds storage files is what an interrupted recording
of ``ros2 bag record`` leaves; the error says so and names ``skypilot bag recover``.
"""

from __future__ import annotations

import json
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import yaml

from skypilot.bags.messages import BagError

CONFIG_KEY = "skypilot.config"        # custom_data key of the configuration a recording stored (JSON)
RECORDING_KEY = "skypilot.recording"  # custom_data key: "in progress" until the recorder closed the bag
PUBLISHERS_KEY = "skypilot.publishers"  # custom_data key: JSON {topic: [publisher node names]} seen while recording
STORAGE_SUFFIXES = (".mcap", ".db3")


@dataclass(frozen=True)
class BagLayout:
    """What ``metadata.yaml`` says: the storage files (each inside the folder, each once) and
    the custom data (strings)."""

    path: Path
    files: list[Path]
    storage: str                      # mcap or sqlite3 (from the files' suffix when unsaid)
    custom: dict[str, str] = field(default_factory=dict)

    @property
    def in_progress(self) -> bool:
        """The recorder had not closed the bag (it was killed, or is still recording)."""
        return self.custom.get(RECORDING_KEY) == "in progress"

    def custom_json(self, key: str) -> Any:
        text = self.custom.get(key)
        if text is None:
            return None
        try:
            return json.loads(text)
        except (TypeError, ValueError) as exc:
            raise BagError(f"{self.path / 'metadata.yaml'}: custom_data {key} is not JSON: {exc}") from None


def storage_files_in(path: Path) -> list[Path]:
    """The storage files lying in the folder (no metadata needed), in name order."""
    return sorted(f for f in path.iterdir() if f.is_file() and f.suffix in STORAGE_SUFFIXES) if path.is_dir() else []


def _no_metadata(path: Path) -> BagError:
    if not path.exists():
        return BagError(f"{path} is not a rosbag2 bag (no such folder)")
    found = storage_files_in(path)
    if found:
        names = ", ".join(f.name for f in found[:3])
        return BagError(f"{path} is not a rosbag2 bag (no metadata.yaml) but holds {names}: an interrupted "
                        f"recording? `skypilot bag recover {path}` rebuilds it")
    return BagError(f"{path} is not a rosbag2 bag (no metadata.yaml)")


def _load_info(meta: Path) -> dict[str, Any]:
    try:
        doc = yaml.safe_load(meta.read_text())
    except (yaml.YAMLError, UnicodeDecodeError, RecursionError) as exc:
        raise BagError(f"{meta} is not rosbag2 metadata: {' '.join(str(exc).split())[:160]}") from None
    if doc is None:
        raise BagError(f"{meta} is empty: not rosbag2 metadata")
    if not isinstance(doc, dict) or "rosbag2_bagfile_information" not in doc:
        got = type(doc).__name__ if not isinstance(doc, dict) else "no rosbag2_bagfile_information key"
        raise BagError(f"{meta} is not rosbag2 metadata: expected a mapping with rosbag2_bagfile_information, "
                       f"got {'a ' + got if not isinstance(doc, dict) else got}")
    info = doc["rosbag2_bagfile_information"]
    if not isinstance(info, dict):
        raise BagError(f"{meta} is not rosbag2 metadata: rosbag2_bagfile_information must be a mapping, "
                       f"got {type(info).__name__}")
    return info


def _check_times(meta: Path, info: dict[str, Any]) -> None:
    """The stamps rosbag2 keeps in metadata must be integers (ns), as ``ros2 bag`` requires."""
    for key, sub in (("starting_time", "nanoseconds_since_epoch"), ("duration", "nanoseconds")):
        if key not in info:
            continue
        value = info[key].get(sub) if isinstance(info[key], dict) else info[key]
        if not isinstance(value, int) or isinstance(value, bool):
            raise BagError(f"{meta}: {key}.{sub} must be an integer number of nanoseconds, got {value!r:.40}")
    if "message_count" in info and (not isinstance(info["message_count"], int) or info["message_count"] < 0):
        raise BagError(f"{meta}: message_count must be a count, got {info['message_count']!r:.40}")


def read_layout(path: str | Path) -> BagLayout:
    """The bag's layout; a missing, unreadable or inconsistent ``metadata.yaml``, or a storage
    file it lists that is missing, outside the folder or listed twice, is a BagError."""
    path = Path(path)
    meta = path / "metadata.yaml"
    if not meta.is_file():
        raise _no_metadata(path)
    info = _load_info(meta)
    rels = info.get("relative_file_paths")
    if not isinstance(rels, list) or not all(isinstance(r, str) and r for r in rels):
        raise BagError(f"{meta} is not rosbag2 metadata: relative_file_paths must be a list of file names, "
                       f"got {rels!r:.80}")
    _check_times(meta, info)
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
    custom = info.get("custom_data") or {}
    if not isinstance(custom, dict):
        raise BagError(f"{meta}: custom_data must be a mapping of strings, got {type(custom).__name__}")
    storage = info.get("storage_identifier")
    if storage not in ("mcap", "sqlite3"):
        storage = "sqlite3" if files and all(f.suffix == ".db3" for f in files) else "mcap"
    return BagLayout(path, files, storage, {str(k): v for k, v in custom.items() if isinstance(v, str)})


def read_bag_config(path: str | Path) -> dict[str, Any] | None:
    """The configuration a Skypilot recording stored in its metadata (map, node parameters,
    mission), or None for a bag recorded elsewhere (``ros2 bag record``, golden flight bags)."""
    layout = read_layout(path)
    config = layout.custom_json(CONFIG_KEY)
    if config is None:
        return None
    if not isinstance(config, dict):
        raise BagError(f"{layout.path / 'metadata.yaml'}: custom_data {CONFIG_KEY} must be a JSON object")
    return config
