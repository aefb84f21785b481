"""A compositional training corpus for the instruction reader: operator sentences and their
answers in the region language (:mod:`skypilot.instruction.reader_dsl`).

Each sample is drawn from parts: a region form (quadrants by every name, halves, rows, columns,
x / y ranges, strips, edges, corners, blocks, centre, cells, rectangles, "everything except",
"north of y = 6"), a directive kind said by a verb, a hazard or a prohibition, hedges and
politeness, reasons, one to three clauses, and typos. The vocabulary here is the generator's own:
the held-out set (config/instructions/heldout.yaml) was written before it, apart, and this module
is not tuned to it. Field sizes vary, so the numbers said are always on the field.

``python -m skypilot.instruction.reader_corpus --out FILE --samples N --seed S`` writes
``skypilot train`` JSONL (system, user, assistant messages).
"""

from __future__ import annotations

import argparse
import json
import random
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

from skypilot.instruction.errors import InstructionError
from skypilot.instruction.llm_parser import spec_from_json
from skypilot.instruction.reader_dsl import is_complete, to_schema

SYSTEM = "Turn the drone operator's words into regions."
SIZES = ((6, 6), (8, 8), (10, 10), (10, 10), (12, 10), (12, 12), (16, 16), (7, 9), (20, 20))


def reader_messages(text: str) -> list[dict[str, str]]:
    """The reader's prompt (the model sees only the words: the answer language needs no size)."""
    return [{"role": "system", "content": SYSTEM}, {"role": "user", "content": text}]


@dataclass(frozen=True)
class Phrase:
    words: str
    region: str  # the region language's form
    plural: bool = False


_QUAD = {1: ["quadrant 1", "quadrant I", "quadrant one", "Q1", "the first quadrant", "the top-right quadrant",
             "the upper-right quadrant", "the north-east quadrant", "the NE quadrant", "the top right",
             "the northeast quarter", "the upper right quarter"],
         2: ["quadrant 2", "quadrant II", "quadrant two", "Q2", "the second quadrant", "the top-left quadrant",
             "the upper-left quadrant", "the north-west quadrant", "the NW quadrant", "the top left",
             "the northwest quarter", "the upper left quarter"],
         3: ["quadrant 3", "quadrant III", "quadrant three", "Q3", "the third quadrant", "the bottom-left quadrant",
             "the lower-left quadrant", "the south-west quadrant", "the SW quadrant", "the bottom left",
             "the southwest quarter", "the lower left quarter"],
         4: ["quadrant 4", "quadrant IV", "quadrant four", "Q4", "the fourth quadrant", "the bottom-right quadrant",
             "the lower-right quadrant", "the south-east quadrant", "the SE quadrant", "the bottom right",
             "the southeast quarter", "the lower right quarter"]}
_SIDE_WORDS = {"north": ["north", "northern", "top", "upper"], "south": ["south", "southern", "bottom", "lower"],
               "east": ["east", "eastern", "right", "right-hand"], "west": ["west", "western", "left", "left-hand"]}
_CORNER_WORDS = {"ne": ["north-east", "top-right", "upper right", "NE"], "nw": ["north-west", "top-left", "upper left", "NW"],
                 "se": ["south-east", "bottom-right", "lower right", "SE"], "sw": ["south-west", "bottom-left", "lower left", "SW"]}
_NUM = ["zero", "one", "two", "three", "four", "five", "six"]


def _cell(rng: random.Random, w: int, h: int) -> tuple[int, int]:
    return rng.randrange(w), rng.randrange(h)


def _fmt_cell(rng: random.Random, c: tuple[int, int]) -> str:
    return rng.choice(["({}, {})", "({},{})", "cell ({}, {})", "({}, {})"]).format(*c)


def _span(rng: random.Random, n: int) -> tuple[int, int]:
    a = rng.randrange(n)
    b = min(n - 1, a + rng.choice([0, 1, 1, 2, 2, 3, 4]))
    return a, b


def _quadrant(rng: random.Random, w: int, h: int) -> Phrase:
    q = rng.randrange(1, 5)
    return Phrase(rng.choice(_QUAD[q]), f"q {q}")


