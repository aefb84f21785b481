"""Stage 3: "right" as an intensifier of a place word ("the zip line runs right along it", "the mast is right
there", "seen right in the middle of it"): no side, dropped before lexing.

Left in, "right" was read as the east, a shape word unread beside a prohibition, so the text was refused
("Row 4 is to be avoided: the zip line runs right along it."). Only straight before a word of where or how
close (along, across, over, through, in, at, there ...), and not after a word that makes it a side or a
direction ("the right", "to the right", "top right", "turn right", "keep right"): those read as before."""

from __future__ import annotations

from skypilot.instruction.tokens import Token

# not "next to", "beside", "by", "near": "the hut right next to (3, 3)" stays refused, as the place a thing is
# beside is not the thing's place ("the hut next to (3, 3)" reads (3, 3) alone: noted for review, session 22)
_PLACE_NEXT = {"along", "across", "over", "through", "in", "into", "inside", "on", "onto", "at", "above", "below",
               "beneath", "under", "underneath", "round", "around", "past", "there", "here", "within", "up", "down",
               "where"}
# before "right", these make it a side or a way to turn ("the right edge", "top right", "turn right along ...")
_SIDE_BEFORE = {"the", "to", "far", "top", "bottom", "upper", "lower", "and", "or", "&", "/", ",", "extreme", "turn",
                "turning", "bear", "veer", "keep", "head", "go", "move", "steer", "drift", "left", "hand", "right", "-"}


def fold_intensifiers(clean: str, toks: list[Token]) -> tuple[list[Token], list[str]]:
    """The tokens without each intensifying "right" (module docstring), and a note for each."""
    out: list[Token] = []
    notes: list[str] = []
    for i, t in enumerate(toks):
        before = toks[i - 1].text if i else ""
        after = toks[i + 1].text if i + 1 < len(toks) else ""
        if t.text == "right" and i > 0 and after in _PLACE_NEXT and before not in _SIDE_BEFORE:
            notes.append(f"'{clean[t.start:t.end]} {after}': 'right' read as 'just', no side")
            continue
        out.append(t)
    return out, notes
