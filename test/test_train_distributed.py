"""torchrun with two CPU processes (gloo) and FSDP full sharding trains exactly what one
process trains: same seed, same batches -> same losses, same gradient norms, same weights."""

from __future__ import annotations

import csv
import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

torch = pytest.importorskip("torch")
pytest.importorskip("transformers")

from test_train import MICRO_SHAPE, micro_config  # noqa: E402

from skypilot.train.config import load_config  # noqa: E402
from skypilot.train.loop import train  # noqa: E402
from skypilot.train.teacher_data import write_set  # noqa: E402

REPO = Path(__file__).resolve().parents[1]


def _log(out: Path) -> list[dict[str, float]]:
    with (out / "train_log.csv").open() as fh:
        return [{k: float(v) for k, v in r.items()} for r in csv.DictReader(fh)]


@pytest.mark.skipif(shutil.which("torchrun", path=str(Path(sys.executable).parent)) is None
                    and not (Path(sys.executable).parent / "torchrun").exists(), reason="torchrun not installed")
def test_fsdp_two_processes_match_one_process(tmp_path):
    data = tmp_path / "d.jsonl"
    write_set(data, 16, seed=11, progress=False)
    cfg = micro_config(tmp_path, grad_accum=2, epochs=1.0, save_every=100,
                       model_shape={**MICRO_SHAPE, "num_hidden_layers": 2})
    # one process: micro batch 4; two processes: micro batch 2 each -> the same 8 samples a step
    single = tmp_path / "single"
    train(load_config(str(cfg), micro_batch=4), data, single, progress=False)
    sharded = tmp_path / "sharded"
    env = {**os.environ, "HF_HUB_OFFLINE": "1", "PYTHONPATH": str(REPO / "src"), "OMP_NUM_THREADS": "1"}
    torchrun = str(Path(sys.executable).parent / "torchrun")
    argv = [torchrun, "--standalone", "--nproc_per_node", "2", "-m", "skypilot.train", "--data", str(data),
            "--config", str(cfg), "--out", str(sharded), "--micro-batch", "2", "--no-progress", "--device", "cpu"]
    proc = subprocess.run(argv, env=env, capture_output=True, text=True, timeout=300)
    if proc.returncode != 0 and "terminate called without an active exception" in proc.stderr:
        # a gloo rank aborted like this once in eight loaded full runs (2026-12-21, three
        # workers): one fresh try; the same abort twice, or any other failure, fails the test
        shutil.rmtree(sharded, ignore_errors=True)
        proc = subprocess.run(argv, env=env, capture_output=True, text=True, timeout=300)
    assert proc.returncode == 0, proc.stderr[-3000:]
    assert "FSDP full sharding" in proc.stderr and "world 2" in proc.stderr
    a, b = _log(single), _log(sharded)
    assert [r["step"] for r in a] == [r["step"] for r in b] == [1.0, 2.0]
    for ra, rb in zip(a, b):
        assert rb["loss"] == pytest.approx(ra["loss"], rel=1e-5)
        assert rb["grad_norm"] == pytest.approx(ra["grad_norm"], rel=1e-4)
        assert rb["tokens"] == ra["tokens"] and rb["answer_tokens"] == ra["answer_tokens"]
    from safetensors.torch import load_file

    wa, wb = load_file(str(single / "model.safetensors")), load_file(str(sharded / "model.safetensors"))
    assert wa.keys() == wb.keys()
    for k in wa:
        assert torch.allclose(wa[k], wb[k], atol=1e-5), k
