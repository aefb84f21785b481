"""The ``llm`` planner: a fine-tuned language model plans the path, the map keeps it valid.

Pipeline per request (the paper's stage 2, Sec. III-C, made safe):

1. the A1 prompt that stage 1 writes into the training set (:func:`skypilot.llm.prompts.
   build_messages` on the :class:`~skypilot.llm.backend.PlanningContext`), rendered by the
   model's own chat template in non-thinking mode;
2. constrained generation (:mod:`skypilot.llm.constrained`, :mod:`skypilot.llm.decode`): only
   moves into flyable cells, end only when every required cell is covered or at the limit;
3. the validator (:func:`skypilot.coverage.validate_plan`), whatever the decoder;
4. repair when the validator objects (only possible with ``constrained=False``): one A2
   retry with the validator's feedback, else the grounded planner's plan. When the model
   stops short of covering everything (its move limit), grounded completes the walk from
   the model's last newly covered cell (the moves after it covered nothing and are dropped).

So the planner never returns an invalid plan. ``Plan.planner`` names the path that produced
it (``llm``, ``llm+repair``, ``llm+grounded``, ``llm+repair+grounded``, ``grounded (llm
fallback)``) and ``extras`` carries the token counts and rates. The model is loaded once per
directory and process (:func:`load_planner_model`, reading it with
:func:`skypilot.llm.loading.load_model`), not per request.
"""

from __future__ import annotations

import threading
import time
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Any

import numpy as np

from skypilot.coverage import CoverageState, metrics_from_visits, validate_plan
from skypilot.errors import RefusedInputError
from skypilot.grid import Cell, GridMap, check_start
from skypilot.llm.backend import Action, PlanningContext
from skypilot.llm.constrained import ConstraintError, MapConstraint, MoveTokens, WalkTracker
from skypilot.llm.decode import decode, decode_ego, decode_ego_best, generate_hf, prompt_ids, torch_threads
from skypilot.llm.ego import EgoCodec, EgoFormatError, diag_table, observation_ids, prefix_ids, read_format
from skypilot.llm.loading import ModelLoadError, load_model, load_tokenizer
from skypilot.llm.prompts import build_messages, parse_plan
from skypilot.planners.base import Plan
from skypilot.planners.grounded import GroundedPlanner
from skypilot.planners.mission import mission_stages, sweep_waypoints
from skypilot.planners.problem import build_problem

DECODERS = ("lean", "generate")


@dataclass
class LoadedModel:
    """A model directory in memory: model, tokenizer, its move tokens and a generation lock."""

    path: str
    model: Any
    tokenizer: Any
    tokens: Any  # MoveTokens
    device: str
    parameters: int
    load_s: float
    lock: threading.Lock = field(default_factory=threading.Lock)
    answer_format: str = "moves"  # what the directory's skypilot_format.json says (skypilot.llm.ego)
    observation_ids: tuple[dict[str, int], dict[str, int]] | None = None  # the ego formats' tokens


_MODELS: dict[tuple[str, float], LoadedModel] = {}
_MODELS_LOCK = threading.Lock()


