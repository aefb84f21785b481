"""How a mission met the obstacles its prior map did not know: was each detected, and before
the vehicle was next to it? Inputs are plain data (the mapper's detection log, the flown cells),
so the simulated missions, the benchmark and the tests judge them the same way."""

from __future__ import annotations

from collections.abc import Iterable, Sequence
from dataclasses import asdict, dataclass

from skypilot.grid import Cell


def adjacent(a: Cell, b: Cell) -> bool:
    """Next to each other, diagonals included (Chebyshev distance 1): the strict reading of
    "before the vehicle enters an adjacent cell"."""
    return a != b and max(abs(a[0] - b[0]), abs(a[1] - b[1])) <= 1


@dataclass(frozen=True)
class UnmappedOutcome:
    cell: Cell
    detected: bool
    distance_m: float | None            # vehicle to the cell centre when it was detected
    trajectory_len_at_detection: int | None  # cells flown (start included) when the map changed
    first_adjacent_step: int | None     # trajectory index of the first cell next to it (None: never)
    entered: bool                       # the flown cells include it (a collision)

    @property
    def detected_before_adjacent(self) -> bool:
        if not self.detected or self.trajectory_len_at_detection is None:
            return False
        return self.first_adjacent_step is None or self.first_adjacent_step >= self.trajectory_len_at_detection

    def as_dict(self) -> dict:
        d = asdict(self)
        d["cell"] = list(self.cell)
        d["detected_before_adjacent"] = self.detected_before_adjacent
        return d


def unmapped_outcomes(unmapped: Iterable[Cell], detection_log: Sequence[dict], trajectory: Sequence[Cell]) -> list[UnmappedOutcome]:
    """One outcome per unmapped cell, from the mapper's log (dicts with ``cell``, ``distance_m``,
    ``trajectory_len``; the first entry per cell counts) and the flown trajectory."""
    first: dict[Cell, dict] = {}
    for logged in detection_log:
        first.setdefault((int(logged["cell"][0]), int(logged["cell"][1])), logged)
    out = []
    for cell in sorted({(int(c[0]), int(c[1])) for c in unmapped}):
        entry = first.get(cell)
        step = next((i for i, c in enumerate(trajectory) if adjacent((c[0], c[1]), cell)), None)
        out.append(UnmappedOutcome(
            cell=cell, detected=entry is not None,
            distance_m=None if entry is None else float(entry["distance_m"]),
            trajectory_len_at_detection=None if entry is None else int(entry["trajectory_len"]),
            first_adjacent_step=step, entered=any(tuple(c) == cell for c in trajectory)))
    return out
