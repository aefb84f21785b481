"""The training log a person can plot: one CSV row per logged step (``train_log.csv``), a JSON
summary with the settings and the measured rates (``train_log.json``) and ``loss.png``."""

from __future__ import annotations

import csv
import json
from pathlib import Path
from typing import Any

COLUMNS = ("step", "epoch", "loss", "lr", "grad_norm", "tokens", "answer_tokens", "samples", "elapsed_s",
           "tokens_per_s", "samples_per_s")


class TrainLog:
    def __init__(self, out_dir: str | Path):
        self.dir = Path(out_dir)
        self.csv = self.dir / "train_log.csv"
        self.json = self.dir / "train_log.json"
        self.png = self.dir / "loss.png"

    def rows(self) -> list[dict[str, float]]:
        if not self.csv.exists():
            return []
        with self.csv.open(newline="") as fh:
            return [{k: float(v) for k, v in r.items() if v not in (None, "")} for r in csv.DictReader(fh)]

    def truncate_after(self, step: int) -> None:
        """Drop rows logged after ``step`` (a resumed run redoes them: no duplicate rows)."""
        rows = [r for r in self.rows() if r["step"] <= step]
        self._write(rows)

    def append(self, row: dict[str, Any]) -> None:
        new = not self.csv.exists()
        with self.csv.open("a", newline="") as fh:
            w = csv.DictWriter(fh, fieldnames=COLUMNS, extrasaction="ignore")
            if new:
                w.writeheader()
            w.writerow(row)

    def _write(self, rows: list[dict[str, float]]) -> None:
        self.dir.mkdir(parents=True, exist_ok=True)
        with self.csv.open("w", newline="") as fh:
            w = csv.DictWriter(fh, fieldnames=COLUMNS, extrasaction="ignore")
            w.writeheader()
            for r in rows:
                w.writerow({k: (int(v) if k in ("step", "tokens", "answer_tokens", "samples") else v) for k, v in r.items()})

    def write_summary(self, summary: dict[str, Any]) -> None:
        doc = dict(summary)
        doc["rows"] = self.rows()
        self.json.write_text(json.dumps(doc, indent=2, default=str) + "\n")

    def plot(self, title: str = "skypilot train") -> Path | None:
        rows = self.rows()
        if not rows:
            return None
        import matplotlib  # noqa: PLC0415

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt  # noqa: PLC0415

        fig, ax = plt.subplots(figsize=(7, 4))
        ax.plot([r["step"] for r in rows], [r["loss"] for r in rows], lw=1.2, label="train loss (answer tokens)")
        ax.set_xlabel("optimizer step")
        ax.set_ylabel("cross-entropy per answer token")
        ax.set_yscale("log")
        ax.grid(alpha=0.3)
        ax2 = ax.twinx()
        ax2.plot([r["step"] for r in rows], [r["lr"] for r in rows], color="tab:orange", lw=0.8, alpha=0.7, label="lr")
        ax2.set_ylabel("learning rate")
        ax.set_title(title)
        fig.legend(loc="upper right", fontsize=8)
        fig.tight_layout()
        fig.savefig(self.png, dpi=110)
        plt.close(fig)
        return self.png
