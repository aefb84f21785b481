"""The egocentric answer format (``ego``) for models trained here: the decoder tells the model
what it sees after every move, so the model never has to integrate its own position.

With the paper's bare move string a model must count its own moves to know its cell; the small
model trained on this CPU did not learn that. In this format the map-aware decoder (which
tracks the walk anyway, :class:`~skypilot.llm.constrained.WalkTracker`) injects after each
move forced observation tokens: ``<oNESWh>`` (each neighbour 0 blocked, 1 nothing to cover,
2 to cover; ``h``: ``L`` when a neighbour is to cover, else the first move of a shortest path
to the nearest such cell, or ``D`` when none is left) and, with diagonals, ``<dABCD>``. The
model chooses only the moves and the end; no loss falls on observation tokens.

Training derives the form from stage-1 samples (:func:`sample_from_messages`), so stage 1 keeps
writing the paper's prompt. A model directory stores the format it speaks (:data:`FORMAT_FILE`);
without that file it is the paper's format. More: docs/training.md.
"""

from __future__ import annotations

import itertools
import json
import re
from collections import deque
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from skypilot.errors import RefusedInputError
from skypilot.llm.constrained import _reachable, _step_table
from skypilot.llm.prompts import MOVE_DELTAS, MOVE_LETTERS
from skypilot.llm.tokenizer import tiny_tokenizer

FORMAT_FILE = "skypilot_format.json"
FORMATS = ("moves", "ego", "ego-diag")  # moves: the paper's bare move string
BLOCKED, DONE, TODO = 0, 1, 2
HINTS = ("N", "E", "S", "W", "L", "D")
DIAG_DELTAS: tuple[tuple[int, int], ...] = ((1, 1), (1, -1), (-1, -1), (-1, 1))  # NE, SE, SW, NW
FLYABLE_MARKS = frozenset(".oFRK@")
TODO_MARKS = frozenset(".F")  # to cover and search carefully; rapid (R) and skip (K) are not required


class EgoFormatError(RefusedInputError):
    """A sample or a tokenizer the egocentric format cannot use."""


def near_token(states: Sequence[int], hint: str) -> str:
    return "<o" + "".join(str(int(s)) for s in states) + hint + ">"


def diag_token(states: Sequence[int]) -> str:
    return "<d" + "".join(str(int(s)) for s in states) + ">"


def observation_vocabulary(fmt: str) -> list[str]:
    """Every observation token of ``fmt`` (486 near tokens, plus 81 diagonal ones)."""
    out = [near_token(s, h) for s in itertools.product(range(3), repeat=4) for h in HINTS]
    if fmt == "ego-diag":
        out += [diag_token(s) for s in itertools.product(range(3), repeat=4)]
    return out


def ego_tokenizer(fmt: str = "ego", model_max_length: int = 2048) -> Any:
    """The from-scratch tokenizer (:func:`skypilot.llm.tokenizer.tiny_tokenizer`) plus one token
    per observation of ``fmt``."""
    from tokenizers import AddedToken  # noqa: PLC0415

    check_format(fmt)
    tok = tiny_tokenizer(model_max_length=model_max_length)
    tok.add_tokens([AddedToken(t, normalized=False, special=False) for t in observation_vocabulary(fmt)])
    return tok


def check_format(fmt: str) -> str:
    if fmt not in FORMATS:
        raise EgoFormatError(f"answer_format must be one of {', '.join(FORMATS)}, got {fmt!r}")
    return fmt


def read_format(model_dir: str | Path) -> str:
    """The answer format a model directory speaks (``moves`` without a format file)."""
    p = Path(model_dir) / FORMAT_FILE
    if not p.is_file():
        return "moves"
    try:
        fmt = json.loads(p.read_text(encoding="utf-8")).get("answer_format", "moves")
    except (json.JSONDecodeError, AttributeError) as exc:
        raise EgoFormatError(f"{p}: not a format file ({exc})") from None
    return check_format(str(fmt))


