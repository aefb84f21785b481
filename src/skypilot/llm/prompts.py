"""What a language model reads and writes: the coverage map as text, plans as compact moves,
the prompts of the paper's four actions (A1-A4) and a parser for the answers.

One encoding of plans for models: moves ``N E S W`` separated by single spaces (N = y + 1,
E = x + 1, S = y - 1, W = x - 1), start excluded. A Qwen tokenizer spends about 7 tokens on a
``[r, c]`` JSON cell and one on `` N``. The A1 prompt built here is exactly what stage 1 writes
into the training set and what the ``llm`` planner sends at run time (byte for byte).

Map text (docs/architecture.md: top row first, and said so): one line per row, north row first, each row
prefixed by its y; legend stated in the prompt. Marks, by precedence: ``@`` the drone, ``#``
obstacle, ``X`` no-fly (configured or "avoid"), ``o`` visited, then unvisited cells by the
instruction's meaning: ``F`` search carefully (focus), ``R`` pass quickly (rapid), ``K`` skip,
``.`` to cover.
"""

from __future__ import annotations

import re
from collections.abc import Sequence
from dataclasses import dataclass, field

from skypilot.coverage import CoverageState
from skypilot.errors import RefusedInputError
from skypilot.grid import Cell, GridMap
from skypilot.llm.backend import Action, ChatMessage, PlanningContext
from skypilot.mission import DirectiveKind, MissionSpec

MOVE_DELTAS: dict[str, Cell] = {"N": (0, 1), "E": (1, 0), "S": (0, -1), "W": (-1, 0)}
MOVE_LETTERS: tuple[str, ...] = ("N", "E", "S", "W")
_DELTA_MOVE = {d: m for m, d in MOVE_DELTAS.items()}
MAP_CHARS = {"drone": "@", "obstacle": "#", "no_fly": "X", "visited": "o", "focus": "F", "rapid": "R",
             "skip": "K", "free": "."}

SYSTEM_PROMPT = (
    "You are Skypilot, the coverage planner of a drone. You plan 4-connected paths over a grid "
    "map: cover the free cells the instruction asks for, revisit as few cells as possible, and "
    "never enter an obstacle, a no-fly cell or leave the map."
)
LEGEND = ("Legend: @ drone, . to cover, o visited, # obstacle, X no-fly, F search carefully, "
          "R pass quickly, K skip.")
ANSWER_RULE = "Answer with the moves only: N (y + 1), E (x + 1), S (y - 1), W (x - 1), separated by spaces."
_WORDS = {"NORTH": "N", "EAST": "E", "SOUTH": "S", "WEST": "W", "UP": "N", "DOWN": "S", "RIGHT": "E", "LEFT": "W"}
_THINK = re.compile(r"<think>.*?</think>", re.S)


class PromptError(RefusedInputError):
    """A context that cannot be put into words (e.g. an A2 prompt without a plan)."""


# --- plans <-> moves ---------------------------------------------------------------------------
def encode_moves(start: Cell, cells: Sequence[Cell]) -> str:
    """``start`` then ``cells`` (start excluded) as ``"N E E S"``. Raises PromptError on a
    step that is not one 4-move (such a plan has no move encoding)."""
    out: list[str] = []
    prev = (int(start[0]), int(start[1]))
    for i, c in enumerate(cells, start=1):
        c = (int(c[0]), int(c[1]))
        d = (c[0] - prev[0], c[1] - prev[1])
        if d not in _DELTA_MOVE:
            raise PromptError(f"step {i} from {prev} to {c} is not a single N/E/S/W move")
        out.append(_DELTA_MOVE[d])
        prev = c
    return " ".join(out)


def decode_moves(start: Cell, moves: Sequence[str]) -> list[Cell]:
    """The cells a move sequence visits from ``start`` (start excluded). No map check here:
    the validator judges the walk."""
    x, y = int(start[0]), int(start[1])
    cells: list[Cell] = []
    for m in moves:
        dx, dy = MOVE_DELTAS[m]
        x, y = x + dx, y + dy
        cells.append((x, y))
    return cells


