"""Map-aware constrained decoding: the tables, the rules per step, and the property that an
untrained random model can only ever emit a valid walk (without the mask it almost never does)."""

from __future__ import annotations

import numpy as np
import pytest

torch = pytest.importorskip("torch")

from skypilot.coverage import CoverageState, validate_plan  # noqa: E402
from skypilot.grid import GridMap  # noqa: E402
from skypilot.llm.backend import PlanningContext  # noqa: E402
from skypilot.llm.constrained import (  # noqa: E402
    ConstraintError,
    MapConstraint,
    MapLogitsProcessor,
    MoveTokens,
    WalkTracker,
    logits_processor_list,
)
from skypilot.llm.decode import decode, generate_hf, prompt_ids  # noqa: E402
from skypilot.llm.prompts import build_messages, parse_plan, training_sample  # noqa: E402
from skypilot.llm.tokenizer import build_domain_tokenizer, encode_chat  # noqa: E402

N, E, S, W = range(4)


@pytest.fixture(scope="module", autouse=True)
def one_thread():
    """One torch thread: a tiny model gains nothing from two, and on this shared 2-core machine
    two spin-wait against the other test processes (20x slower)."""
    before = torch.get_num_threads()
    torch.set_num_threads(1)
    yield
    torch.set_num_threads(before)


@pytest.fixture(scope="module")
def tok():
    return build_domain_tokenizer()


@pytest.fixture(scope="module")
def moves(tok):
    return MoveTokens.from_tokenizer(tok)


@pytest.fixture(scope="module")
def model(tok):
    """An untrained tiny Qwen3 (the tests' shape: hidden 64, 2 layers) on the domain tokenizer."""
    from transformers import Qwen3ForCausalLM

    from skypilot.llm.tiny import TinyModelConfig, qwen3_config

    with torch.random.fork_rng(devices=[]):
        torch.manual_seed(0)
        return Qwen3ForCausalLM(qwen3_config(tok, TinyModelConfig())).eval()


def random_case(rng: np.random.Generator, max_side: int = 20):
    """A random map up to max_side x max_side (any obstacle density, parts may be walled off),
    random no-fly and visited cells, a random free start."""
    w, h = int(rng.integers(2, max_side + 1)), int(rng.integers(2, max_side + 1))
    obs = rng.random((h, w)) < rng.uniform(0.0, 0.4)
    free = np.argwhere(~obs)
    if len(free) == 0:
        obs[0, 0] = False
        free = np.argwhere(~obs)
    y, x = free[int(rng.integers(len(free)))]
    start = (int(x), int(y))
    grid = GridMap(obs)
    cells = [(int(c[1]), int(c[0])) for c in free]
    no_fly = frozenset(c for c in cells if c != start and rng.random() < 0.05)
    cov = CoverageState.empty(grid)
    for c in cells:
        if rng.random() < 0.1:
            cov.visit(c)
    return grid, cov, start, no_fly


# --- tables and rules ------------------------------------------------------------------------
def test_tables_mark_obstacles_no_fly_and_the_edge():
    #   y=2  . X .
    #   y=1  . # .
    #   y=0  @ . .      (X no-fly, # obstacle; (2, 0) visited already)
    obs = np.zeros((3, 3), dtype=bool)
    obs[1, 1] = True
    grid = GridMap(obs)
    cov = CoverageState.empty(grid)
    cov.visit((2, 0))
    c = MapConstraint.build(grid, cov, (0, 0), no_fly={(1, 2)})
    assert c.step_to[0].tolist() == [3, 1, -1, -1]  # N to (0, 1), E to (1, 0); S, W leave the map
    assert c.step_to[1].tolist() == [-1, 2, -1, 0]  # N of (1, 0) is the obstacle
    assert c.step_to[2 * 3 + 0].tolist() == [-1, -1, 3, -1]  # (0, 2): E is no-fly, N leaves the map
    # required: every flyable unvisited cell but the start: (1,0) (0,1) (2,1) (0,2) (2,2)
    assert sorted(c.cell(i) for i in np.flatnonzero(c.required)) == [(0, 1), (0, 2), (1, 0), (2, 1), (2, 2)]
    assert c.max_moves == 15  # 3 moves per required cell by default
    assert MapConstraint.build(grid, cov, (0, 0), horizon=4, max_moves=9).max_moves == 4
    with pytest.raises(ConstraintError, match="obstacle"):
        MapConstraint.build(grid, cov, (1, 1))
    with pytest.raises(ConstraintError, match="no-fly"):
        MapConstraint.build(grid, cov, (1, 2), no_fly={(1, 2)})


