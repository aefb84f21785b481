"""Plans as text an operator can read in a terminal (top, north, row first), and the mission's
picture after the flight (mission.png)."""

from __future__ import annotations

from collections.abc import Collection, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING, Any

from skypilot.grid import Cell, GridMap

if TYPE_CHECKING:
    from skypilot.mission import MissionSpec

_ARROWS = {(0, 1): "^", (1, 0): ">", (0, -1): "v", (-1, 0): "<"}


def render_plan(grid: GridMap, start: Cell, cells: Sequence[Cell], no_fly: frozenset[Cell] = frozenset()) -> str:
    """Draw the field: '#' obstacle, 'X' no-fly, 'S' start, arrows the direction each cell is
    left in, 'E' the last cell, '.' free and not on the plan. North is up (row y = height-1 first).
    A cell flown more than once shows its last exit direction; revisits are counted below."""
    marks: dict[Cell, str] = {}
    path = [start, *cells]
    for here, nxt in zip(path, path[1:]):
        marks[here] = _ARROWS.get((nxt[0] - here[0], nxt[1] - here[1]), "?")
    if cells:
        marks[cells[-1]] = "E"
    marks[start] = "S" if not cells else marks.get(start, "S")
    lines = []
    for y in range(grid.height - 1, -1, -1):
        row = []
        for x in range(grid.width):
            c = (x, y)
            if not grid.is_free(c):
                row.append("#")
            elif c in no_fly:
                row.append("X")
            elif c == start:
                row.append("S")
            else:
                row.append(marks.get(c, "."))
        lines.append(f"{y:>3} " + " ".join(row))
    lines.append("    " + " ".join(str(x % 10) for x in range(grid.width)))
    revisits = len(path) - len(set(path))
    lines.append(f"    (north up; S start, E end, arrows = direction of travel; {revisits} revisits)")
    return "\n".join(lines)


@dataclass(frozen=True)
class Picture:
    """Where the field's metres landed in the saved PNG: ``to_pixel(x, y)`` -> (column, row)."""

    width: int
    height: int
    affine: tuple[float, float, float, float, float, float]  # column = a x + b y + c, row = d x + e y + f

    def to_pixel(self, x: float, y: float) -> tuple[int, int]:
        a, b, c, d, e, f = self.affine
        return round(a * x + b * y + c), round(d * x + e * y + f)


def focus_sweeps(grid: GridMap, trajectory: Sequence[Cell], spec: MissionSpec | None) -> list[list[tuple[float, float]]]:
    """The sub-cell sweeps of the focus cells the trajectory entered (first entry), in ENU metres,
    as the mission planner flies them (:func:`skypilot.planners.mission.sweep_waypoints`)."""
    if spec is None or len(trajectory) < 1:
        return []
    from skypilot.planners.mission import sweep_waypoints  # noqa: PLC0415 - the planners are heavy to import

    points, _ = sweep_waypoints(trajectory[0], list(trajectory[1:]), spec, set())
    runs: list[list[tuple[float, float]]] = []
    run: list[tuple[float, float]] = []
    for x, y in points:
        if float(x).is_integer() and float(y).is_integer():
            if len(run) > 1:
                runs.append(run)
            run = []
        else:
            run.append((grid.origin[0] + (x + 0.5) * grid.resolution, grid.origin[1] + (y + 0.5) * grid.resolution))
    if len(run) > 1:
        runs.append(run)
    return runs


SWEEP_COLOUR = (204, 26, 179)  # magenta: the picture's focus sweeps (tests read it back)
TRACK_COLOUR = (33, 33, 33)


