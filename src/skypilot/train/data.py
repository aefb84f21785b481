"""Training data: stage-1 JSONL samples -> token ids and a loss mask on the answer only.

A sample is one JSON line with ``messages`` = [system, user, assistant] (what ``skypilot
collect`` writes; of the other keys only ``id`` is read). A line that is not JSON or has no
such messages refuses the data set (DataError naming file and line). A sample whose answer is
not moves (``N E E S``: the letters N, E, S, W separated by single spaces) is skipped, and a
second sample with an ``id`` already seen is trained once; both are reported by file and line
(:class:`DataReport`). The data files are only read. The prompt is rendered with the
tokenizer's chat template exactly as the ``llm`` planner renders it at run time
(``add_generation_prompt=True``, ``enable_thinking=False``: for Qwen3 that ends with the empty
think block), and the answer's tokens plus the end-of-turn token follow it. Labels are -100 on
every prompt token, so the loss is on the answer (and its end token) only.
"""

from __future__ import annotations

import json
import re
from collections.abc import Callable, Iterable, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from skypilot.errors import RefusedInputError
from skypilot.instruction.reader_dsl import is_complete
from skypilot.llm.ego import EgoFormatError, answer_sequence
from skypilot.llm.tokenizer import move_token_ids

IGNORE_INDEX = -100  # torch's cross_entropy ignore_index
MOVES = re.compile(r"[NESW](?: [NESW])*")  # an answer: one move letter, then " " + letter each
SHOWN = 10  # lines named per report line; the rest are counted


class DataError(RefusedInputError):
    """Training data that cannot be used (missing, empty, malformed, too long)."""


@dataclass(frozen=True)
class EncodedSample:
    input_ids: list[int]
    labels: list[int]  # IGNORE_INDEX on the prompt

    @property
    def answer_tokens(self) -> int:
        return sum(1 for t in self.labels if t != IGNORE_INDEX)

    def __len__(self) -> int:
        return len(self.input_ids)


def data_files(path: str | Path) -> list[Path]:
    """The JSONL files of ``path``, sorted: the file itself, or in a directory (recursively)
    the ``samples.jsonl`` files of ``skypilot collect`` output directories when there are any
    (their ``rejected.jsonl`` / ``timing.jsonl`` are not training data), else every ``*.jsonl``."""
    p = Path(path)
    if not p.exists():
        raise DataError(f"training data not found: {p}")
    if p.is_file():
        files = [p]
    else:
        files = sorted(q for q in p.rglob("samples.jsonl") if q.is_file()) or sorted(
            q for q in p.rglob("*.jsonl") if q.is_file())
    if not files:
        raise DataError(f"no .jsonl files in {p}")
    return files


@dataclass(frozen=True)
class Skipped:
    where: str  # file:line
    why: str


@dataclass
class DataReport:
    """The samples to train on, in file order, and what was left out of them."""

    samples: list[list[dict[str, str]]] = field(default_factory=list)
    not_moves: list[Skipped] = field(default_factory=list)  # answer not in the move format
    duplicates: list[Skipped] = field(default_factory=list)  # an id seen before

    def lines(self) -> list[str]:
        """One report line per kind of skip (nothing when nothing was skipped)."""
        out = []
        for items, what in ((self.not_moves, "answer(s) that are not moves (N E S W separated by spaces)"),
                            (self.duplicates, "duplicate id(s), trained once")):
            if items:
                shown = "; ".join(f"{s.where} ({s.why})" for s in items[:SHOWN])
                more = f"; and {len(items) - SHOWN} more" if len(items) > SHOWN else ""
                out.append(f"train: skipped {len(items)} sample(s) with {what}: {shown}{more}")
        return out

    def say(self, emit: Callable[[str], None]) -> None:
        for line in self.lines():
            emit(line)


def read_samples(path: str | Path) -> DataReport:
    """Every usable sample of ``path`` with the report of the skipped ones. Raises DataError
    naming the file and line of the first malformed line, or when no usable sample is left."""
    report = DataReport()
    seen: dict[str, str] = {}
    for f in data_files(path):
        with f.open("rb") as fh:
            for n, raw in enumerate(fh, start=1):
                if not raw.strip():
                    continue
                try:
                    line = raw.decode("utf-8")
                except UnicodeDecodeError:
                    raise DataError(f"{f}:{n}: not UTF-8 text") from None
                _take(report, seen, line, f"{f}:{n}")
    if not report.samples:
        skipped = len(report.not_moves) + len(report.duplicates)
        tail = f" ({skipped} sample(s) skipped: {' '.join(report.lines())})" if skipped else ""
        raise DataError(f"training data is empty: {path}{tail}")
    return report


def _take(report: DataReport, seen: dict[str, str], line: str, where: str) -> None:
    try:
        doc = json.loads(line)
    except json.JSONDecodeError as exc:
        raise DataError(f"{where}: not JSON ({exc.msg})") from None
    messages = check_messages(doc.get("messages") if isinstance(doc, dict) else None, where)
    answer = messages[-1]["content"].strip()
    if not MOVES.fullmatch(answer) and not _region_answer(doc, answer):
        report.not_moves.append(Skipped(where, f"answer {answer[:40]!r}"))
        return
    sid = doc.get("id")
    if isinstance(sid, str):
        if sid in seen:
            report.duplicates.append(Skipped(where, f"{sid[:40]!r}, first at {seen[sid]}"))
            return
        seen[sid] = where
    report.samples.append(messages)


