"""skypilot train: answer-only loss mask, the paper's settings, the memory estimate, the step
plan, refusals, checkpoints + resume after a kill, LoRA and the teacher stage-1 set."""

from __future__ import annotations

import json
import math
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

torch = pytest.importorskip("torch")
pytest.importorskip("transformers")

from skypilot.cli import main as cli_main  # noqa: E402
from skypilot.errors import RefusedInputError
from skypilot.train import batches as B  # noqa: E402
from skypilot.train.config import TrainConfig, load_config  # noqa: E402
from skypilot.train.data import IGNORE_INDEX, DataError, check_move_alphabet, encode_samples, load_samples  # noqa: E402
from skypilot.train.loop import lr_factor, train  # noqa: E402
from skypilot.train.memory import GB, MemoryError_, ModelDims, check_fit, estimate_memory  # noqa: E402
from skypilot.train.model import PROMPT_PHRASES, tiny_tokenizer  # noqa: E402
from skypilot.train.teacher_data import make_sample, write_set  # noqa: E402

REPO = Path(__file__).resolve().parents[1]
# A model small enough that a training step takes milliseconds.
MICRO_SHAPE = {"hidden_size": 32, "intermediate_size": 64, "num_hidden_layers": 2, "num_attention_heads": 2,
               "num_key_value_heads": 1, "head_dim": 16, "max_position_embeddings": 1024, "rope_theta": 10000.0,
               "rms_norm_eps": 1e-6, "tie_word_embeddings": True}


def micro_config(tmp: Path, **over) -> Path:
    doc = {"lr": 3e-3, "warmup_ratio": 0.1, "micro_batch": 4, "grad_accum": 2, "epochs": 1.0, "precision": "fp32",
           "gradient_checkpointing": False, "save_every": 2, "log_every": 1, "model_shape": dict(MICRO_SHAPE)}
    doc.update(over)
    path = tmp / f"micro-{len(list(tmp.glob('micro-*.yaml')))}.yaml"
    import yaml

    path.write_text(yaml.safe_dump(doc))
    return path


@pytest.fixture(scope="module")
def data_file(tmp_path_factory) -> Path:
    path = tmp_path_factory.mktemp("stage1") / "teacher.jsonl"
    write_set(path, 48, seed=7, progress=False)
    return path


def cli(capsys, *argv):
    rc = cli_main(list(argv))
    return rc, capsys.readouterr().err


# --- data -----------------------------------------------------------------------------------
def test_loss_mask_covers_the_answer_tokens_only(data_file):
    tok = tiny_tokenizer()
    samples = load_samples(data_file)[:5]
    for messages, enc in zip(samples, encode_samples(tok, samples)):
        prompt = tok.apply_chat_template(messages[:-1], tokenize=False, add_generation_prompt=True,
                                         enable_thinking=False)
        n_prompt = len(tok(prompt, add_special_tokens=False)["input_ids"])
        assert prompt.endswith("<|im_start|>assistant\n<think>\n\n</think>\n\n")  # Qwen3 non-thinking
        assert enc.labels[:n_prompt] == [IGNORE_INDEX] * n_prompt
        answer = enc.labels[n_prompt:]
        assert IGNORE_INDEX not in answer and answer == enc.input_ids[n_prompt:]
        assert tok.decode(answer) == messages[-1]["content"] + "<|im_end|>"
        n_moves = len(messages[-1]["content"].split())
        assert enc.answer_tokens == n_moves + 1  # one token per move, plus the end of the turn
        # the training text is the template's own rendering of the whole chat (minus the final newline)
        full = tok.apply_chat_template(messages, tokenize=False, enable_thinking=False)
        assert tok.decode(enc.input_ids) == full.rstrip("\n")