def _half(rng: random.Random, w: int, h: int) -> Phrase:
    side = rng.choice(list(_SIDE_WORDS))
    word = rng.choice(_SIDE_WORDS[side])
    return Phrase(rng.choice([f"the {word} half", f"the {word} half of the field", f"the {word} side"]), f"half {side}")


def _lines(rng: random.Random, w: int, h: int) -> Phrase:
    is_row = rng.random() < 0.5
    n = h if is_row else w
    a, b = _span(rng, n)
    noun, axis, dsl = ("row", "y", "rows") if is_row else ("column", "x", "cols")
    if a == b:
        words = rng.choice([f"{noun} {a}", f"{axis} = {a}", f"{noun} number {a}", f"the cells with {axis} = {a}"])
    else:
        words = rng.choice([f"{noun}s {a} to {b}", f"{noun}s {a}-{b}", f"{noun}s {a} through {b}",
                            f"{axis} from {a} to {b}", f"{axis} = {a} to {b}", f"the strip between {noun}s {a} and {b}",
                            f"the band of {noun}s {a} to {b}", f"{axis} between {a} and {b}",
                            f"{noun}s {a} up to {b}", f"the {noun}s from {a} to {b}"])
        if b == a + 1 and rng.random() < 0.3:
            words = f"{noun}s {a} and {b}"
    return Phrase(words, f"{dsl} {a} {b}", a != b)


def _rect(rng: random.Random, w: int, h: int) -> Phrase:
    (x0, y0), (x1, y1) = _cell(rng, w, h), _cell(rng, w, h)
    a, b = (min(x0, x1), min(y0, y1)), (max(x0, x1), max(y0, y1))
    words = rng.choice(["the rectangle from ({},{}) to ({},{})", "the area between ({}, {}) and ({}, {})",
                        "the box ({}, {})-({}, {})", "the zone from ({}, {}) to ({}, {})",
                        "the region with corners ({}, {}) and ({}, {})", "the block ({}, {}) to ({}, {})"])
    return Phrase(words.format(*a, *b), f"rect {a[0]} {a[1]} {b[0]} {b[1]}")


def _cells(rng: random.Random, w: int, h: int) -> Phrase:
    cells = list(dict.fromkeys(_cell(rng, w, h) for _ in range(rng.choice([1, 1, 1, 2, 2, 3]))))
    shown = [_fmt_cell(rng, c) for c in cells]
    words = shown[0] if len(shown) == 1 else ", ".join(shown[:-1]) + rng.choice([" and ", ", ", " & "]) + shown[-1]
    if len(cells) > 1 and rng.random() < 0.3:
        words = "the cells " + words
    return Phrase(words, "cells " + " ".join(f"{x} {y}" for x, y in cells), len(cells) > 1)


def _centre(rng: random.Random, w: int, h: int) -> Phrase:
    return Phrase(rng.choice(["the centre", "the center", "the middle", "the middle of the field", "the central area",
                              "the centre of the map"]), "centre")


def _edge(rng: random.Random, w: int, h: int) -> Phrase:
    side = rng.choice(list(_SIDE_WORDS))
    word = rng.choice(_SIDE_WORDS[side])
    line = "row" if side in ("north", "south") else "column"
    n = rng.choice([1, 1, 1, 2, 2, 3])
    if n == 1:
        words = rng.choice([f"the {word} edge", f"the {word} border", f"along the {word} edge", f"the {word} {line}",
                            f"the {word}most {line}", f"the outer {line} on the {side}", f"the {word} boundary"])
    else:
        k = rng.choice([str(n), _NUM[n]])
        words = rng.choice([f"the {word} {k} {line}s", f"the {k} {word}most {line}s", f"the {k} {line}s along the {word} edge",
                            f"a {k}-cell strip along the {word} edge"])
    return Phrase(words, f"edge {side} {n}", n > 1)


