"""Where someone was last seen is the reason for the search said over it ("Walker last seen at (2, 2). Focus on the
south-west quadrant."): an orphan place that may be dropped (``reading_state._drop_avoided_orphans``). Narrow on
purpose: a word between the sighting and its place, or after the place, may be a hazard the vocabulary lacks
("... at (2, 2) where the power line came down"); R2, session 21."""

from __future__ import annotations

from typing import TYPE_CHECKING

from skypilot.instruction.phrase_lex import _SEPARATORS
from skypilot.mission import Directive, DirectiveKind

if TYPE_CHECKING:
    from skypilot.instruction.reading_state import _Reading

# a sighting of the one searched for ("walker last seen at X", "her phone last pinged in column 4", "last known
# position X"): the place is why the search is where it is, not a hazard (R2 s21)
_SIGHTED = {("last", "seen"), ("last", "spotted"), ("last", "sighted"), ("last", "pinged"), ("last", "known"),
            ("last", "heard"), ("last", "located"), ("last", "fix"), ("went", "missing"), ("was", "lost")}
# ... unless a hazard is said of it ("fire last seen at X"): then the search over it is never guessed
_SIGHTED_HAZARDS = {"fire", "fires", "smoke", "flames", "blaze", "wasps", "hornets", "bees", "swarm", "bull", "bulls",
                    "wire", "wires", "cable", "cables", "chemical", "chemicals", "drums", "gas", "leak", "explosive",
                    "explosives", "bomb", "suspect", "gunman", "armed", "shooter", "sinkhole", "collapse", "hazard",
                    "danger", "dangerous", "toxic", "crane", "mast", "pylon", "tower", "poles", "pole"}


_SIGHTING_GLUE = {"at", "in", "on", "near", "by", "around", "round", "beside", "next", "to", "close", "the", "a", "right",
                  "just", "somewhere", "of", "inside", "within", "about", "roughly", "approximately", "cell", "square",
                  "was", "were", "is", "position", "location", "known", "heading", "towards", "into"}


def _sighting_searched(r: _Reading, resolved: list[Directive], said: str, cells: frozenset[tuple[int, int]],
                       sentence: int) -> bool:
    """``said`` (an orphan) is where someone or something searched for was last seen, and a search (cover or
    focus) said in its sentence or after it holds every one of its cells ("Walker last seen at (2, 2). Focus on
    the south-west quadrant."). A place merely said under a wider search ("Hornet nest at (2, 2). Focus on the
    south-west quadrant.") stays refused: it may be a hazard the vocabulary lacks (session 19)."""
    at = r.orphan_starts.get(said, -1)
    if at < 0:
        return False
    start = max((i + 1 for i in range(at) if r.toks[i].text in _SEPARATORS), default=0)
    end = next((i for i in range(at, len(r.toks)) if r.toks[i].text in _SEPARATORS), len(r.toks))
    words = [t.text.lower() for t in r.toks[start:end]]  # its sentence: "Walker last seen at (2, 2)"
    pair = next((i for i, p in enumerate(zip(words, words[1:], strict=False)) if p in _SIGHTED), None)
    if pair is None or _SIGHTED_HAZARDS & set(words):
        return False
    # between the sighting and the place only words that place it, and nothing said after the place: any other
    # word may be a hazard the vocabulary lacks ("... at (2, 2) where the power line came down", "last seen by the
    # bonfire at (2, 2)"; found attacking this rule before it shipped its first form)
    between = words[pair + 2:at - start]
    after = [t.text.lower() for t in r.toks[r.orphan_ends.get(said, end):end]]
    if any(w.isalpha() and w not in _SIGHTING_GLUE for w in between) or any(w.isalpha() for w in after):
        return False
    searched = [d.cells for d in resolved if d.kind in (DirectiveKind.COVER, DirectiveKind.FOCUS) and cells <= d.cells]
    return any(c in searched and at >= sentence for c, at in r.tasks_at)
