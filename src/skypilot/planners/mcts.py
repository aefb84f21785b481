"""Stage 1's Monte Carlo tree search over LLM actions (paper Sec. III-B, Algorithm 1).

The root is the input (coverage map, instruction, drone cell); every other node is a candidate
trajectory an LLM answer produced, by A1 generate (from the root), A2 regenerate with the
validator's feedback, A3 fine-tune toward a goal of the instruction, and judged by A4 evaluate
(``skypilot.llm.backend.Action``). Rollouts use UCT selection with progressive widening; a
node's reward is Eq. 2, Q = c1 CR - c2 DR + c3 E for a valid trajectory, else 0
(:mod:`skypilot.planners.mcts_reward`), back-propagated by Eq. 3. An answer that does not parse
is a node with Q = 0 and the parser's feedback, never a crash. The search answers the valid
node with the highest own reward.

Deterministic under a seed (each backend call's seed comes from the search seed and the node
id); only a wall-clock cap (``time_budget_s``, off by default) can make two runs differ, and a
plan it cut says so (``extras["search_capped"]``). The algorithm in full: docs/stage1.md.
"""

from __future__ import annotations

import json
import math
import time
import zlib
from collections.abc import Sequence
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
import yaml

from skypilot import resources
from skypilot.coverage import CoverageState
from skypilot.errors import RefusedInputError
from skypilot.grid import Cell, GridMap, check_start
from skypilot.llm import make_backend
from skypilot.llm.backend import Action, GenerationParams, LLMBackend, LLMError, PlanningContext
from skypilot.llm.prompts import build_messages, parse_evaluation, parse_plan
from skypilot.mission import DirectiveKind, MissionSpec
from skypilot.planners.base import Plan
from skypilot.planners.effort import report_cap
from skypilot.planners.mcts_reward import PlanScore, RewardWeights, score_plan
from skypilot.planners.problem import build_problem
from skypilot.planners.proposer import ProposerBackend, ProposerConfig

DEFAULT_CONFIG = resources.path("config/mcts.yaml")

GOAL_REVISITS = "revisit fewer cells: shorten the transits between the sweeps"
GOAL_STOP = "stop where covering more would cost more revisits than it gains"


@dataclass
class MCTSConfig:
    rollouts: int = 8
    max_depth: int = 3
    root_children: int = 3
    children_per_node: int = 2
    max_nodes: int = 64
    time_budget_s: float | None = None
    dedupe: bool = True
    w: float = 1.0
    eps: float = 1e-3
    alpha: float = 0.5
    backprop_base: str = "reward"
    weights: RewardWeights = field(default_factory=RewardWeights)
    p_a2: float = 0.15
    p_a3: float = 0.85
    compliance_from: str = "model"
    evaluate_invalid: bool = False
    a4: str = "backend"  # who answers A4: the backend (a model call) or local (the proposer's rule, no call)
    generation: dict[str, Any] = field(default_factory=lambda: {"max_new_tokens": 512, "temperature": 0.7, "top_p": 0.8, "top_k": 20})
    proposer: dict[str, Any] = field(default_factory=dict)

    @classmethod
    def load(cls, path: str | Path | None = None, **overrides: Any) -> MCTSConfig:
        """The YAML config (default config/mcts.yaml) with flat overrides (``rollouts=4``)."""
        p = Path(path) if path else DEFAULT_CONFIG
        doc: dict[str, Any] = {}
        if path or p.exists():
            if not p.exists():
                raise FileNotFoundError(f"mcts config not found: {p}")
            doc = yaml.safe_load(p.read_text()) or {}
        s, u, b, r = doc.get("search", {}) or {}, doc.get("uct", {}) or {}, doc.get("backprop", {}) or {}, doc.get("reward", {}) or {}
        a, e = doc.get("actions", {}) or {}, doc.get("evaluate", {}) or {}
        cfg = cls(
            rollouts=int(s.get("rollouts", 8)), max_depth=int(s.get("max_depth", 3)),
            root_children=int(s.get("root_children", 3)), children_per_node=int(s.get("children_per_node", 2)),
            max_nodes=int(s.get("max_nodes", 64)), dedupe=bool(s.get("dedupe", True)),
            time_budget_s=None if s.get("time_budget_s") is None else float(s["time_budget_s"]),
            w=float(u.get("w", 1.0)), eps=float(u.get("eps", 1e-3)),
            alpha=float(b.get("alpha", 0.5)), backprop_base=str(b.get("base", "reward")),
            weights=RewardWeights(float(r.get("c1", 1.0)), float(r.get("c2", 2.0)), float(r.get("c3", 1.0))),
            p_a2=float(a.get("A2", 0.15)), p_a3=float(a.get("A3", 0.85)),
            compliance_from=str(e.get("compliance_from", "model")), evaluate_invalid=bool(e.get("evaluate_invalid", False)),
            a4=str(e.get("a4", "backend")),
            generation=dict(doc.get("generation") or cls().generation), proposer=dict(doc.get("proposer") or {}),
        )
        for k, v in overrides.items():
            if v is None:
                continue
            if k in ("c1", "c2", "c3"):
                cfg.weights = RewardWeights(**{**asdict(cfg.weights), k: float(v)})
            elif hasattr(cfg, k):
                setattr(cfg, k, v)
            else:
                raise RefusedInputError(f"unknown mcts setting {k!r}")
        return cfg.check()

    def check(self) -> MCTSConfig:
        if self.rollouts < 1 or self.max_depth < 1 or self.root_children < 1 or self.children_per_node < 1 or self.max_nodes < 1:
            raise RefusedInputError("mcts: rollouts, max_depth, root_children, children_per_node and max_nodes must be >= 1")
        if not 0.0 < self.alpha <= 1.0:
            raise RefusedInputError(f"mcts: backprop alpha must be in (0, 1], got {self.alpha}")
        if self.eps <= 0 or self.w < 0:
            raise RefusedInputError("mcts: uct eps must be > 0 and w >= 0")
        if self.backprop_base not in ("reward", "estimate"):
            raise RefusedInputError(f"mcts: backprop base must be reward or estimate, got {self.backprop_base!r}")
        if self.a4 not in ("backend", "local"):
            raise RefusedInputError(f"mcts: evaluate a4 must be backend or local, got {self.a4!r}")
        if self.compliance_from not in ("model", "computed"):
            raise RefusedInputError(f"mcts: compliance_from must be model or computed, got {self.compliance_from!r}")
        if self.p_a2 < 0 or self.p_a3 < 0 or self.p_a2 + self.p_a3 <= 0:
            raise RefusedInputError("mcts: action probabilities must be >= 0 and not all 0")
        return self


