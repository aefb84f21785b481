"""The regression report: report.md, summary.json and two PNGs, deterministic for the same
bag and code (timings, the one wall-clock part, are kept apart and marked)."""

from __future__ import annotations

import json
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from skypilot.regress.compare import Comparison, Finding, _fmt
from skypilot.regress.streams import Streams


@dataclass
class ReportContext:
    """What the report says about the run besides the figures."""

    title: str                                  # e.g. "skypilot regress out/demo/bag"
    recorded: str                               # bag (path as given)
    replayed: str                               # bag or "replay of nodes ..."
    settings: dict[str, Any] = field(default_factory=dict)   # nodes, rate, tolerances ...
    inputs: dict[str, int] = field(default_factory=dict)     # topic -> messages replayed


def write_report(out: Path, comparison: Comparison, ctx: ReportContext, recorded: Streams,
                 replayed: Streams) -> list[Path]:
    """Writes report.md, summary.json, trajectory.png, coverage_diff.png; returns the paths."""
    out.mkdir(parents=True, exist_ok=True)
    summary = {"title": ctx.title, "recorded": ctx.recorded, "replayed": ctx.replayed,
               "settings": ctx.settings, "inputs": dict(sorted(ctx.inputs.items())), **comparison.as_dict()}
    paths = [out / "report.md", out / "summary.json"]
    paths[1].write_text(json.dumps(summary, indent=2, sort_keys=True, default=str) + "\n")
    paths[0].write_text(_markdown(comparison, ctx))
    paths += _plots(out, recorded, replayed)
    return paths


def _row(f: Finding) -> str:
    return (f"| {f.topic} | {f.figure} | {_fmt(f.recorded)} | {_fmt(f.replayed)} | {f.tolerance} | "
            f"{'ok' if f.ok else '**REGRESSED**'} |")


def write_refusal(out: Path, ctx: ReportContext, findings: list[str], reason: str) -> None:
    """report.md and summary.json for a bag turned down before its replay (nothing replayed)."""
    out.mkdir(parents=True, exist_ok=True)
    summary = {"title": ctx.title, "recorded": ctx.recorded, "settings": ctx.settings, "verdict": "refused",
               "reason": reason, "bag_findings": findings, "regressions": [], "findings": [], "notes": []}
    (out / "summary.json").write_text(json.dumps(summary, indent=2, sort_keys=True, default=str) + "\n")
    lines = [f"# {ctx.title}", "", f"**REFUSED: {reason}**", "", f"- recorded: `{ctx.recorded}`", "",
             "## Bag findings (before the replay; not node regressions)", ""] + [f"- {b}" for b in findings]
    (out / "report.md").write_text("\n".join([*lines, ""]))


def _markdown(c: Comparison, ctx: ReportContext) -> str:
    verdict = "PASS: nothing regressed beyond tolerance" if c.passed else f"FAIL: {len(c.regressions)} regressed"
    lines = [f"# {ctx.title}", "", f"**{verdict}**", "", f"- recorded: `{ctx.recorded}`",
             f"- replayed: `{ctx.replayed}`"]
    lines += [f"- {k}: {v}" for k, v in ctx.settings.items() if k != "tolerances"]
    if c.bag_findings:
        lines += ["", "## Bag findings (before the replay; not node regressions)", ""] + [f"- {b}" for b in c.bag_findings]
    if c.regressions:
        lines += ["", "## Regressions", ""] + [f"- {f.line()}" for f in c.regressions]
    header = ["| topic | figure | recorded | replayed | tolerance | verdict |", "|---|---|---|---|---|---|"]
    lines += ["", "## Figures", ""] + header + [_row(f) for f in c.findings if not f.timing]
    timed = [f for f in c.findings if f.timing]
    if timed:
        lines += ["", "## Timings", "", "Wall-clock figures: they vary from run to run and with the machine's "
                  "load; the tolerance is wide on purpose.", ""] + header + [_row(f) for f in timed]
    if ctx.inputs:
        lines += ["", "## Inputs replayed", ""] + [f"- {t}: {n} messages" for t, n in sorted(ctx.inputs.items())]
    if c.notes:
        lines += ["", "## Notes", ""] + [f"- {n}" for n in c.notes]
    if "tolerances" in ctx.settings:
        lines += ["", "## Tolerances", ""] + [f"- {k} = {v}" for k, v in ctx.settings["tolerances"].items()]
    lines += ["", "Plots: trajectory.png (recorded vs replayed poses), coverage_diff.png (final coverage maps).", ""]
    return "\n".join(lines)


def _plots(out: Path, recorded: Streams, replayed: Streams) -> list[Path]:
    import matplotlib  # noqa: PLC0415 - plots only here; keep the core import light

    matplotlib.use("Agg")
    matplotlib.rcParams["svg.hashsalt"] = "skypilot"  # fixed ids: the same data gives the same file
    import matplotlib.pyplot as plt  # noqa: PLC0415

    paths = [out / "trajectory.png", out / "coverage_diff.png"]
    fig, ax = plt.subplots(figsize=(6, 6))
    for s, style, label in ((recorded, "-", "recorded"), (replayed, "--", "replayed")):
        if s.poses:
            ax.plot([p.x for p in s.poses], [p.y for p in s.poses], style, lw=1.2, label=f"{label} ({len(s.poses)} poses)")
    ax.set_aspect("equal")
    ax.set_xlabel("east (m)")
    ax.set_ylabel("north (m)")
    ax.set_title("/skypilot/pose: recorded vs replayed", fontsize=10)
    if recorded.poses or replayed.poses:
        ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(paths[0], dpi=100, metadata={"Software": None})
    plt.close(fig)

    fig, axes = plt.subplots(1, 3, figsize=(12, 4))
    maps = [s.coverage[-1] if s.coverage else None for s in (recorded, replayed)]
    for ax, cov, name in zip(axes[:2], maps, ("recorded", "replayed")):
        if cov is not None:
            ax.imshow(np.where(cov.obstacles, -1, cov.visits), origin="lower", cmap="viridis", vmin=-1)
        ax.set_title(f"{name}: visits per cell", fontsize=10)
    a, b = maps
    if a is not None and b is not None and a.visits.shape == b.visits.shape:
        diff = b.visits - a.visits
        lim = max(1, int(np.abs(diff).max()))
        im = axes[2].imshow(diff, origin="lower", cmap="coolwarm", vmin=-lim, vmax=lim)
        fig.colorbar(im, ax=axes[2], fraction=0.046)
    axes[2].set_title("replayed - recorded", fontsize=10)
    fig.tight_layout()
    fig.savefig(paths[1], dpi=100, metadata={"Software": None})
    plt.close(fig)
    return paths