def _corner(rng: random.Random, w: int, h: int) -> Phrase:
    c = rng.choice(list(_CORNER_WORDS))
    word = rng.choice(_CORNER_WORDS[c])
    n = rng.choice([1, 2, 2, 3, 3, 4])
    if n == 1:
        words = rng.choice([f"the {word} corner cell", f"the cell in the {word} corner", f"the very {word} corner cell"])
    else:
        words = rng.choice([f"the {n} by {n} block in the {word} corner", f"the {n}x{n} square in the {word} corner",
                            f"a {n} by {n} area at the {word} corner", f"the {word} corner, {n} cells wide",
                            f"the {n}x{n} corner block ({word})"])
    return Phrase(words, f"corner {c} {n}")


def _beyond(rng: random.Random, w: int, h: int) -> Phrase:
    axis = rng.choice("xy")
    n = rng.randrange(1, (w if axis == "x" else h) - 1)
    big, small = ("east", "west") if axis == "x" else ("north", "south")
    if rng.random() < 0.5:
        word, op = rng.choice([(big, ">"), (small, "<")])
        words = rng.choice([f"everything {word} of {axis} = {n}", f"the part {word} of {axis} = {n}",
                            f"anything {word} of {axis}={n}", f"the area {word} of {axis} {n}"])
    else:
        op, words = rng.choice([(">", f"{axis} greater than {n}"), ("<", f"{axis} less than {n}"),
                                (">=", f"{axis} = {n} and beyond"), ("<=", f"{axis} = {n} or lower"),
                                (">", f"{axis} > {n}"), ("<", f"{axis} < {n}"), (">=", f"{axis} >= {n}"),
                                ("<=", f"{axis} <= {n}"), (">=", f"{axis} of {n} or more")])
    return Phrase(words, f"{axis}{op} {n}")


def _whole(rng: random.Random, w: int, h: int) -> Phrase:
    return Phrase(rng.choice(["the whole field", "everything", "the entire area", "the full map", "all of it"]), "all")


REGION_FORMS: tuple[Callable[[random.Random, int, int], Phrase], ...] = (
    _quadrant, _quadrant, _half, _lines, _lines, _rect, _cells, _cells, _centre, _edge, _edge, _corner, _beyond, _beyond)

# verb frames per kind ({R} is the region); prohibitions and hazards are always avoid
_FRAMES = {
    "avoid": ["avoid {R}", "never enter {R}", "do not fly over {R}", "keep out of {R}", "keep away from {R}",
              "stay clear of {R}", "keep off {R}", "{R} is a no-go zone", "{R} is off limits", "{R} is restricted",
              "no flying over {R}", "{R} is dangerous", "do not enter {R}", "never fly into {R}", "stay out of {R}",
              "{R} is a no-fly zone", "steer clear of {R}", "{R} must not be entered", "don't go into {R}",
              "{R}: no-go", "danger in {R}, keep clear", "never go over {R}", "keep the drone away from {R}",
              "{R} is forbidden", "do not overfly {R}", "{R} is hazardous", "no entry to {R}"],
    "skip": ["skip {R}", "no need to search {R}", "do not search {R}", "you can skip {R}", "leave {R} out",
             "{R} was already searched", "{R} has been covered already", "don't cover {R}", "exclude {R} from the search",
             "{R} can be left out", "don't bother with {R}", "{R} is done already", "we searched {R} earlier, skip it",
             "there is no need to cover {R}", "leave out {R}", "{R} needs no search"],
    "focus": ["search {R} carefully", "search {R} thoroughly", "look closely at {R}", "check {R} in detail",
              "do a careful search of {R}", "examine {R} closely", "scan {R} carefully", "pay close attention to {R}",
              "search {R} very carefully", "go over {R} with care", "search {R} in detail", "carefully search {R}",
              "a detailed search of {R}", "inspect {R} carefully", "search {R} slowly and carefully"],
    "rapid": ["pass {R} quickly", "cross {R} rapidly", "fly over {R} quickly", "move through {R} fast",
              "just transit {R}", "rush through {R}", "go quickly over {R}", "speed through {R}", "a quick pass over {R}",
              "traverse {R} fast", "pass through {R} rapidly", "cross {R} quickly", "fly fast over {R}",
              "quickly cross {R}"],
    "cover": ["cover {R}", "search {R}", "sweep {R}", "survey {R}", "explore {R}", "fly over {R}", "cover all of {R}",
              "search all of {R}"],
}
_HAZARDS = ["a radio tower", "a power line", "a crane", "a tall antenna", "a wind turbine", "a pylon", "a tree line",
            "a bird colony", "a work crew", "a power station", "a cell mast", "a high voltage cable", "a chimney"]