def load_planner_model(model_dir: str | Path, device: str = "auto") -> LoadedModel:
    """Load (once per process: cached by resolved path and config time) a causal LM and its
    tokenizer from a local directory, offline. ValueError with the reason when the directory
    is missing, is not a model, or its tokenizer cannot spell a move as one token."""
    p = Path(model_dir).expanduser()
    if not str(model_dir).strip():
        raise RefusedInputError("planner llm needs a model directory (--model DIR / model=DIR / the node's model_dir)")
    if not p.is_dir():
        raise RefusedInputError(f"model directory {p} does not exist")
    cfg = p / "config.json"
    if not cfg.is_file():
        raise RefusedInputError(f"{p} is not a model directory (no config.json)")
    key = (str(p.resolve()), cfg.stat().st_mtime)
    with _MODELS_LOCK:
        hit = _MODELS.get(key)
        if hit is not None:
            return hit
        t0 = time.perf_counter()
        import torch
        from transformers.utils import logging as hf_logging

        hf_logging.disable_progress_bar()  # one model load is not a long job: no bar on the CLI
        dev = ("cuda" if torch.cuda.is_available() else "cpu") if device == "auto" else device
        dtype = torch.bfloat16 if dev.startswith("cuda") and torch.cuda.is_bf16_supported() else torch.float32
        try:
            tok = load_tokenizer(p)
            model = load_model(p, dtype=dtype, device=dev).eval()
        except ModelLoadError as exc:
            raise RefusedInputError(str(exc)) from None
        try:
            gen_eos = getattr(model.generation_config, "eos_token_id", None)
            extra = [gen_eos] if isinstance(gen_eos, int) else list(gen_eos or [])
            tokens = MoveTokens.from_tokenizer(tok, extra_end=extra)
            fmt = read_format(p)
            obs = observation_ids(tok, fmt) if fmt != "moves" else None
        except (ConstraintError, EgoFormatError) as exc:
            raise RefusedInputError(f"{p}: {exc}") from None
        if fmt != "moves":  # every move follows an observation token: always the " N" spelling
            tokens = MoveTokens(first=tokens.after, after=tokens.after, end=tokens.end)
        lm = LoadedModel(str(p), model, tok, tokens, dev, sum(q.numel() for q in model.parameters()),
                         time.perf_counter() - t0, answer_format=fmt, observation_ids=obs)
        _MODELS[key] = lm
        return lm


@dataclass
class Attempt:
    """One generation: what it gave and what the validator said."""

    cells: list[Cell]
    problems: list[str]
    complete: bool | None
    prompt_tokens: int
    new_tokens: int
    seconds: float
    tokens_per_s: float
    text: str