def test_cells_the_spec_does_not_ask_for_are_not_required():
    from skypilot.instruction import parse_instruction

    grid = GridMap(np.zeros((4, 4), dtype=bool))
    spec = parse_instruction("avoid the top row", 4, 4)
    c = MapConstraint.build(grid, None, (0, 0), spec=spec)
    top = [c.cell(i)[1] for i in np.flatnonzero(c.required)]
    assert top and max(top) < 3  # the avoided top row is neither required nor enterable
    assert all(c.step_to[2 * 4 + x, N] == -1 for x in range(4))


def test_allowed_tokens_follow_the_walk(moves):
    grid = GridMap(np.zeros((2, 2), dtype=bool))  # 2 x 2 field, start (0, 0): 3 cells to cover
    tr = WalkTracker(MapConstraint.build(grid, None, (0, 0), max_moves=4), moves)
    assert tr.allowed_ids() == sorted([moves.first[N], moves.first[E]])  # no end before coverage
    tr.advance([moves.first[E]])
    assert tr.allowed_ids() == sorted([moves.after[N], moves.after[W]])  # " N" after a move
    tr.advance([moves.after[N]])
    tr.advance([moves.after[W]])
    assert tr.complete()
    assert tr.allowed_ids() == sorted([moves.after[S], moves.after[E], *moves.end])  # covered: end or go on
    tr.advance([moves.after[E]])
    assert tr.allowed_ids() == sorted(moves.end)  # the limit: only end
    with pytest.raises(ConstraintError, match="not allowed"):
        tr.advance([moves.after[E]])
    tr.advance([moves.end[0]])
    assert tr.cells() == [(1, 0), (1, 1), (0, 1), (1, 1)] and tr.letters() == ["E", "N", "W", "E"]
    assert tr.allowed_ids() == sorted(moves.end)  # a finished row stays finished


def test_revisit_bias_penalises_moves_into_covered_cells_only(moves):
    grid = GridMap(np.zeros((2, 3), dtype=bool))  # 3 x 2, start (0, 0)
    tr = WalkTracker(MapConstraint.build(grid, None, (0, 0)), moves)
    tr.advance([moves.first[E]])  # at (1, 0): W is covered (the start), N and E are fresh
    bias = dict(zip(tr.candidates.tolist(), tr.revisit_bias(2.5)[0].tolist()))
    assert bias[moves.after[W]] == -2.5 and bias[moves.after[N]] == 0.0 and bias[moves.after[E]] == 0.0
    assert all(v == 0.0 for t, v in bias.items() if t not in moves.after)


def test_a_walled_in_start_allows_only_the_end(moves):
    obs = np.array([[False, True, False], [True, False, False]])
    tr = WalkTracker(MapConstraint.build(GridMap(obs), None, (0, 0)), moves)
    assert tr.constraint.required_count == 0
    assert tr.allowed_ids() == sorted(moves.end)


def test_a_tokenizer_without_single_token_moves_is_refused():
    from tokenizers import Tokenizer
    from tokenizers.models import WordLevel
    from tokenizers.pre_tokenizers import Split
    from transformers import PreTrainedTokenizerFast

    vocab = {"<unk>": 0, "<|im_end|>": 1, "N": 2, "E": 3, " ": 4}
    core = Tokenizer(WordLevel(vocab, unk_token="<unk>"))
    core.pre_tokenizer = Split("", "isolated")  # one token per character: " N" is two
    tok = PreTrainedTokenizerFast(tokenizer_object=core, eos_token="<|im_end|>", unk_token="<unk>")
    with pytest.raises(ConstraintError, match="one token per move"):
        MoveTokens.from_tokenizer(tok)


