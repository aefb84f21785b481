"""The proposer backend: answers in the text a model gives, deterministic per (context, seed),
and each action does what it says (A2 repairs the flagged step, A3 moves toward the goal,
A4 scores E and says whether to go on)."""

from __future__ import annotations

import pytest

from skypilot.compliance import compliance
from skypilot.coverage import CoverageState, evaluate_trajectory, validate_plan
from skypilot.errors import RefusedInputError
from skypilot.grid import GridMap, generate_map
from skypilot.instruction import parse_instruction
from skypilot.llm.backend import Action, GenerationParams, LLMBackend, PlanningContext
from skypilot.llm.prompts import build_messages, parse_evaluation, parse_plan
from skypilot.mission import DirectiveKind
from skypilot.planners import make_planner
from skypilot.planners.mcts import GOAL_REVISITS, GOAL_STOP, default_backend
from skypilot.planners.mcts_reward import RewardWeights, score_plan
from skypilot.planners.proposer import ProposerBackend, ProposerConfig

GRID = generate_map("blocks", "medium", 10, 10, seed=11)
START = GRID.free_cells()[0]


def ask(backend, ctx, seed=0):
    out = backend.chat(build_messages(ctx), GenerationParams(seed=seed), ctx)
    return out, parse_plan(out.text, ctx.start)


def test_default_backend_builds_the_proposer_by_name():
    b = default_backend("proposer")
    assert isinstance(b, ProposerBackend) and b.name == "proposer" and isinstance(b.model, str)


def test_a1_answers_are_moves_seeded_and_varied():
    b = ProposerBackend(ProposerConfig(a1_error_rate=0.0))
    assert isinstance(b, LLMBackend) and b.name == "proposer"
    ctx = PlanningContext(GRID, CoverageState.empty(GRID), START)
    texts = set()
    for seed in range(8):
        out, p = ask(b, ctx, seed)
        assert p.ok and validate_plan(GRID, START, p.cells) == []
        assert out.text == ask(b, ctx, seed)[0].text  # deterministic for (context, seed)
        # tokens are whitespace words: the answer is one word per move
        assert out.completion_tokens == len(p.moves) and out.extras["token_unit"] == "whitespace words"
        assert out.prompt_tokens == sum(len(m.content.split()) for m in build_messages(ctx))
        texts.add(out.text)
    assert len(texts) >= 4  # a sample over operators, seeds and efforts, not one answer


def test_a1_mistakes_look_like_a_models():
    b = ProposerBackend(ProposerConfig(a1_error_rate=1.0))
    ctx = PlanningContext(GRID, CoverageState.empty(GRID), START, no_fly=frozenset({(5, 5), (5, 6)}))
    bad = 0
    for seed in range(10):
        _, p = ask(b, ctx, seed)
        assert p.ok  # always readable moves
        bad += bool(validate_plan(GRID, START, p.cells, ctx.no_fly))
    assert bad >= 5


def test_a2_repairs_the_flagged_steps():
    no_fly = frozenset((x, 4) for x in range(2, 6))
    walk = make_planner("grounded").plan(GRID, None, START).cells  # flown as if no no-fly existed
    problems = validate_plan(GRID, START, walk, no_fly)
    assert any("no-fly" in f for f in problems)
    b = ProposerBackend()
    for seed in range(6):
        ctx = PlanningContext(GRID, CoverageState.empty(GRID), START, Action.REGENERATE, no_fly=no_fly, plan=walk,
                              feedback=tuple(problems))
        _, p = ask(b, ctx, seed)
        assert p.ok and validate_plan(GRID, START, p.cells, no_fly) == []
        reachable = {c for c in GRID.free_cells() if c not in no_fly}
        assert set(p.cells) | {START} >= reachable & set(walk)  # what the plan covered is still covered


def test_a3_goals_move_the_plan_toward_them():
    w = RewardWeights(1.0, 2.0, 1.0)
    b = ProposerBackend(ProposerConfig(weights=w))
    spec = parse_instruction("pass quadrant II quickly", 10, 10)
    walk = make_planner("grounded", search_nodes=20_000).plan(GRID, None, START).cells  # sweeps quadrant II too (fixed effort)
    base = CoverageState.empty(GRID)
    ctx = PlanningContext(GRID, base, START, Action.FINETUNE, spec, plan=walk, goal="pass quadrant II quickly: cross it on the shortest line")
    _, p = ask(b, ctx)
    rapid = spec.of_kind(DirectiveKind.RAPID)[0].cells
    assert validate_plan(GRID, START, p.cells) == []
    assert len(set(p.cells) & rapid) < len(set(walk) & rapid)
    assert compliance(spec, [START, *p.cells], GRID).overall > compliance(spec, [START, *walk], GRID).overall
    # fewer revisits / stopping: never a worse plan than the one given when an improvement exists
    lawn = make_planner("lawnmower").plan(GRID, None, START).cells
    for goal in (GOAL_REVISITS, GOAL_STOP):
        ctx = PlanningContext(GRID, base, START, Action.FINETUNE, plan=lawn, goal=goal)
        _, p = ask(b, ctx)
        assert validate_plan(GRID, START, p.cells) == []
        assert score_plan(GRID, base, START, p.cells, None, w).reward > score_plan(GRID, base, START, lawn, None, w).reward


def test_a4_scores_compliance_and_says_whether_to_go_on():
    b = ProposerBackend()
    spec = parse_instruction("search quadrant I carefully", 10, 10)
    walk = make_planner("mission").plan(GRID, None, START, spec=spec).cells
    ctx = PlanningContext(GRID, CoverageState.empty(GRID), START, Action.EVALUATE, spec, plan=walk)
    out = b.chat(build_messages(ctx), GenerationParams(), ctx)
    ev = parse_evaluation(out.text)
    assert not ev.problems and 0.0 <= ev.score <= 1.0
    assert ev.score == pytest.approx(score_plan(GRID, ctx.coverage, START, walk, spec, RewardWeights()).e, abs=1e-6)
    # a perfect plan (3 x 1 strip, covered once) says STOP; an invalid one CONTINUE with score 0
    strip = GridMap.from_text("...")
    ctx = PlanningContext(strip, CoverageState.empty(strip), (0, 0), Action.EVALUATE, plan=[(1, 0), (2, 0)])
    assert b.chat(build_messages(ctx), GenerationParams(), ctx).text == "SCORE 1 STOP"
    ctx = PlanningContext(strip, CoverageState.empty(strip), (0, 0), Action.EVALUATE, plan=[(1, 0), (1, 1)])
    assert b.chat(build_messages(ctx), GenerationParams(), ctx).text == "SCORE 0 CONTINUE"
    m = evaluate_trajectory(strip, [(0, 0), (1, 0), (2, 0)])
    assert m.coverage_rate == 1.0 and m.duplicate_rate == 0.0


def test_without_context_it_says_so_and_config_is_checked():
    b = ProposerBackend()
    ctx = PlanningContext(GRID, CoverageState.empty(GRID), START)
    out = b.chat(build_messages(ctx), GenerationParams(), None)
    assert out.finish_reason == "error" and not parse_plan(out.text, START).ok
    with pytest.raises(RefusedInputError, match="unknown proposer setting"):
        ProposerConfig.from_dict({"a9_tries": 3})
