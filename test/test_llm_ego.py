"""The egocentric answer format (skypilot.llm.ego): observations derived at training time
from the paper's A1 prompt equal the ones the decoder injects at run time, the loss is on the
moves only, the format travels with the model directory, and the llm planner decodes it under
the map constraint (valid walks) or free (the validator names the first bad move)."""

from __future__ import annotations

import json

import numpy as np
import pytest

torch = pytest.importorskip("torch")

from skypilot.coverage import CoverageState, validate_plan  # noqa: E402
from skypilot.errors import RefusedInputError
from skypilot.grid import GridMap, generate_map  # noqa: E402
from skypilot.llm.backend import PlanningContext  # noqa: E402
from skypilot.llm.constrained import MapConstraint, MoveTokens, WalkTracker  # noqa: E402
from skypilot.llm.ego import (  # noqa: E402
    FORMAT_FILE,
    EgoCodec,
    EgoFormatError,
    diag_table,
    ego_tokenizer,
    observation_vocabulary,
    parse_a1,
    prefix_ids,
    read_format,
    write_format,
)
from skypilot.llm.prompts import decode_moves, training_sample  # noqa: E402
from skypilot.planners import make_planner  # noqa: E402
from skypilot.train.data import IGNORE_INDEX, DataError, encode_samples, sample_ids  # noqa: E402


@pytest.fixture(scope="module")
def tok():
    return ego_tokenizer("ego-diag")


def _flyable(grid, avoid=frozenset()):
    f = ~np.asarray(grid.obstacles, dtype=bool)
    for x, y in avoid:
        f[y, x] = False
    return f


def _states():
    """Fresh, mid-mission and instruction states like the teacher set's."""
    from skypilot.instruction import parse_instruction

    out = []
    for seed, family in enumerate(("blocks", "scattered", "blocks")):
        grid = generate_map(family, "dense", 10, 10, seed=seed + 40)
        start = grid.free_cells()[3]
        cov = CoverageState.empty(grid)
        out.append((grid, cov, start, None))
        cov2 = CoverageState.empty(grid)
        walk = make_planner("grounded").plan(grid, cov2, start).cells
        for c in walk[:30]:
            cov2.visit(c)
        out.append((grid, cov2, walk[29], None))
    grid = generate_map("scattered", "medium", 10, 10, seed=7)
    spec = parse_instruction("avoid the top left quarter and search the bottom right corner carefully", 10, 10)
    start = next(c for c in grid.free_cells() if c not in spec.avoid_cells())
    out.append((grid, CoverageState.empty(grid), start, spec))
    return out


def test_training_observations_equal_the_decoders_on_teacher_walks(tok):
    for grid, cov, start, spec in _states():
        avoid = frozenset(spec.avoid_cells()) if spec is not None else frozenset()
        planner = make_planner("mission" if spec is not None else "grounded")
        cells = planner.plan(grid, cov, start, spec=spec, no_fly=avoid).cells
        ctx = PlanningContext(grid, cov, start, spec=spec, no_fly=avoid)
        messages = training_sample(ctx, cells)
        ids, labels = sample_ids(tok, "ego-diag", messages[1]["content"], messages[2]["content"])
        # the run-time side: the constraint the planner builds, the tracker, the codec
        c = MapConstraint.build(grid, cov, start, spec, avoid)
        st = parse_a1(messages[1]["content"])
        assert np.array_equal(st.todo, c.required), "A1 text and MapConstraint disagree on what to cover"
        tokens = MoveTokens.from_tokenizer(tok)
        tokens = MoveTokens(tokens.after, tokens.after, tokens.end)
        tr = WalkTracker(c, tokens)
        near, diag = EgoCodec.build("ego-diag", c.step_to, _flyable(grid, avoid), tok).near_ids, None
        codec = EgoCodec.build("ego-diag", c.step_to, _flyable(grid, avoid), tok)
        expect = prefix_ids(tok) + codec.observe(tr.todo[0], int(tr.pos[0]))
        for m in messages[2]["content"].split():
            t = tokens.after["NESW".index(m)]
            assert bool(tr.allowed()[0][list(tr.candidates).index(t)])
            tr.advance([t])
            expect += [t, *codec.observe(tr.todo[0], int(tr.pos[0]))]
        expect.append(tokens.end[0])
        assert ids == expect
        assert near and diag is None
        # the loss is on the moves and the end token only, never on an observation
        learned = [t for t, lab in zip(ids, labels) if lab != IGNORE_INDEX]
        assert learned == [t for t in expect if t in tokens.after] + [tokens.end[0]]
        assert labels[-1] == tokens.end[0] and all(lab == IGNORE_INDEX for lab in labels[:len(prefix_ids(tok)) + 2])