# --- the property: constrained walks are always valid ----------------------------------------
class AlphabetOnly:
    """The ablation's decoder without the map: moves and end only, anywhere (what a model that
    learned the answer format but not the map would do)."""

    def __init__(self, moves: MoveTokens, max_moves: int):
        self.batch = 1
        self.candidates = moves.candidates
        self.constraint = type("C", (), {"max_moves": max_moves})()
        self._first = np.isin(self.candidates, moves.first)
        self._after = np.isin(self.candidates, moves.after)
        self._end = np.isin(self.candidates, moves.end)
        self.moves = moves
        self.steps = 0

    def allowed(self):
        m = (self._first if self.steps == 0 else self._after) | (self._end if self.steps else False)
        return m[None, :] if self.steps < self.constraint.max_moves else self._end[None, :]

    def advance(self, toks):
        if self.moves.letter(int(toks[0])):
            self.steps += 1

    def letters(self, row=0):
        return []

    def cells(self, row=0):
        return []

    def complete(self, row=0):
        return False


def run_property(model, tok, moves, n_maps: int, seed: int, max_moves: int, compare_every: int = 1) -> dict[str, int]:
    """Constrained walks on ``n_maps`` random cases; every ``compare_every``-th case also without
    the mask (free text, and moves-only without the map)."""
    rng = np.random.default_rng(seed)
    counts = {"maps": 0, "constrained_valid": 0, "compared": 0, "free_valid": 0, "alphabet_valid": 0}
    for i in range(n_maps):
        grid, cov, start, no_fly = random_case(rng)
        ctx = PlanningContext(grid, cov, start, no_fly=no_fly)
        ids = prompt_ids(tok, build_messages(ctx))
        c = MapConstraint.build(grid, cov, start, no_fly=no_fly, max_moves=max_moves)
        tr = WalkTracker(c, moves)
        r = decode(model, ids, moves, tr, temperature=1.0, top_k=0, top_p=1.0, seed=i, tokenizer=tok)
        problems = validate_plan(grid, start, r.cells, no_fly)
        assert problems == [], f"map {i}: {problems}"
        # the answer text the model wrote says the same walk, and it ended where the rules allow
        assert parse_plan(r.text, start).cells == r.cells
        assert r.token_ids[-1] in moves.end
        assert r.complete or len(r.cells) == c.max_moves or c.step_to[tr.pos[0]].max() < 0
        counts["maps"] += 1
        counts["constrained_valid"] += 1
        if i % compare_every:
            continue
        counts["compared"] += 1
        for key, tracker in (("free_valid", None), ("alphabet_valid", AlphabetOnly(moves, max_moves))):
            u = decode(model, ids, moves, tracker, max_new_tokens=2 * max_moves + 1, temperature=1.0, top_k=0,
                       top_p=1.0, seed=i, tokenizer=tok)
            parsed = parse_plan(u.text, start)
            if parsed.ok and not validate_plan(grid, start, parsed.cells, no_fly):
                counts[key] += 1
    return counts


def test_random_maps_constrained_walks_are_valid_unconstrained_are_not(model, tok, moves):
    counts = run_property(model, tok, moves, n_maps=50, seed=11, max_moves=30)
    assert counts["constrained_valid"] == counts["maps"] == 50  # CSI's safety part: 100 %
    assert counts["free_valid"] < 25 and counts["alphabet_valid"] < 25  # most are not valid


@pytest.mark.slow
def test_random_maps_constrained_walks_are_valid_1000_maps(model, tok, moves):
    counts = run_property(model, tok, moves, n_maps=1000, seed=12, max_moves=40, compare_every=10)
    assert counts["constrained_valid"] == 1000 and counts["compared"] == 100
    assert counts["free_valid"] < 50 and counts["alphabet_valid"] < 50


