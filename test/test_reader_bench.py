"""python -m skypilot.bench.reader_bench: the bench's cases, scoring and files with a chosen adapter."""

from __future__ import annotations

import json
from pathlib import Path

from skypilot.bench.reader_bench import main
from skypilot.bench.reading import load_cases


def test_it_writes_the_bench_files_with_the_adapter_named(tmp_path: Path) -> None:
    held = Path(__file__).resolve().parents[1] / "config" / "instructions" / "heldout.yaml"
    assert main(["--heldout", str(held), "--reader", "rules", "--adapter", "models/x", "--out", str(tmp_path)]) == 0
    doc = json.loads((tmp_path / "results.json").read_text(encoding="utf-8"))
    (res,) = doc["results"]
    assert doc["adapter"] == "models/x" and res["reader"] == "rules" and res["cases"] == len(load_cases(held))
    assert res["safety_errors"] == 0 and "| rules |" in (tmp_path / "table.md").read_text(encoding="utf-8")