def test_observation_says_neighbours_and_the_way_to_the_nearest_uncovered_cell(tok):
    # 4 x 3, y = 0 at the bottom: a wall at (1, 0) and (1, 1); start at (0, 0), cover everything
    obstacles = np.zeros((3, 4), dtype=bool)
    obstacles[0, 1] = obstacles[1, 1] = True
    grid = GridMap(obstacles)
    cov = CoverageState.empty(grid)
    for c in [(0, 0), (0, 1), (0, 2)]:
        cov.visit(c)
    c = MapConstraint.build(grid, cov, (0, 1))
    codec = EgoCodec.build("ego-diag", c.step_to, _flyable(grid), tok)
    todo = c.required.copy()
    # N (0, 2) visited, E (1, 1) wall, S (0, 0) visited, W off the map; nearest to cover: (1, 2) via N
    assert codec.observe_tokens(todo, c.start) == ["<o1010N>", "<d2000>"]
    todo[:] = False
    assert codec.observe_tokens(todo, c.start)[0] == "<o1010D>"  # nothing left: end allowed
    todo[2 * 4 + 1] = True
    assert codec.observe_tokens(todo, 2 * 4 + 0)[0] == "<o0210L>"  # at (0, 2): N off, E to cover, S flown, W off


def test_vocabulary_and_format_file(tmp_path, tok):
    assert len(observation_vocabulary("ego")) == 486 and len(observation_vocabulary("ego-diag")) == 567
    assert all(len(tok.encode(t, add_special_tokens=False)) == 1 for t in observation_vocabulary("ego-diag"))
    assert read_format(tmp_path) == "moves"  # no file: the paper's format (Qwen3-4B, older models)
    write_format(tmp_path, "ego-diag")
    assert read_format(tmp_path) == "ego-diag"
    (tmp_path / FORMAT_FILE).write_text(json.dumps({"answer_format": "pictures"}))
    with pytest.raises(EgoFormatError, match="answer_format must be one of"):
        read_format(tmp_path)


def test_a_sample_the_format_cannot_read_is_refused_with_its_index(tok):
    grid = generate_map("blocks", "dense", 10, 10, seed=3)
    start = grid.free_cells()[0]
    msgs = training_sample(PlanningContext(grid, CoverageState.empty(grid), start), [])
    msgs[2]["content"] = "S S S S S S S S S S S"  # leaves the map
    with pytest.raises(DataError, match="sample 0: answer move .* leaves the flyable map"):
        encode_samples(tok, [msgs], "ego-diag")
    with pytest.raises(DataError, match="sample 0: not an A1 prompt"):
        encode_samples(tok, [[{"role": "user", "content": "hello"}, {"role": "assistant", "content": "N"}]], "ego-diag")


@pytest.fixture(scope="module")
def ego_model(tmp_path_factory, tok):
    """An untrained ego-diag model directory (random weights)."""
    from skypilot.llm.tokenizer import save_tokenizer
    from skypilot.train.model import build_model

    d = tmp_path_factory.mktemp("ego")
    shape = {"hidden_size": 32, "intermediate_size": 64, "num_hidden_layers": 2, "num_attention_heads": 2,
             "num_key_value_heads": 1, "head_dim": 16, "max_position_embeddings": 1024}
    model = build_model(shape, tok, seed=1)
    model.save_pretrained(str(d))
    save_tokenizer(tok, d)
    write_format(d, "ego-diag")
    return str(d)


def test_planner_decodes_the_format_constrained_and_free(ego_model):
    grid = generate_map("scattered", "dense", 10, 10, seed=5)
    start = grid.free_cells()[2]
    p = make_planner("llm", model=ego_model, max_moves=60)
    assert p.lm.answer_format == "ego-diag"
    ctx = PlanningContext(grid, CoverageState.empty(grid), start)
    c = MapConstraint.build(grid, None, start, max_moves=60)
    a = p._generate(p.lm, ctx, c)
    assert a.problems == [] and len(a.cells) == 60 and a.text.split() and len(a.text.split()) == 60
    assert decode_moves(start, a.text.split()) == a.cells
    assert a.new_tokens == 60 * 3 + 1  # move + 2 observations per move, then the forced end at the limit
    plan = p.plan(grid, None, start)
    assert validate_plan(grid, start, plan.cells) == [] and plan.planner.startswith("llm")
    free = make_planner("llm", model=ego_model, constrained=False, max_moves=60, repair=False)
    b = free._generate(free.lm, ctx, c)
    # a random model soon emits an observation token or walks into a wall: the validator says so
    assert b.problems and len(b.cells) <= 60


def test_llm_plans_carry_the_mission_planners_focus_sweeps(ego_model):
    from skypilot.compliance import compliance
    from skypilot.instruction import parse_instruction

    grid = generate_map("blocks", "sparse", 10, 10, seed=2)
    spec = parse_instruction("search the bottom left corner carefully", 10, 10)
    start = grid.free_cells()[-1]
    plan = make_planner("llm", model=ego_model).plan(grid, None, start, spec=spec)
    pts = plan.extras["waypoints"]
    assert validate_plan(grid, start, plan.cells) == [] and len(plan.extras["waypoint_index"]) == len(plan.cells) + 1
    assert any(x != int(x) or y != int(y) for x, y in pts)  # sub-cell points inside the focus cells
    centres = [(float(x), float(y)) for x, y in [start, *plan.cells]]
    assert compliance(spec, pts, grid).by_kind()["focus"] > compliance(spec, centres, grid).by_kind()["focus"]


