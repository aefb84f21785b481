"""Map-aware constrained decoding: a model can only ever emit a valid walk.

A plan is moves ``N E E S`` (:mod:`skypilot.llm.prompts`); each move is one token (``"N"`` for the
first move of an answer, ``" N"`` after a move, :func:`skypilot.llm.tokenizer.move_token_ids`).
So the set of valid walks is a language over a handful of tokens, and whether a move is legal
depends only on the cell the walk is in. :class:`MapConstraint` precomputes, once per request,
where each move leads from every cell (``step_to[cell, move]``, -1 = obstacle, no-fly / avoid
cell or off the map) and which cells the plan must still cover. :class:`WalkTracker` keeps the
state of a batch of walks (cell, moves made, required cells left) in numpy arrays; every token
costs a few array look-ups, never a Python re-validation of the walk.

Rules per step, for every row of the batch:

* a move is allowed only into a flyable cell (free, not no-fly / avoid, inside the field);
* end of plan (EOS / ``<|im_end|>``) is allowed only once every required cell the walk can
  reach is covered, or when the move limit (horizon / ``max_moves``) is reached: then ONLY
  end is allowed; when no move is legal at all (a walled-in start) only end is allowed too;
* a row that has ended allows only end (``generate`` pads it anyway).

:class:`MapLogitsProcessor` is the ``transformers`` ``LogitsProcessor`` over the same tracker
(for ``model.generate``); :mod:`skypilot.llm.decode` runs the tracker in a lean loop of its own.
"""

from __future__ import annotations

from collections import deque
from collections.abc import Iterable, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

from skypilot.coverage import CoverageState
from skypilot.errors import RefusedInputError
from skypilot.grid import Cell, GridError, GridMap, check_start
from skypilot.llm.prompts import MOVE_DELTAS, MOVE_LETTERS
from skypilot.llm.tokenizer import TokenizerError, move_token_ids

# default move budget when neither a horizon nor max_moves is given: a covering walk on the
# Table I maps needs about 1.05-1.2 moves per free cell; 3x leaves room and still ends
DEFAULT_MOVES_PER_CELL = 3.0


class ConstraintError(RefusedInputError):
    """A constraint that cannot be built (tokenizer without single-token moves, bad start)."""


@dataclass(frozen=True)
class MoveTokens:
    """The token ids the decoder may emit: per move (N, E, S, W) the id of the first move of
    an answer (``"N"``) and of every later one (``" N"``), and the end-of-plan ids."""

    first: tuple[int, int, int, int]
    after: tuple[int, int, int, int]
    end: tuple[int, ...]

    @classmethod
    def from_tokenizer(cls, tokenizer: Any, extra_end: Iterable[int] = ()) -> MoveTokens:
        """From any tokenizer with single-token moves (the domain one, Qwen's BPE). End ids:
        the tokenizer's EOS and ``<|im_end|>`` (the chat turn's end), plus ``extra_end``."""

        try:
            ids = move_token_ids(tokenizer, strict=True)
        except TokenizerError as exc:
            raise ConstraintError(str(exc)) from None
        end: list[int] = []
        eos = getattr(tokenizer, "eos_token_id", None)
        for cand in (eos, _token_id(tokenizer, "<|im_end|>"), *extra_end):
            if cand is not None and int(cand) >= 0 and int(cand) not in end:
                end.append(int(cand))
        if not end:
            raise ConstraintError("tokenizer has no end-of-turn token (eos_token or <|im_end|>)")
        return cls(
            first=tuple(ids[m][1] for m in MOVE_LETTERS),  # type: ignore[arg-type]
            after=tuple(ids[m][0] for m in MOVE_LETTERS),  # type: ignore[arg-type]
            end=tuple(end),
        )

    @property
    def candidates(self) -> np.ndarray:
        """Every id the constraint can ever allow, sorted (ties in argmax break as in the full
        vocabulary), as one index array."""
        return np.array(sorted({*self.first, *self.after, *self.end}), dtype=np.int64)

    def letter(self, token_id: int) -> str | None:
        for table in (self.first, self.after):
            if token_id in table:
                return MOVE_LETTERS[table.index(token_id)]
        return None


def _token_id(tokenizer: Any, text: str) -> int | None:
    try:
        i = tokenizer.convert_tokens_to_ids(text)
    except (KeyError, ValueError, TypeError):
        return None
    unk = getattr(tokenizer, "unk_token_id", None)
    return None if i is None or (unk is not None and i == unk and text != getattr(tokenizer, "unk_token", None)) else int(i)


