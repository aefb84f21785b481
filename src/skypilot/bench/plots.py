"""PNG plots of the Table I run: bars per density, the CR-DR trade-off against the paper's
points, and latency growth. matplotlib with the Agg backend (no display on a drone)."""

from __future__ import annotations

from pathlib import Path
from typing import Any

from skypilot.bench import paper


def write_plots(doc: dict[str, Any], out: Path) -> list[Path]:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    written: list[Path] = []
    dens = [d for d in paper.DENSITY_ORDER if d in doc["config"]["densities"]]
    sky = paper.TABLE1[paper.SKYPILOT]
    for fam, by_d in doc["summary"].items():
        planners = list(next(iter(by_d.values())).keys())
        series = [(paper.SKYPILOT, [sky[d][0] for d in dens], [sky[d][2] for d in dens], [sky[d][4] for d in dens])]
        series.append(("GPT-4o (paper)", [paper.TABLE1["GPT-4o"][d][0] for d in dens], [paper.TABLE1["GPT-4o"][d][2] for d in dens], [paper.TABLE1["GPT-4o"][d][4] for d in dens]))
        for p in planners:
            series.append((p, [100 * by_d[d][p]["cr_mean"] for d in dens], [100 * by_d[d][p]["dr_mean"] for d in dens], [100 * by_d[d][p]["csi"] for d in dens]))
        fig, axes = plt.subplots(1, 3, figsize=(15, 4.5))
        width = 0.8 / len(series)
        for ax, metric, idx in zip(axes, ("CR (%)", "DR (%)", "CSI (%)"), (1, 2, 3)):
            for i, s in enumerate(series):
                xs = [j + (i - (len(series) - 1) / 2) * width for j in range(len(dens))]
                ax.bar(xs, s[idx], width, label=s[0])
            ax.set_xticks(range(len(dens)), dens)
            ax.set_title(metric)
            ax.grid(axis="y", alpha=0.3)
        axes[0].legend(fontsize=7, loc="lower left")
        fig.suptitle(f"Table I on `{fam}` maps ({doc['config']['episodes']} episodes per density) vs the paper")
        fig.tight_layout()
        p = out / f"bars_{fam}.png"
        fig.savefig(p, dpi=110)
        plt.close(fig)
        written.append(p)
    # trade-off curve
    if doc.get("tradeoff"):
        fams = list(doc["tradeoff"].keys())
        fig, axes = plt.subplots(1, len(dens), figsize=(5 * len(dens), 4.5), squeeze=False)
        for ax, d in zip(axes[0], dens):
            for fam in fams:
                pts = doc["tradeoff"][fam][d]
                ax.plot([100 * p["dr"] for p in pts], [100 * p["cr"] for p in pts], "o-", ms=3, label=f"grounded, {fam} (c2 sweep)")
                op = doc.get("operating_points", {}).get(fam, {}).get(d)
                if op:
                    ax.plot([100 * op["dr"]], [100 * op["cr"]], "*", ms=14, label=f"operating point, {fam} (c2={op['c2']:g})")
            for model, rows in paper.TABLE1.items():
                cr, _, dr, _, _, _ = rows[d]
                ax.plot([dr], [cr], "s" if model == paper.SKYPILOT else "x", color="red" if model == paper.SKYPILOT else "grey", ms=8 if model == paper.SKYPILOT else 5)
                if model == paper.SKYPILOT:
                    ax.annotate("Skypilot (paper)", (dr, cr), textcoords="offset points", xytext=(5, -12), fontsize=8, color="red")
                    ax.axhline(cr, color="red", lw=0.5, ls="--")
                    ax.axvline(dr, color="red", lw=0.5, ls="--")
            if d == "dense":
                m = paper.MCTS_DENSE
                ax.plot([m["dr"]], [m["cr"]], "D", color="darkred", ms=6)
                ax.annotate("MCTS (paper)", (m["dr"], m["cr"]), textcoords="offset points", xytext=(5, 4), fontsize=8, color="darkred")
            ax.set_xlabel("DR (%)  (lower is better)")
            ax.set_ylabel("CR (%)  (higher is better)")
            ax.set_title(f"{d}: CR-DR trade-off (x: the paper's other LLMs)", fontsize=10)
            ax.grid(alpha=0.3)
            ax.legend(fontsize=7, loc="lower right")
        fig.tight_layout()
        p = out / "tradeoff.png"
        fig.savefig(p, dpi=110)
        plt.close(fig)
        written.append(p)
    if doc.get("latency_growth"):
        rows = doc["latency_growth"]
        fig, ax = plt.subplots(figsize=(6, 4))
        ax.loglog([r["free_cells_mean"] for r in rows], [1e3 * r["latency_p50_s"] for r in rows], "o-", label="grounded full plan, p50")
        for r in rows:
            ax.annotate(f"{r['size']}x{r['size']}", (r["free_cells_mean"], 1e3 * r["latency_p50_s"]), textcoords="offset points", xytext=(4, -10), fontsize=7)
        ax.axhline(1e3 * paper.SKYPILOT_LATENCY_S, color="red", ls="--", lw=0.8, label="Skypilot (paper) 4.37 s, 10x10")
        ax.set_xlabel("free cells")
        ax.set_ylabel("latency (ms)")
        ax.grid(alpha=0.3, which="both")
        ax.legend(fontsize=8)
        fig.tight_layout()
        p = out / "latency_growth.png"
        fig.savefig(p, dpi=110)
        plt.close(fig)
        written.append(p)
    return written
