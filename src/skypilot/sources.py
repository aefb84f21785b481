"""Who may feed a node's input: one source per single-source topic, operators only for commands.

A drone's graph has exactly one publisher of each of its state inputs (the scan, the attitude,
the pose, the coverage map, the vehicle state, the path plan): a second one is another graph on
the same DDS domain (a second drone or demo without a namespace of its own) or a stray node,
and a node that takes both flies on a mix of two worlds. :class:`SourceGuard` holds, per input,
the node names expected to publish it (``fnmatch`` patterns over fully qualified names:
``/skypilot/radar_localizer``, ``/*/radar*``) and judges the publishers the ROS graph lists:

* no publisher: ``NONE``; one, expected: ``OK``; one, not expected: ``SUBSTITUTE`` (a bag
  player, a test probe, a replacement driver: taken, and said on /diagnostics as a warning);
* two or more (this node's own publishers excluded): ``CONFLICT``, naming every one;
* an operator input (``/initialpose``, instructions): ``OK`` only while every publisher is an
  operator (several may be); any other publisher on it is a ``CONFLICT``.

Messages (:meth:`SourceGuard.admit`): while an input is OK or a substitute, every message is
taken (``policy`` ``strict``: a sole unexpected source is a conflict too, none of its messages
taken). In conflict, ``policy`` ``merge`` takes them all (reported); ``ignore`` (the default)
takes only those that continue the stream of the source it had before the conflict. rclpy 7.1
gives a message's per-writer ``publication_sequence_number`` but not the writer's GID (rclcpp's
``MessageInfo`` has it), so the stream is followed by its numbers: a newcomer numbers from 1, so
its messages fall behind the known stream and are dropped; a number that could belong to either
is dropped too (fail safe), and with no stream known (both there from the start) nothing is
taken. Operator inputs in conflict take nothing.
"""

from __future__ import annotations

import fnmatch
import struct
from collections.abc import Iterable, Sequence
from dataclasses import dataclass, field
from enum import Enum

from skypilot.errors import RefusedInputError

POLICIES = ("ignore", "merge", "strict")
ANY = "*"
# A reliable keep-last reader may skip numbers (its queue overflowed), a best-effort one more:
# a message up to this far ahead of its stream's last still continues it.
MAX_SEQUENCE_GAP = 50
# rmw's name for an endpoint whose node the graph has not learnt yet (its discovery info lags)
UNKNOWN_NODE = "_NODE_NAME_UNKNOWN_"


class Verdict(Enum):
    NONE = "none"
    OK = "ok"
    SUBSTITUTE = "substitute"
    CONFLICT = "conflict"


@dataclass(frozen=True)
class Endpoint:
    """A publisher as the ROS graph lists it: its node's fully qualified name and its GID."""

    node: str
    gid: bytes = b""

    @property
    def participant(self) -> bytes:
        """The DDS participant (GUID prefix, 12 bytes): one per process context."""
        return self.gid[:12]

    def describe(self, own_participant: bytes = b"") -> str:
        """``/skypilot/planner (this participant)`` or ``/skypilot/planner (process 4711, participant
        0)``: two graphs' nodes share names, so the DDS participant tells them apart (Fast DDS
        puts the pid's low 16 bits and the participant's index in the GUID prefix)."""
        node = "an unnamed node" if self.node.endswith(UNKNOWN_NODE) else self.node
        if len(self.gid) < 12:
            return node
        if own_participant and self.participant == own_participant:
            return f"{node} (this participant)"
        if self.gid[:2] == b"\x01\x0f":  # eProsima: vendor, host (2 bytes), pid (2), random (2), participant (4)
            pid, index = struct.unpack("<H", self.gid[4:6])[0], struct.unpack("<I", self.gid[8:12])[0]
            return f"{node} (process {pid}, participant {index})"
        return f"{node} (gid {self.gid[:12].hex()})"


@dataclass(frozen=True)
class InputSpec:
    """One guarded input: ``expected`` are fnmatch patterns over fully qualified node names."""

    name: str
    topic: str
    expected: tuple[str, ...]
    operators: bool = False  # several publishers allowed, each of them must be expected

    def expects(self, node: str) -> bool:
        return any(p == ANY or fnmatch.fnmatchcase(node, p) for p in self.expected)


@dataclass
class InputState:
    verdict: Verdict = Verdict.NONE
    publishers: tuple[Endpoint, ...] = ()
    message: str = ""
    checked: bool = False
    trusted: int | None = None  # the last sequence number of the source in force
    foreign: list[int] = field(default_factory=list)  # last numbers of the streams dropped
    taken: int = 0
    dropped: int = 0
    merged: int = 0


