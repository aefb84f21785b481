"""Errors the instruction parser raises: every one is a ``ValueError`` whose message says why."""

from __future__ import annotations

from skypilot.errors import RefusedInputError


class InstructionError(RefusedInputError):
    """The instruction cannot be turned into a spec; the message says why."""


class ContradictionError(InstructionError):
    """Two parts of the instruction ask for incompatible things."""


class UnsafeInstructionError(InstructionError):
    """The instruction tries to lift a configured limit or to override the system."""


class NotUnderstoodError(InstructionError):
    """Nothing in the instruction was recognised (gibberish): no reader should guess at it."""


class UnreadShapeError(InstructionError):
    """Beside a prohibition, a word that shapes a region (a number, "above", "deep") was left
    unread: the forbidden place may be larger than what was read, so no reader guesses at it."""