def test_tiny_tokenizer_keeps_the_map_per_character_and_the_phrases_whole(data_file):
    from skypilot.llm.tokenizer import build_domain_tokenizer, move_token_ids

    tok, plain = tiny_tokenizer(), build_domain_tokenizer()
    messages = load_samples(data_file)[0]
    text = tok.apply_chat_template(messages, tokenize=False, enable_thinking=False)
    for phrase in PROMPT_PHRASES:
        assert phrase in text or phrase == "Instruction: " and "Instruction" in text, phrase
    ids = tok(text, add_special_tokens=False)["input_ids"]
    assert tok.decode(ids) == text
    assert len(ids) < 0.4 * len(plain(text, add_special_tokens=False)["input_ids"])
    assert move_token_ids(tok) == move_token_ids(plain)  # same move ids as the domain tokenizer
    row = next(line for line in messages[1]["content"].splitlines() if line.startswith("9 "))
    assert len(tok(row, add_special_tokens=False)["input_ids"]) == len(row)  # one token per cell


def test_a_collect_directory_yields_its_samples_only(tmp_path, data_file):
    col = tmp_path / "collect"
    col.mkdir()
    lines = data_file.read_text().splitlines()
    (col / "samples.jsonl").write_text("\n".join(lines[:3]) + "\n")
    (col / "rejected.jsonl").write_text(lines[3] + "\n")  # collect's rejects: not training data
    (col / "timing.jsonl").write_text('{"episode": 0, "seconds": 0.1}\n')
    assert len(load_samples(col)) == 3
    plain = tmp_path / "plain"
    plain.mkdir()
    (plain / "a.jsonl").write_text("\n".join(lines[:2]) + "\n")
    (plain / "b.jsonl").write_text(lines[2] + "\n")
    assert len(load_samples(plain)) == 3


def test_move_alphabet_check_refuses_a_tokenizer_that_merges_moves():
    from tokenizers import Tokenizer, models, pre_tokenizers
    from transformers import PreTrainedTokenizerFast

    vocab = {"<unk>": 0, "N": 1, "E": 2, "S": 3, "W": 4, "NE": 5, " ": 6}
    core = Tokenizer(models.BPE(vocab=vocab, merges=[("N", "E")], unk_token="<unk>"))
    core.pre_tokenizer = pre_tokenizers.Split(" ", "isolated")
    tok = PreTrainedTokenizerFast(tokenizer_object=core, unk_token="<unk>")
    with pytest.raises(DataError, match="move alphabet"):
        check_move_alphabet(tok)
    assert set(check_move_alphabet(tiny_tokenizer())) == {"N", "E", "S", "W"}


def test_teacher_set_is_valid_mixed_and_resumes_without_loss_or_duplicates(tmp_path):
    path = tmp_path / "t.jsonl"
    write_set(path, 30, seed=3, progress=False)
    full = path.read_text().splitlines()
    lines = [json.loads(x) for x in full]
    assert {s["meta"]["kind"] for s in lines} >= {"fresh", "mid_mission"}
    assert all(s["metrics"]["valid"] and s["metrics"]["cr"] == 1.0 or s["meta"]["kind"] == "instruction" for s in lines)
    assert [m["role"] for m in lines[0]["messages"]] == ["system", "user", "assistant"]
    # a kill after 12 lines, mid-way through the 13th
    path.write_text("\n".join(full[:12]) + "\n" + full[12][:40])
    write_set(path, 30, seed=3, progress=False)
    again = [json.loads(x) for x in path.read_text().splitlines()]
    assert path.read_text().splitlines()[:12] == full[:12]  # kept, not redone
    # the same episodes in the same order, none lost or twice (the grounded search is time-budgeted,
    # so under another CPU load a plan, and a mid-mission state cut from it, may differ a little)
    key = [(s["id"], s["seed"], s["meta"]["kind"], s["meta"]["instruction"]) for s in again]
    assert key == [(s["id"], s["seed"], s["meta"]["kind"], s["meta"]["instruction"]) for s in lines]


