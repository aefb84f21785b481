"""The marks that end a sentence or a clause as the reader's stages split text: one list, read by all."""

from __future__ import annotations

SENTENCE_ENDS = frozenset({".", ";", "!", "?", "\n"})
# a clause also ends at a comma, a colon and the end of the text ("")
CLAUSE_ENDS = SENTENCE_ENDS | {",", ":", ""}
# where a pause falls before a list marker ("1)", "a.")
PAUSES = SENTENCE_ENDS | {",", ":"}

__all__ = ["CLAUSE_ENDS", "PAUSES", "SENTENCE_ENDS"]