def write_format(model_dir: str | Path, fmt: str) -> Path | None:
    """Record ``fmt`` in the directory (nothing for the paper's format: no file = ``moves``)."""
    check_format(fmt)
    p = Path(model_dir) / FORMAT_FILE
    if fmt == "moves":
        return None
    doc = {"answer_format": fmt, "doc": "skypilot.llm.ego: observation tokens after every move, forced by the decoder"}
    p.write_text(json.dumps(doc, indent=2) + "\n", encoding="utf-8")
    return p


# --- the map as tables --------------------------------------------------------------------------
def diag_table(flyable: np.ndarray) -> np.ndarray:
    """[cells, 4] flat ids of the NE, SE, SW, NW cells, -1 where blocked or off the map."""
    h, w = flyable.shape
    ys, xs = np.mgrid[0:h, 0:w]
    out = np.full((h * w, 4), -1, dtype=np.int32)
    for k, (dx, dy) in enumerate(DIAG_DELTAS):
        nx, ny = xs + dx, ys + dy
        inside = (nx >= 0) & (nx < w) & (ny >= 0) & (ny < h)
        ok = inside.copy()
        ok[inside] = flyable[ny[inside], nx[inside]]
        out[:, k] = np.where(ok.reshape(-1), (ny * w + nx).reshape(-1), -1)
    return out


def _hint(step_to: np.ndarray, todo: np.ndarray, pos: int, near: Sequence[int]) -> str:
    if TODO in near:
        return "L"
    if not todo.any():
        return "D"
    # BFS from pos; the first move of the path to the nearest cell still to cover
    first = {}
    queue: deque[int] = deque()
    seen = {pos}
    for k in range(4):
        d = int(step_to[pos, k])
        if d >= 0 and d not in seen:
            seen.add(d)
            first[d] = k
            queue.append(d)
    while queue:
        c = queue.popleft()
        if todo[c]:
            return MOVE_LETTERS[first[c]]
        for d in step_to[c]:
            d = int(d)
            if d >= 0 and d not in seen:
                seen.add(d)
                first[d] = first[c]
                queue.append(d)
    return "D"  # what is left cannot be reached


@dataclass
class EgoCodec:
    """Observation tokens of one map: ``observe(todo, pos)`` -> token ids to inject."""

    fmt: str
    step_to: np.ndarray  # [cells, 4] as MapConstraint.step_to
    diag_to: np.ndarray  # [cells, 4]
    near_ids: dict[str, int]
    diag_ids: dict[str, int]

    @classmethod
    def build(cls, fmt: str, step_to: np.ndarray, flyable: np.ndarray, tokenizer: Any) -> EgoCodec:
        near_ids, diag_ids = observation_ids(tokenizer, fmt)
        return cls(fmt, step_to, diag_table(flyable), near_ids, diag_ids)

    def observe_tokens(self, todo: np.ndarray, pos: int) -> list[str]:
        near = [BLOCKED if d < 0 else (TODO if todo[d] else DONE) for d in self.step_to[pos].tolist()]
        out = [near_token(near, _hint(self.step_to, todo, pos, near))]
        if self.fmt == "ego-diag":
            out.append(diag_token([BLOCKED if d < 0 else (TODO if todo[d] else DONE) for d in self.diag_to[pos].tolist()]))
        return out

    def observe(self, todo: np.ndarray, pos: int) -> list[int]:
        toks = self.observe_tokens(todo, pos)
        return [self.near_ids[toks[0]], *([self.diag_ids[toks[1]]] if len(toks) > 1 else [])]


def observation_ids(tokenizer: Any, fmt: str) -> tuple[dict[str, int], dict[str, int]]:
    """Token ids of the observation vocabulary; EgoFormatError when the tokenizer lacks one."""
    vocab = tokenizer.get_vocab()
    near: dict[str, int] = {}
    diag: dict[str, int] = {}
    for t in observation_vocabulary(fmt):
        if t not in vocab:
            raise EgoFormatError(f"the tokenizer has no observation token {t} (format {fmt}): "
                                 "train with answer_format set, or use the paper's format")
        (diag if t.startswith("<d") else near)[t] = int(vocab[t])
    return near, diag


