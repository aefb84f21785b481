"""Stage 1's MCTS: one real search (proposer backend, seeded 4 x 3 map) checked against a hand
computation of its rewards, UCT choices and back-propagated values; robustness to junk answers;
the tree dump; the planner interface."""

from __future__ import annotations

import json
import math

import pytest

from skypilot.coverage import validate_plan
from skypilot.errors import RefusedInputError
from skypilot.grid import GridMap, generate_map
from skypilot.llm.backend import Completion, LLMError
from skypilot.llm.prompts import decode_moves
from skypilot.planners import PLANNER_NAMES, make_planner
from skypilot.planners.mcts import MCTS, MCTSConfig
from skypilot.planners.mcts_reward import RewardWeights
from skypilot.planners.proposer import ProposerBackend, ProposerConfig

# y = 2 at the top; free cells: 10 (obstacles at (0, 2) and (1, 1))
SMALL = GridMap.from_text("#...\n.#..\n....")


def small_config(**kw) -> MCTSConfig:
    # every constant spelled out, so the hand computation below does not depend on config/mcts.yaml
    base = dict(rollouts=5, max_depth=3, root_children=2, children_per_node=2, max_nodes=64, time_budget_s=None, dedupe=False,
                w=1.0, eps=1e-3, alpha=0.5, backprop_base="reward", weights=RewardWeights(1.0, 2.0, 1.0),
                p_a2=0.15, p_a3=0.85, compliance_from="model", evaluate_invalid=False, a4="backend")
    base.update(kw)
    return MCTSConfig(**base).check()


def small_search(seed: int = 0, **kw):
    proposer = ProposerBackend(ProposerConfig(a1_operators={"grounded": 0.4, "mission": 0.3, "lawnmower": 0.15, "greedy": 0.15},
                                              a1_kicks=(0, 2, 10, 50), a1_restarts=(1, 2, 4), a1_error_rate=0.2,
                                              a2_regenerate_share=0.3, a3_tries=8, weights=RewardWeights(1.0, 2.0, 1.0)))
    return MCTS(small_config(**kw), proposer).search(SMALL, None, (0, 0), seed=seed)


