"""The project's one error family: what went wrong, in the few kinds a caller acts on.

Every exception the core raises on purpose derives from :class:`SkypilotError` through one of
three kinds; none is a ``ValueError``, so a builtin ``ValueError``/``TypeError``/``KeyError``
escaping the core is a programming error and is never mistaken for a refusal:

* :class:`RefusedInputError` (``REFUSED_INPUT``): the caller gave something malformed or out
  of range (an instruction, a map, a scan, a bag, a file, a parameter). Fix the input.
* :class:`InfeasibleError` (``INFEASIBLE``): the input is well formed but asks for the
  impossible (nothing left to plan, walled-in cells, a budget no plan meets). Change the request.
* :class:`UnavailableError` (``UNAVAILABLE``): something the request needs is not there right
  now (a model file, a serial link, a backend, a source). Retry or fix the environment.

Adapters (the CLI, the ROS nodes) catch ``SkypilotError`` and report ``exc.code`` with the
one-line message; anything else is logged with its traceback and counted as a fault.
"""

from __future__ import annotations

from enum import Enum
from typing import ClassVar


class ErrorKind(str, Enum):
    """Stable codes for the kinds; services/actions map them to their numeric error codes."""

    REFUSED_INPUT = "REFUSED_INPUT"
    INFEASIBLE = "INFEASIBLE"
    UNAVAILABLE = "UNAVAILABLE"


class SkypilotError(Exception):
    """Base of every error the project raises on purpose; ``kind`` says how a caller reacts."""

    kind: ClassVar[ErrorKind] = ErrorKind.REFUSED_INPUT

    @property
    def code(self) -> str:
        """The kind's stable short code (``"REFUSED_INPUT"`` ...)."""
        return self.kind.value

    def one_line(self) -> str:
        """The message on one line (whitespace collapsed), or the class name when empty."""
        return " ".join(str(self).split()) or type(self).__name__


class RefusedInputError(SkypilotError):
    """A malformed or out-of-range input: an instruction, map, scan, bag, file or parameter."""

    kind = ErrorKind.REFUSED_INPUT


class InfeasibleError(SkypilotError):
    """A well-formed request that cannot be met: nothing to plan, walled cells, a budget."""

    kind = ErrorKind.INFEASIBLE


class UnavailableError(SkypilotError):
    """A resource the request needs is missing now: a model file, a link, a backend."""

    kind = ErrorKind.UNAVAILABLE


# CLI exit status: 2 for any error of the family (the kind is in the message's words; scripts
# already rely on 2 for bad input), 70 (EX_SOFTWARE of sysexits.h) for a fault: any other exception.
EXIT_ERROR = 2
EXIT_FAULT = 70
