"""table.md: the paper's Table I rows beside ours, plus what the paper does not report."""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

from skypilot.bench import paper
from skypilot.bench.config import operating_point

LABELS = {
    "grounded": "grounded (complete coverage)",
    "grounded-x5": "grounded, 5 x the default effort (4,000 kicks)",
    "grounded@op": "grounded @ operating point",
    "grounded@dr": "grounded @ DR <= paper's DR (every mission)",
    "grounded@dr-shared": "grounded @ mean DR <= paper's DR (budget shared by the run's missions)",
    "lawnmower": "lawnmower (boustrophedon + BFS)",
    "greedy": "greedy (nearest unvisited)",
    "reference": "reference (proved minimum walk)",
}


def _pct(m: float, s: float | None = None) -> str:
    return f"{100 * m:.2f}" + (f" ± {100 * s:.2f}" if s is not None else "")


def _ms(s: float) -> str:
    return f"{1e3 * s:.1f} ms" if s < 1 else f"{s:.2f} s"


def render_table(doc: dict[str, Any]) -> str:
    """table.md for a Table I results document: the paper's rows, ours per map family, then
    each optional section whose results the document holds."""
    cfg = doc["config"]
    dens = [d for d in paper.DENSITY_ORDER if d in cfg["densities"]]
    head = "| planner | " + " | ".join(f"{d} CR | {d} DR | {d} CSI" for d in dens) + " | latency |"
    sep = "|---|" + "---|" * (3 * len(dens)) + "---|"
    out = _intro(cfg) + _paper_section(dens, head, sep) + _ours_section(doc, dens, head, sep)
    for key, section in _SECTIONS:
        if doc.get(key):
            out += section(doc, dens)
    out.append("")
    return "\n".join(out)


def _intro(cfg: dict[str, Any]) -> list[str]:
    """The title and what the numbers mean."""
    return [
        "# Table I: single-drone coverage by obstacle density",
        "",
        f"{cfg['episodes']} episodes per density and family, seed {cfg['seed']}, {cfg['size'][0]} x {cfg['size'][1]} cells; "
        "CR, DR, CSI in %, mean ± std over episodes. CR = visited free / free, DR = cells visited more than once / "
        "visited, CSI = CR x SR (SR: share of missions without collision). Paper rows are copied from its Table I "
        "(its maps, not ours); ours are measured on the `blocks` and `scattered` families "
        "(10 / 20 / 30 % obstacle cells, every free cell reachable, so CR over free = over reachable). "
        "Latency: one full plan, p50 (p95), on this machine.",
        "",
    ]


def _paper_section(dens: list[str], head: str, sep: str) -> list[str]:
    """The paper's Table I rows (and its MCTS ablation)."""
    out = ["## Paper (Table I)", "", head, sep]
    for model, rows in paper.TABLE1.items():
        cells = []
        for d in dens:
            cr, crs, dr, drs, csi, csis = rows[d]
            cells += [f"{cr:.2f} ± {crs:.2f}", f"{dr:.2f} ± {drs:.2f}", f"{csi:.2f} ± {csis:.2f}"]
        lat = f"{paper.SKYPILOT_LATENCY_S} s" if model == paper.SKYPILOT else "-"
        out.append(f"| {model} | " + " | ".join(cells) + f" | {lat} |")
    m = paper.MCTS_DENSE
    out.append("| Qwen3-4B + MCTS (ablation, dense only) | " + " | ".join(["-"] * 3 * (len(dens) - 1))
               + (" | " if len(dens) > 1 else "") + f"{m['cr']:.2f} | {m['dr']:.2f} | {m['csi']:.2f} | {m['latency_s']} s |")
    return out


def _ours_section(doc: dict[str, Any], dens: list[str], head: str, sep: str) -> list[str]:
    """Our rows, one table per map family."""
    out: list[str] = []
    for fam, by_d in doc["summary"].items():
        out += ["", f"## Ours: `{fam}` maps", "", head, sep]
        planners = list(next(iter(by_d.values())).keys())
        for p in planners:
            cells = []
            lats = []
            for d in dens:
                s = by_d[d].get(p)
                if s is None:
                    cells += ["-"] * 3
                    continue
                cells += [_pct(s["cr_mean"], s["cr_std"]), _pct(s["dr_mean"], s["dr_std"]), _pct(s["csi"])]
                lats.append(s["latency_p50_s"])
            lab = LABELS.get(p, p)
            if p == "grounded@op":
                ops = doc["config"]["operating_points"]
                pts = [(d, operating_point(ops, fam, d)) for d in dens]
                lab += " (" + ", ".join(f"{d}: c2={o['c2']:g}" for d, o in pts if o) + ")"
            lat_txt = " / ".join(_ms(x) for x in lats)
            out.append(f"| {lab} | " + " | ".join(cells) + f" | {lat_txt} |")
    return out