def _region_answer(doc: Any, answer: str) -> bool:
    """The instruction reader's samples (``"answer_format": "regions"``, written by
    skypilot.instruction.reader_corpus) answer in its region language, checked by its grammar."""
    if not isinstance(doc, dict) or doc.get("answer_format") != "regions":
        return False
    return is_complete(answer)


def load_samples(path: str | Path) -> list[list[dict[str, str]]]:
    """The usable samples' ``messages`` (:func:`read_samples` without its report)."""
    return read_samples(path).samples


def check_messages(messages: Any, where: str) -> list[dict[str, str]]:
    if not isinstance(messages, list) or len(messages) < 2:
        raise DataError(f"{where}: expected 'messages' with a prompt and an assistant answer")
    for m in messages:
        if not isinstance(m, dict) or not isinstance(m.get("role"), str) or not isinstance(m.get("content"), str):
            raise DataError(f"{where}: every message needs a 'role' and a text 'content'")
    if messages[-1]["role"] != "assistant":
        raise DataError(f"{where}: the last message must be the assistant's answer, got {messages[-1]['role']!r}")
    if not messages[-1]["content"].strip():
        raise DataError(f"{where}: the assistant answer is empty")
    return [{"role": m["role"], "content": m["content"]} for m in messages]


def prompt_text(tokenizer: Any, messages: Sequence[dict[str, str]]) -> str:
    """The run-time prompt: chat template with the generation prompt, thinking off."""
    return tokenizer.apply_chat_template(
        list(messages), tokenize=False, add_generation_prompt=True, enable_thinking=False
    )


def end_of_turn_id(tokenizer: Any) -> int:
    """The token that ends the assistant's turn (``<|im_end|>`` for ChatML / Qwen3)."""
    tid = tokenizer.convert_tokens_to_ids("<|im_end|>") if "<|im_end|>" in tokenizer.get_vocab() else None
    if tid is None:
        tid = tokenizer.eos_token_id
    if tid is None:
        raise DataError("the tokenizer has neither <|im_end|> nor an eos token to end the answer")
    return int(tid)


def encode_samples(tokenizer: Any, samples: Iterable[Sequence[dict[str, str]]],
                   answer_format: str = "moves") -> list[EncodedSample]:
    """Token ids and labels for each sample (prompt masked). Batched through the fast
    tokenizer, so 20,000 samples take seconds. ``answer_format`` other than the paper's
    ``moves`` derives that format's sequence from the sample (:mod:`skypilot.llm.ego`)."""
    samples = list(samples)
    if answer_format != "moves":
        return _encode_ego(tokenizer, samples, answer_format)
    prompts = [prompt_text(tokenizer, s[:-1]) for s in samples]
    answers = [s[-1]["content"].strip() for s in samples]
    p_ids = tokenizer(prompts, add_special_tokens=False)["input_ids"]
    a_ids = tokenizer(answers, add_special_tokens=False)["input_ids"]
    eot = end_of_turn_id(tokenizer)
    out = []
    for p, a in zip(p_ids, a_ids):
        ids = list(p) + list(a) + [eot]
        out.append(EncodedSample(ids, [IGNORE_INDEX] * len(p) + list(a) + [eot]))
    return out


def sample_ids(tokenizer: Any, fmt: str, user_text: str, answer: str) -> tuple[list[int], list[int]]:
    """Input ids and labels (-100 on the prompt and every observation) of one stage-1 sample
    in the answer format ``fmt`` (:func:`skypilot.llm.ego.answer_sequence`), then end of turn."""
    ids, written = answer_sequence(tokenizer, fmt, user_text, answer)
    eot = end_of_turn_id(tokenizer)
    labels = [t if learned else IGNORE_INDEX for t, learned in zip(ids, written)]
    return ids + [eot], labels + [eot]


def _encode_ego(tokenizer: Any, samples: list[Sequence[dict[str, str]]], fmt: str) -> list[EncodedSample]:
    out = []
    for n, s in enumerate(samples):
        user = next((m["content"] for m in s if m["role"] == "user"), "")
        try:
            ids, labels = sample_ids(tokenizer, fmt, user, s[-1]["content"].strip())
        except EgoFormatError as exc:
            raise DataError(f"sample {n}: {exc}") from None
        out.append(EncodedSample(ids, labels))
    return out


def check_lengths(encoded: Sequence[EncodedSample], max_len: int) -> None:
    """Refuse a data set with a sample longer than the model's context (truncating would
    teach the model a cut-off plan or drop its end token)."""
    worst = max(range(len(encoded)), key=lambda i: len(encoded[i]))
    if len(encoded[worst]) > max_len:
        n_over = sum(1 for e in encoded if len(e) > max_len)
        raise DataError(
            f"sample {worst} is {len(encoded[worst])} tokens, longer than the model's context of {max_len} "
            f"({n_over} of {len(encoded)} samples are); use a model with a longer context or shorter samples"
        )


def check_move_alphabet(tokenizer: Any) -> dict[str, tuple[int, ...]]:
    """Each move must be one token of its own inside an answer (the constrained decoder masks
    per token): :func:`skypilot.llm.tokenizer.move_token_ids`, its refusal as a DataError."""
    try:
        found = move_token_ids(tokenizer)
    except Exception as exc:  # its own words say what is missing
        raise DataError(f"the tokenizer cannot encode the move alphabet: {exc}") from None
    return {str(k): tuple(int(i) for i in v) for k, v in dict(found).items()}
