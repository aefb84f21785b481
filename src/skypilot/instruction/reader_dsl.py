"""The reader model's answer language: a one-line form of the named-region schema.

The local reader (SmolLM2-135M, :mod:`skypilot.instruction.reader`) writes a few tokens instead of a
JSON object, e.g. ``avoid cols 3 3 ; focus q 4`` or ``only ; cover edge west 1``; each item maps
one-to-one onto a directive of :data:`skypilot.instruction.llm_parser.SCHEMA` (:func:`to_schema`),
so the answer then goes through exactly the checks, no-fly merge and hard limits of any LLM
answer (:func:`skypilot.instruction.llm_parser.spec_from_json`).

Grammar (:data:`PATTERN`; decoding is constrained to it token by token, so every answer parses)::

    answer := "none" | item (" ; " item)*
    item   := "only" | kind " " ["except "] region
    kind   := cover | focus | rapid | avoid | skip
    region := all | centre | q D | half SIDE | rows N N | cols N N | rect N N N N
            | cells N N (N N)* | edge SIDE N | corner (ne|nw|se|sw) N | (x|y)(>|<|>=|<=) N
"""

from __future__ import annotations

from typing import Any

import regex  # type: ignore[import-untyped]  # the partial-match engine (no stubs)

from skypilot.instruction.errors import InstructionError

KINDS = ("cover", "focus", "rapid", "avoid", "skip")
SIDES = ("north", "south", "east", "west")
CORNERS = ("ne", "nw", "se", "sw")
MAX_ITEMS = 8
_N = r"\d{1,2}"
_SIDE = "(?:north|south|east|west)"
_BASE = (rf"(?:all|centre|q [1-4]|half {_SIDE}|rows {_N} {_N}|cols {_N} {_N}|rect {_N} {_N} {_N} {_N}"
         rf"|cells {_N} {_N}(?: {_N} {_N}){{0,7}}|edge {_SIDE} {_N}|corner (?:ne|nw|se|sw) {_N}"
         rf"|[xy](?:>=|<=|>|<) {_N})")
_ITEM = rf"(?:only|(?:{'|'.join(KINDS)}) (?:except )?{_BASE})"
PATTERN = rf"(?:none|{_ITEM}(?: ; {_ITEM}){{0,{MAX_ITEMS - 1}}})"
_COMPILED = regex.compile(PATTERN)
ALPHABET = frozenset("abcdefghijklmnopqrstuvwxyz0123456789 ;<>=")


def is_prefix(text: str) -> bool:
    """True when ``text`` can still grow into an answer of the grammar."""
    return _COMPILED.fullmatch(text, partial=True) is not None


def is_complete(text: str) -> bool:
    return _COMPILED.fullmatch(text) is not None


def _region(words: list[str]) -> dict[str, Any]:
    head, args = words[0], words[1:]
    nums = [int(a) for a in args if a.isdigit()]
    if head == "all":
        return {"all": True}
    if head == "centre":
        return {"centre": True}
    if head == "q":
        return {"quadrant": nums[0]}
    if head == "half":
        return {"half": args[0]}
    if head in ("rows", "cols"):
        return {"rows" if head == "rows" else "columns": nums[:2]}
    if head == "rect":
        return {"rect": [nums[0:2], nums[2:4]]}
    if head == "cells":
        return {"cells": [nums[i:i + 2] for i in range(0, len(nums), 2)]}
    if head == "edge":
        return {"edge": [args[0], nums[0]]}
    if head == "corner":
        return {"corner": [args[0], nums[0]]}
    return {"beyond": [head, nums[0]]}  # "x>", "y<=", ...


def to_schema(answer: str) -> dict[str, Any]:
    """The answer as a :data:`~skypilot.instruction.llm_parser.SCHEMA` object. An answer off the
    grammar (only possible from an unconstrained backend) is an :class:`InstructionError`."""
    text = " ".join(answer.strip().split())
    if not is_complete(text):
        raise InstructionError(f"reader answer is not in the region language: {text[:80]!r}")
    out: dict[str, Any] = {"directives": []}
    if text == "none":
        return out
    for item in text.split(" ; "):
        words = item.split()
        if words == ["only"]:
            out["only"] = True
            continue
        kind, rest = words[0], words[1:]
        region = _region(rest[1:]) if rest[0] == "except" else _region(rest)
        out["directives"].append({"kind": kind, "region": {"except": region} if rest[0] == "except" else region})
    return out


def _base_text(region: dict[str, Any]) -> str:
    (key, v), = region.items()
    if key in ("all", "centre"):
        return key
    if key == "quadrant":
        return f"q {v}"
    if key == "half":
        return f"half {v}"
    if key in ("rows", "columns"):
        return f"{'rows' if key == 'rows' else 'cols'} {v[0]} {v[1]}"
    if key == "rect":
        return f"rect {v[0][0]} {v[0][1]} {v[1][0]} {v[1][1]}"
    if key == "cells":
        return "cells " + " ".join(f"{x} {y}" for x, y in v)
    if key in ("edge", "corner"):
        return f"{key} {v[0]} {v[1]}"
    if key == "beyond":
        return f"{v[0]} {v[1]}"
    raise InstructionError(f"no region-language form for {region!r}")


def from_schema(data: dict[str, Any]) -> str:
    """The inverse of :func:`to_schema` (the corpus writes its answers with it)."""
    items = ["only"] if data.get("only") else []
    for d in data.get("directives", []):
        region = d["region"]
        if "except" in region:
            items.append(f"{d['kind']} except {_base_text(region['except'])}")
        else:
            items.append(f"{d['kind']} {_base_text(region)}")
    return " ; ".join(items) or "none"


__all__ = ["ALPHABET", "CORNERS", "KINDS", "PATTERN", "SIDES", "from_schema", "is_complete", "is_prefix", "to_schema"]
