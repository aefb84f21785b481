"""The ablation's outputs (``skypilot bench llm``): results.json, table.md, ablation.png and the
summary lines the CLI prints."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

from skypilot.bench.llm_rows import ROWS
from skypilot.errors import RefusedInputError


def _pct(v: float | None, nd: int = 2) -> str:
    return "–" if v is None else f"{100 * v:.{nd}f}"


def render_table(doc: dict[str, Any]) -> str:
    lines = ["# skypilot bench llm: the ablation on the Table I maps", ""]
    cfg = doc["config"]
    lines.append(f"Episodes per family and density: {cfg['episodes']} (trained + MCTS: {min(cfg['mcts_episodes'], cfg['episodes'])}); "
                 f"seed {cfg['seed']}; model `{doc['models'].get('trained')}` ({doc['models'].get('parameters') or '?'} parameters); "
                 f"move limit {cfg['moves_per_cell']} x cells to cover; {cfg['threads']} torch thread(s).")
    lines.append("Rows without \"planner\" are the model's own single answer (no repair, no completion; an invalid answer "
                 "is a failed mission). Moves / min: complete-coverage episodes against the proved minimum walk.")
    lines.append("")
    for f, by_d in doc["summary"].items():
        for d, by_r in by_d.items():
            lines += [f"## {f} / {d}", "",
                      "| row | CR % | DR % | SR % | CSI % | complete % | moves / min | fewer moves than greedy % | p50 latency s | p95 s | tokens | tokens/s |",
                      "|---|---|---|---|---|---|---|---|---|---|---|---|"]
            for r, s in by_r.items():
                if not s:
                    continue
                mv = "–" if s["moves_vs_min_mean"] is None else f"{s['moves_vs_min_mean']:.3f} ({s['moves_vs_min_n']})"
                tps = "–" if not s["tokens_per_s_mean"] else f"{s['tokens_per_s_mean']:.0f}"
                lines.append(f"| {r} | {_pct(s['cr_mean'])} | {_pct(s['dr_mean'])} | {_pct(s['sr'], 1)} | {_pct(s['csi'])} | "
                             f"{_pct(s['complete_share'], 1)} | {mv} | {_pct(s['fewer_than_greedy_share'], 1)} | "
                             f"{s['latency_p50_s']:.3f} | {s['latency_p95_s']:.3f} | {s['new_tokens_mean']:.0f} | {tps} |")
            if d == "dense":
                for name, p in doc["paper_dense"].items():
                    lines.append(f"| {name} | {p.get('cr', '–')} | {p.get('dr', '–')} | – | {p.get('csi', '–')} | – | – | – | "
                                 f"{p.get('latency_s', '–')} | – | – | – |")
            lines.append("")
    costs = doc.get("costs")
    if costs:
        lines += ["## Decoding costs (whole 10 x 10 plans)", "",
                  "| model | parameters | prompt tokens | new tokens | prefill ms | model ms/token | constraint µs/token | share | plan s p50 | plan s p95 | tokens/s |",
                  "|---|---|---|---|---|---|---|---|---|---|---|"]
        for label in ("fresh", "trained"):
            r = costs.get(label)
            if not r:
                continue
            lines.append(f"| {label} | {r['parameters']:,} | {r['prompt_tokens_mean']:.0f} | {r['new_tokens_mean']:.0f} | "
                         f"{r['prefill_ms_p50']:.1f} | {r['model_ms_per_token_p50']:.2f} | {r['constraint_us_per_token_p50']:.1f} | "
                         f"{100 * r['constraint_share_of_token']:.1f} % | {r['plan_s_p50']:.3f} | {r['plan_s_p95']:.3f} | {r['tokens_per_s_p50']:.0f} |")
        fr = costs.get("fresh", {})
        if "generate_ms_per_token_p50" in fr:
            lines += ["", f"`model.generate` on the fresh model: {fr['generate_ms_per_token_p50']:.2f} ms/token with the "
                      f"processor ({fr['generate_processor_us_per_token_p50']:.1f} µs/token of it in the processor), "
                      f"{fr['generate_no_processor_ms_per_token_p50']:.2f} ms/token without; a whole plan "
                      f"{fr['generate_plan_s_p50']:.3f} s p50 (lean loop: {fr['plan_s_p50']:.3f} s)."]
        if costs.get("qwen_processor_us_per_token"):
            lines.append(f"The processor on a Qwen-sized (151,936) score vector: {costs['qwen_processor_us_per_token']:.1f} µs per token.")
        lines.append("")
    return "\n".join(lines)


def write_plot(doc: dict[str, Any], out: Path) -> Path | None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fams = list(doc["summary"])
    if not fams:
        return None
    dens = list(doc["summary"][fams[0]])
    rows = [r for r in ROWS if any(r in doc["summary"][f][d] for f in fams for d in dens)]
    fig, axes = plt.subplots(len(fams), 2, figsize=(14, 4.2 * len(fams)), squeeze=False)
    width = 0.8 / max(len(rows), 1)
    for i, f in enumerate(fams):
        for j, (metric, key, scale) in enumerate((("CSI (%)", "csi", 100), ("moves / proved minimum", "moves_vs_min_mean", 1))):
            ax = axes[i][j]
            for k, r in enumerate(rows):
                vals = [(doc["summary"][f][d].get(r) or {}).get(key) for d in dens]
                xs = [x + (k - (len(rows) - 1) / 2) * width for x in range(len(dens))]
                ax.bar(xs, [0 if v is None else scale * v for v in vals], width, label=r)
            ax.set_xticks(range(len(dens)), dens)
            ax.set_title(f"{f}: {metric}")
            ax.grid(axis="y", alpha=0.3)
            if key == "moves_vs_min_mean":
                ax.set_ylim(0.9, None)
    handles, labels = axes[0][0].get_legend_handles_labels()
    fig.legend(handles, labels, loc="lower center", ncol=min(len(rows), 5), fontsize=8)
    fig.suptitle("skypilot bench llm: untrained / trained, with / without the map-aware decoder")
    fig.tight_layout(rect=(0, 0.07, 1, 1))
    p = out / "ablation.png"
    fig.savefig(p, dpi=110)
    plt.close(fig)
    return p


def write_outputs(doc: dict[str, Any], out: Path, plots: bool = True) -> list[Path]:
    out.mkdir(parents=True, exist_ok=True)
    files = [out / "results.json", out / "table.md"]
    files[0].write_text(json.dumps(doc, indent=1, default=lambda o: o.item() if hasattr(o, "item") else str(o)))
    files[1].write_text(render_table(doc))
    if plots:
        p = write_plot(doc, out)
        if p is not None:
            files.append(p)
    return files


def merge_rows(base: dict[str, Any], extra: dict[str, Any], rows: list[str]) -> dict[str, Any]:
    """``base`` (an earlier run's results.json) with ``rows`` of ``extra`` (a run of those rows on
    the same maps) put in: their summaries and episodes replace or join base's, in ``ROWS``
    order. The runs must agree on what makes the maps (episodes, seed, size); a row of ``extra``
    judged against greedy keeps its own run's greedy, so include greedy in ``extra``."""
    mismatch = [k for k in ("episodes", "seed", "size") if base["config"].get(k) != extra["config"].get(k)]
    if mismatch:
        said = ", ".join(f"{k} {base['config'].get(k)} vs {extra['config'].get(k)}" for k in mismatch)
        raise RefusedInputError(f"--merge-into: the earlier run differs in {said}: not the same maps")
    merged = json.loads(json.dumps(base))
    for section in ("summary", "episodes"):
        for f, by_d in extra[section].items():
            for d, by_r in by_d.items():
                old = merged[section].setdefault(f, {}).setdefault(d, {})
                new = {r: by_r[r] for r in rows if r in by_r}
                names = [r for r in ROWS if r in old or r in new]
                merged[section][f][d] = {r: new.get(r, old.get(r)) for r in names}
    # the settings of a merged row come with it (a LoRA-only run must not rewrite the MCTS episodes)
    for row, keys in (("lora", ("lora_model",)), ("trained + MCTS", ("mcts_episodes", "mcts_rollouts", "mcts_temperature"))):
        if row in rows:
            merged["config"].update({k: extra["config"].get(k) for k in keys})
    merged.setdefault("merged", []).append({"rows": rows, "config": extra["config"], "models": extra["models"]})
    return merged


def summary_lines(doc: dict[str, Any]) -> list[str]:
    lines = []
    for f, by_d in doc["summary"].items():
        for d, by_r in by_d.items():
            for r, s in by_r.items():
                if not s:
                    continue
                mv = "-" if s["moves_vs_min_mean"] is None else f"{s['moves_vs_min_mean']:.3f}"
                lines.append(f"{f:9s} {d:6s} {r:20s} CR {100 * s['cr_mean']:6.2f} DR {100 * s['dr_mean']:5.2f} "
                             f"CSI {100 * s['csi']:6.2f} moves/min {mv} p50 {s['latency_p50_s']:.3f} s")
    c = doc.get("costs", {})
    for label in ("fresh", "trained"):
        if label in c:
            r = c[label]
            lines.append(f"costs {label}: model {r['model_ms_per_token_p50']:.2f} ms/token, constraint "
                         f"{r['constraint_us_per_token_p50']:.1f} us/token, plan p50 {r['plan_s_p50']:.3f} s")
    return lines