# --- settings, schedule, batches ------------------------------------------------------------
def test_defaults_are_the_papers_and_tiny_is_stated_apart():
    cfg = TrainConfig()
    assert (cfg.lr, cfg.scheduler, cfg.warmup_ratio, cfg.precision) == (1e-5, "cosine", 0.1, "auto")
    assert cfg.per_device_batch == 2 and cfg.global_batch(4) == 8  # the notes' reading of "effective batch 2"
    assert load_config("paper").as_dict() == {**cfg.as_dict()} | {"save_every": 500}
    tiny = load_config("tiny")
    assert tiny.lr > 10 * cfg.lr and tiny.model_shape["num_hidden_layers"] >= 2
    with pytest.raises(RefusedInputError, match="unknown training setting 'lrr'"):
        load_config(None, lrr=1.0)
    with pytest.raises(RefusedInputError, match="warmup_ratio"):
        load_config(None, warmup_ratio=1.5)


def test_lr_warms_up_over_ten_percent_then_follows_a_cosine():
    total, warm = 100, 10
    f = [lr_factor(s, total, warm, "cosine", 0.0) for s in range(total)]
    assert f[0] == pytest.approx(0.1) and f[9] == pytest.approx(1.0)
    assert all(a < b for a, b in zip(f[:10], f[1:10]))
    assert lr_factor(55, total, warm, "cosine", 0.0) == pytest.approx(0.5)
    assert lr_factor(100, total, warm, "cosine", 0.0) == pytest.approx(0.0, abs=1e-12)
    assert all(a >= b for a, b in zip(f[10:], f[11:]))


def test_step_plan_is_shared_by_one_and_two_processes():
    lengths = [10 + (i * 7) % 13 for i in range(40)]
    one = B.epoch_steps(lengths, 4, 2, seed=1, epoch=0, group_by_length=True)
    assert len(one) == B.steps_per_epoch(40, 4, 2) == 5
    flat = [i for s in one for m in s for i in m]
    assert len(flat) == len(set(flat)) == 40
    micro = one[2][1]
    assert B.rank_slice(micro, 0, 2) + B.rank_slice(micro, 1, 2) == micro
    assert B.step_at(7, lengths, 4, 2, 1, True) == B.epoch_steps(lengths, 4, 2, 1, 1, True)[2]
    assert B.epoch_steps(lengths, 4, 2, 1, 1) != B.epoch_steps(lengths, 4, 2, 1, 0)
    with pytest.raises(RefusedInputError, match="do not fill one optimiser step"):
        B.total_steps(5, 4, 2, 1.0, None)


# --- memory -----------------------------------------------------------------------------------
def test_memory_estimate_gives_the_zero3_figure_for_qwen3_4b_on_four_gpus():
    dims = ModelDims.qwen3_4b()
    est = estimate_memory(dims, world=4, sharded=True, precision="bf16", micro_batch=1, seq_len=1024)
    # DeepSpeed's estimate: 4 * largest layer + 18 * P / N = 1.56 + 18.10 GB
    assert est.model_states / GB == pytest.approx(4 * 151_936 * 2560 / GB + 18 * 4.022468096 / 4, rel=1e-9)
    assert est.model_states / GB == pytest.approx(19.66, abs=0.01)
    assert (est.parameters, est.gradients, est.optimizer) == pytest.approx(
        (2 * dims.n_params / 4, 4 * dims.n_params / 4, 12 * dims.n_params / 4))
    check_fit(est, 24 * GB)  # fits an RTX 4090 with checkpointing at 1,024 tokens
    with pytest.raises(MemoryError_, match=r"needs \d+\.\d\d GB per device"):
        check_fit(estimate_memory(dims, world=1, precision="bf16"), 24 * GB)  # one GPU: 72 GB of states
    no_ckpt = estimate_memory(dims, world=4, sharded=True, seq_len=4096, gradient_checkpointing=False)
    assert no_ckpt.activations > 10 * est.activations
    lora = estimate_memory(ModelDims(**{**dims.__dict__, "trainable": 33_030_144}), world=1)
    assert lora.total < 16 * GB  # the LoRA row fits one 24 GB card