def prefix_ids(tokenizer: Any) -> list[int]:
    """The generation prompt of the format: ``<|im_start|>assistant\\n`` (the observation follows)."""
    return list(tokenizer.encode("<|im_start|>assistant\n", add_special_tokens=False))


# --- training samples from the paper's A1 prompt -----------------------------------------------
_MAP_HEAD = re.compile(r"Map: (\d+) x (\d+) cells")
_DRONE = re.compile(r"Drone at \((\d+), (\d+)\)")


@dataclass(frozen=True)
class ParsedState:
    width: int
    height: int
    flyable: np.ndarray  # [h, w] bool
    todo: np.ndarray  # [h * w] bool: required, reachable, not the start
    start: int  # flat id


def parse_a1(user_text: str) -> ParsedState:
    """The map, coverage and start of an A1 prompt (:func:`skypilot.llm.prompts.user_prompt`)."""
    head, drone = _MAP_HEAD.search(user_text), _DRONE.search(user_text)
    if head is None or drone is None:
        raise EgoFormatError("not an A1 prompt: no 'Map: W x H cells' or 'Drone at (x, y)' line")
    w, h = int(head.group(1)), int(head.group(2))
    lines = user_text.splitlines()
    rows: dict[int, str] = {}
    for line in lines:
        m = re.fullmatch(r"\s*(\d+) (\S+)", line)
        if m and len(m.group(2)) == w and set(m.group(2)) <= set(".oFRK@#X"):
            rows[int(m.group(1))] = m.group(2)
    if sorted(rows) != list(range(h)):
        raise EgoFormatError(f"A1 prompt map has rows {sorted(rows)[:5]}..., expected y = 0..{h - 1}")
    marks = np.array([list(rows[y]) for y in range(h)])  # [y, x]
    flyable = np.isin(marks, list(FLYABLE_MARKS))
    sx, sy = int(drone.group(1)), int(drone.group(2))
    if not (0 <= sx < w and 0 <= sy < h) or marks[sy, sx] != "@":
        raise EgoFormatError(f"drone ({sx}, {sy}) is not the '@' of the map")
    step_to = _step_table(flyable)
    start = sy * w + sx
    todo = np.isin(marks, list(TODO_MARKS)).reshape(-1) & _reachable(step_to, start)
    todo[start] = False
    return ParsedState(w, h, flyable, todo, start)


def answer_sequence(tokenizer: Any, fmt: str, user_text: str, answer: str) -> tuple[list[int], list[bool]]:
    """The token ids of one stage-1 sample in ``fmt`` after its chat prompt, and which of them
    the model writes: prefix, first observation, then per move the move token and its
    observation. Only the move tokens are the model's (True); the prefix and every observation
    come from the decoder. The end of turn is the caller's (:func:`skypilot.train.data.sample_ids`)."""
    st = parse_a1(user_text)
    step_to = _step_table(st.flyable)
    codec = EgoCodec.build(fmt, step_to, st.flyable, tokenizer)
    move_ids = {m: tokenizer.convert_tokens_to_ids(" " + m) for m in MOVE_LETTERS}
    todo = st.todo.copy()
    pos = st.start
    ids = prefix_ids(tokenizer) + codec.observe(todo, pos)
    written = [False] * len(ids)
    for i, m in enumerate(answer.split()):
        if m not in MOVE_DELTAS:
            raise EgoFormatError(f"answer word {i + 1} {m[:10]!r} is not a move N E S W")
        dest = int(step_to[pos, MOVE_LETTERS.index(m)])
        if dest < 0:
            raise EgoFormatError(f"answer move {i + 1} ({m}) leaves the flyable map")
        pos = dest
        todo[pos] = False
        obs = codec.observe(todo, pos)
        ids += [move_ids[m], *obs]
        written += [True] + [False] * len(obs)
    return ids, written


__all__ = ["BLOCKED", "DONE", "EgoCodec", "EgoFormatError", "FORMATS", "FORMAT_FILE", "HINTS", "TODO",
           "check_format", "diag_table", "ego_tokenizer", "observation_ids", "observation_vocabulary", "parse_a1",
           "prefix_ids", "read_format", "answer_sequence", "write_format"]
