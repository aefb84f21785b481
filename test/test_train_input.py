"""``skypilot train`` input checks (issue 23, items 12 and 17): every numeric option finite and
in range before anything is loaded; answers that are not moves skipped and reported by line,
duplicate ids trained once and reported; the data file only read."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

pytest.importorskip("torch")
pytest.importorskip("transformers")

from skypilot.cli import main as cli_main  # noqa: E402
from skypilot.errors import RefusedInputError
from skypilot.train.config import load_config  # noqa: E402
from skypilot.train.data import DataError, read_samples  # noqa: E402
from skypilot.train.teacher_data import write_set  # noqa: E402

SHAPE = {"hidden_size": 32, "intermediate_size": 64, "num_hidden_layers": 1, "num_attention_heads": 2,
         "num_key_value_heads": 1, "head_dim": 16, "max_position_embeddings": 1024, "rope_theta": 10000.0,
         "rms_norm_eps": 1e-6, "tie_word_embeddings": True}


@pytest.fixture(scope="module")
def teacher(tmp_path_factory) -> Path:
    path = tmp_path_factory.mktemp("stage1") / "teacher.jsonl"
    write_set(path, 6, seed=7, progress=False)
    return path


@pytest.fixture
def micro(tmp_path) -> Path:
    import yaml

    path = tmp_path / "micro.yaml"
    path.write_text(yaml.safe_dump({"lr": 3e-3, "micro_batch": 2, "grad_accum": 1, "precision": "fp32",
                                    "gradient_checkpointing": False, "model_shape": SHAPE}))
    return path


def cli(capsys, *argv) -> tuple[int, str]:
    try:
        rc = cli_main([str(a) for a in argv])
    except SystemExit as exc:
        rc = exc.code if isinstance(exc.code, int) else 2
    return rc, capsys.readouterr().err


# --- item 12 ------------------------------------------------------------------------------------------
@pytest.mark.parametrize("flag,value,needle", [
    ("--lr", "inf", "lr must be a finite number in (0, 1], got inf"),
    ("--lr", "nan", "lr must be a finite number in (0, 1], got nan"),
    ("--lr", "-1e-5", "lr must be a finite number in (0, 1], got -1e-05"),
    ("--lr", "1e10", "lr must be a finite number in (0, 1], got 1e+10"),
    ("--epochs", "inf", "epochs must be a finite number in (0, 10000], got inf"),
    ("--epochs", "-2", "epochs must be a finite number"),
    ("--max-steps", "99999999999999999999", "max_steps must be an integer in [1, 1000000000]"),
    ("--micro-batch", "1000000000", "micro_batch must be an integer in [1, 4096]"),
    ("--grad-accum", "0", "grad_accum must be an integer in [1, 65536]"),
    ("--save-every", "0", "save_every must be an integer in [1, 1000000000]"),
    ("--log-every", "-1", "log_every must be an integer in [1, 1000000000]"),
    ("--seed", "-1", "seed must be an integer in [0, 4294967295]"),
    ("--device-memory-gb", "nan", "device_memory_gb must be a finite number in (0, 100000], got nan"),
    ("--device-memory-gb", "-4", "device_memory_gb must be a finite number"),
])
def test_item12_every_numeric_option_is_refused_up_front_with_one_line(capsys, tmp_path, teacher, micro, flag, value,
                                                                       needle):
    out = tmp_path / "run"
    rc, err = cli(capsys, "train", "--data", teacher, "--config", micro, "--out", out, "--no-progress", f"{flag}={value}")
    assert rc == 2 and err.count("\n") == 1 and "Traceback" not in err and needle in err, err
    assert not out.exists()  # refused before anything was built or written


def test_item12_config_files_are_checked_the_same_way(tmp_path):
    bad = tmp_path / "bad.yaml"
    for text, needle in (("lr: .inf\n", "lr must be a finite number"), ("betas: [0.9, 1.5]\n", "betas[1]"),
                         ("max_grad_norm: .nan\n", "max_grad_norm"), ("lr: [1\n", "not valid YAML"),
                         ("lora_settings: {r: 0}\n", "lora_settings.r"), ("warmup_ratio: 1.0\n", "warmup_ratio")):
        bad.write_text(text)
        with pytest.raises(RefusedInputError, match=needle.replace("[", r"\[").replace(".", r"\.")):
            load_config(str(bad))
    bad.write_text("lr: 1e-5\n")  # YAML reads this as a string; it is a number
    assert load_config(str(bad)).lr == 1e-5


# --- item 17 ------------------------------------------------------------------------------------------
def hostile_copy(teacher: Path, tmp_path: Path) -> tuple[Path, list[dict]]:
    """The 6 teacher samples, each twice (12 lines, 6 ids), then 2 whose answers are not moves."""
    recs = [json.loads(ln) for ln in teacher.read_text().splitlines()]
    assert len(recs) == 6 and len({r["id"] for r in recs}) == 6
    bidi = json.loads(json.dumps(recs[0]))
    bidi["id"] = "bidi"
    bidi["messages"][-1]["content"] = "E E E\u202eWSEN gnidaer"  # a right-to-left override, then letters
    prose = json.loads(json.dumps(recs[1]))
    prose["id"] = "prose"
    prose["messages"][-1]["content"] = "Moves: N E, then stop"
    path = tmp_path / "hostile.jsonl"
    path.write_text("".join(json.dumps(r) + "\n" for r in [*recs, *recs, bidi, prose]))
    return path, recs


def test_item17_non_move_answers_and_duplicate_ids_are_skipped_and_reported_by_line(tmp_path, teacher):
    path, recs = hostile_copy(teacher, tmp_path)
    report = read_samples(path)
    assert report.samples == [r["messages"] for r in recs]  # each id once, in file order
    assert [s.where for s in report.duplicates] == [f"{path}:{n}" for n in range(7, 13)]
    assert [s.where for s in report.not_moves] == [f"{path}:13", f"{path}:14"]
    moves_line, dup_line = report.lines()
    assert moves_line.startswith("train: skipped 2 sample(s) with answer(s) that are not moves") and ":13 (" in moves_line
    assert "\\u202e" in moves_line and "\u202e" not in moves_line  # the override is shown escaped, never applied
    assert dup_line.startswith("train: skipped 6 sample(s) with duplicate id(s), trained once")
    assert f"first at {path}:1" in dup_line


def test_item17_a_run_trains_each_id_once_reports_the_skips_and_leaves_the_file(capsys, tmp_path, teacher, micro):
    path, _ = hostile_copy(teacher, tmp_path)
    before = path.read_bytes()
    rc, err = cli(capsys, "train", "--data", path, "--config", micro, "--out", tmp_path / "run", "--max-steps", "1",
                  "--no-progress")
    assert rc == 0, err
    assert "skipped 2 sample(s) with answer(s) that are not moves" in err and "skipped 6 sample(s) with duplicate" in err
    state = json.loads((tmp_path / "run" / "checkpoint" / "state.json").read_text())
    assert state["n_samples"] == 6  # 14 before: every duplicate trained twice, the two non-moves too
    assert path.read_bytes() == before


def test_item17_a_set_with_no_move_answer_is_refused(tmp_path, teacher):
    path, _ = hostile_copy(teacher, tmp_path)
    only_bad = tmp_path / "bad.jsonl"
    only_bad.write_text("".join(path.read_text().splitlines(keepends=True)[12:]))
    with pytest.raises(DataError, match=r"training data is empty: .*2 sample\(s\) skipped"):
        read_samples(only_bad)
    (tmp_path / "bin.jsonl").write_bytes(b'{"messages": "\xff"}\n')
    with pytest.raises(DataError, match=r"bin\.jsonl:1: not UTF-8"):
        read_samples(tmp_path / "bin.jsonl")