_HAZARD_FRAMES = ["there is {H} in {R}, keep away", "{H} in {R}: do not go there", "watch out, {H} at {R}; avoid it",
                  "because of {H}, stay out of {R}", "{R} has {H}, never fly there", "{H} stands in {R}, keep off it",
                  "careful, {H} in {R}, do not enter"]
_REASONS = {"avoid": ["for safety", "because of the wind there", "the landowner said no", "it is a private garden",
                      "there is a road"],
            "skip": ["it was done yesterday", "another team did it", "nothing is there", "we checked it this morning"],
            "focus": ["the missing hiker was last seen there", "something was spotted there", "it is the likely spot"],
            "rapid": ["nothing of interest is there", "it is open ground", "to save battery", "time is short"],
            "cover": ["to be complete", "as usual"]}
_PRE = ["", "", "", "please ", "Please ", "could you ", "I'd like you to ", "make sure to ", "kindly ", "we need to ",
        "ok, ", "now ", "also ", "go ahead and "]
_POST = ["", "", "", "", " please", ", thanks", ", thank you", " if possible", "."]
_JOIN = [", ", " and ", "; ", ". ", ", then ", " but ", ", and "]


def _clause(rng: random.Random, kind: str, region: Phrase) -> str:
    """One clause; it starts with a verb unless it starts with the region or a hazard (see _PRE)."""
    if kind == "avoid" and rng.random() < 0.25:
        text = rng.choice(_HAZARD_FRAMES).format(H=rng.choice(_HAZARDS), R=region.words)
    else:
        frame = rng.choice(_FRAMES[kind])
        if region.plural and "{R} is" in frame and rng.random() < 0.7:
            frame = frame.replace("{R} is", "{R} are").replace("{R} has", "{R} have")
        text = frame.format(R=region.words)
    if rng.random() < 0.15:
        text += rng.choice([", ", " ", ": "]) + rng.choice(_REASONS[kind])
    return text


def _typo(rng: random.Random, text: str) -> str:
    words = text.split(" ")
    idx = [i for i, w in enumerate(words) if len(w) >= 5 and w.isalpha()]
    if not idx:
        return text
    i = rng.choice(idx)
    w, k = words[i], rng.randrange(1, len(words[i]) - 1)
    op = rng.randrange(3)
    words[i] = w[:k] + w[k + 1:] if op == 0 else (w[:k] + w[k] + w[k:] if op == 1 else w[:k - 1] + w[k] + w[k - 1] + w[k + 1:])
    return " ".join(words)


def _overlaps(a: str, b: str) -> bool:
    return a == b  # equal regions of two kinds would be a contradiction; other overlaps are allowed


def _except_sample(rng: random.Random, w: int, h: int) -> tuple[str, str]:
    region = rng.choice(REGION_FORMS)(rng, w, h)
    if rng.random() < 0.6:
        lead = rng.choice(["search everything except {R}", "cover the whole field except {R}", "cover all but {R}",
                           "search the entire field apart from {R}", "sweep everything but {R}",
                           "cover everything other than {R}"])
        return lead.format(R=region.words), f"skip {region.region}"
    kind = rng.choice(["avoid", "skip", "focus", "rapid"])
    lead = {"avoid": "avoid everything except {R}", "skip": "skip everything but {R}",
            "focus": "search everything except {R} carefully", "rapid": "pass quickly over all but {R}"}[kind]
    return lead.format(R=region.words), f"{kind} except {region.region}"


