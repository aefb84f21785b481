"""The lines of a collection's JSONL files, read and checked without touching the file.

``scan`` splits a file into lines of bytes and checks each one: UTF-8, JSON, a record of this
collection (``check_sample`` / ``check_rejected``: the keys ``skypilot collect`` writes, finite
numbers, an id of this collection's seed), and no second line for an id. The result says which
lines are good, which are bad (by number, with the reason), and whether the last line was cut
short by an interrupted write (no newline after it: what a kill leaves). Nothing is edited.
"""

from __future__ import annotations

import json
import math
import re
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

Check = Callable[[Any], "str | None"]  # a decoded line -> why it is not a record, or None
SHOWN = 10  # bad lines named in one refusal; the rest are counted

_FLOATS = ("cr", "dr", "e", "reward", "best_a1_reward", "length_vs_grounded")
_INTS = ("length", "grounded_length", "nodes", "rollouts", "calls", "prompt_tokens", "completion_tokens")


@dataclass(frozen=True)
class BadLine:
    number: int  # 1-based
    why: str


@dataclass
class Scan:
    path: Path
    lines: dict[str, str] = field(default_factory=dict)  # id -> its line, in file order
    bad: list[BadLine] = field(default_factory=list)
    torn: BadLine | None = None  # the last line, cut short by an interrupted write

    def describe_bad(self) -> str:
        """``line 3 (not JSON), line 7 (no 'meta')``, at most SHOWN of them, then a count."""
        shown = ", ".join(f"line {b.number} ({b.why})" for b in self.bad[:SHOWN])
        more = len(self.bad) - SHOWN
        return shown + (f", and {more} more" if more > 0 else "")


def _id_of(doc: Any, seed: int) -> tuple[str | None, str | None]:
    if not isinstance(doc, dict):
        return None, f"a JSON {type(doc).__name__}, not an object"
    rid = doc.get("id")
    if not isinstance(rid, str):
        return None, "no 'id'"
    if not re.fullmatch(rf"s{seed}-e\d{{6,}}", rid):
        return None, f"id {rid[:40]!r} is not an episode of this collection (seed {seed})"
    return rid, None


def _finite(value: Any) -> bool:
    return isinstance(value, (int, float)) and not isinstance(value, bool) and math.isfinite(value)


def check_sample(doc: Any, seed: int) -> str | None:
    """Why ``doc`` is not a sample line of collection ``seed``, or None."""
    _, why = _id_of(doc, seed)
    if why:
        return why
    for key, kind in (("seed", int), ("messages", list), ("metrics", dict), ("meta", dict)):
        if key not in doc:
            return f"no {key!r}"
        if not isinstance(doc[key], kind) or isinstance(doc[key], bool):
            return f"{key!r} is not a{'n' if kind is int else ''} {kind.__name__}"
    msgs = doc["messages"]
    if len(msgs) != 3 or not all(isinstance(m, dict) and isinstance(m.get("content"), str) for m in msgs):
        return "'messages' is not [system, user, assistant] texts"
    m = doc["metrics"]
    for key in (*_FLOATS, *_INTS):
        if not _finite(m.get(key)):
            return f"metrics.{key} is not a finite number ({m.get(key)!r})"
    for key in ("valid", "improved_over_a1"):
        if not isinstance(m.get(key), bool):
            return f"metrics.{key} is not true or false"
    by = m.get("calls_by_action")
    if not isinstance(by, dict) or not all(_finite(v) for v in by.values()):
        return "metrics.calls_by_action is not a mapping of counts"
    if not isinstance(m.get("best_action"), str):
        return "metrics.best_action is not a text"
    meta = doc["meta"]
    if not isinstance(meta.get("family"), str) or not isinstance(meta.get("density"), str):
        return "meta.family / meta.density is not a text"
    if not isinstance(meta.get("kinds"), list) or not all(isinstance(k, str) for k in meta["kinds"]):
        return "meta.kinds is not a list of texts"
    if not isinstance(meta.get("mid_mission"), bool):
        return "meta.mid_mission is not true or false"
    return None


def check_rejected(doc: Any, seed: int) -> str | None:
    """Why ``doc`` is not a rejected-episode line of collection ``seed``, or None."""
    _, why = _id_of(doc, seed)
    if why:
        return why
    if not isinstance(doc.get("why"), str):
        return "no 'why'"
    return None


def _decode(raw: bytes, check: Check) -> tuple[str | None, str | None, str | None]:
    """(id, line text, None) of a good line, else (None, None, why)."""
    try:
        text = raw.decode("utf-8")
    except UnicodeDecodeError:
        return None, None, "not UTF-8"
    try:
        doc = json.loads(text)
    except ValueError:
        return None, None, "not JSON"
    why = check(doc)
    if why:
        return None, None, why
    return str(doc["id"]), text, None


def scan(path: Path, check: Check) -> Scan:
    """Every line of ``path`` checked (a missing file is an empty scan); the file is read once
    and never written."""
    out = Scan(path)
    if not path.exists():
        return out
    raw = path.read_bytes()
    pieces = raw.split(b"\n")
    tail = pieces.pop()  # after the last newline: b"" for a whole file
    first: dict[str, int] = {}
    for n, piece in enumerate(pieces, start=1):
        if not piece.strip():
            continue
        rid, text, why = _decode(piece, check)
        if why is None and rid in first:
            why = f"a second line for {rid} (first at line {first[rid]})"
        if why is not None or rid is None or text is None:
            out.bad.append(BadLine(n, why or "unreadable"))
            continue
        first[rid] = n
        out.lines[rid] = text
    if tail.strip():
        n = len(pieces) + 1
        rid, text, why = _decode(tail, check)
        if why is None and rid is not None and text is not None and rid not in first:
            out.lines[rid] = text  # a whole record that only lacks its newline
        elif tail.lstrip().startswith(b"{") and why in ("not JSON", "not UTF-8"):
            out.torn = BadLine(n, f"cut short after {len(tail)} bytes")
        else:
            out.bad.append(BadLine(n, why or "a second line for an id"))
    return out


__all__ = ["BadLine", "Scan", "check_rejected", "check_sample", "scan"]
