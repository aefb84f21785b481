"""Files the core reads by default, as package data: ``config/`` (limits, planner, collection,
model and training configurations, the sample map) and ``skypilot_msgs/`` (the message
definitions bags are decoded with).

In a checkout ``config`` and ``skypilot_msgs`` here are links to the repository's folders of the
same names (one copy of each file; users keep passing ``config/...`` paths); a wheel carries the
files themselves (pyproject's package-data), so an installed ``skypilot`` finds them without the
source tree. Read them through :func:`path`, never relative to ``__file__``.
"""

from __future__ import annotations

from importlib.resources import files
from pathlib import Path


def path(relative: str) -> Path:
    """The packaged file or folder ``relative`` (e.g. ``"config/mcts.yaml"``); it may not exist."""
    return Path(str(files(__name__).joinpath(relative)))


def resolve(name: str, base: Path) -> Path:
    """A relative file name a configuration gives (``mcts_config: config/mcts.yaml``): the
    packaged file when the package carries it, else ``base / name``."""
    packaged = path(name)
    return packaged if packaged.exists() else base / name