@dataclass
class Node:
    id: int
    parent: int | None
    action: str  # "root", "A1", "A2", "A3"
    depth: int
    cells: list[Cell] | None = None  # the trajectory (start excluded); None for the root / an unparsable answer
    answer: str = ""
    goal: str = ""
    feedback: list[str] = field(default_factory=list)  # validator / parser messages about this node
    valid: bool = False
    cr: float = 0.0
    dr: float = 0.0
    e: float = 0.0
    reward: float = 0.0  # own Q(s) by Eq. 2
    q: float = 0.0  # back-propagated Q^(s)
    n: int = 0
    children: list[int] = field(default_factory=list)
    terminal: bool = False
    evaluation: str = ""  # the A4 answer
    keep_exploring: bool = True

    def as_dict(self) -> dict[str, Any]:
        d = asdict(self)
        d["cells"] = None if self.cells is None else [list(c) for c in self.cells]
        return d


@dataclass
class CallStats:
    calls: int = 0
    prompt_tokens: int = 0
    completion_tokens: int = 0
    by_action: dict[str, int] = field(default_factory=dict)
    errors: int = 0

    def add(self, action: Action, prompt: int, completion: int) -> None:
        self.calls += 1
        self.prompt_tokens += int(prompt)
        self.completion_tokens += int(completion)
        self.by_action[action.value] = self.by_action.get(action.value, 0) + 1