@dataclass(frozen=True)
class MapConstraint:
    """One request's map, coverage and limits as lookup tables over flat cell ids
    ``y * width + x``."""

    width: int
    height: int
    start: int  # flat id of the start cell
    step_to: np.ndarray  # [cells, 4] int32: where N, E, S, W lead, -1 = not allowed
    required: np.ndarray  # [cells] bool: must be covered (unvisited, reachable, asked for)
    max_moves: int

    @classmethod
    def build(
        cls,
        grid: GridMap,
        coverage: CoverageState | None,
        start: Cell,
        spec: Any = None,
        no_fly: Iterable[Cell] = (),
        max_moves: int | None = None,
        horizon: int | None = None,
        moves_per_cell: float = DEFAULT_MOVES_PER_CELL,
    ) -> MapConstraint:
        """The constraint of one planning request. Flyable = free, not no-fly, not a spec avoid
        cell. Required = flyable cells the start can reach that are unvisited and that the spec
        asks to cover (cover / focus; rapid and skip cells are not required). The move limit is
        ``min(horizon, max_moves)``; with neither, ``moves_per_cell`` x the required cells."""
        try:
            s = check_start(grid, start)
        except GridError as exc:
            raise ConstraintError(str(exc)) from None
        w, h = grid.width, grid.height
        flyable = ~np.asarray(grid.obstacles, dtype=bool)
        avoid = set(no_fly)
        if spec is not None and hasattr(spec, "avoid_cells"):
            avoid |= set(spec.avoid_cells())
        for x, y in avoid:
            if 0 <= x < w and 0 <= y < h:
                flyable[y, x] = False
        if not flyable[s[1], s[0]]:
            raise ConstraintError(f"start {s} is inside the no-fly zone")
        step_to = _step_table(flyable)
        reach = _reachable(step_to, s[1] * w + s[0])
        visited = np.zeros((h, w), dtype=bool) if coverage is None else np.asarray(coverage.visits) > 0
        required = reach & ~visited.reshape(-1)
        if spec is not None and hasattr(spec, "required_cells"):
            asked = np.zeros(w * h, dtype=bool)
            for x, y in spec.required_cells():
                if 0 <= x < w and 0 <= y < h:
                    asked[y * w + x] = True
            required &= asked
        sid = s[1] * w + s[0]
        required[sid] = False  # the drone is there
        limit = [int(v) for v in (max_moves, horizon) if v is not None and int(v) > 0]
        if not limit:
            limit = [max(4, int(np.ceil(moves_per_cell * max(int(required.sum()), 1))))]
        return cls(w, h, sid, step_to, required, min(limit))

    @property
    def required_count(self) -> int:
        return int(self.required.sum())

    def cell(self, flat: int) -> Cell:
        return (int(flat % self.width), int(flat // self.width))


def _step_table(flyable: np.ndarray) -> np.ndarray:
    """[cells, 4] destination of N, E, S, W from every cell (vectorised), -1 where not allowed."""
    h, w = flyable.shape
    ys, xs = np.mgrid[0:h, 0:w]
    table = np.full((h * w, 4), -1, dtype=np.int32)
    for k, m in enumerate(MOVE_LETTERS):
        dx, dy = MOVE_DELTAS[m]
        nx, ny = xs + dx, ys + dy
        inside = (nx >= 0) & (nx < w) & (ny >= 0) & (ny < h)
        ok = inside.copy()
        ok[inside] = flyable[ny[inside], nx[inside]]
        dest = (ny * w + nx).reshape(-1)
        table[:, k] = np.where(ok.reshape(-1), dest, -1)
    return table


def _reachable(step_to: np.ndarray, start: int) -> np.ndarray:
    seen = np.zeros(step_to.shape[0], dtype=bool)
    seen[start] = True
    queue = deque([start])
    while queue:
        c = queue.popleft()
        for d in step_to[c]:
            if d >= 0 and not seen[d]:
                seen[d] = True
                queue.append(int(d))
    return seen


class WalkTracker:
    """The state of ``batch`` walks under one constraint, and the tokens each may emit next.

    ``allowed()`` gives a [batch, K] bool matrix over ``candidates`` (K <= 10 ids);
    ``advance(tokens)`` consumes the token each row emitted. Everything is vectorised over the
    batch; the per-token cost is a few small numpy operations."""

    def __init__(self, constraint: MapConstraint, tokens: MoveTokens, batch: int = 1):
        self.constraint = constraint
        self.tokens = tokens
        self.batch = batch
        cand = tokens.candidates
        self.candidates = cand
        col = {int(t): i for i, t in enumerate(cand.tolist())}
        self._first_col = np.array([col[t] for t in tokens.first], dtype=np.int64)
        self._after_col = np.array([col[t] for t in tokens.after], dtype=np.int64)
        self._end_col = np.array([col[t] for t in tokens.end], dtype=np.int64)
        # per-cell masks over the candidates, built once: which move tokens each cell allows
        legal = constraint.step_to >= 0  # [cells, 4]
        self._mask_first = np.zeros((legal.shape[0], len(cand)), dtype=bool)
        self._mask_first[:, self._first_col] = legal
        self._mask_after = np.zeros_like(self._mask_first)
        self._mask_after[:, self._after_col] = legal
        self._has_move = legal.any(axis=1)
        self._end_only = np.zeros((1, len(cand)), dtype=bool)
        self._end_only[0, self._end_col] = True
        # token id -> move index (0..3), 4 = end, -1 = anything else (one array look-up per row)
        kind = np.full(int(cand.max()) + 1, -1, dtype=np.int64)
        kind[list(tokens.first)] = np.arange(4)
        kind[list(tokens.after)] = np.arange(4)
        kind[list(tokens.end)] = 4
        self._kind = kind
        n = constraint.step_to.shape[0]
        self.pos = np.full(batch, constraint.start, dtype=np.int64)
        self.steps = np.zeros(batch, dtype=np.int64)
        self.left = np.full(batch, constraint.required_count, dtype=np.int64)
        self.todo = np.broadcast_to(constraint.required, (batch, n)).copy()  # still to cover
        self.done = np.zeros(batch, dtype=bool)
        self.stopped_early = np.zeros(batch, dtype=bool)  # ended before covering everything
        self._moves = np.zeros((batch, constraint.max_moves), dtype=np.int8)

    # -- what may come next ------------------------------------------------------------------
    def allowed(self) -> np.ndarray:
        c = self.constraint
        if self.batch == 1:  # the decode loop's case: one table row and at most one OR
            n = int(self.steps[0])
            if self.done[0] or n >= c.max_moves:
                return self._end_only.copy()
            p = int(self.pos[0])
            row = (self._mask_first if n == 0 else self._mask_after)[p]
            if self.left[0] == 0 or not self._has_move[p]:  # type: ignore[index]  # an array of flags
                return (row | self._end_only[0])[None, :]
            return row[None, :].copy()
        first = (self.steps == 0)[:, None]
        out = np.where(first, self._mask_first[self.pos], self._mask_after[self.pos])  # [B, K], a copy
        stop = self.done | (self.steps >= c.max_moves)
        out &= ~stop[:, None]
        end_ok = stop | (self.left == 0) | ~out.any(axis=1)
        out[:, self._end_col] = end_ok[:, None]
        return out

    def revisit_bias(self, penalty: float) -> np.ndarray:
        """[batch, K] additive logit bias: ``-penalty`` on each move into a cell that is not
        still to cover (visited, or not asked for), 0 elsewhere. Optional and off by default:
        a soft, map-grounded preference (as in Grounded Decoding), not a rule; the mask alone
        decides what is allowed."""
        steps = self.steps
        dest = self.constraint.step_to[self.pos]  # [B, 4]
        rows = np.arange(self.batch)[:, None]
        fresh = (dest >= 0) & self.todo[rows, np.maximum(dest, 0)]
        move_bias = np.where(fresh, 0.0, -float(penalty)).astype(np.float32)
        out = np.zeros((self.batch, len(self.candidates)), dtype=np.float32)
        first = steps == 0
        out[np.ix_(first, self._first_col)] = move_bias[first]
        out[np.ix_(~first, self._after_col)] = move_bias[~first]
        return out

    def allowed_ids(self, row: int = 0) -> list[int]:
        return self.candidates[self.allowed()[row]].tolist()

    # -- consume ---------------------------------------------------------------------------
    def advance(self, tokens: Sequence[int] | np.ndarray) -> None:
        """Each row emitted ``tokens[row]``. A move token moves the walk (it must have been
        allowed: the caller masked with ``allowed()``); an end token ends the row; anything
        else (padding after the end) is ignored."""
        c = self.constraint
        if self.batch == 1:  # the decode loop's case: plain Python on one row is cheaper than numpy
            self._advance_one(int(tokens[0]))
            return
        toks = np.asarray(tokens, dtype=np.int64).reshape(-1)
        inside = (toks >= 0) & (toks < self._kind.shape[0])
        k = np.where(inside, self._kind[np.clip(toks, 0, self._kind.shape[0] - 1)], -1)
        active = ~self.done
        ended = active & (k == 4)
        mv = active & (k >= 0) & (k < 4)
        if mv.any():
            rows = np.flatnonzero(mv)
            km = k[rows]
            dest = c.step_to[self.pos[rows], km]
            bad = (dest < 0) | (self.steps[rows] >= c.max_moves)
            if bad.any():  # unreachable when the caller masks with allowed(); never corrupt the state
                b = int(rows[np.argmax(bad)])
                raise ConstraintError(f"row {b}: move {MOVE_LETTERS[int(k[b])]} from {c.cell(int(self.pos[b]))} "
                                      f"after {int(self.steps[b])} moves is not allowed")
            self._moves[rows, self.steps[rows]] = km
            self.pos[rows] = dest
            self.steps[rows] += 1
            fresh = self.todo[rows, dest]
            self.todo[rows, dest] = False
            self.left[rows] -= fresh
        if ended.any():
            self.done |= ended
            self.stopped_early |= ended & (self.left > 0)

    def _advance_one(self, t: int) -> None:
        if self.done[0]:
            return
        k = int(self._kind[t]) if 0 <= t < self._kind.shape[0] else -1
        if k == 4:
            self.done[0] = True
            self.stopped_early[0] = self.left[0] > 0
            return
        if k < 0:
            return
        c = self.constraint
        p, n = int(self.pos[0]), int(self.steps[0])
        dest = int(c.step_to[p, k])
        if dest < 0 or n >= c.max_moves:
            raise ConstraintError(f"move {MOVE_LETTERS[k]} from {c.cell(p)} after {n} moves is not allowed")
        self._moves[0, n] = k
        self.pos[0] = dest
        self.steps[0] = n + 1
        if self.todo[0, dest]:
            self.todo[0, dest] = False
            self.left[0] -= 1

    # -- results ---------------------------------------------------------------------------
    def move_indices(self, row: int = 0) -> list[int]:
        return self._moves[row, : int(self.steps[row])].tolist()

    def letters(self, row: int = 0) -> list[str]:
        return [MOVE_LETTERS[k] for k in self.move_indices(row)]

    def cells(self, row: int = 0) -> list[Cell]:
        """The cells row ``row`` has flown (start excluded)."""
        c = self.constraint
        out: list[Cell] = []
        p = c.start
        for k in self.move_indices(row):
            p = int(c.step_to[p, k])
            out.append(c.cell(p))
        return out

    def complete(self, row: int = 0) -> bool:
        return bool(self.left[row] == 0)


class MapLogitsProcessor:
    """``transformers`` ``LogitsProcessor``: masks every token but the allowed moves / end.

    Batch-aware (one walk per row, all rows under the same map). It learns the prompt length
    on its first call and from then on consumes the tokens ``generate`` appended since the last
    call, so one instance serves one ``generate`` call (greedy or sampled; beam search reorders
    rows and is not supported)."""

    def __init__(self, constraint: MapConstraint, tokens: MoveTokens, batch: int = 1, revisit_penalty: float = 0.0):
        self.tracker = WalkTracker(constraint, tokens, batch)
        self.revisit_penalty = float(revisit_penalty)
        self._seen: int | None = None
        self._cand_t: Any = None

    def __call__(self, input_ids: Any, scores: Any) -> Any:
        import torch

        if input_ids.shape[0] != self.tracker.batch:
            raise ConstraintError(f"processor built for batch {self.tracker.batch}, got {input_ids.shape[0]} rows")
        if self._seen is None:
            self._seen = int(input_ids.shape[1])
        else:
            self.consume(input_ids)
        if self._cand_t is None or self._cand_t.device != scores.device:
            self._cand_t = torch.as_tensor(self.tracker.candidates, device=scores.device)
        allowed = torch.as_tensor(self.tracker.allowed(), device=scores.device)
        keep = scores.index_select(1, self._cand_t)
        if self.revisit_penalty:
            keep = keep + torch.as_tensor(self.tracker.revisit_bias(self.revisit_penalty), device=scores.device, dtype=keep.dtype)
        out = torch.full_like(scores, float("-inf"))
        out[:, self._cand_t] = torch.where(allowed, keep, torch.full_like(keep, float("-inf")))
        return out

    def consume(self, sequences: Any) -> None:
        """Advance the walks over the tokens of ``sequences`` not seen yet (``generate`` never
        shows the processor its last token: call this on its output to finish the walks)."""
        length = int(sequences.shape[1])
        if self._seen is not None and length > self._seen:
            new = sequences[:, self._seen:length].cpu().numpy()
            for j in range(new.shape[1]):
                self.tracker.advance(new[:, j])
            self._seen = length


def logits_processor_list(constraint: MapConstraint, tokens: MoveTokens, batch: int = 1,
                          revisit_penalty: float = 0.0) -> Any:
    """A ``LogitsProcessorList`` holding one fresh :class:`MapLogitsProcessor` (for generate;
    transformers calls its processors by duck typing, so this module needs no transformers
    import until here)."""
    from transformers import LogitsProcessorList

    return LogitsProcessorList([MapLogitsProcessor(constraint, tokens, batch, revisit_penalty)])


__all__ = ["ConstraintError", "MapConstraint", "MapLogitsProcessor", "MoveTokens", "WalkTracker",
           "logits_processor_list"]
