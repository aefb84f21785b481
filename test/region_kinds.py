"""Shared by the region-form tests (test_region_*.py): a reading's cells by kind, cover left out."""

from __future__ import annotations

from collections.abc import Callable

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
