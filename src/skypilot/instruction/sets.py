"""Seeded instruction sets for the bench's instruction-following table: every one parses."""

from __future__ import annotations

from skypilot.instruction.errors import InstructionError
from skypilot.instruction.parser import parse_instruction

# --- seeded instruction sets (for the bench's instruction-following table) ----------------------
_QUAD_TEXT = {1: ("quadrant I", "the top-right", "the north-east quadrant"),
              2: ("quadrant II", "the top-left", "the upper left quadrant"),
              3: ("quadrant III", "the bottom-left", "the south-west quadrant"),
              4: ("quadrant IV", "the bottom-right", "the lower right quadrant")}


def instruction_set(seed: int, n: int, width: int = 10, height: int = 10) -> list[str]:
    """``n`` operator instructions drawn with ``seed``: the paper's kinds (complete coverage,
    rapid traversal, careful search of a quadrant, no-fly cells, quadrant-by-quadrant
    sub-tasks, an area already searched). Every one parses on a ``width x height`` field (>= 4 x 4)."""
    import random

    rng = random.Random(seed)
    out: list[str] = []
    while len(out) < n:
        q = rng.sample(range(1, 5), 4)
        name = {k: rng.choice(v) for k, v in _QUAD_TEXT.items()}
        cell = (rng.randrange(width), rng.randrange(height))
        form = rng.randrange(7)
        if form == 0:
            text = rng.choice(["complete coverage", "cover everything", "search the whole field"])
        elif form == 1:
            text = f"search {name[q[0]]} {rng.choice(['carefully', 'thoroughly', 'in detail'])}"
        elif form == 2:
            text = f"{rng.choice(['pass', 'cross', 'fly through'])} {name[q[0]]} {rng.choice(['quickly', 'rapidly'])}"
        elif form == 3:
            text = f"search {name[q[0]]} carefully, pass {name[q[1]]} quickly, never enter ({cell[0]}, {cell[1]})"
        elif form == 4:
            text = (f"First cover {name[q[0]]}, then search {name[q[1]]} carefully, then pass "
                    f"{name[q[2]]} quickly, finally cover {name[q[3]]}")
        elif form == 5:
            text = f"avoid ({cell[0]}, {cell[1]}) and cover the rest"
        else:
            text = f"skip {name[q[0]]}, it was already searched; cover the rest"
        try:
            parse_instruction(text, width, height)
        except InstructionError:
            continue  # e.g. the no-fly cell swallowed a tiny quadrant
        out.append(text)
    return out