def test_search_matches_the_hand_computation():
    r = small_search(seed=0)
    nodes = r.nodes
    # The answers of this seeded search (what the proposer said; the tree dump shows them too)
    answers = {
        1: "E E E N W S W W N S E E N N W E E",
        2: "E E E N W N W E E W S S W W N",
        3: "E E E N W N W",
        4: "N S E E N N W E E S S",
        5: "E E N N E S S",
        6: "E E E N N W S",
        7: "N S E E N N W E E S S",  # A2 on a valid node answered #4's walk again (dedupe is off here)
        8: "E E N N E S S",
        9: "E E E N W N E",
        10: "E E E N W",
        11: "E E N E S",
    }
    assert {i: nodes[i].answer for i in answers} == answers
    assert [n.action for n in nodes] == ["root", "A1", "A2", "A3", "A1", "A3", "A3", "A2", "A3", "A3", "A3", "A3"]
    assert [n.parent for n in nodes] == [None, 0, 1, 2, 0, 4, 5, 4, 7, 5, 1, 10]

    # Rewards by hand, Q = 1 CR - 2 DR + 1 E, E = 1 (no instruction), 10 free cells, start (0, 0):
    #  #1 visits (1,0) (2,0) (3,0) (3,1) (2,1) (2,0) (1,0) (0,0) (0,1) (0,0) (1,0) (2,0) (2,1) (2,2) (1,2) (2,2) (3,2):
    #     all 10 cells, revisited (0,0) (1,0) (2,0) (2,1) (2,2): DR 5/10 -> Q = 1 - 1 + 1 = 1.0
    #  #2 all 10, revisited (2,2) (2,1) (2,0) (1,0) (0,0): DR 0.5 -> 1.0
    #  #3 (0,0) (1,0) (2,0) (3,0) (3,1) (2,1) (2,2) (1,2): CR 8/10, no revisit -> 0.8 + 1 = 1.8
    #  #4 = #7: all 10, revisited (0,0) (2,2): DR 0.2 -> 1 - 0.4 + 1 = 1.6
    #  #5 = #8: (0,0) (1,0) (2,0) (2,1) (2,2) (3,2) (3,1) (3,0): 8 cells once -> 1.8
    #  #6: (0,0) (1,0) (2,0) (3,0) (3,1) (3,2) (2,2) (2,1) -> 1.8;  #9: ... (3,1) (2,1) (2,2) (3,2) -> 1.8
    #  #10: (0,0) (1,0) (2,0) (3,0) (3,1) (2,1): CR 0.6 -> 1.6;  #11: (0,0) (1,0) (2,0) (2,1) (3,1) (3,0) -> 1.6
    hand_reward = {1: 1.0, 2: 1.0, 3: 1.8, 4: 1.6, 5: 1.8, 6: 1.8, 7: 1.6, 8: 1.8, 9: 1.8, 10: 1.6, 11: 1.6}
    for i, q in hand_reward.items():
        assert nodes[i].valid
        assert nodes[i].reward == pytest.approx(q, abs=1e-12), i
        assert not validate_plan(SMALL, (0, 0), decode_moves((0, 0), answers[i].split()))

    # Rollouts by hand (w = 1, eps = 1e-3, UCT = Q^ + sqrt((ln N(parent) + 1) / (N + eps)), a = 0.5):
    #  R1: root grows #1 (1.0); #1 grows #2 (A2, 1.0); #2 grows #3 (A3, 1.8, depth 3: terminal).
    #      back-prop from #3: #2 = 0.5 * 1.0 + 0.5 * 1.8 = 1.4; #1 = 0.5 * 1.0 + 0.5 * 1.4 = 1.2; root = 1.2
    #  R2: root (N 2) grows #4 (1.6); UCT #1 = 1.2 + sqrt((ln 2 + 1) / 1.001) = 2.5006, #4 (unvisited)
    #      = 1.6 + sqrt(1.6931 / 0.001) = 42.75 -> #4; #4 grows #5 (1.8): #4 = 0.5 * 1.6 + 0.5 * 1.8 = 1.7;
    #      #5 grows #6 (1.8, terminal): #5 = 1.8, #4 = 1.7, root = 1.7
    #  R3: root (N 3) is full: #1 = 1.2 + sqrt((ln 3 + 1) / 1.001) = 2.6479, #4 = 1.7 + 1.4479 = 3.1479 -> #4;
    #      #4 grows #7 (A2, 1.6), #4 = 0.5 * 1.6 + 0.5 * max(1.8, 1.6) = 1.7; the unvisited #7 wins;
    #      #7 grows #8 (1.8, terminal): #7 = 0.5 * 1.6 + 0.5 * 1.8 = 1.7
    #  R4: root (N 4): #1 = 1.2 + sqrt((ln 4 + 1) / 1.001) = 2.7440, #4 (N 2) = 1.7 + sqrt(2.3863 / 2.001) = 2.7920
    #      -> #4 (full); parent N 3: #5 = 1.8 + 1.4479 = 3.2479, #7 = 1.7 + 1.4479 = 3.1479 -> #5;
    #      #5 grows #9 (1.8, terminal), #5 = 1.8
    #  R5: root (N 5): #1 (N 1) = 1.2 + sqrt((ln 5 + 1) / 1.001) = 2.8146, #4 (N 3) = 1.7 + sqrt(2.6094 / 3.001)
    #      = 2.6325 -> #1 (exploration wins); #1 grows #10 (1.6): #1 = 0.5 * 1.0 + 0.5 * max(1.4, 1.6) = 1.3;
    #      the unvisited #10 wins; #10 grows #11 (1.6, terminal): #10 = 1.6
    assert [t["path"] for t in r.trace] == [[0, 1, 2, 3], [0, 4, 5, 6], [0, 4, 7, 8], [0, 4, 5, 9], [0, 1, 10, 11]]
    assert [t["expanded"] for t in r.trace] == [[1, 2, 3], [4, 5, 6], [7, 8], [9], [10, 11]]

    def uct(q, n, parent_n):
        return q + 1.0 * math.sqrt((math.log(parent_n) + 1) / (n + 1e-3))

    assert uct(1.2, 1, 2) == pytest.approx(2.5006, abs=1e-4)
    assert uct(1.7, 2, 4) > uct(1.2, 1, 4)  # R4 goes to #4
    assert uct(1.8, 1, 3) > uct(1.7, 1, 3)  # ... then to #5
    assert uct(1.2, 1, 5) > uct(1.7, 3, 5)  # R5 goes to #1

    assert [n.n for n in nodes] == [5, 2, 1, 1, 3, 2, 1, 1, 1, 1, 1, 1]
    hand_q = [1.7, 1.3, 1.4, 1.8, 1.7, 1.8, 1.8, 1.7, 1.8, 1.8, 1.6, 1.6]
    assert [n.q for n in nodes] == pytest.approx(hand_q, abs=1e-12)
    assert [n.terminal for n in nodes] == [False, False, False, True, False, False, True, False, True, True, False, True]
    # the answer: the best own reward (1.8; #3 is the oldest of those) beats the best A1 proposal (#4's 1.6)
    assert r.best == 3 and r.best_a1 == 4
    assert r.best_reward > r.best_a1_reward
    # calls: 11 answers (A1-A3) plus one A4 evaluation per valid node (all 11 are valid)
    assert r.stats.calls == 22 and r.stats.by_action == {"A1": 2, "A2": 2, "A3": 7, "A4": 11}