# --- the two decoders agree; the processor is batch-aware ------------------------------------
def _episode(seed: int):
    from skypilot.grid import generate_map

    grid = generate_map("blocks", "medium", 8, 8, seed=seed)
    return grid, grid.free_cells()[seed % 5]


@pytest.mark.parametrize("seed", [0, 1])
def test_lean_loop_and_generate_give_the_same_greedy_plan(model, tok, moves, seed):
    grid, start = _episode(seed)
    ids = prompt_ids(tok, build_messages(PlanningContext(grid, CoverageState.empty(grid), start)))
    c = MapConstraint.build(grid, None, start, max_moves=40)
    lean = decode(model, ids, moves, WalkTracker(c, moves), tokenizer=tok)
    full = decode(model, ids, moves, WalkTracker(c, moves), tokenizer=tok, k_row_head=False)
    hf = generate_hf(model, ids, moves, WalkTracker(c, moves), tokenizer=tok)
    assert lean.cells and lean.token_ids == full.token_ids == hf.token_ids
    assert lean.cells == hf.cells and lean.text == hf.text
    assert validate_plan(grid, start, lean.cells) == []


def test_processor_tracks_each_row_of_a_sampled_batch(model, tok, moves):
    grid, start = _episode(2)
    ids = torch.tensor([prompt_ids(tok, build_messages(PlanningContext(grid, CoverageState.empty(grid), start)))] * 4)
    c = MapConstraint.build(grid, None, start, max_moves=25)
    procs = logits_processor_list(c, moves, batch=4)
    torch.manual_seed(3)
    out = model.generate(ids, attention_mask=torch.ones_like(ids), logits_processor=procs, do_sample=True,
                         temperature=1.0, top_k=0, top_p=1.0, max_new_tokens=26, eos_token_id=list(moves.end),
                         pad_token_id=tok.pad_token_id)
    procs[0].consume(out)
    tr = procs[0].tracker
    walks = {tuple(tr.cells(b)) for b in range(4)}
    assert len(walks) > 1  # the rows really are different samples
    for b in range(4):
        assert tr.done[b] and validate_plan(grid, start, tr.cells(b)) == []
        assert parse_plan(tok.decode(out[b, ids.shape[1]:], skip_special_tokens=True), start).cells == tr.cells(b)


def test_processor_masks_everything_but_the_legal_moves(moves):
    grid = GridMap(np.zeros((3, 3), dtype=bool))
    proc = MapLogitsProcessor(MapConstraint.build(grid, None, (0, 0)), moves)
    scores = torch.zeros(1, 120)
    out = proc(torch.zeros(1, 7, dtype=torch.long), scores)
    assert torch.isfinite(out[0]).nonzero().flatten().tolist() == sorted([moves.first[N], moves.first[E]])
    with pytest.raises(ConstraintError, match="batch"):
        proc(torch.zeros(2, 8, dtype=torch.long), torch.zeros(2, 120))


# --- prompts: what the decoder continues is what the model trained on ------------------------
def test_the_prompt_is_the_training_prefix_and_answers_are_move_tokens(tok, moves):
    grid, start = _episode(3)
    ctx = PlanningContext(grid, CoverageState.empty(grid), start)
    tr = WalkTracker(MapConstraint.build(grid, None, start), moves)
    for t in [moves.first[N], moves.after[N], moves.after[E]]:
        if t not in tr.allowed_ids():
            t = tr.allowed_ids()[0]
        tr.advance([t])
    sample = training_sample(ctx, tr.cells())
    full = tok.encode(encode_chat(tok, sample, add_generation_prompt=False), add_special_tokens=False)
    prompt = prompt_ids(tok, build_messages(ctx))
    assert full[: len(prompt)] == prompt
    answer = full[len(prompt):]
    expect = [moves.first["NESW".index(tr.letters()[0])]] + [moves.after["NESW".index(m)] for m in tr.letters()[1:]]
    assert answer[: len(expect)] == expect and answer[len(expect)] in moves.end