@dataclass
class SearchResult:
    nodes: list[Node]
    best: int | None  # node id of the answer (None: no valid node)
    best_a1: int | None  # the best A1 proposal (for "the search adds something")
    rollouts: int
    stats: CallStats
    seconds: float
    start: Cell
    config: dict[str, Any]
    trace: list[dict[str, list[int]]] = field(default_factory=list)  # per rollout: nodes walked, nodes made
    capped: bool = False  # the wall-clock cap (time_budget_s), not the rollout count, ended the search

    @property
    def best_cells(self) -> list[Cell]:
        return list(self.nodes[self.best].cells or []) if self.best is not None else []

    @property
    def best_reward(self) -> float:
        return self.nodes[self.best].reward if self.best is not None else 0.0

    @property
    def best_a1_reward(self) -> float:
        return self.nodes[self.best_a1].reward if self.best_a1 is not None else 0.0

    def to_json(self) -> dict[str, Any]:
        return {"start": list(self.start), "best": self.best, "best_a1": self.best_a1, "rollouts": self.rollouts,
                "best_reward": self.best_reward, "best_a1_reward": self.best_a1_reward, "seconds": self.seconds,
                "stats": asdict(self.stats), "config": self.config, "trace": self.trace,
                "nodes": [n.as_dict() for n in self.nodes]}

    def render_text(self) -> str:
        """The tree, one node a line, children indented: action, Q, N, own reward, metrics, feedback."""
        lines = [f"MCTS tree: {len(self.nodes)} nodes, {self.rollouts} rollouts, {self.stats.calls} backend calls; "
                 f"best node {self.best} (Q {self.best_reward:.4f}), best A1 {self.best_a1} (Q {self.best_a1_reward:.4f})"]

        def walk(i: int, indent: int) -> None:
            n = self.nodes[i]
            if n.action == "root":
                head = f"#{n.id} root x  Q^ {n.q:.4f}  N {n.n}"
            else:
                size = "unparsed" if n.cells is None else f"{len(n.cells)} moves"
                head = (f"#{n.id} {n.action}{' (' + n.goal + ')' if n.goal else ''}  Q^ {n.q:.4f}  N {n.n}  "
                        f"reward {n.reward:.4f}  {'valid' if n.valid else 'INVALID'} {size}  "
                        f"CR {n.cr:.3f} DR {n.dr:.3f} E {n.e:.3f}" + ("  terminal" if n.terminal else "")
                        + ("  <- best" if i == self.best else ""))
            lines.append("  " * indent + head)
            for f in n.feedback[:4]:
                lines.append("  " * indent + "    feedback: " + f)
            if n.evaluation:
                lines.append("  " * indent + "    A4: " + n.evaluation)
            for c in n.children:
                walk(c, indent + 1)

        walk(0, 0)
        return "\n".join(lines) + "\n"

    def dump(self, out_dir: str | Path) -> list[Path]:
        out = Path(out_dir)
        out.mkdir(parents=True, exist_ok=True)
        pj, pt = out / "tree.json", out / "tree.txt"
        pj.write_text(json.dumps(self.to_json(), indent=1) + "\n")
        pt.write_text(self.render_text())
        return [pj, pt]


def finetune_goals(spec: MissionSpec | None) -> list[str]:
    """A3's qualitative goals for this instruction, in words a model reads (always: fewer
    revisits, a better stopping point)."""
    goals: list[str] = []
    if spec is not None:
        for d in spec.directives:
            if d.kind is DirectiveKind.FOCUS:
                goals.append(f"search {d.region.name} carefully: cover it first and completely")
            elif d.kind is DirectiveKind.RAPID:
                goals.append(f"pass {d.region.name} quickly: cross it on the shortest line, do not sweep it")
            elif d.kind is DirectiveKind.SKIP:
                goals.append(f"leave {d.region.name} out: it need not be covered")
        if any(d.order is not None for d in spec.directives):
            goals.append("keep the order of the tasks as the instruction gives it")
    goals += [GOAL_REVISITS, GOAL_STOP]
    return list(dict.fromkeys(goals))


def default_backend(name: str = "proposer", config: MCTSConfig | None = None, **kwargs: Any) -> LLMBackend:
    """``proposer`` built with the config's operator settings and reward weights; any other
    name through ``skypilot.llm.make_backend`` (its parameters in ``kwargs``)."""
    if name == "proposer":
        cfg = config or MCTSConfig.load()
        return ProposerBackend(ProposerConfig.from_dict(cfg.proposer, cfg.weights))
    try:
        return make_backend(name, **kwargs)
    except LLMError as exc:
        raise RefusedInputError(str(exc)) from None