def test_dedupe_scores_a_repeated_answer_without_a_call_and_stops_there():
    r = small_search(seed=0, dedupe=True)
    twins = [n for n in r.nodes[1:] if any(f.startswith("same trajectory as node #") for f in n.feedback)]
    assert twins and all(n.terminal and not n.children for n in twins)
    for n in twins:
        first = r.nodes[int(n.feedback[-1].rsplit("#", 1)[1])]
        assert first.cells == n.cells and first.reward == n.reward and first.id < n.id
    distinct_valid = {tuple(n.cells) for n in r.nodes[1:] if n.valid}
    assert r.stats.by_action["A4"] == len(distinct_valid)


def test_local_a4_gives_the_same_tree_without_the_calls():
    """With the proposer, A4 answered locally (no call) is the same judgement: the same tree."""
    a, b = small_search(seed=0), small_search(seed=0, a4="local")
    assert [(n.answer, n.reward, n.q, n.n, n.terminal) for n in a.nodes] == [(n.answer, n.reward, n.q, n.n, n.terminal) for n in b.nodes]
    assert "A4" not in b.stats.by_action and b.stats.calls == a.stats.calls - a.stats.by_action["A4"]
    with pytest.raises(RefusedInputError, match="a4"):
        small_config(a4="nobody")


def test_backprop_base_estimate_and_alpha_one():
    """alpha = 1: a node's value is its best child's (its own reward no longer counts)."""
    r = small_search(seed=0, alpha=1.0)
    for n in r.nodes:
        if n.children:
            assert n.q == pytest.approx(max(r.nodes[c].q for c in n.children))
    with pytest.raises(RefusedInputError, match="alpha"):
        small_config(alpha=0.0)


def test_search_is_deterministic_and_seed_dependent():
    g = generate_map("blocks", "medium", 10, 10, seed=4)
    start = g.free_cells()[0]
    eng = MCTS(MCTSConfig.load(None, rollouts=4))
    a = eng.search(g, None, start, seed=3).to_json()
    b = eng.search(g, None, start, seed=3).to_json()
    c = eng.search(g, None, start, seed=4).to_json()
    for d in (a, b, c):
        d.pop("seconds")
    assert a == b
    assert [n["answer"] for n in a["nodes"]] != [n["answer"] for n in c["nodes"]]


class JunkBackend:
    """Answers A1 with prose, then a move list into the wall, then raises."""

    name = "junk"
    model = "junk-1"

    def __init__(self):
        self.calls = 0

    def chat(self, messages, params=None, context=None):
        self.calls += 1
        if self.calls == 1:
            text = "Sure! Here is a great plan: go around the field."
        elif self.calls == 2:
            text = "W W W"
        else:
            raise LLMError("junk backend: server went away")
        return Completion(text, 10, len(text.split()), 0.0, self.name, self.model)


