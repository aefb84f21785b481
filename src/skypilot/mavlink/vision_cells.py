"""Where the localizer's poses were good, cell by cell: the landing spot on vision.

Pure (the caller's clock). Every pose the bridge sends is noted in its field cell; a cell is
*poor* once a pose there was dropped as too uncertain (``vision_max_sigma_m``) or a pose came
there after a gap of more than ``gap_s`` with none sent. The cells of the poses sent form the
*trail*: the cells flown, in order. A land in a poor cell first goes back along the trail,
through edge-adjacent cells already flown, to the nearest cell that is not poor
(``retreat_path``): PX4 holds its position on the poses through the descent, and where the radar
sees one side only they are scarce or wrong (the sample field's (0, 1), where the demo ends:
22-32 % of the poses there carried 400 m^2 in s15 w4 / v15, and v15 lost them and its position).
The bridge flies that way back only while poses come (``silent`` false): without them PX4
flies it on its drifting estimate (s16 q6 / q14).
"""

from __future__ import annotations

from dataclasses import dataclass, field

Cell = tuple[int, int]

TRAIL_CELLS = 32  # the trail kept (a retreat looks back a few cells only)


@dataclass
class VisionCells:
    gap_s: float = 0.3  # a pose after this long without one marks its cell poor
    poor: set[Cell] = field(default_factory=set)
    trail: list[Cell] = field(default_factory=list)
    last_sent_s: float | None = None

    def sent(self, cell: Cell, now_s: float) -> None:
        """A pose sent in ``cell`` at ``now_s``."""
        if self.last_sent_s is not None and now_s - self.last_sent_s > self.gap_s:
            self.poor.add(cell)
        self.last_sent_s = now_s
        if not self.trail or self.trail[-1] != cell:
            self.trail.append(cell)
            del self.trail[:-TRAIL_CELLS]

    def dropped(self, cell: Cell) -> None:
        """A pose in ``cell`` dropped as too uncertain."""
        self.poor.add(cell)

    def silent(self, now_s: float) -> bool:
        """No pose sent for more than ``gap_s`` (or none yet)."""
        return self.last_sent_s is None or now_s - self.last_sent_s > self.gap_s

    def retreat_path(self, current: Cell, now_s: float, max_cells: int = 3) -> list[Cell]:
        """The cells to fly back through, the last one good, before a land in ``current``;
        [] where ``current`` is good (not poor, poses flowing), or no good cell lies within
        ``max_cells`` back along the trail through edge-adjacent cells (the first of them
        ``current`` or beside it: else the vehicle is not where the last poses put it)."""
        if current not in self.poor and not self.silent(now_s):
            return []
        back = self.trail[:-1] if self.trail and self.trail[-1] == current else self.trail
        path: list[Cell] = []
        prev = current
        for cell in reversed(back):  # the trail ends here, or in the cell flown from (no pose sent here)
            if abs(cell[0] - prev[0]) + abs(cell[1] - prev[1]) != 1 or len(path) == max_cells:
                return []
            path.append(cell)
            if cell not in self.poor:
                return path
            prev = cell
        return []