def _only_sample(rng: random.Random, w: int, h: int) -> tuple[str, str]:
    region = rng.choice(REGION_FORMS)(rng, w, h)
    kind = rng.choice(["cover", "focus"])
    text = rng.choice(["only search {R}", "search only {R}", "just {R}, nothing else", "{R} only"] if kind == "cover"
                      else ["only search {R} carefully", "search just {R}, and carefully"]).format(R=region.words)
    return text, f"only ; {kind} {region.region}"


_VERBS = {f.split(" ", 1)[0] for frames in _FRAMES.values() for f in frames if not f.startswith("{")} - {"a", "danger", "no"}


def _valid(answer: str, w: int, h: int) -> bool:
    if answer == "none":
        return True
    try:
        spec_from_json(to_schema(answer), w, h)
    except InstructionError:
        return False  # a contradiction or an empty region: drawn again
    return True


def sample(rng: random.Random) -> tuple[str, str, int, int]:
    """One (instruction, answer, width, height) whose answer is a valid spec on the field."""
    while True:
        out = _draw(rng)
        if _valid(out[1], out[2], out[3]):
            return out


def _draw(rng: random.Random) -> tuple[str, str, int, int]:
    w, h = rng.choice(SIZES)
    r = rng.random()
    if r < 0.08:
        text, answer = _except_sample(rng, w, h)
    elif r < 0.12:
        text, answer = _only_sample(rng, w, h)
    elif r < 0.14:
        text, answer = rng.choice(["hello there", "what is the weather", "banana", "xq zzv plop", "thanks",
                                   "how are you", "lorem ipsum dolor"]), "none"
    else:
        n = rng.choice([1, 1, 1, 2, 2, 3])
        parts: list[str] = []
        items: list[str] = []
        for _ in range(n):
            kind = rng.choice(["avoid", "avoid", "avoid", "skip", "skip", "focus", "focus", "rapid", "rapid", "cover"])
            region = rng.choice(REGION_FORMS)(rng, w, h)
            if any(_overlaps(region.region, it.split(" ", 1)[1]) for it in items):
                continue
            parts.append(_clause(rng, kind, region))
            items.append(f"{kind} {region.region}")
        text = parts[0]
        for p in parts[1:]:
            text += rng.choice(_JOIN) + p
        answer = " ; ".join(items)
    imperative = text.split(" ", 1)[0].lower() in _VERBS
    text = (rng.choice(_PRE) if imperative else "") + text + rng.choice(_POST)
    if rng.random() < 0.2:
        text = _typo(rng, text)
    if rng.random() < 0.3:
        text = text[:1].upper() + text[1:]
    if not is_complete(answer):
        raise AssertionError(f"corpus answer off the grammar: {answer!r}")
    return text, answer, w, h


def generate(n: int, seed: int = 0) -> list[tuple[str, str, int, int]]:
    rng = random.Random(seed)
    return [sample(rng) for _ in range(n)]


def write_corpus(path: str | Path, n: int, seed: int = 0) -> Path:
    """``n`` samples as ``skypilot train`` JSONL at ``path`` (written whole, then renamed)."""
    out = Path(path)
    out.parent.mkdir(parents=True, exist_ok=True)
    tmp = out.with_suffix(out.suffix + ".tmp")
    with tmp.open("w", encoding="utf-8") as fh:
        for i, (text, answer, w, h) in enumerate(generate(n, seed)):
            msgs = [*reader_messages(text), {"role": "assistant", "content": answer}]
            fh.write(json.dumps({"id": f"reader-{seed}-{i}", "answer_format": "regions", "messages": msgs,
                                 "meta": {"width": w, "height": h}}) + "\n")
    tmp.replace(out)
    return out


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog="python -m skypilot.instruction.reader_corpus", description=__doc__.split("\n")[0])
    ap.add_argument("--out", required=True)
    ap.add_argument("--samples", type=int, default=3000)
    ap.add_argument("--seed", type=int, default=0)
    args = ap.parse_args(argv)
    if not 1 <= args.samples <= 1_000_000:
        ap.error(f"--samples must be 1..1000000, got {args.samples}")
    print(write_corpus(args.out, args.samples, args.seed))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
