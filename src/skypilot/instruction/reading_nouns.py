"""A task word said as a noun is no task where an avoid holds its place: "On my map the top-left square is a
pond. Don't fly there.", "The approach along column 3 is watched - avoid column 3.", "The patrol route along row 7
is busy. Avoid row 7."

The reader takes "map", "approach", "scan", "search", "patrol" for the verb of a task wherever they stand, so the
place they are said with was given a search, and the avoid of the same place after it made the text a
contradiction (refused). After "my", "our", "your", "the", "this" ... the word names a thing (the operator's map,
the approach road), not an order; with an avoid that holds every cell of that "task", the avoid is what the
operator asked for, and dropping the noun's task can only leave a place avoided that was searched. An order said
as one ("Search row 3. Never fly over row 3.", "Do a sweep of column 2, and keep off column 2": "a" is no
possessive) stays a contradiction. R2, session 21.
"""

from __future__ import annotations

from skypilot.instruction.reading_state import _Reading
from skypilot.mission import TASK_KINDS, Directive, DirectiveKind

# the words that make the next one a noun: a thing owned or pointed at, never an order
_NOUN_MARKERS = {"my", "our", "your", "the", "their", "his", "her", "its", "this", "that", "these", "those"}


def _said_as_a_noun(r: _Reading, source: str) -> bool:
    """``source`` (a task's words) starts with a word right after a noun marker in the text."""
    at = r.clean.find(source) if source and source[:1].isalpha() else -1
    if at <= 0:
        return False
    before = r.clean[:at].split()
    return bool(before) and before[-1].lower() in _NOUN_MARKERS


def drop_noun_tasks(r: _Reading, resolved: list[Directive]) -> None:
    """Drop (in place) each task said as a noun whose every cell an avoid of the reading holds."""
    avoided = [d.cells for d in resolved if d.kind is DirectiveKind.AVOID]
    for i in range(len(resolved) - 1, -1, -1):
        d = resolved[i]
        if d.kind in TASK_KINDS and any(d.cells <= a for a in avoided) and _said_as_a_noun(r, d.source):
            del resolved[i]
            r.notes.append(f"'{d.source}': a task word said as a noun, under an avoid of its place: the avoid holds")