@dataclass
class ParsedPlan:
    moves: list[str]
    cells: list[Cell]
    unparsed: list[str] = field(default_factory=list)  # words that were not a move

    @property
    def ok(self) -> bool:
        return bool(self.moves) and not self.unparsed

    def feedback(self) -> list[str]:
        """What to tell the model about its answer (empty when it parsed cleanly)."""
        out = []
        if not self.moves:
            out.append("the answer contains no moves; answer with N E S W separated by spaces")
        if self.unparsed:
            shown = ", ".join(repr(u) for u in self.unparsed[:5])
            more = f" and {len(self.unparsed) - 5} more" if len(self.unparsed) > 5 else ""
            out.append(f"could not read {shown}{more} as moves N E S W")
        return out


def strip_thinking(text: str) -> str:
    """Drop Qwen3's ``<think>...</think>`` block (and anything before a dangling ``</think>``)."""
    text = _THINK.sub(" ", text)
    if "</think>" in text:
        text = text.rsplit("</think>", 1)[1]
    return text


def parse_plan(text: str, start: Cell, max_moves: int = 100_000) -> ParsedPlan:
    """Read an answer as moves. Accepts ``N E S W`` (any case), glued runs (``NNEE``), the words
    north/up/... and ignores punctuation and a leading ``Moves:``; every other word is reported
    in ``unparsed``, never guessed. Never raises on any text."""
    if not isinstance(text, str):
        return ParsedPlan([], [], [f"answer is not text: {type(text).__name__}"])
    body = strip_thinking(text)
    moves: list[str] = []
    unparsed: list[str] = []
    for raw in re.split(r"[\s,;|\[\]()\"'`]+", body):
        word = raw.strip(".:-*>").upper()
        if not word or word in ("MOVES", "PLAN", "ANSWER", "PATH", "END", "DONE"):
            continue
        if word in _WORDS:
            moves.append(_WORDS[word])
        elif set(word) <= set(MOVE_LETTERS):
            moves.extend(word)
        else:
            unparsed.append(raw[:40])
        if len(moves) > max_moves:
            unparsed.append(f"more than {max_moves} moves")
            moves = moves[:max_moves]
            break
    return ParsedPlan(moves, decode_moves(start, moves), unparsed)


# --- the map as text ---------------------------------------------------------------------------
def cell_marks(grid: GridMap, coverage: CoverageState | None, start: Cell, spec: MissionSpec | None,
               no_fly: frozenset[Cell] = frozenset()) -> dict[Cell, str]:
    kinds = spec.effective_kinds() if spec is not None else {}
    avoid = set(no_fly) | (set(spec.avoid_cells()) if spec is not None else set())
    marks: dict[Cell, str] = {}
    for y in range(grid.height):
        for x in range(grid.width):
            c = (x, y)
            if c == tuple(start):
                ch = MAP_CHARS["drone"]
            elif grid.obstacles[y, x]:
                ch = MAP_CHARS["obstacle"]
            elif c in avoid:
                ch = MAP_CHARS["no_fly"]
            elif coverage is not None and coverage.visited(c):
                ch = MAP_CHARS["visited"]
            else:
                k = kinds.get(c)
                ch = {DirectiveKind.FOCUS: "F", DirectiveKind.RAPID: "R", DirectiveKind.SKIP: "K"}.get(k, ".")  # type: ignore[arg-type]  # None maps to "." by the default
            marks[c] = ch
    return marks


def render_map(grid: GridMap, coverage: CoverageState | None, start: Cell, spec: MissionSpec | None = None,
               no_fly: frozenset[Cell] = frozenset()) -> str:
    """The map as the model reads it: north row first, each row prefixed by its y."""
    marks = cell_marks(grid, coverage, start, spec, no_fly)
    w = len(str(grid.height - 1))
    return "\n".join(
        f"{y:>{w}d} " + "".join(marks[(x, y)] for x in range(grid.width))
        for y in range(grid.height - 1, -1, -1)
    )


