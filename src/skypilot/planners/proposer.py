"""``proposer``: an LLM backend with no model, so stage 1 runs on a machine without one.

It reads the :class:`~skypilot.llm.backend.PlanningContext` behind a prompt and answers in the
text a model would give (moves for A1-A3, ``SCORE x CONTINUE|STOP`` for A4), so the MCTS code
path (prompt -> text -> parser -> validator -> reward) is the same as with a model. Each action
is a programmatic operator over the planners: A1 a seeded pick of grounded, mission,
boustrophedon or nearest-unvisited walks, a share ``a1_error_rate`` with one model-like
mistake; A2 repairs what the feedback flags; A3 edits toward the instruction's goal (focus
first, rapid / skip crossed only in transit, order, fewer revisits) and answers the best of
``a3_tries``; A4 computes E(s, I).

Deterministic for (context, seed). Token counts are whitespace-separated words, not a
tokenizer's tokens. More: docs/stage1.md.
"""

from __future__ import annotations

import hashlib
import re
import time
from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from skypilot.coverage import CoverageState
from skypilot.errors import RefusedInputError
from skypilot.grid import Cell
from skypilot.llm.backend import Action, ChatMessage, Completion, GenerationParams, PlanningContext
from skypilot.llm.prompts import MOVE_LETTERS, PromptError, decode_moves, encode_moves
from skypilot.mission import DirectiveKind
from skypilot.planners.grounded import GroundedPlanner
from skypilot.planners.mcts_reward import RewardWeights, hard_no_fly, score_plan
from skypilot.planners.mission import MissionPlanner
from skypilot.planners.problem import best_stop, build_problem, prefix_metrics, reroute_transits

VERSION = "proposer-1"
_STEP = re.compile(r"step (\d+)")
_CELL = re.compile(r"\((-?\d+), (-?\d+)\)")


@dataclass
class ProposerConfig:
    a1_operators: dict[str, float] = field(default_factory=lambda: {"grounded": 0.4, "mission": 0.3, "lawnmower": 0.15, "greedy": 0.15})
    a1_kicks: tuple[int, ...] = (0, 2, 10, 50)  # grounded/mission search effort drawn per answer
    a1_restarts: tuple[int, ...] = (1, 2, 4)
    a1_error_rate: float = 0.2  # answers with one deliberate model-like mistake
    a2_regenerate_share: float = 0.3  # A2: plan again from the first flagged step (else splice detours)
    a3_tries: int = 8  # local edits tried per A3 answer
    weights: RewardWeights = field(default_factory=RewardWeights)

    @classmethod
    def from_dict(cls, d: dict[str, Any] | None, weights: RewardWeights | None = None) -> ProposerConfig:
        d = dict(d or {})
        cfg = cls(weights=weights or RewardWeights())
        for k, v in d.items():
            if not hasattr(cfg, k) or k == "weights":
                raise RefusedInputError(f"unknown proposer setting {k!r}")
            setattr(cfg, k, tuple(v) if isinstance(v, list) else v)
        return cfg


def _words(text: str) -> int:
    return len(text.split())


