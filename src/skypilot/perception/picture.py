"""The mission picture with radar perception: prior obstacles, unmapped obstacles of the world
(red outline), the cells the radar detected (orange hatch) and the flown path."""

from __future__ import annotations

from collections.abc import Collection, Sequence
from pathlib import Path

from skypilot.grid import Cell, GridMap


def plot_detections(prior: GridMap, trajectory: Sequence[Cell], path: str | Path, unmapped: Collection[Cell] = (),
                    detected: Collection[Cell] = (), no_fly: Collection[Cell] = (), title: str = "") -> None:
    """PNG of the field (north up): what the prior map knew (grey), what the world had besides
    (red outline), what the radar found (orange hatch), no-fly cells (red fill), the path."""
    import matplotlib  # noqa: PLC0415 - plots are optional; keep the core import light

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt  # noqa: PLC0415

    fig, ax = plt.subplots(figsize=(6, 6))
    x0, y0 = prior.origin
    r = prior.resolution
    extent = (x0, x0 + prior.width * r, y0, y0 + prior.height * r)
    ax.imshow(prior.obstacles, origin="lower", extent=extent, cmap="Greys", vmin=0, vmax=1.4)

    def box(cell: Cell, **style) -> None:
        ax.add_patch(plt.Rectangle((x0 + cell[0] * r, y0 + cell[1] * r), r, r, **style))

    for cell in no_fly:
        box(cell, color="tab:red", alpha=0.35)
    for cell in detected:
        box(cell, facecolor="tab:orange", alpha=0.6, hatch="//", edgecolor="k", lw=0.5)
    for cell in unmapped:
        box(cell, fill=False, edgecolor="tab:red", lw=2.5)
    if trajectory:
        pts = [prior.cell_center(c) for c in trajectory]
        xs, ys = zip(*pts)
        ax.plot(xs, ys, "-", color="tab:blue", lw=1.5, alpha=0.8)
        ax.plot(xs[0], ys[0], "^", color="gold", ms=12, mec="k", label="start")
        ax.plot(xs[-1], ys[-1], "s", color="tab:green", ms=9, mec="k", label="end")
    handles = [plt.Rectangle((0, 0), 1, 1, facecolor="tab:orange", alpha=0.6, hatch="//", edgecolor="k"),
               plt.Rectangle((0, 0), 1, 1, fill=False, edgecolor="tab:red", lw=2.5)]
    ax.legend([*ax.get_legend_handles_labels()[0], *handles],
              [*ax.get_legend_handles_labels()[1], "detected by radar", "not on the prior map"],
              loc="upper right", fontsize=8)
    ax.set_xticks([x0 + i * r for i in range(prior.width + 1)])
    ax.set_yticks([y0 + i * r for i in range(prior.height + 1)])
    ax.grid(True, lw=0.3)
    ax.set_xlabel("east (m)")
    ax.set_ylabel("north (m)")
    ax.set_title(title or "flown path, radar detections", fontsize=10)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