# --- the command line -----------------------------------------------------------------------
def test_cli_refuses_bad_input_with_one_line_and_exit_2(capsys, tmp_path, data_file):
    cfg = str(micro_config(tmp_path))
    out = str(tmp_path / "run")
    rc, err = cli(capsys, "train", "--data", str(tmp_path / "nothing"), "--config", cfg, "--out", out)
    assert rc == 2 and "training data not found" in err and err.count("\n") == 1
    (tmp_path / "empty.jsonl").write_text("\n")
    rc, err = cli(capsys, "train", "--data", str(tmp_path / "empty.jsonl"), "--config", cfg, "--out", out)
    assert rc == 2 and "training data is empty" in err
    (tmp_path / "bad.jsonl").write_text('{"messages": [{"role": "user", "content": "x"}]}\n')
    rc, err = cli(capsys, "train", "--data", str(tmp_path / "bad.jsonl"), "--config", cfg, "--out", out)
    assert rc == 2 and "bad.jsonl:1" in err
    short = str(micro_config(tmp_path, model_shape={**MICRO_SHAPE, "max_position_embeddings": 64}))
    rc, err = cli(capsys, "train", "--data", str(data_file), "--config", short, "--out", out)
    assert rc == 2 and "longer than the model's context of 64" in err
    rc, err = cli(capsys, "train", "--data", str(data_file), "--config", cfg, "--out", out,
                  "--device-memory-gb", "0.001")
    assert rc == 2 and err.count("skypilot train: error:") == 1
    estimate, refusal = err.strip().splitlines()[-2:]  # the estimate is printed first, then the one-line refusal
    assert "memory per device" in estimate and "optimizer" in estimate and "activations" in estimate
    assert refusal.startswith("skypilot train: error: run cannot fit: needs") and "GB usable" in refusal
    rc, err = cli(capsys, "train", "--data", str(data_file), "--out", out)
    assert rc == 2 and "--model DIR" in err
    assert not (tmp_path / "run" / "checkpoint").exists()


def test_cli_refuses_a_model_whose_tokenizer_cannot_encode_the_moves(capsys, tmp_path, data_file):
    from tokenizers import Tokenizer, models, pre_tokenizers
    from transformers import PreTrainedTokenizerFast

    core = Tokenizer(models.WordLevel(vocab={"<unk>": 0, "a": 1}, unk_token="<unk>"))
    core.pre_tokenizer = pre_tokenizers.Whitespace()
    tok = PreTrainedTokenizerFast(tokenizer_object=core, unk_token="<unk>", eos_token="<unk>")
    model_dir = tmp_path / "model"
    tok.save_pretrained(str(model_dir))
    rc, err = cli(capsys, "train", "--data", str(data_file), "--model", str(model_dir), "--out", str(tmp_path / "o"))
    assert rc == 2 and "cannot encode the move" in err


class PowerCut(RuntimeError):
    pass


def _losses(out: Path) -> list[float]:
    import csv

    with (out / "train_log.csv").open() as fh:
        return [float(r["loss"]) for r in csv.DictReader(fh)]


@pytest.fixture(scope="module")
def reference_run(tmp_path_factory, data_file):
    """12 uninterrupted steps of 8 samples: what every resumed run must reproduce."""
    tmp = tmp_path_factory.mktemp("ref")
    cfg_path = micro_config(tmp, epochs=2.0)
    ref = tmp / "ref"
    res = train(load_config(str(cfg_path)), data_file, ref, progress=False)
    return cfg_path, ref, res


def test_a_run_writes_model_tokenizer_checkpoint_and_logs(reference_run):
    _, ref, res = reference_run
    assert res.steps == 12 and res.global_batch == 8
    losses = _losses(ref)
    assert len(losses) == 12 and losses[-1] < losses[0] - 0.3  # it learns
    for name in ("config.json", "model.safetensors", "tokenizer.json", "loss.png", "train_log.json",
                 "checkpoint/model_state.pt", "checkpoint/optimizer.pt", "checkpoint/scheduler.pt",
                 "checkpoint/tokenizer/tokenizer.json"):
        assert (ref / name).is_file(), name
    summary = json.loads((ref / "train_log.json").read_text())
    assert summary["global_batch"] == 8 and summary["tokens_per_s"] > 0 and len(summary["rows"]) == 12
    assert json.loads((ref / "checkpoint" / "state.json").read_text())["step"] == 12