class ProposerBackend:
    """LLMBackend without a model (see the module docstring)."""

    name = "proposer"

    def __init__(self, config: ProposerConfig | None = None):
        self.config = config or ProposerConfig()
        self.model = VERSION
        self.calls = 0

    # --- the backend interface ----------------------------------------------------------------
    def chat(self, messages: list[ChatMessage], params: GenerationParams = GenerationParams(),
             context: PlanningContext | None = None) -> Completion:
        t0 = time.perf_counter()
        self.calls += 1
        prompt_text = "\n".join(m.content for m in messages)
        if context is None:
            text = "the proposer needs the planning context behind the prompt"
            reason = "error"
        else:
            digest = hashlib.sha256(prompt_text.encode("utf-8")).digest()
            rng = np.random.default_rng([int(params.seed) & 0xFFFFFFFF, int.from_bytes(digest[:8], "little")])
            text = self._answer(context, rng)
            reason = "stop"
        return Completion(
            text=text,
            prompt_tokens=sum(_words(m.content) for m in messages),
            completion_tokens=_words(text),
            latency_s=time.perf_counter() - t0,
            backend=self.name,
            model=self.model,
            finish_reason=reason,
            extras={"token_unit": "whitespace words", "prompt_chars": sum(len(m.content) for m in messages),
                    "completion_chars": len(text)},
        )

    def _answer(self, ctx: PlanningContext, rng: np.random.Generator) -> str:
        if ctx.action is Action.EVALUATE:
            return self.evaluate(ctx)
        if ctx.action is Action.GENERATE:
            cells = self.generate(ctx, rng)
        elif ctx.action is Action.REGENERATE:
            cells = self.regenerate(ctx, rng)
        else:
            cells = self.finetune(ctx, rng)
        try:
            return encode_moves(ctx.start, cells)
        except PromptError:  # cannot happen for the operators below; say so rather than guess
            return "could not encode the plan as moves"

    # --- helpers ------------------------------------------------------------------------------
    def _problem(self, ctx: PlanningContext, coverage: CoverageState | None = None, start: Cell | None = None,
                 no_fly: frozenset[Cell] | None = None):
        nf = hard_no_fly(ctx.spec, ctx.no_fly) if no_fly is None else no_fly
        return build_problem(ctx.grid, ctx.coverage if coverage is None else coverage, ctx.start if start is None else start,
                             nf, allow_unreachable=True)

    def _score(self, ctx: PlanningContext, cells: Sequence[Cell]) -> float:
        return score_plan(ctx.grid, ctx.coverage, ctx.start, cells, ctx.spec, self.config.weights, ctx.no_fly).reward

    def _order_of(self, prob, cells: Sequence[Cell]) -> list[int]:
        """Local ids (prob.nodes) of the targets in the order ``cells`` first visits them."""
        loc = {prob.closure.cells[int(g)]: i for i, g in enumerate(prob.nodes)}
        seen: set[int] = {0}
        out: list[int] = []
        for c in cells:
            i = loc.get((int(c[0]), int(c[1])))
            if i is not None and i not in seen:
                seen.add(i)
                out.append(i)
        return out

    # --- A1 -----------------------------------------------------------------------------------
    def generate(self, ctx: PlanningContext, rng: np.random.Generator, coverage: CoverageState | None = None,
                 start: Cell | None = None, allow_error: bool = True) -> list[Cell]:
        cfg = self.config
        ops = {k: v for k, v in cfg.a1_operators.items() if v > 0 and (k != "mission" or ctx.spec is not None)}
        names = sorted(ops)
        p = np.array([ops[k] for k in names], dtype=float)
        op = names[int(rng.choice(len(names), p=p / p.sum()))]
        error = allow_error and rng.random() < cfg.a1_error_rate
        nf = hard_no_fly(ctx.spec, ctx.no_fly)
        ignore_no_fly = error and bool(nf) and rng.random() < 0.5
        cov = ctx.coverage if coverage is None else coverage
        pos = ctx.start if start is None else start
        prob = self._problem(ctx, cov, pos, frozenset() if ignore_no_fly else None)
        seed = int(rng.integers(0, 2**31 - 1))
        kicks = int(rng.choice(cfg.a1_kicks))
        restarts = int(rng.choice(cfg.a1_restarts))
        # effort-bound, not time-bound searches (a long budget the kick count ends first): answers
        # do not depend on the machine's speed
        if op == "grounded" or (op == "mission" and ignore_no_fly):
            planner = GroundedPlanner(kicks=kicks, restarts=restarts, fast_restarts=restarts, time_budget_s=5.0, seed=seed,
                                      allow_unreachable=True)
            cells = planner.plan(ctx.grid, cov, pos, no_fly=prob.no_fly).cells
        elif op == "mission":
            planner = MissionPlanner(kicks=kicks, restarts=restarts, time_budget_s=5.0, seed=seed, allow_unreachable=True)  # type: ignore[assignment]  # both are Planners
            cells = planner.plan(ctx.grid, cov, pos, spec=ctx.spec, no_fly=frozenset(ctx.no_fly)).cells
        elif op == "lawnmower":
            cells = prob.cells_of_order(self._serpentine(prob, rng))
        else:
            cells = prob.cells_of_order(self._greedy(prob, rng))
        cells = [(int(c[0]), int(c[1])) for c in cells]
        if error and not ignore_no_fly and len(cells) > 3:
            cells = self._slip(pos, cells, rng)
        return cells

    def _serpentine(self, prob, rng: np.random.Generator) -> list[int]:
        """Boustrophedon over the targets: rows or columns, from a random corner."""
        cells = prob.closure.cells
        nodes = prob.nodes
        cols, flip_a, flip_b = bool(rng.integers(2)), bool(rng.integers(2)), bool(rng.integers(2))

        def key(i: int) -> tuple[int, int]:
            x, y = cells[int(nodes[i])]
            a, b = (x, y) if cols else (y, x)
            a = -a if flip_a else a
            forward = (a % 2 == 0) != flip_b
            return (a, b if forward else -b)

        return sorted(range(1, len(nodes)), key=key)

    def _greedy(self, prob, rng: np.random.Generator) -> list[int]:
        """Nearest unvisited target, ties broken at random."""
        nodes = prob.nodes
        D = prob.closure.dist[np.ix_(nodes, nodes)].astype(np.int64)
        left = np.ones(len(nodes), dtype=bool)
        left[0] = False
        cur, out = 0, []
        while left.any():
            row = np.where(left & (D[cur] >= 0), D[cur], np.iinfo(np.int64).max)
            best = np.flatnonzero(row == row.min())
            if row.min() == np.iinfo(np.int64).max:
                break
            cur = int(best[int(rng.integers(len(best)))])
            left[cur] = False
            out.append(cur)
        return out

    def _slip(self, start: Cell, cells: list[Cell], rng: np.random.Generator) -> list[Cell]:
        """One wrong or missing move letter (a model's typical slip in the move encoding): the
        rest of the walk shifts, and may run into an obstacle or off the map."""
        moves = encode_moves(start, cells).split()
        i = int(rng.integers(len(moves)))
        if rng.random() < 0.5:
            del moves[i]
        else:
            moves[i] = str(rng.choice([m for m in MOVE_LETTERS if m != moves[i]]))
        return decode_moves(start, moves)

    # --- A2 -----------------------------------------------------------------------------------
    def regenerate(self, ctx: PlanningContext, rng: np.random.Generator) -> list[Cell]:
        plan = [(int(c[0]), int(c[1])) for c in (ctx.plan or [])]
        if not plan:
            return self.generate(ctx, rng, allow_error=False)
        steps = sorted(int(m) for f in ctx.feedback for m in _STEP.findall(f))
        if rng.random() < self.config.a2_regenerate_share or not steps:
            # keep the walk up to the first flagged step (or a random cut when nothing is flagged)
            k = steps[0] - 1 if steps else int(rng.integers(0, len(plan)))
            keep = self._splice(ctx, plan[:k])
            cov = (ctx.coverage.copy() if ctx.coverage is not None else CoverageState.empty(ctx.grid))
            if not cov.visited(ctx.start):
                cov.visit(ctx.start)
            for c in keep:
                cov.visit(c)
            pos = keep[-1] if keep else ctx.start
            return keep + self.generate(ctx, rng, coverage=cov, start=pos, allow_error=False)
        return self._splice(ctx, plan)

    def _splice(self, ctx: PlanningContext, plan: list[Cell]) -> list[Cell]:
        """Drop cells that may not be flown (off the map, obstacle, no-fly) and join what is left
        by BFS detours; cells the detours cannot reach are dropped too."""
        prob = self._problem(ctx)
        cl = prob.closure
        cur = prob.s
        out: list[Cell] = []
        for c in plan:
            j = cl.index.get(c)
            if j is None or cl.dist[cur, j] < 0 or j == cur:
                continue
            if cl.dist[cur, j] == 1:
                out.append(c)
            else:
                out.extend(cl.cells[i] for i in cl.path(cur, j))
            cur = j
        return out

    # --- A3 -----------------------------------------------------------------------------------
    def finetune(self, ctx: PlanningContext, rng: np.random.Generator) -> list[Cell]:
        plan = self._splice(ctx, [(int(c[0]), int(c[1])) for c in (ctx.plan or [])])
        if not plan:
            return self.generate(ctx, rng, allow_error=False)
        goal = (ctx.goal or "").lower()
        prob = self._problem(ctx)
        order = self._order_of(prob, plan)
        spec = ctx.spec
        kind_of = (lambda i: spec.kind_at(prob.closure.cells[int(prob.nodes[i])])) if spec is not None else (lambda i: DirectiveKind.COVER)
        if "stop" in goal:
            cut = self._trim(ctx, prob, plan)
            if cut != plan:
                return cut
        if "carefully" in goal:
            order = [i for i in order if kind_of(i) is DirectiveKind.FOCUS] + [i for i in order if kind_of(i) is not DirectiveKind.FOCUS]
        elif "quickly" in goal:
            order = [i for i in order if kind_of(i) is not DirectiveKind.RAPID]
        elif "leave" in goal:
            order = [i for i in order if kind_of(i) is not DirectiveKind.SKIP]
        elif "order" in goal and spec is not None:
            free = ctx.grid.free_cells()
            rank: dict[Cell, int] = {}
            for r, (_, task_cells) in enumerate(spec.tasks_in_order(free)):
                for c in task_cells:
                    rank.setdefault(c, r)
            order = sorted(order, key=lambda i: rank.get(prob.closure.cells[int(prob.nodes[i])], 1 << 20))
        cur, cur_q = plan, self._score(ctx, plan)
        fallback: tuple[float, list[Cell]] | None = None  # the best edit, if none improves
        if order != self._order_of(prob, plan):  # the goal's reorder is the first edit
            cells = prob.cells_of_order(order)
            q = self._score(ctx, cells)
            fallback = (q, cells)
            if q > cur_q:
                cur, cur_q = cells, q
        # DR-aware transits (cells revisited anyway are crossed again) first, then per try a dead
        # end left out (goals on revisits / stopping) or a segment edit on the order of first
        # visits (2-opt, or-opt); an edit that scores better becomes the plan edited next
        prune = "revisit" in goal or "stop" in goal
        first = self._reroute(prob, cur, float(rng.choice([0.5, 1.0, 3.0])))
        for t in range(max(0, int(self.config.a3_tries))):
            if t == 0:
                cells = first
            else:
                dead = self._dead_ends(prob, cur, order) if prune and rng.random() < 0.5 else []
                if dead:
                    d = dead[int(rng.integers(len(dead)))]
                    cand_order = [i for i in order if i != d]
                else:
                    cand_order = self._edit(order, rng)  # type: ignore[assignment]  # None ends the loop
                    if cand_order is None:
                        break
                cells = prob.cells_of_order(cand_order)
            if cells == cur:
                continue
            q = self._score(ctx, cells)
            if q > cur_q:
                cur, cur_q = cells, q
                order = self._order_of(prob, cur)
            elif fallback is None or q > fallback[0]:
                fallback = (q, cells)
        if cur is plan and fallback is not None:
            cur = fallback[1]  # a model answers an edit even when it is not better; MCTS judges
        return [(int(c[0]), int(c[1])) for c in cur]

    def _dead_ends(self, prob, cells: list[Cell], order: list[int]) -> list[int]:
        """Targets (local ids) entered and left the way they came: each makes the cell before it
        revisited; leaving one out trades a covered cell for a revisited one fewer."""
        seq = [prob.start, *cells]
        loc = {prob.closure.cells[int(g)]: i for i, g in enumerate(prob.nodes)}
        dead = {loc[seq[i]] for i in range(1, len(seq) - 1) if seq[i - 1] == seq[i + 1] and seq[i] in loc}
        return [i for i in order if i in dead]

    def _reroute(self, prob, cells: list[Cell], weight: float) -> list[Cell]:
        cl = prob.closure
        ys, xs = prob._cell_yx()
        base = np.minimum(prob.coverage.visits[ys, xs], 2).astype(np.int64)
        base[prob.s] = max(int(base[prob.s]), 1)
        ids = reroute_transits(cl, prob.s, [cl.index[c] for c in cells], base, weight)
        return [cl.cells[i] for i in ids]

    def _edit(self, order: list[int], rng: np.random.Generator) -> list[int] | None:
        n = len(order)
        if n < 3:
            return None
        if rng.random() < 0.5:  # 2-opt: reverse a segment
            i, j = sorted(int(v) for v in rng.choice(n + 1, size=2, replace=False))
            if j - i < 2:
                j = min(n, i + 2)
            return order[:i] + order[i:j][::-1] + order[j:]
        k = int(rng.integers(1, 4))  # or-opt: move a run of 1-3 first visits elsewhere
        i = int(rng.integers(0, max(1, n - k + 1)))
        seg, rest = order[i : i + k], order[:i] + order[i + k :]
        j = int(rng.integers(0, len(rest) + 1))
        return rest[:j] + seg + rest[j:]

    def _trim(self, ctx: PlanningContext, prob, plan: list[Cell]) -> list[Cell]:
        """Stop where going on costs more (c2 DR) than it gains (c1 CR); E judged on the result."""
        w = self.config.weights
        cr, dr, _ = prefix_metrics(prob, plan)
        k, _ = best_stop(cr, dr, w.c1, w.c2)
        cut = plan[:k]
        return cut if self._score(ctx, cut) >= self._score(ctx, plan) else plan

    # --- A4 -----------------------------------------------------------------------------------
    def evaluate(self, ctx: PlanningContext) -> str:
        plan = [(int(c[0]), int(c[1])) for c in (ctx.plan or [])]
        s = score_plan(ctx.grid, ctx.coverage, ctx.start, plan, ctx.spec, self.config.weights, ctx.no_fly)
        if not s.valid:
            return "SCORE 0 CONTINUE"
        prob = self._problem(ctx)
        reachable = len(prob.targets)
        covered = len(set(plan) & {prob.closure.cells[int(i)] for i in prob.targets})
        done = covered == reachable and s.revisited == (0 if ctx.coverage is None else int((ctx.coverage.visits > 1).sum())) and s.e >= 1.0
        return f"SCORE {s.e:.6g} {'STOP' if done else 'CONTINUE'}"


__all__ = ["VERSION", "ProposerBackend", "ProposerConfig"]
