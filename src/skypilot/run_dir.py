"""An output folder per running program: two demos started at once never write into each other.

``claim(out)`` takes ``out`` unless another live run holds it (an exclusive ``flock`` on
``out/.skypilot-run.lock``, released when the process ends), else the first free
``out-2``, ``out-3``, ... The second demo's bag would otherwise replace the first's while it
records (a demo output is replaced by the next run of the demo, never by a concurrent one).
"""

from __future__ import annotations

import fcntl
from pathlib import Path
from typing import IO

from skypilot.errors import RefusedInputError

LOCK_NAME = ".skypilot-run.lock"
_HELD: list[IO[str]] = []


def claim(out: Path, tries: int = 100) -> Path:
    """``out`` or ``out-N``, created and locked for this process's life."""
    for n in range(1, tries + 1):
        path = out if n == 1 else out.with_name(f"{out.name}-{n}")
        path.mkdir(parents=True, exist_ok=True)
        handle = open(path / LOCK_NAME, "w")  # kept open: the lock is the claim
        try:
            fcntl.flock(handle, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except OSError:
            handle.close()
            continue
        _HELD.append(handle)
        return path
    raise RefusedInputError(f"{out} and {tries - 1} numbered siblings are all in use by running programs")