class MCTS:
    """One search engine; ``search`` is deterministic for (inputs, seed, config, backend)."""

    def __init__(self, config: MCTSConfig | None = None, backend: LLMBackend | None = None):
        self.config = config or MCTSConfig.load()
        self.backend = backend or default_backend("proposer", self.config)

    # --- one backend call -------------------------------------------------------------------
    def _call(self, ctx: PlanningContext, seed: int, stats: CallStats) -> str | None:
        g = self.config.generation
        params = GenerationParams(max_new_tokens=int(g.get("max_new_tokens", 512)), temperature=float(g.get("temperature", 0.7)),
                                  top_p=float(g.get("top_p", 0.8)), top_k=int(g.get("top_k", 20)), seed=int(seed))
        try:
            out = self.backend.chat(build_messages(ctx), params, ctx)
        except LLMError as exc:
            stats.errors += 1
            stats.add(ctx.action, 0, 0)
            self._last_error = str(exc)
            return None
        stats.add(ctx.action, out.prompt_tokens, out.completion_tokens)
        return out.text

    def search(self, grid: GridMap, coverage: CoverageState | None, start: Cell, spec: MissionSpec | None = None,
               no_fly: frozenset[Cell] = frozenset(), seed: int = 0) -> SearchResult:
        cfg = self.config
        t0 = time.perf_counter()
        start = check_start(grid, start)
        if coverage is None:
            coverage = CoverageState.empty(grid)
        if not coverage.visited(start):
            coverage = coverage.copy()
            coverage.visit(start)
        self._last_error = ""
        tree = _Tree(self, grid, coverage, start, spec, frozenset(no_fly), seed, finetune_goals(spec))
        rollouts = 0
        trace: list[dict[str, list[int]]] = []
        capped = False
        for _ in range(cfg.rollouts):
            if cfg.time_budget_s is not None and time.perf_counter() - t0 > cfg.time_budget_s:
                capped = True
                break
            if 0 in tree.exhausted:
                break
            rollouts += 1
            trace.append(tree.rollout())
        nodes = tree.nodes
        valid = [n for n in nodes[1:] if n.valid]
        best = max(valid, key=lambda n: (n.reward, -n.id)).id if valid else None
        a1 = [n for n in valid if n.action == "A1"]
        best_a1 = max(a1, key=lambda n: (n.reward, -n.id)).id if a1 else None
        conf = asdict(cfg)
        return SearchResult(nodes, best, best_a1, rollouts, tree.stats, time.perf_counter() - t0, start, conf, trace, capped)

    def _score(self, node: Node, grid: GridMap, coverage: CoverageState, start: Cell, spec: MissionSpec | None,
               no_fly: frozenset[Cell], stats: CallStats, a4_seed: int) -> None:
        cfg = self.config
        s: PlanScore = score_plan(grid, coverage, start, node.cells or [], spec, cfg.weights, no_fly)
        node.valid, node.cr, node.dr, node.e = s.valid, s.cr, s.dr, s.e
        node.feedback = list(s.problems)
        if not s.valid and not cfg.evaluate_invalid:
            node.reward = 0.0
            return
        ctx = PlanningContext(grid, coverage, start, Action.EVALUATE, spec, frozenset(no_fly), plan=list(node.cells or []),
                              feedback=tuple(s.problems))
        if cfg.a4 == "local":  # the computed E and stopping rule, no model call (cheaper collections)
            text: str | None = ProposerBackend(ProposerConfig(weights=cfg.weights)).evaluate(ctx)
        else:
            text = self._call(ctx, a4_seed, stats)
        if text is not None:
            node.evaluation = text.strip()
            ev = parse_evaluation(text)
            node.keep_exploring = ev.keep_exploring
            if not ev.keep_exploring:
                node.terminal = True
            if cfg.compliance_from == "model" and s.valid:
                if ev.score is not None:
                    node.e = float(ev.score)
                else:
                    node.feedback = node.feedback + [f"A4 answer unreadable ({'; '.join(ev.problems)}); E computed instead"]
        node.reward = cfg.weights.combine(node.cr, node.dr, node.e) if s.valid else 0.0


