"""skypilot.sources.SourceGuard: who may feed an input, and which of its messages are taken."""

from __future__ import annotations

import struct

import pytest
from skypilot.errors import RefusedInputError
from skypilot.sources import MAX_SEQUENCE_GAP, Endpoint, InputSpec, SourceGuard, Verdict


def _gid(pid: int, participant: int = 0, entity: int = 1) -> bytes:
    return b"\x01\x0f\x78\xfd" + struct.pack("<H", pid) + b"\x00\x00" + struct.pack("<I", participant) \
        + struct.pack(">I", entity)


OWN = _gid(100)[:12]  # this node's participant: the GUID prefix
LOC = Endpoint("/skypilot/radar_localizer", _gid(100, entity=7))
TWIN = Endpoint("/skypilot/radar_localizer", _gid(200, entity=7))
STRAY = Endpoint("/stray", _gid(300))
POSE = InputSpec("pose", "/skypilot/pose", ("/skypilot/radar_localizer",))
INITIAL = InputSpec("initialpose", "/initialpose", ("/skypilot/demo_operator", "/rviz2"), operators=True)


def _guard(*specs: InputSpec, policy: str = "ignore") -> SourceGuard:
    return SourceGuard(specs or (POSE,), policy, own_nodes={"/skypilot/coverage_mapper"}, own_participant=OWN)


def test_one_expected_publisher_is_ok_and_its_messages_are_taken():
    g = _guard()
    assert g.observe("pose", [LOC]) and g.states["pose"].verdict is Verdict.OK
    assert not g.observe("pose", [LOC])  # nothing changed
    assert all(g.admit("pose", seq) for seq in range(1, 20))
    assert g.conflicts() == {} and g.warnings() == {}


def test_a_sole_unexpected_publisher_is_taken_with_a_warning():
    g = _guard()
    g.observe("pose", [STRAY])
    assert g.states["pose"].verdict is Verdict.SUBSTITUTE
    assert g.warnings()["pose"] == "/skypilot/pose comes from /stray (process 300, participant 0), not from " \
                                   "/skypilot/radar_localizer"
    assert g.admit("pose", 1)


def test_a_twin_of_the_expected_node_is_a_conflict_naming_both_participants():
    g = _guard()
    g.observe("pose", [LOC, TWIN])
    text = g.conflicts()["pose"]
    assert text.startswith("/skypilot/pose has 2 publishers, one expected: ")
    assert "/skypilot/radar_localizer (this participant)" in text
    assert "/skypilot/radar_localizer (process 200, participant 0)" in text


def test_this_nodes_own_publisher_on_the_topic_is_not_a_second_source():
    g = _guard()
    own = Endpoint("/skypilot/coverage_mapper", _gid(100, entity=9))
    g.observe("pose", [LOC, own])
    assert g.states["pose"].verdict is Verdict.OK
    # a same-named node in another participant is not this node
    g.observe("pose", [LOC, Endpoint("/skypilot/coverage_mapper", _gid(200, entity=9))])
    assert g.states["pose"].verdict is Verdict.CONFLICT


def test_in_conflict_the_known_stream_goes_on_and_a_newcomers_numbering_is_dropped():
    g = _guard()
    g.observe("pose", [LOC])
    for seq in range(1, 101):
        assert g.admit("pose", seq)
    g.observe("pose", [LOC, STRAY])
    taken = [g.admit("pose", s) for s in (101, 1, 102, 2, 104, 3, 105)]  # 103 lost in transit
    assert taken == [True, False, True, False, True, False, True]
    assert g.counts() == {"foreign_dropped_pose": 3}
    # a number that could continue either stream is dropped (fail safe)
    g2 = _guard()
    g2.observe("pose", [LOC])
    g2.admit("pose", 10)
    g2.observe("pose", [LOC, STRAY])
    assert not g2.admit("pose", 9)  # the stray's, behind
    assert not g2.admit("pose", 11)  # 11 continues both 10 and 9: ambiguous
    assert g2.admit("pose", 10 + MAX_SEQUENCE_GAP + 1) is False  # too far ahead of the known stream
    assert g2.conflicts()


def test_with_no_known_stream_a_conflict_takes_nothing_and_merge_takes_all():
    g = _guard()
    g.observe("pose", [LOC, TWIN])  # both there from the start
    assert not any(g.admit("pose", s) for s in range(1, 10))
    m = _guard(policy="merge")
    m.observe("pose", [LOC, TWIN])
    assert all(m.admit("pose", s) for s in range(1, 10))
    assert m.counts() == {"foreign_merged_pose": 9}


def test_a_substitutes_stream_is_not_trusted_once_the_expected_node_appears():
    g = _guard()
    g.observe("pose", [STRAY])
    assert g.admit("pose", 50)
    g.observe("pose", [STRAY, LOC])
    assert not g.admit("pose", 51)  # the stream followed was the stray's


def test_operator_inputs_take_several_operators_and_refuse_everything_while_a_stranger_is_on():
    g = _guard(INITIAL)
    rviz, op = Endpoint("/rviz2", _gid(400)), Endpoint("/skypilot/demo_operator", _gid(100, entity=3))
    g.observe("initialpose", [rviz, op])
    assert g.states["initialpose"].verdict is Verdict.OK and g.admit("initialpose", 1)
    g.observe("initialpose", [rviz, op, STRAY])
    assert "/stray (process 300, participant 0) is not an operator" in g.conflicts()["initialpose"]
    assert not g.admit("initialpose", 2)
    g.observe("initialpose", [rviz])  # the stranger left
    assert g.admit("initialpose", 3)


def test_any_operator_and_patterns():
    spec = InputSpec("instruction", "/skypilot/instruction", ("*",), operators=True)
    g = _guard(spec)
    g.observe("instruction", [STRAY])
    assert g.states["instruction"].verdict is Verdict.OK
    assert InputSpec("scan", "/skypilot/scan", ("/skypilot/*radar*",)).expects("/skypilot/radar_sim")
    assert not InputSpec("scan", "/skypilot/scan", ("/skypilot/*radar*",)).expects("/uav2/radar_sim")


def test_a_bad_policy_is_refused():
    with pytest.raises(RefusedInputError, match="source_policy must be ignore, merge or strict"):
        SourceGuard((POSE,), "trust")


def test_a_publisher_whose_node_the_graph_does_not_know_yet_is_named_so_and_is_no_operator():
    unnamed = Endpoint("_NODE_NAMESPACE_UNKNOWN_/_NODE_NAME_UNKNOWN_", _gid(500))
    assert unnamed.describe(OWN) == "an unnamed node (process 500, participant 0)"
    g = _guard(INITIAL)
    g.observe("initialpose", [unnamed])
    assert g.states["initialpose"].verdict is Verdict.CONFLICT and not g.admit("initialpose", 1)


def test_strict_makes_a_sole_unexpected_source_a_conflict_and_takes_none_of_it():
    g = _guard(policy="strict")
    g.observe("pose", [STRAY])
    assert g.conflicts()["pose"].endswith("not from /skypilot/radar_localizer; its messages are refused")
    assert not any(g.admit("pose", s) for s in range(1, 5))
    g.observe("pose", [LOC])  # the expected node alone: taken
    assert g.conflicts() == {} and g.admit("pose", 1)
    g.observe("pose", [LOC, TWIN])  # two publishers: as ignore, the known stream goes on
    assert g.admit("pose", 2) and not g.admit("pose", 1)