@dataclass
class LLMPlanner:
    """Plans with a causal LM from ``model`` (a local directory). ``constrained`` masks the
    decoder with the map (the default; False is the ablation's unconstrained row: the
    validator and repair still keep the output valid). ``decoder``: ``lean`` (our KV-cache
    loop) or ``generate`` (``model.generate`` with the logits processor)."""

    model: str = ""
    name: str = "llm"
    constrained: bool = True
    decoder: str = "lean"
    temperature: float = 0.0  # 0 = greedy: the same plan for the same map and seed
    top_k: int = 20
    top_p: float = 0.8
    seed: int = 0
    max_moves: int | None = None  # limit per plan; None = moves_per_cell x the cells to cover
    moves_per_cell: float = 3.0
    max_new_tokens: int = 2048  # unconstrained generations stop here at the latest
    revisit_penalty: float = 0.0  # > 0: soft logit penalty on moves into covered cells (off: the model's own choice)
    samples: int = 1  # egocentric models, constrained: > 1 = best of this many walks (greedy + sampled), batched
    sample_temperature: float = 0.7
    repair: bool = True  # one A2 retry with the validator's feedback before falling back
    complete_with_grounded: bool = True  # a walk the model left short is completed by grounded
    trim_wander: bool = True  # ... from the model's last newly covered cell (the moves after it gained nothing)
    c1: float = 1.0
    c2: float = 0.0
    c3: float = 1.0
    device: str = "auto"
    threads: int = 1  # torch threads while generating (0 = torch's default); see decode.torch_threads
    search_nodes: int | None = None  # grounded's completion / fallback: its kernel nodes (a fixed effort either way); None = its default effort

    def __post_init__(self) -> None:
        if self.decoder not in DECODERS:
            raise RefusedInputError(f"decoder must be one of {', '.join(DECODERS)}, got {self.decoder!r}")
        self._grounded()  # its settings (search_nodes) are checked here, not at the first completion
        if self.model:
            self.lm = load_planner_model(self.model, self.device)  # at construction: the node loads it at start

    # -- one generation ------------------------------------------------------------------------
    def _generate(self, lm: LoadedModel, ctx: PlanningContext, constraint: Any) -> Attempt:
        tracker = WalkTracker(constraint, lm.tokens) if self.constrained else None
        if lm.answer_format != "moves":
            res = self._generate_ego(lm, ctx, constraint)
        else:
            ids = prompt_ids(lm.tokenizer, build_messages(ctx))
            run = decode if self.decoder == "lean" else generate_hf
            with lm.lock, torch_threads(self.threads):
                res = run(lm.model, ids, lm.tokens, tracker, max_new_tokens=self.max_new_tokens,
                          temperature=self.temperature, top_k=self.top_k, top_p=self.top_p, seed=self.seed,
                          tokenizer=lm.tokenizer, revisit_penalty=self.revisit_penalty if tracker is not None else 0.0)
        if tracker is not None:
            cells, extra = res.cells, []
        else:
            parsed = parse_plan(res.text, ctx.start, max_moves=constraint.max_moves)
            cells, extra = parsed.cells, parsed.feedback()
        problems = extra + validate_plan(ctx.grid, ctx.start, cells, no_fly=ctx.no_fly)
        complete = res.complete if tracker is not None else None
        return Attempt(cells, problems, complete, res.prompt_tokens, res.new_tokens, res.total_s,
                       res.tokens_per_s, res.text)

    def _generate_ego(self, lm: LoadedModel, ctx: PlanningContext, constraint: Any) -> Any:
        """One generation in the egocentric format: the decoder injects the observations (the
        A1 text is not this model's input; the map reaches it through them)."""

        flyable = ~np.asarray(ctx.grid.obstacles, dtype=bool)
        for x, y in ctx.no_fly:
            if 0 <= x < ctx.grid.width and 0 <= y < ctx.grid.height:
                flyable[y, x] = False
        near, diag = lm.observation_ids  # type: ignore[misc]  # set for egocentric models
        codec = EgoCodec(lm.answer_format, constraint.step_to, diag_table(flyable), near, diag)
        if self.samples > 1 and self.constrained:
            with lm.lock, torch_threads(self.threads):
                return decode_ego_best(lm.model, prefix_ids(lm.tokenizer), lm.tokens,
                                       WalkTracker(constraint, lm.tokens, batch=self.samples), codec,
                                       temperature=self.sample_temperature, top_k=self.top_k, top_p=0.95, seed=self.seed)
        with lm.lock, torch_threads(self.threads):
            return decode_ego(lm.model, prefix_ids(lm.tokenizer), lm.tokens, WalkTracker(constraint, lm.tokens), codec,
                              constrained=self.constrained, max_new_tokens=self.max_new_tokens,
                              temperature=self.temperature, top_k=self.top_k, top_p=self.top_p, seed=self.seed,
                              tokenizer=lm.tokenizer)

    def _generate_staged(self, lm: LoadedModel, ctx: PlanningContext, constraint: Any) -> Attempt:
        """An instruction's tasks one after the other (the mission planner's stages: its order,
        focus before cover): per stage the observations call only that stage's cells "to
        cover", so the egocentric model sweeps them before it moves on. Rapid stages are
        passes, not sweeps: none of their cells is required."""

        flyable = frozenset(c for c in ctx.grid.free_cells() if c not in ctx.no_fly)
        w = ctx.grid.width
        todo = constraint.required.copy()
        cells: list[tuple[int, int]] = []
        cur, parts = constraint.start, []
        for stage in mission_stages(ctx.spec, flyable):  # type: ignore[arg-type]  # only called with a spec
            if len(cells) >= constraint.max_moves:
                break
            mask = np.zeros_like(todo)
            for x, y in stage.cells:
                mask[y * w + x] = True
            mask &= todo
            if not mask.any():
                continue
            # this stage's own budget, inside what the request allows (horizon / max_moves)
            limit = min(max(4, int(np.ceil(self.moves_per_cell * int(mask.sum())))), constraint.max_moves - len(cells))
            sub = replace(constraint, start=cur, required=mask, max_moves=limit)
            part = self._generate(lm, replace(ctx, start=constraint.cell(cur)), sub)
            parts.append(part)
            if part.problems:  # unconstrained and invalid: the whole answer is judged as such
                cells += part.cells
                break
            for x, y in part.cells:
                todo[y * w + x] = False
            cells += part.cells
            if cells:
                cur = cells[-1][1] * w + cells[-1][0]
            if len(cells) >= constraint.max_moves:
                break
        problems = [p for a in parts for p in a.problems] or validate_plan(ctx.grid, ctx.start, cells, no_fly=ctx.no_fly)
        secs = sum(a.seconds for a in parts)
        new = sum(a.new_tokens for a in parts)
        return Attempt(cells, problems, not todo.any(), sum(a.prompt_tokens for a in parts), new, secs,
                       new / secs if secs > 0 else 0.0, " ".join(a.text for a in parts))

    # -- the planner protocol -------------------------------------------------------------------
    def plan(
        self,
        grid: GridMap,
        coverage: CoverageState | None,
        start: Cell,
        spec: Any = None,
        horizon: int | None = None,
        no_fly: frozenset[Cell] = frozenset(),
    ) -> Plan:
        t0 = time.perf_counter()
        start = check_start(grid, start)
        # the same input checks (and GridError messages) as every other planner: walled-in free
        # cells, a start in the no-fly zone, a coverage array of another size
        build_problem(grid, coverage, start, no_fly, spec=spec)
        coverage = CoverageState.empty(grid) if coverage is None else coverage
        avoid = frozenset(no_fly) | (frozenset(spec.avoid_cells()) if spec is not None and hasattr(spec, "avoid_cells") else frozenset())
        lm = self.lm if self.model else load_planner_model(self.model)  # raises the clear "needs a model" error
        try:
            constraint = MapConstraint.build(grid, coverage, start, spec, avoid, self.max_moves, horizon,
                                             self.moves_per_cell)
        except ConstraintError as exc:
            raise RefusedInputError(str(exc)) from None
        extras: dict[str, Any] = {"model_dir": lm.path, "constrained": self.constrained, "decoder": self.decoder,
                                  "required_cells": constraint.required_count, "max_moves": constraint.max_moves}
        if constraint.required_count == 0:
            return self._finish(grid, coverage, start, spec, [], "llm", t0, "nothing left to cover", extras)
        ctx = PlanningContext(grid, coverage, start, Action.GENERATE, spec, avoid, horizon=horizon)
        staged = lm.answer_format != "moves" and spec is not None and hasattr(spec, "tasks_in_order")
        attempts = [self._generate_staged(lm, ctx, constraint) if staged else self._generate(lm, ctx, constraint)]
        path = "llm"
        if attempts[-1].problems and self.repair:
            retry = PlanningContext(grid, coverage, start, Action.REGENERATE, spec, avoid, plan=attempts[-1].cells,
                                    feedback=tuple(attempts[-1].problems), horizon=horizon)
            attempts.append(self._generate(lm, retry, constraint))
            path = "llm+repair"
        last = attempts[-1]
        extras.update(
            attempts=len(attempts),
            prompt_tokens=sum(a.prompt_tokens for a in attempts),
            new_tokens=sum(a.new_tokens for a in attempts),
            tokens_per_s=round(sum(a.new_tokens for a in attempts) / max(sum(a.seconds for a in attempts), 1e-9), 1),
            generation_s=round(sum(a.seconds for a in attempts), 4),
            model_valid=not attempts[0].problems,
            model_problems=attempts[0].problems[:5],
        )
        if last.problems:  # the model could not make a valid plan: grounded's, and say why
            g = self._grounded().plan(grid, coverage, start, spec=spec, horizon=horizon, no_fly=avoid)
            why = "; ".join(last.problems[:3])
            extras.update(model_moves=0, grounded_moves=len(g.cells))
            return self._finish(grid, coverage, start, spec, list(g.cells), "grounded (llm fallback)", t0,
                                f"model plan rejected by the validator ({why}); flying grounded's plan", extras)
        cells = list(last.cells)
        if horizon is not None:
            cells = cells[:horizon]
        extras["model_moves"] = len(cells)
        note = f"{len(cells)} moves from the model"
        short = horizon is None or len(cells) < horizon
        if self.complete_with_grounded and short and self._left(grid, coverage, start, cells, constraint):
            cells, more = self._complete(ctx, constraint, cells, extras)
            note += more
            path += "+grounded"
        if path == "llm+repair" or path == "llm+repair+grounded":
            note = f"first answer invalid ({'; '.join(attempts[0].problems[:2])}), A2 retry valid; " + note
        return self._finish(grid, coverage, start, spec, cells, path, t0, note, extras)

    # -- helpers ------------------------------------------------------------------------------
    def _complete(self, ctx: PlanningContext, constraint: Any, cells: list[Cell], extras: dict[str, Any]) -> tuple[list[Cell], str]:
        """The model's moves (trimmed of a wander that covered nothing new) followed by grounded's
        plan for what is left (within what is left of the horizon): (cells, the note's addition).
        ``ctx``: the request (grid, coverage, start, spec, cells to avoid, horizon)."""
        grid, coverage, start, horizon = ctx.grid, ctx.coverage, ctx.start, ctx.horizon
        note = ""
        if self.trim_wander:  # moves after the last newly covered cell gained nothing: grounded goes on from there
            keep = self._last_fresh(grid, cells, constraint)
            if keep < len(cells):
                note += f", the last {len(cells) - keep} covered nothing new and were dropped"
                extras["trimmed_moves"] = len(cells) - keep
                cells = cells[:keep]
                extras["model_moves"] = keep
        end = cells[-1] if cells else start
        after = coverage.copy()
        after.visit(start)
        for c in cells:
            after.visit(c)
        g = self._grounded().plan(grid, after, end, spec=ctx.spec,
                                  horizon=None if horizon is None else horizon - len(cells), no_fly=ctx.no_fly)
        extras["grounded_moves"] = len(g.cells)
        note += f", stopped short of complete coverage: grounded completed it with {len(g.cells)} more"
        return cells + list(g.cells), note

    def _grounded(self) -> Any:
        return GroundedPlanner(c1=self.c1, c2=self.c2, search_nodes=self.search_nodes)

    @staticmethod
    def _last_fresh(grid: GridMap, cells: list[Cell], constraint: Any) -> int:
        """Length of the prefix of ``cells`` that ends with its last newly covered cell."""
        todo = constraint.required.copy()
        keep = 0
        for i, (x, y) in enumerate(cells, start=1):
            if todo[y * grid.width + x]:
                todo[y * grid.width + x] = False
                keep = i
        return keep

    @staticmethod
    def _left(grid: GridMap, coverage: CoverageState, start: Cell, cells: list[Cell], constraint: Any) -> bool:
        """Whether required cells remain after flying ``cells``."""
        todo = constraint.required.copy()
        for x, y in cells:
            todo[y * grid.width + x] = False
        return bool(todo.any())

    def _finish(self, grid: GridMap, coverage: CoverageState, start: Cell, spec: Any, cells: list[Cell], path: str,
                t0: float, note: str, extras: dict[str, Any]) -> Plan:
        if spec is not None and hasattr(spec, "focus_factor_at"):
            # the flown points as the mission planner makes them: a dense sub-cell sweep the first
            # time the walk enters a focus cell ("search carefully"), cell centres elsewhere
            done = {c for c in grid.free_cells() if coverage.visited(c)}
            if len(done) <= 1:
                done.discard(start)  # the mission begins here: its start cell is not swept yet
            pts, index = sweep_waypoints(start, cells, spec, done)
            extras.update(waypoints=pts, waypoint_index=index)
        visits = coverage.visits.astype(np.int64)
        if visits[start[1], start[0]] == 0:
            visits[start[1], start[0]] = 1
        for x, y in cells:
            visits[y, x] += 1
        m = metrics_from_visits(grid, visits, len(cells))
        extras["path"] = path
        tps = extras.get("tokens_per_s")
        rate = f", {extras.get('new_tokens', 0)} tokens at {tps:.0f} tokens/s" if tps else ""
        return Plan(
            cells=cells,
            planner=path,
            latency_s=time.perf_counter() - t0,
            predicted_coverage_rate=m.coverage_rate,
            predicted_duplicate_rate=m.duplicate_rate,
            score=self.c1 * m.coverage_rate - self.c2 * m.duplicate_rate,
            explanation=f"{path}: {note}{rate} ({'constrained' if self.constrained else 'unconstrained'} "
                        f"{self.decoder} decoding of {Path(self.model).name or 'model'})",
            start=start,
            extras=extras,
        )


__all__ = ["DECODERS", "LLMPlanner", "LoadedModel", "load_planner_model"]