@dataclass
class _Tree:
    """One search's tree and what its rollouts share: the inputs, the nodes made so far, the
    finished subtrees and the trajectories already in the tree (for ``dedupe``)."""

    engine: MCTS
    grid: GridMap
    coverage: CoverageState  # the start already visited
    start: Cell
    spec: MissionSpec | None
    no_fly: frozenset[Cell]
    seed: int
    goals: list[str]  # A3's goals for this instruction
    stats: CallStats = field(default_factory=CallStats)
    nodes: list[Node] = field(default_factory=lambda: [Node(0, None, "root", 0)])
    exhausted: set[int] = field(default_factory=set)
    seen: dict[tuple[Cell, ...], int] = field(default_factory=dict)  # trajectory -> first node with it (dedupe)

    @property
    def cfg(self) -> MCTSConfig:
        return self.engine.config

    def rollout(self) -> dict[str, list[int]]:
        """One pass from the root (see the module docstring); the nodes walked and the nodes made."""
        s = self.nodes[0]
        trail = [s]
        made: list[int] = []
        while True:
            s.n += 1
            if s.terminal:
                break
            if self.can_grow(s):
                made.append(self.expand(s).id)
            kids = [self.nodes[c] for c in s.children if c not in self.exhausted]
            if not kids:
                break
            s = max(kids, key=lambda c: (self.uct(trail[-1], c), -c.id))
            trail.append(s)
        for n in reversed(trail):  # mark finished subtrees so rollouts are not spent there
            if self.is_exhausted(n):
                self.exhausted.add(n.id)
        return {"path": [n.id for n in trail], "expanded": made}

    def ctx_for(self, action: Action, node: Node | None, feedback: Sequence[str] = (), goal: str = "") -> PlanningContext:
        return PlanningContext(self.grid, self.coverage, self.start, action, self.spec, frozenset(self.no_fly),
                               plan=None if node is None else list(node.cells or []), feedback=tuple(feedback), goal=goal)

    def call_seed(self, node_id: int, what: str) -> int:
        return zlib.crc32(f"{self.seed}/{node_id}/{what}".encode()) & 0x7FFFFFFF

    def width(self, n: Node) -> int:
        return self.cfg.root_children if n.action == "root" else self.cfg.children_per_node

    def can_grow(self, n: Node) -> bool:
        cfg = self.cfg
        return not n.terminal and n.depth < cfg.max_depth and len(n.children) < self.width(n) and len(self.nodes) - 1 < cfg.max_nodes

    def choose_action(self, s: Node, nid: int) -> tuple[Action, Sequence[str], str]:
        """(action, feedback, A3 goal) for the child ``nid`` of ``s``: A1 at the root, A2 with the
        validator's feedback below an invalid node, else A2 or A3 at random (the node's own rng)."""
        rng = np.random.default_rng([self.seed & 0xFFFFFFFF, nid])
        if s.action == "root":
            return Action.GENERATE, (), ""
        if not s.valid:
            return Action.REGENERATE, s.feedback, ""
        if rng.random() < self.cfg.p_a2 / (self.cfg.p_a2 + self.cfg.p_a3):
            return Action.REGENERATE, self.soft_feedback(s), ""
        return Action.FINETUNE, (), self.goals[int(rng.integers(len(self.goals)))]

    def expand(self, s: Node) -> Node:
        """Make, score and back-propagate one child of ``s``."""
        nid = len(self.nodes)
        action, feedback, goal = self.choose_action(s, nid)
        ctx = self.ctx_for(action, None if s.action == "root" else s, feedback, goal)
        text = self.engine._call(ctx, self.call_seed(nid, action.value), self.stats)
        child = Node(nid, s.id, action.value, s.depth + 1, goal=goal, answer=text or "")
        if text is None:
            child.feedback = [f"backend error: {self.engine._last_error}"]
        else:
            parsed = parse_plan(text, self.start)
            if parsed.unparsed or not parsed.moves and _remaining(self.coverage, self.grid, self.start):
                child.feedback = parsed.feedback()
            else:
                child.cells = list(parsed.cells)
        self.judge(child)
        if child.depth >= self.cfg.max_depth:
            child.terminal = True
        child.q = child.reward
        self.nodes.append(child)
        s.children.append(nid)
        self.backprop(child)
        return child

    def judge(self, child: Node) -> None:
        """A4 for a new node with a trajectory; a trajectory already in the tree takes its
        twin's score without an A4 call and is terminal (nothing new below it)."""
        twin = self.seen.get(tuple(child.cells)) if child.cells is not None and self.cfg.dedupe else None
        if twin is not None:
            t = self.nodes[twin]
            child.valid, child.cr, child.dr, child.e, child.reward = t.valid, t.cr, t.dr, t.e, t.reward
            child.feedback = list(t.feedback) + [f"same trajectory as node #{twin}"]
            child.evaluation, child.terminal = t.evaluation, True
        elif child.cells is not None:
            self.engine._score(child, self.grid, self.coverage, self.start, self.spec, self.no_fly, self.stats,
                               self.call_seed(child.id, "A4"))
            self.seen[tuple(child.cells)] = child.id

    def soft_feedback(self, n: Node) -> list[str]:
        out = []
        left = _remaining(self.coverage, self.grid, self.start) - len({c for c in (n.cells or []) if not self.coverage.visited(c)})
        if left > 0:
            out.append(f"{left} free cell(s) are still not covered")
        if n.dr > 0:
            out.append(f"the plan revisits cells (duplicate rate {n.dr:.1%})")
        if n.e < 1.0:
            out.append(f"the instruction is followed only in part (compliance {n.e:.2f})")
        return out or ["make the plan shorter"]

    def backprop(self, child: Node) -> None:
        cfg = self.cfg
        p = child.parent
        while p is not None:
            a = self.nodes[p]
            best = max(self.nodes[c].q for c in a.children)
            if a.action == "root":
                a.q = best
            else:
                base = a.reward if cfg.backprop_base == "reward" else a.q
                a.q = (1.0 - cfg.alpha) * base + cfg.alpha * best
            p = a.parent

    def uct(self, parent: Node, child: Node) -> float:
        cfg = self.cfg
        return child.q + cfg.w * math.sqrt((math.log(max(parent.n, 1)) + 1.0) / (child.n + cfg.eps))

    def is_exhausted(self, n: Node) -> bool:
        if n.terminal:
            return True
        if self.can_grow(n):
            return False
        return all(c in self.exhausted for c in n.children)