def test_unparsable_answers_and_backend_errors_become_zero_nodes():
    cfg = small_config(rollouts=3, root_children=3, max_depth=1)
    r = MCTS(cfg, JunkBackend()).search(SMALL, None, (0, 0), seed=0)
    n1, n2, n3 = r.nodes[1:4]
    assert n1.cells is None and n1.reward == 0.0 and not n1.valid
    assert any("could not read" in f for f in n1.feedback)
    assert n2.cells == [(-1, 0), (-2, 0), (-3, 0)] and n2.reward == 0.0
    assert n2.feedback[0] == "step 1 leaves the map at (-1, 0)"
    assert n3.reward == 0.0 and "server went away" in n3.feedback[0]
    assert r.best is None and r.stats.errors == 1
    planner = make_planner("mcts")
    planner._engine = MCTS(cfg, JunkBackend())
    plan = planner.plan(SMALL, None, (0, 0))
    assert plan.cells == [] and "no valid node" in plan.explanation


def test_invalid_node_is_repaired_by_a2_with_its_feedback():
    """A1 answers with a no-fly entry; the child of that node is A2 and fixes it."""
    g = generate_map("scattered", "sparse", 8, 8, seed=1)
    start = g.free_cells()[0]
    no_fly = frozenset({c for c in g.free_cells() if c[0] == 3 and c[1] >= 2})
    prop = ProposerBackend(ProposerConfig(a1_error_rate=1.0))
    found = False
    for seed in range(6):
        r = MCTS(small_config(rollouts=6, root_children=3), prop).search(g, None, start, no_fly=no_fly, seed=seed)
        for n in r.nodes[1:]:
            if not n.valid and n.children:
                kid = r.nodes[n.children[0]]
                assert kid.action == "A2"
                found = found or kid.valid
        assert r.best is not None and not validate_plan(g, start, r.best_cells, no_fly)
    assert found


def test_tree_dump_and_planner_registry(tmp_path):
    assert "mcts" in PLANNER_NAMES
    planner = make_planner("mcts", rollouts=3, tree_dump=str(tmp_path / "tree"))
    g = generate_map("blocks", "sparse", 6, 6, seed=2)
    start = g.free_cells()[3]
    plan = planner.plan(g, None, start, horizon=4)
    assert len(plan.cells) == 4 and plan.planner == "mcts"
    assert not validate_plan(g, start, plan.extras["walk"])
    doc = json.loads((tmp_path / "tree" / "tree.json").read_text())
    assert len(doc["nodes"]) == plan.extras["nodes"] + 1 and doc["best"] is not None
    assert {"action", "q", "n", "feedback", "reward"} <= set(doc["nodes"][1])
    text = (tmp_path / "tree" / "tree.txt").read_text()
    assert text.splitlines()[1].startswith("#0 root x") and "<- best" in text and "Q^" in text
    with pytest.raises(RefusedInputError, match="rollouts"):
        make_planner("mcts", rollouts=0).plan(g, None, start)


def test_bench_rows_report_the_answer_against_the_best_a1():
    from skypilot.bench.config import Table1Config
    from skypilot.bench.episode import episode_map, run_one, summarise

    cfg = Table1Config.load(None)
    recs = []
    for fam in cfg.families:
        for dens in cfg.densities:
            grid, start = episode_map(fam, dens, 0, 0, (10, 10))
            recs.append(run_one("mcts", {"rollouts": 3}, grid, start))
    assert all(r["valid"] and r["mcts_reward"] >= r["best_a1_reward"] for r in recs)
    s = summarise(recs)["mcts_vs_a1"]
    assert s["episodes"] == 6 and s["below"] == 0 and s["improved"] == sum(r["mcts_reward"] > r["best_a1_reward"] for r in recs)
    assert "mcts" in cfg.planners  # the Table I config has the MCTS row