def _table_heading(title: str, columns: list[str], *notes: str) -> list[str]:
    """A section's heading, its notes and a markdown table header."""
    return ["", title, "", *[line for note in notes for line in (note, "")],
            "| " + " | ".join(columns) + " |", "|" + "---|" * len(columns)]


def _per_cell(by_family: dict[str, dict[str, Any]], dens: list[str]):
    """(family, density, entry) for every family and density that has an entry, in table order."""
    for fam, by_d in by_family.items():
        for d in dens:
            if by_d.get(d):
                yield fam, d, by_d[d]


def _operating_points_section(doc: dict[str, Any], dens: list[str]) -> list[str]:
    """Operating points (c2 rows) against the paper's Skypilot row."""
    out = _table_heading("## Operating points against the paper's Skypilot row",
                         ["family", "density", "c1", "c2", "CR", "DR", "paper CR", "paper DR", "CR above and DR below?"])
    for fam, d, o in _per_cell(doc["operating_points"], dens):
        out.append(f"| {fam} | {d} | {o['c1']:g} | {o['c2']:g} | {_pct(o['cr'])} | {_pct(o['dr'])} | "
                   f"{_pct(o['paper_cr'])} | {_pct(o['paper_dr'])} | {'yes' if o['beats_paper'] else 'no'} |")
    return out


def _dr_budget_section(doc: dict[str, Any], dens: list[str]) -> list[str]:
    """Operating points by a DR budget (table1_budget): the paper's DR as the limit."""
    out: list[str] = []
    hb = doc.get("hub_bound") or {}
    out += ["", "## Operating points by a DR budget (the paper's DR) against the paper's Skypilot row", "",
            "`grounded` with `dr_budget` = the paper's DR and a fixed search effort: every mission within the budget, or the "
            "run's missions sharing one budget (a mission may use what earlier ones left and what a few later ones would get, "
            "priced and paced; the run's mean DR within it by construction). "
            "Bold: CR above and DR at most the paper's.", "",
            "| family | density | every mission | shared budget | c2 row | paper CR / DR | ILP bound on mean CR at the paper's DR | p50 plan time |",
            "|---|---|---|---|---|---|---|---|"]
    for fam, by_d in doc["dr_budget_points"].items():
        for d in dens:
            o = by_d.get(d)
            if not o:
                continue
            own, sh = o.get("grounded@dr"), o.get("grounded@dr-shared")
            op = doc.get("operating_points", {}).get(fam, {}).get(d)
            h = hb.get(fam, {}).get(d)

            def cell(c: dict[str, Any] | None) -> str:
                if not c:
                    return "-"
                txt = f"{_pct(c['cr'])} / {_pct(c['dr'])}"
                return f"**{txt}**" if c["beats_paper"] else txt

            lat = " / ".join(_ms(c["latency_p50_s"]) for c in (own, sh) if c)
            out.append(f"| {fam} | {d} | {cell(own)} | {cell(sh)} | {cell(op)} | {_pct(o[next(iter(o))]['paper_cr'])} / {_pct(o[next(iter(o))]['paper_dr'])} | "
                       f"{_pct(h['max_cr_at_paper_dr']) if h else '-'} | {lat} |")
    return out


def _hub_bound_section(doc: dict[str, Any], dens: list[str]) -> list[str]:
    """What is possible at all: the ILP bound on CR at the paper's DR."""
    out: list[str] = []
    out += ["", "## Upper bound: the most CR any walk reaches at the paper's DR (exact ILP on our maps)", "",
            "DR counts distinct revisited cells, so at DR below ~1.5 % a walk over ~70 cells may revisit at most one cell. "
            "Per episode map and start, an integer programme (`skypilot.planners.hub_bound`) bounds the cells a walk covers "
            "with at most k = 0, 1, 2 distinct revisited cells (proved optimum, or the HiGHS dual bound at the time limit: "
            "still an upper bound). A walk with k >= 1 revisited cells has DR >= k / B_k; with more than 2, CR <= 100 % and "
            "DR >= 3 / free cells. A linear programme mixing these per-map options gives the highest MEAN CR any planner can "
            "reach at mean DR <= the paper's DR on these 50 maps.", "",
            "| family | density | maps | mean bound CR, k=0 / 1 / 2 | proved (of maps) | max mean CR at DR <= paper | paper CR / DR | paper's CR possible? |",
            "|---|---|---|---|---|---|---|---|"]
    for fam, by_d in doc["hub_bound"].items():
        for d in dens:
            h = by_d.get(d)
            if h:
                bc = " / ".join(f"{100 * b:.1f}" for b in h["mean_bound_cr"])
                pr = " / ".join(str(x) for x in h["proved"])
                out.append(f"| {fam} | {d} | {h['episodes']} | {bc} | {pr} | {_pct(h['max_cr_at_paper_dr'])} | "
                           f"{_pct(h['paper_cr'])} / {_pct(h['paper_dr'])} | {'yes' if h['paper_cr_possible'] else '**no**'} |")
    return out