def test_resume_after_a_crash_repeats_nothing_and_loses_nothing(tmp_path, data_file, reference_run, monkeypatch):
    from skypilot.train import loop

    cfg_path, ref, _ = reference_run
    real_save = loop._save_checkpoint

    def save_then_crash(out, model, optimizer, scheduler, tokenizer, state, env):
        real_save(out, model, optimizer, scheduler, tokenizer, state, env)
        if state["step"] == 6:
            raise PowerCut  # right after the step-6 checkpoint

    monkeypatch.setattr(loop, "_save_checkpoint", save_then_crash)
    run = tmp_path / "run"
    with pytest.raises(PowerCut):
        train(load_config(str(cfg_path)), data_file, run, progress=False)
    monkeypatch.setattr(loop, "_save_checkpoint", real_save)
    assert len(_losses(run)) == 6
    res = train(load_config(str(cfg_path)), data_file, run, resume=True, progress=False)
    assert res.steps == 12
    assert _losses(run) == pytest.approx(_losses(ref), rel=1e-6, abs=1e-7)
    from safetensors.torch import load_file

    a, b = load_file(str(ref / "model.safetensors")), load_file(str(run / "model.safetensors"))
    assert a.keys() == b.keys() and all(torch.allclose(a[k], b[k], atol=1e-6) for k in a)
    with pytest.raises(RefusedInputError, match="already holds a checkpoint"):
        train(load_config(str(cfg_path)), data_file, run, progress=False)
    again = train(load_config(str(cfg_path)), data_file, run, resume=True, progress=False)  # finished: re-export
    assert again.steps == 12 and again.final_loss == pytest.approx(_losses(ref)[-1])
    assert json.loads((run / "train_log.json").read_text())["final_loss"] == pytest.approx(_losses(ref)[-1])


