"""Shared by the region-form tests (test_region_*.py): a reading's cells by kind, cover left out,
and a field's rows and columns."""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

from skypilot import regions as R
from skypilot.instruction import parse_instruction
from skypilot.mission import DirectiveKind, MissionSpec


def kinds(text: str, w: int, h: int,
          read: Callable[[str, int, int], MissionSpec] = parse_instruction) -> dict[DirectiveKind, frozenset]:
    """The cells of ``read(text, w, h)`` whose effective kind is not cover, by kind."""
    out: dict[DirectiveKind, set] = {}
    for c, k in read(text, w, h).effective_kinds().items():
        if k is not DirectiveKind.COVER:
            out.setdefault(k, set()).add(c)
    return {k: frozenset(v) for k, v in out.items()}


@dataclass(frozen=True)
class Field:
    """A ``w`` x ``h`` field read by ``read``: ``cells(text)`` is ``kinds`` on it, ``rows(a, b)`` /
    ``cols(a, b)`` the cells of rows / columns a to b (what a test expects a reading to hold)."""

    w: int
    h: int
    read: Callable[[str, int, int], MissionSpec] = parse_instruction

    def cells(self, text: str) -> dict[DirectiveKind, frozenset]:
        return kinds(text, self.w, self.h, self.read)

    def rows(self, a: int, b: int) -> frozenset:
        return R.rows(a, b, self.w, self.h).cells

    def cols(self, a: int, b: int) -> frozenset:
        return R.columns(a, b, self.w, self.h).cells
