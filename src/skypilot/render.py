"""Plans as text an operator can read in a terminal: top (north) row first."""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path

from skypilot.grid import Cell, GridMap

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


def plot_mission(grid: GridMap, trajectory: Sequence[Cell], path: str | Path,
                 no_fly: frozenset[Cell] = frozenset(), title: str = "") -> None:
    """PNG of the field (north up) with the flown trajectory, numbered start and end."""
    import matplotlib  # noqa: PLC0415 - plots are optional; keep the core import light

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt  # noqa: PLC0415

    fig, ax = plt.subplots(figsize=(6, 6))
    x0, y0 = grid.origin
    extent = (x0, x0 + grid.width * grid.resolution, y0, y0 + grid.height * grid.resolution)
    ax.imshow(grid.obstacles, origin="lower", extent=extent, cmap="Greys", vmin=0, vmax=1.4)
    for cell in no_fly:
        cx, cy = grid.cell_center(cell)
        h = grid.resolution / 2
        ax.add_patch(plt.Rectangle((cx - h, cy - h), 2 * h, 2 * h, color="tab:red", alpha=0.35))
    if trajectory:
        pts = [grid.cell_center(c) for c in trajectory]
        xs, ys = zip(*pts)
        ax.plot(xs, ys, "-", color="tab:blue", lw=1.5, alpha=0.8)
        ax.plot(xs[0], ys[0], "^", color="gold", ms=12, mec="k", label="start")
        ax.plot(xs[-1], ys[-1], "s", color="tab:green", ms=9, mec="k", label="end")
        seen: set[Cell] = set()
        for c, (px, py) in zip(trajectory, pts):
            if c in seen:
                ax.plot(px, py, "o", color="tab:orange", ms=4)
            seen.add(c)
        ax.legend(loc="upper right", fontsize=8)
    ax.set_xticks([x0 + i * grid.resolution for i in range(grid.width + 1)])
    ax.set_yticks([y0 + i * grid.resolution for i in range(grid.height + 1)])
    ax.grid(True, lw=0.3)
    ax.set_xlabel("east (m)")
    ax.set_ylabel("north (m)")
    ax.set_title(title or "flown coverage path (orange dots: revisits)", fontsize=10)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
