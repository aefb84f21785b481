"""An edge band said as how far to keep from the edge, in lines (stage 3, a token fold): "keep 2 columns off
the east edge", "keep three rows back from the southern boundary", "stay 2 rows away from the north edge",
"stay 2 columns clear of the east side".

The count of lines stood before the keep-away particle, where the reader looks for a margin in cells, so
"columns off the east edge" was refused ("which column?"). Folded to the order the reader reads ("keep
away from the southern 3 rows"): the band of that many lines along that edge, as "keep off the east 2
columns" always read. Only with a line noun that runs along the edge named (rows along the north / south,
columns along the east / west); "back" is spelt "away" (the reader has no "keep back from"). Anything else
is left as it was (read or refused as before)."""

from __future__ import annotations

from skypilot.instruction.region_words import _num
from skypilot.instruction.tokens import Token

_KEEPS = {"keep", "stay", "remain", "steer", "hold", "keeping", "staying", "remaining"}
_GLUE = {"the", "drone", "it", "at", "least", "well", "a", "good", "full"}
_LINES = {"row": "rows", "rows": "rows", "column": "columns", "columns": "columns", "col": "columns", "cols": "columns"}
_PARTICLES = {"off": "off", "away": "away", "clear": "clear", "back": "away", "in": "in"}
_SIDES = {"north": "rows", "northern": "rows", "top": "rows", "south": "rows", "southern": "rows",
          "bottom": "rows", "east": "columns", "eastern": "columns", "right": "columns", "west": "columns",
          "western": "columns", "left": "columns"}
_EDGES = {"edge", "side", "boundary", "border", "end", "fence", "perimeter"}


def fold_edge_bands(clean: str, toks: list[Token]) -> tuple[list[Token], list[str]]:
    """The tokens with each "<keep> N <lines> <particle> [from / of] the <side> <edge>" reordered to
    "<keep> <particle> [from / of] the <side> N <lines>", and a note for each."""
    out: list[Token] = []
    notes: list[str] = []
    i = 0
    while i < len(toks):
        band = _band_at(toks, i)
        if band is None:
            out.append(toks[i])
            i += 1
            continue
        end, n_tok, line_tok, particle, between, side_tok = band
        out += [Token(particle, toks[i + 2].start, toks[i + 2].end), *between, side_tok,
                Token(str(_num(n_tok)), n_tok.start, n_tok.end), Token(_LINES[line_tok.text], line_tok.start, line_tok.end)]
        notes.append(f"read '{clean[n_tok.start:toks[end - 1].end]}' as the {_LINES[line_tok.text]} along that edge")
        i = end
    return out, notes


def _band_at(toks: list[Token], i: int) -> tuple[int, Token, Token, str, list[Token], Token] | None:
    """At ``i``, a count: (end, the count, the line noun, the particle, the words to the side, the side), or None."""
    k = i - 1
    while k >= 0 and toks[k].text in _GLUE:
        k -= 1
    if k < 0 or toks[k].text not in _KEEPS or _num(toks[i]) is None or i + 5 >= len(toks):
        return None
    line, particle = toks[i + 1].text, toks[i + 2].text
    if line not in _LINES or particle not in _PARTICLES or (particle == "in" and toks[i + 3].text != "from"):
        return None
    j = i + 3
    between = []
    if toks[j].text in ("from", "of"):
        between.append(toks[j])
        j += 1
    if j + 2 > len(toks) or toks[j].text != "the" or _SIDES.get(toks[j + 1].text) != _LINES[line]:
        return None
    if j + 2 >= len(toks) or toks[j + 2].text not in _EDGES:
        return None
    return j + 3, toks[i], toks[i + 1], _PARTICLES[particle] if particle != "in" else "away", [*between, toks[j]], toks[j + 1]