def _state_lines(ctx: PlanningContext) -> list[str]:
    g = ctx.grid
    visited = int(((ctx.coverage.visits > 0) & ~g.obstacles).sum())
    instruction = ctx.spec.text if ctx.spec is not None and ctx.spec.text else "cover the whole field"
    return [
        f"Map: {g.width} x {g.height} cells, top row (y = {g.height - 1}) first, x = 0 at the left; "
        "each row starts with its y.",
        LEGEND,
        render_map(g, ctx.coverage, ctx.start, ctx.spec, ctx.no_fly),
        f"Drone at ({ctx.start[0]}, {ctx.start[1]}); {visited} of {g.free_count} free cells visited.",
        f"Instruction: {instruction}",
    ]


def _plan_line(ctx: PlanningContext) -> str:
    if ctx.plan is None:
        raise PromptError(f"action {ctx.action.value} needs the current plan")
    try:
        return "Current plan: " + (encode_moves(ctx.start, ctx.plan) or "(empty)")
    except PromptError:
        return "Current plan (cells): " + " ".join(f"({x},{y})" for x, y in ctx.plan)


def user_prompt(ctx: PlanningContext) -> str:
    lines = _state_lines(ctx)
    if ctx.action is Action.GENERATE:
        lines += ["Plan the path.", ANSWER_RULE]
    elif ctx.action is Action.REGENERATE:
        fb = list(ctx.feedback) or ["(no feedback given)"]
        lines += [_plan_line(ctx), "Feedback:", *(f"- {f}" for f in fb),
                  "Regenerate the whole path so that it breaks no constraint.", ANSWER_RULE]
    elif ctx.action is Action.FINETUNE:
        goal = ctx.goal or "cover more cells with fewer revisits"
        lines += [_plan_line(ctx), f"Goal: {goal}",
                  "Improve the plan with local edits toward the goal and give the whole new path.", ANSWER_RULE]
    elif ctx.action is Action.EVALUATE:
        lines += [_plan_line(ctx), *(f"Note: {f}" for f in ctx.feedback),
                  "Rate how well this plan follows the instruction from 0 to 1 and say whether to keep "
                  "searching for a better one. Answer: SCORE <number> CONTINUE or SCORE <number> STOP."]
    else:  # pragma: no cover - Action is closed
        raise PromptError(f"unknown action {ctx.action!r}")
    return "\n".join(lines)


def build_messages(ctx: PlanningContext) -> list[ChatMessage]:
    """System + user messages for ``ctx.action``. For A1 this is the training prompt."""
    return [ChatMessage("system", SYSTEM_PROMPT), ChatMessage("user", user_prompt(ctx))]


def training_sample(ctx: PlanningContext, cells: Sequence[Cell]) -> list[dict[str, str]]:
    """One chat-format sample: the A1 prompt for ``ctx`` and ``cells`` as the answer."""
    gen = PlanningContext(ctx.grid, ctx.coverage, ctx.start, Action.GENERATE, ctx.spec, ctx.no_fly,
                          horizon=ctx.horizon)
    return [m.as_dict() for m in build_messages(gen)] + [
        {"role": "assistant", "content": encode_moves(ctx.start, cells)}
    ]


# --- A4's answer -------------------------------------------------------------------------------
@dataclass(frozen=True)
class Evaluation:
    score: float | None  # the model's compliance opinion in [0, 1], None if unreadable
    keep_exploring: bool  # True unless the model clearly said STOP
    problems: tuple[str, ...] = ()


_SCORE = re.compile(r"SCORE\s*[:=]?\s*([-+]?\d*\.?\d+(?:[eE][-+]?\d+)?)", re.I)


def parse_evaluation(text: str) -> Evaluation:
    if not isinstance(text, str):
        return Evaluation(None, True, ("answer is not text",))
    body = strip_thinking(text)
    m = _SCORE.search(body)
    problems: list[str] = []
    score: float | None = None
    if m:
        v = float(m.group(1))
        if 0.0 <= v <= 1.0:
            score = v
        else:
            problems.append(f"score {v} is outside [0, 1]")
    else:
        problems.append("no 'SCORE <number>' in the answer")
    stop = re.search(r"\bSTOP\b", body, re.I) is not None
    cont = re.search(r"\bCONTINUE\b", body, re.I) is not None
    return Evaluation(score, not (stop and not cont), tuple(problems))