@pytest.mark.slow  # 25-45 s: a whole training process killed and resumed; the fast tier resumes after an in-process crash
def test_training_resumes_after_sigkill(tmp_path, data_file, reference_run):
    cfg_path, ref, _ = reference_run
    ref_losses = _losses(ref)

    run = tmp_path / "run"
    env = {**os.environ, "HF_HUB_OFFLINE": "1", "PYTHONPATH": str(REPO / "src")}
    proc = subprocess.Popen([sys.executable, "-m", "skypilot.train", "--data", str(data_file), "--config",
                             str(cfg_path), "--out", str(run), "--no-progress"], env=env,
                            stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    deadline = time.monotonic() + 120
    while not (run / "checkpoint" / "state.json").exists() and proc.poll() is None and time.monotonic() < deadline:
        time.sleep(0.02)
    proc.send_signal(signal.SIGKILL)
    proc.wait()
    killed_at = json.loads((run / "checkpoint" / "state.json").read_text())["step"]
    assert killed_at < 12, "the run finished before it could be killed"
    res = train(load_config(str(cfg_path)), data_file, run, resume=True, progress=False)
    assert res.steps == 12
    assert _losses(run) == pytest.approx(ref_losses, rel=1e-6, abs=1e-7)  # same batches, same updates, no duplicate row
    from safetensors.torch import load_file

    a, b = load_file(str(ref / "model.safetensors")), load_file(str(run / "model.safetensors"))
    assert a.keys() == b.keys() and all(torch.allclose(a[k], b[k], atol=1e-6) for k in a)
    with pytest.raises(RefusedInputError, match="already holds a checkpoint"):
        train(load_config(str(cfg_path)), data_file, run, progress=False)


def test_trained_directory_loads_as_a_plain_transformers_model(tmp_path, data_file):
    from transformers import AutoModelForCausalLM, AutoTokenizer

    from skypilot.llm.tokenizer import move_token_ids

    out = tmp_path / "m"
    train(load_config(str(micro_config(tmp_path)), max_steps=2), data_file, out, progress=False)
    tok = AutoTokenizer.from_pretrained(str(out), local_files_only=True)
    model = AutoModelForCausalLM.from_pretrained(str(out), local_files_only=True)
    assert move_token_ids(tok) == move_token_ids(tiny_tokenizer())
    enc = encode_samples(tok, load_samples(data_file)[:1])[0]
    loss = model(input_ids=torch.tensor([enc.input_ids]), labels=torch.tensor([enc.labels])).loss.item()
    assert math.isfinite(loss) and loss < math.log(len(tok))  # better than uniform after 2 steps


def test_lora_trains_adapters_only_and_exports_a_merged_model(tmp_path, data_file, capsys):
    from transformers import AutoModelForCausalLM

    cfg = load_config(str(micro_config(tmp_path)), max_steps=2, lora=True)
    cfg.lora_settings.target_modules = ("q_proj", "v_proj")
    out = tmp_path / "lora"
    train(cfg, data_file, out, progress=False)
    err = capsys.readouterr().err
    total, trainable = (int(x.replace(",", "")) for x in
                        __import__("re").search(r"([\d,]+) parameters \(([\d,]+) trainable\)", err).groups())
    assert 0 < trainable < total / 4
    assert "LoRA" in err and (out / "adapter" / "adapter_config.json").is_file()
    merged = AutoModelForCausalLM.from_pretrained(str(out), local_files_only=True)
    assert not any("lora" in n for n, _ in merged.named_parameters())


def test_the_trainer_path_trains_on_the_same_data_and_refuses_deepspeed_when_missing(tmp_path, data_file):
    """skypilot.train.hf_trainer: the paper's engine path (transformers Trainer; DeepSpeed when
    installed). Here: two CPU steps without DeepSpeed, the warm-up share and the batch as set."""
    pytest.importorskip("accelerate")
    from skypilot.train import hf_trainer
    from skypilot.train.model import build_model

    model_dir = tmp_path / "base"
    tok = tiny_tokenizer()
    build_model(MICRO_SHAPE, tok).save_pretrained(str(model_dir))
    tok.save_pretrained(str(model_dir))
    cfg = load_config("paper", max_steps=2, gradient_checkpointing=False, lr=1e-3)
    args = hf_trainer.training_arguments(cfg, tmp_path / "o", None, bf16=False)
    assert (args.learning_rate, args.lr_scheduler_type.value, args.gradient_accumulation_steps,
            args.per_device_train_batch_size) == (1e-3, "cosine", 2, 1)
    out = hf_trainer.run(str(data_file), str(model_dir), str(tmp_path / "o"), None, cfg)
    assert (out / "model.safetensors").is_file() and (out / "tokenizer.json").is_file()
    try:
        import deepspeed  # noqa: F401
    except ImportError:
        rc = hf_trainer.main(["--data", str(data_file), "--model", str(model_dir), "--out", str(tmp_path / "d"),
                              "--deepspeed", str(hf_trainer.ZERO3)])
        assert rc == 2
    zero3 = json.loads(hf_trainer.ZERO3.read_text())
    assert zero3["zero_optimization"]["stage"] == 3 and zero3["bf16"]["enabled"] == "auto"


def test_the_papers_settings_run_on_a_weights_directory(capsys, tmp_path, data_file):
    """--model DIR with the paper's config: micro 1 x accumulation 2, gradient checkpointing,
    fp32 on a CPU (bf16 only where the device has it), global batch logged."""
    from skypilot.train.model import build_model

    model_dir = tmp_path / "base"
    tok = tiny_tokenizer()
    build_model(MICRO_SHAPE, tok).save_pretrained(str(model_dir))
    tok.save_pretrained(str(model_dir))
    out = tmp_path / "o"
    rc, err = cli(capsys, "train", "--data", str(data_file), "--model", str(model_dir), "--config", "paper",
                  "--out", str(out), "--max-steps", "2", "--no-progress", "--device", "cpu")
    assert rc == 0, err
    assert "global batch 2 = micro 1 x accumulation 2 x world 1" in err and "fp32" in err
    summary = json.loads((out / "train_log.json").read_text())
    assert summary["config"]["lr"] == 1e-5 and summary["config"]["gradient_checkpointing"] is True
    assert summary["base_model"] == str(model_dir) and summary["steps"] == 2