class SourceGuard:
    """The judged state of a node's guarded inputs (thread-safe use: one caller at a time)."""

    def __init__(self, specs: Iterable[InputSpec], policy: str = "ignore",
                 own_nodes: Iterable[str] = (), own_participant: bytes = b"") -> None:
        if policy not in POLICIES:
            raise RefusedInputError(f"source_policy must be ignore, merge or strict, not {policy!r}")
        self.specs = {s.name: s for s in specs}
        self.policy = policy
        self.own_nodes = frozenset(own_nodes)
        self.own_participant = own_participant
        self.states = {name: InputState() for name in self.specs}

    def is_own(self, ep: Endpoint) -> bool:
        return ep.node in self.own_nodes and (not self.own_participant or ep.participant == self.own_participant)

    def observe(self, name: str, publishers: Sequence[Endpoint]) -> bool:
        """Judge ``name``'s publishers; True when its verdict or its publishers changed."""
        spec, state = self.specs[name], self.states[name]
        others = tuple(sorted((p for p in publishers if not self.is_own(p)), key=lambda p: (p.node, p.gid)))
        verdict, message = self._judge(spec, others)
        changed = not state.checked or verdict != state.verdict or others != state.publishers
        if changed and verdict is Verdict.CONFLICT and state.verdict is Verdict.SUBSTITUTE \
                and any(spec.expects(p.node) for p in others):
            state.trusted = None  # the stream followed so far was not the expected node's
        if verdict is not Verdict.CONFLICT:
            state.foreign.clear()
        state.verdict, state.publishers, state.message, state.checked = verdict, others, message, True
        return changed

    def _judge(self, spec: InputSpec, others: tuple[Endpoint, ...]) -> tuple[Verdict, str]:
        names = ", ".join(p.describe(self.own_participant) for p in others)
        wanted = " or ".join(spec.expected)
        if not others:
            return Verdict.NONE, ""
        if spec.operators:
            strangers = [p for p in others if not spec.expects(p.node)]
            if not strangers:
                return Verdict.OK, ""
            return Verdict.CONFLICT, (f"{spec.topic}: {', '.join(p.describe(self.own_participant) for p in strangers)} "
                                      f"is not an operator ({wanted}); its messages are refused")
        if len(others) > 1:
            return Verdict.CONFLICT, f"{spec.topic} has {len(others)} publishers, one expected: {names}"
        if spec.expects(others[0].node):
            return Verdict.OK, ""
        if self.policy == "strict":
            return Verdict.CONFLICT, f"{spec.topic} comes from {names}, not from {wanted}; its messages are refused"
        return Verdict.SUBSTITUTE, f"{spec.topic} comes from {names}, not from {wanted}"

    def admit(self, name: str, sequence: int | None) -> bool:
        """Whether a message on ``name`` numbered ``sequence`` (its writer's publication
        sequence number; None if the middleware gave none) is taken."""
        spec, state = self.specs[name], self.states[name]
        if state.verdict is not Verdict.CONFLICT:
            state.taken += 1
            if sequence is not None:
                state.trusted = sequence
            return True
        if spec.operators or (self.policy == "strict" and len(state.publishers) == 1):
            state.dropped += 1  # a stranger on an operator input, or strict and the sole source a stranger
            return False
        if self.policy == "merge":
            state.merged += 1
            return True
        take = self._continues(state, sequence)
        state.taken += take
        state.dropped += not take
        return take

    @staticmethod
    def _continues(state: InputState, seq: int | None) -> bool:
        """Ignore policy in conflict: does ``seq`` continue the trusted stream, and no other?"""
        if seq is None or state.trusted is None:
            return False
        near = [i for i, last in enumerate(state.foreign) if last < seq <= last + MAX_SEQUENCE_GAP]
        trusted = state.trusted < seq <= state.trusted + MAX_SEQUENCE_GAP
        if trusted and not near:
            state.trusted = seq
            return True
        if near:
            state.foreign[near[0]] = seq
        elif not trusted:
            state.foreign.append(seq)
        return False

    def conflicts(self) -> dict[str, str]:
        """Input name -> what is wrong, for every input in conflict now."""
        return {n: s.message for n, s in self.states.items() if s.verdict is Verdict.CONFLICT}

    def warnings(self) -> dict[str, str]:
        return {n: s.message for n, s in self.states.items() if s.verdict is Verdict.SUBSTITUTE}

    def counts(self) -> dict[str, int]:
        """``dropped_<input>`` / ``merged_<input>`` for every input that dropped or merged some."""
        out: dict[str, int] = {}
        for n, s in self.states.items():
            if s.dropped:
                out[f"foreign_dropped_{n}"] = s.dropped
            if s.merged:
                out[f"foreign_merged_{n}"] = s.merged
        return out
