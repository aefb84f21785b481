"""English instruction -> :class:`~skypilot.mission.MissionSpec`, with no LLM.

Entry point: :func:`parse_instruction` ``(text, width, height) -> MissionSpec``.

How it reads a message (each step is small and testable):

1. :func:`sanitize`: bytes must be UTF-8, at most :data:`MAX_CHARS` characters, no control or
   invisible format characters; NFKC folds full-width digits and "Ⅱ" into plain text.
2. :func:`check_unsafe`: prompt-injection and limit-lifting phrases ("ignore previous
   instructions", "disable the geofence", "fly into the no-fly zone") reject the whole message.
3. Tokens; hyphens inside words are dropped ("top-left" = "top left"); unknown words within
   edit distance 1 (2 for long words) of the vocabulary are corrected, and the note says so.
4. Items: region phrases (quadrants, halves, rows, columns, cells, rectangles, centre, whole
   field, "the rest") and a phrase lexicon (actions, adverbs, negation, ordering, except,
   only, start / end).
5. Phrases: each action cue attaches forward to the regions after it or back to those before
   it; "and" / "," list regions; "then", "first", "before", "after" order phrases.
6. Kinds per phrase: avoid > skip > focus > rapid > cover; negation turns "search" into skip
   and "enter" / "fly through" into avoid. A phrase asking both "carefully" and "quickly" is a
   contradiction; a phrase with a region but no action inherits the previous action.
7. The spec is validated (:meth:`MissionSpec.validate`): overlapping contradictory
   directives raise :class:`ContradictionError`.

It never guesses: words it did not use are returned in ``spec.unparsed`` (``strict=True``
turns them into an error), and a message in which nothing was understood is an error.
"""

from __future__ import annotations

from skypilot.instruction.errors import ContradictionError, InstructionError, NotUnderstoodError, UnsafeInstructionError
from skypilot.instruction.lexicon import VOCABULARY, Cat, It
from skypilot.instruction.parser import parse_instruction
from skypilot.instruction.regions import Item, Special
from skypilot.instruction.sanitise import MAX_CHARS, check_unsafe, sanitize
from skypilot.instruction.sets import instruction_set
from skypilot.instruction.spelling import correct_word
from skypilot.instruction.tokens import Token, tokenize

__all__ = [
    "ContradictionError",
    "InstructionError",
    "MAX_CHARS",
    "NotUnderstoodError",
    "UnsafeInstructionError",
    "VOCABULARY",
    "Cat",
    "It",
    "Item",
    "Special",
    "Token",
    "check_unsafe",
    "correct_word",
    "instruction_set",
    "parse_instruction",
    "sanitize",
    "tokenize",
]