def _tradeoff_section(doc: dict[str, Any], dens: list[str]) -> list[str]:
    """The CR-DR trade-off curve over c2: points that beat the paper on this run."""
    out: list[str] = []
    out += ["", "## CR-DR trade-off of `grounded` over c2 (c1 = 1)", "", "CR / DR in % per c2; **bold** = CR above and DR below the paper's Skypilot row.", ""]
    c2s = [pt["c2"] for pt in next(iter(next(iter(doc["tradeoff"].values())).values()))]
    out += ["| family | density | " + " | ".join(f"c2={c:g}" for c in c2s) + " |", "|---|---|" + "---|" * len(c2s)]
    for fam, by_d in doc["tradeoff"].items():
        for d in dens:
            p = paper.TABLE1[paper.SKYPILOT][d]
            cells = []
            for pt in by_d.get(d, []):
                txt = f"{100 * pt['cr']:.1f} / {100 * pt['dr']:.2f}"
                cells.append(f"**{txt}**" if pt["cr"] * 100 > p[0] and pt["dr"] * 100 < p[2] else txt)
            out.append(f"| {fam} | {d} | " + " | ".join(cells) + " |")
    return out


def _walk_section(doc: dict[str, Any], dens: list[str]) -> list[str]:
    """Walk length against the proved minimum."""
    out = _table_heading("## Walk length of `grounded` against the proved minimum (`reference`)",
                         ["family", "density", "planner", "mean excess", "max excess", "equal to optimum",
                          "DR minus reference DR", "reference proved", "reference time (mean)"],
                         "Excess = moves / proved minimum - 1 (over the lower bound where the solver hit its time limit).")
    for fam, d, by_planner in _per_cell(doc["walk_vs_reference"], dens):
        for p, w in by_planner.items():
            out.append(f"| {fam} | {d} | {LABELS.get(p, p)} | {100 * w['excess_mean']:.2f} % | {100 * w['excess_max']:.2f} % | "
                       f"{w['equal_to_optimum']}/{w['episodes']} | {w['dr_minus_reference_pp']:+.2f} pp | "
                       f"{w['reference_proved']}/{w['episodes']} | {_ms(w['reference_latency_mean_s'])} |")
    return out


def _receding_horizon_section(doc: dict[str, Any], dens: list[str]) -> list[str]:
    """Receding horizon replans."""
    out = _table_heading("## Receding horizon (plan, fly one cell, replan) with `grounded`",
                         ["family", "density", "episodes", "replans", "warm replan p50", "p95", "first plan p50", "CR", "DR"])
    for fam, d, r in _per_cell(doc["receding_horizon"], dens):
        out.append(f"| {fam} | {d} | {r['episodes']} | {r['replans']} | {_ms(r['replan_p50_s'])} | {_ms(r['replan_p95_s'])} | "
                   f"{_ms(r['first_plan_p50_s'])} | {_pct(r['cr_mean'])} | {_pct(r['dr_mean'])} |")
    return out


def _latency_growth_section(doc: dict[str, Any], dens: list[str]) -> list[str]:
    """Latency growth of a full plan with map size."""
    out: list[str] = []
    out += ["", "## Latency growth of a full `grounded` plan with map size", "",
            "| map | free cells | p50 | max | moves per free cell |", "|---|---|---|---|---|"]
    for r in doc["latency_growth"]:
        out.append(f"| {r['size']} x {r['size']} | {r['free_cells_mean']:.0f} | {_ms(r['latency_p50_s'])} | {_ms(r['latency_max_s'])} | {r['length_per_free_cell_mean']:.3f} |")
    return out


# the optional sections of table.md, in their order: (key in the results document, renderer)
_SECTIONS: list[tuple[str, Callable[[dict[str, Any], list[str]], list[str]]]] = [
    ("operating_points", _operating_points_section),
    ("dr_budget_points", _dr_budget_section),
    ("hub_bound", _hub_bound_section),
    ("tradeoff", _tradeoff_section),
    ("walk_vs_reference", _walk_section),
    ("receding_horizon", _receding_horizon_section),
    ("latency_growth", _latency_growth_section),
]