def _remaining(coverage: CoverageState, grid: GridMap, start: Cell) -> int:
    free = ~grid.obstacles
    return int((free & (coverage.visits == 0)).sum())


@dataclass
class MCTSPlanner:
    """``mcts`` planner: the stage-1 search as a Planner (the proposer backend by default)."""

    name: str = "mcts"
    config: str | None = None  # YAML path (default config/mcts.yaml)
    backend: str = "proposer"
    seed: int = 0
    rollouts: int | None = None
    max_depth: int | None = None
    time_budget_s: float | None = None
    c1: float | None = None
    c2: float | None = None
    c3: float | None = None
    tree_dump: str | None = None  # write tree.json / tree.txt of every search here
    allow_unreachable: bool = False  # as the other planners: walled-in free cells are an input error
    last_result: SearchResult | None = field(default=None, init=False, repr=False)
    _engine: MCTS | None = field(default=None, init=False, repr=False)

    def engine(self) -> MCTS:
        if self._engine is None:
            cfg = MCTSConfig.load(self.config, rollouts=self.rollouts, max_depth=self.max_depth,
                                  time_budget_s=self.time_budget_s, c1=self.c1, c2=self.c2, c3=self.c3)
            self._engine = MCTS(cfg, default_backend(self.backend, cfg))
        return self._engine

    def plan(self, grid: GridMap, coverage: CoverageState | None, start: Cell, spec: Any = None,
             horizon: int | None = None, no_fly: frozenset[Cell] = frozenset()) -> Plan:
        if horizon is not None and horizon < 1:
            raise RefusedInputError(f"horizon must be at least 1 cell, got {horizon}")
        if spec is not None and not isinstance(spec, MissionSpec):
            raise TypeError(f"spec must be a MissionSpec or None, got {type(spec).__name__}")
        t0 = time.perf_counter()

        # the same input checks (and one-line GridErrors) as every planner: start, empty map, walled-in cells
        build_problem(grid, coverage, start, no_fly, self.allow_unreachable, spec)
        res = self.engine().search(grid, coverage, start, spec, frozenset(no_fly), self.seed)
        self.last_result = res
        if self.tree_dump:
            res.dump(self.tree_dump)
        cells = res.best_cells
        best = res.nodes[res.best] if res.best is not None else None
        why = (f"MCTS: {len(res.nodes) - 1} nodes in {res.rollouts} rollouts, {res.stats.calls} {self.engine().backend.name} calls; "
               + (f"best node #{best.id} ({best.action}) Q {best.reward:.3f} vs best A1 {res.best_a1_reward:.3f}" if best else "no valid node"))
        plan = Plan(
            cells=cells if horizon is None else cells[:horizon],
            planner=self.name,
            latency_s=time.perf_counter() - t0,
            predicted_coverage_rate=best.cr if best else 0.0,
            predicted_duplicate_rate=best.dr if best else 0.0,
            score=res.best_reward,
            explanation=why,
            start=res.start,
            extras={"walk_length": len(cells), "walk": cells, "compliance": best.e if best else 0.0, "nodes": len(res.nodes) - 1,
                    "rollouts": res.rollouts, "best_a1_reward": res.best_a1_reward, "calls": res.stats.calls,
                    "prompt_tokens": res.stats.prompt_tokens, "completion_tokens": res.stats.completion_tokens, "search_capped": res.capped},
        )
        return report_cap(plan, float(self.engine().config.time_budget_s or 0.0)) if res.capped else plan


__all__ = ["GOAL_REVISITS", "GOAL_STOP", "MCTS", "MCTSConfig", "MCTSPlanner", "Node", "SearchResult", "default_backend", "finetune_goals"]