def test_an_instructions_tasks_are_decoded_stage_by_stage_in_its_order(ego_model, monkeypatch):
    from skypilot.instruction import parse_instruction
    from skypilot.planners.llm import Attempt, LLMPlanner

    grid = GridMap(np.zeros((6, 6), dtype=bool))
    spec = parse_instruction("first search the top right corner carefully, then cover the bottom left corner", 6, 6)
    seen = []

    def scripted(self, lm, ctx, constraint):  # the stage's cells in grounded's order, as a model would
        req = {constraint.cell(i) for i in np.flatnonzero(constraint.required)}
        seen.append((ctx.start, req))
        cov = CoverageState.empty(grid)
        for c in grid.free_cells():
            if c not in req:
                cov.visit(c)
        walk = make_planner("grounded").plan(grid, cov, ctx.start).cells if req else []
        return Attempt(list(walk), [], True, 1, len(walk) + 1, 0.01, 100.0, "")

    monkeypatch.setattr(LLMPlanner, "_generate", scripted)
    plan = make_planner("llm", model=ego_model).plan(grid, None, (0, 3), spec=spec)
    focus = set(spec.required_cells()) & {c for c, k in spec.effective_kinds().items() if k.value == "focus"}
    assert seen[0][1] == focus - {(0, 3)}  # the focus task first, its cells only
    assert seen[1][0] in focus  # the next stage starts where the focus sweep ended
    assert all(not (s[1] & focus) for s in seen[1:])  # later stages never ask for the focus cells again
    assert validate_plan(grid, (0, 3), plan.cells) == [] and plan.extras["model_valid"]


def test_train_writes_an_ego_model_the_planner_decodes_that_way(tmp_path):
    import yaml

    from skypilot.train.config import load_config
    from skypilot.train.loop import train
    from skypilot.train.teacher_data import write_set

    data = write_set(tmp_path / "teacher.jsonl", 16, seed=3, progress=False)
    shape = {"hidden_size": 32, "intermediate_size": 64, "num_hidden_layers": 1, "num_attention_heads": 2,
             "num_key_value_heads": 1, "head_dim": 16, "max_position_embeddings": 1024}
    cfg_path = tmp_path / "micro.yaml"
    cfg_path.write_text(yaml.safe_dump({"lr": 3e-3, "micro_batch": 4, "grad_accum": 1, "max_steps": 2, "precision": "fp32",
                                        "gradient_checkpointing": False, "answer_format": "ego-diag",
                                        "model_shape": shape}))
    res = train(load_config(str(cfg_path)), data, tmp_path / "out", progress=False)
    assert res.steps == 2 and read_format(tmp_path / "out") == "ego-diag"
    p = make_planner("llm", model=str(tmp_path / "out"), max_moves=30)
    assert p.lm.answer_format == "ego-diag" and len(p.lm.tokenizer) == len(ego_tokenizer("ego-diag"))
    grid = generate_map("blocks", "medium", 10, 10, seed=9)
    plan = p.plan(grid, None, grid.free_cells()[0])
    assert validate_plan(grid, grid.free_cells()[0], plan.cells) == []
    with pytest.raises(RefusedInputError, match="answer_format must be moves, ego or ego-diag"):
        load_config(str(cfg_path), answer_format="pixels")


def test_best_of_n_decodes_valid_walks(ego_model):
    grid = generate_map("blocks", "dense", 10, 10, seed=4)
    start = grid.free_cells()[1]
    ctx = PlanningContext(grid, CoverageState.empty(grid), start)
    c = MapConstraint.build(grid, None, start, max_moves=400)
    p = make_planner("llm", model=ego_model, samples=4)
    a = p._generate(p.lm, ctx, c)
    assert a.problems == [] and decode_moves(start, a.text.split()) == a.cells
    assert len(a.cells) <= 400 and a.new_tokens >= 3 * len(a.cells)  # every row's tokens are counted


def test_best_of_8_is_never_longer_than_the_committed_models_greedy_answer():
    from pathlib import Path

    from skypilot.bench.llm import _raw
    from skypilot.bench.episode import episode_map

    model = Path(__file__).resolve().parents[1] / "models" / "skypilot-tiny"
    one, best = make_planner("llm", model=str(model)), make_planner("llm", model=str(model), samples=8)
    grid, start = episode_map("blocks", "dense", 1, 0, (10, 10))
    a, b = _raw(one, grid, start), _raw(best, grid, start)
    assert a["cr"] == b["cr"] == 1.0 and b["path_length"] <= a["path_length"]  # measured: 92 against 109