def plot_mission(grid: GridMap, trajectory: Sequence[Cell], path: str | Path,
                 no_fly: Collection[Cell] = frozenset(), title: str = "",
                 track: Sequence[tuple[float, float]] = (), sweeps: Sequence[Sequence[tuple[float, float]]] = (),
                 unmapped: Collection[Cell] = (), detected: Collection[Cell] = ()) -> Picture:
    """PNG of the field (north up): prior obstacles (grey), no-fly cells (red), obstacles the
    radar detected (orange hatch) and those the prior map lacked (red outline), the cell
    sequence (thin blue), the true flown ``track`` (ENU metres, black), the focus ``sweeps``
    (ENU metres, magenta), start and end. Returns where the metres are in the PNG."""
    import matplotlib  # noqa: PLC0415 - plots are optional; keep the core import light

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt  # noqa: PLC0415

    dpi = 110
    fig, ax = plt.subplots(figsize=(6, 6), dpi=dpi)
    x0, y0 = grid.origin
    r = grid.resolution
    extent = (x0, x0 + grid.width * r, y0, y0 + grid.height * r)
    ax.imshow(grid.obstacles, origin="lower", extent=extent, cmap="Greys", vmin=0, vmax=1.4)

    def box(cell: Cell, **style: Any) -> None:
        ax.add_patch(plt.Rectangle((x0 + cell[0] * r, y0 + cell[1] * r), r, r, **style))

    for cell in no_fly:
        box(cell, color="tab:red", alpha=0.35)
    for cell in detected:
        box(cell, facecolor="tab:orange", alpha=0.6, hatch="//", edgecolor="k", lw=0.5, label=None)
    for cell in unmapped:
        box(cell, fill=False, edgecolor="tab:red", lw=2.5)
    rgb = {name: tuple(v / 255 for v in c) for name, c in (("sweep", SWEEP_COLOUR), ("track", TRACK_COLOUR))}
    for i, run in enumerate(sweeps):
        xs, ys = zip(*run)
        ax.plot(xs, ys, "-", color=rgb["sweep"], lw=3.0, label="focus sweeps" if i == 0 else None, zorder=3)
    if trajectory:
        pts = [grid.cell_center(c) for c in trajectory]
        xs, ys = zip(*pts)
        ax.plot(xs, ys, "-", color="tab:blue", lw=1.0, alpha=0.5, label="cell sequence", zorder=2)
        ax.plot(xs[0], ys[0], "^", color="gold", ms=12, mec="k", label="start", zorder=5)
        ax.plot(xs[-1], ys[-1], "s", color="tab:green", ms=9, mec="k", label="end", zorder=5)
    if len(track) > 1:
        xs, ys = zip(*track)
        ax.plot(xs, ys, "-", color=rgb["track"], lw=0.9, label="flown track", zorder=4)
    handles, labels = ax.get_legend_handles_labels()
    if detected:
        handles.append(plt.Rectangle((0, 0), 1, 1, facecolor="tab:orange", alpha=0.6, hatch="//", edgecolor="k"))
        labels.append("detected by radar")
    if unmapped:
        handles.append(plt.Rectangle((0, 0), 1, 1, fill=False, edgecolor="tab:red", lw=2.5))
        labels.append("not on the prior map")
    if handles:
        ax.legend(handles, labels, loc="upper right", fontsize=7, framealpha=0.8)
    ax.set_xticks([x0 + i * r for i in range(grid.width + 1)])
    ax.set_yticks([y0 + i * r for i in range(grid.height + 1)])
    ax.grid(True, lw=0.3)
    ax.set_xlabel("east (m)")
    ax.set_ylabel("north (m)")
    ax.set_title(title or "flown track, focus sweeps and cell sequence", fontsize=10)
    fig.tight_layout()
    fig.canvas.draw()
    width, height = (int(v) for v in fig.canvas.get_width_height())
    (c0, r0), (c1, _), (_, r2) = ax.transData.transform([(0.0, 0.0), (1.0, 0.0), (0.0, 1.0)])
    # display coordinates run bottom-up; PNG rows top-down
    picture = Picture(width, height, (c1 - c0, 0.0, c0, 0.0, -(r2 - r0), height - r0))
    fig.savefig(path, dpi=dpi)
    plt.close(fig)
    return picture
