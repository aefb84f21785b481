"""An LLM reads the instruction; the same checks as the rule parser decide whether to trust it.

The model is any backend wrapped as ``complete(prompt) -> text`` (a local transformers model,
an OpenAI-compatible server, llama.cpp); nothing here loads or downloads weights. The model
must answer with one JSON object under :data:`SCHEMA`, whose regions are *named* (quadrant,
half, rows, columns, rectangle, cells, all, centre) so that this module, not the model, turns
them into cells. The answer is then checked field by field and validated like any spec:

* the text is sanitised and screened for injection *before* the model sees it
  (:func:`skypilot.instruction.sanitize`, :func:`skypilot.instruction.check_unsafe`);
* anything off-schema, off the field or contradictory is an :class:`InstructionError`;
* hard limits still go through :func:`skypilot.mission_limits.merge_with_hard_limits` afterwards,
  so whatever the model says, configured no-fly cells and the geofence stay.
"""

from __future__ import annotations

import json
import re
from collections.abc import Callable
from dataclasses import dataclass, field, replace
from typing import Any

from skypilot import regions as R
from skypilot.instruction import (
    ContradictionError,
    InstructionError,
    UnsafeInstructionError,
    check_unsafe,
    parse_instruction,
    sanitize,
)
from skypilot.instruction.errors import NotUnderstoodError, UnreadShapeError
from skypilot.instruction.model_binding import check_model_binding
from skypilot.instruction.model_checks import check_model_reading
from skypilot.instruction.reader_dsl import to_schema
from skypilot.instruction.reader_policy import FORBIDS, MODEL_REFUSALS, model_reasons, reconcile
from skypilot.instruction.safety_guard import PROHIBITION, check_prohibition
from skypilot.instruction.safety_spelling import prohibitions_respelled
from skypilot.llm.backend import ChatMessage, GenerationParams, LLMBackend
from skypilot.mission import (
    DEFAULT_FOCUS_FACTOR,
    MAX_FOCUS_FACTOR,
    Directive,
    DirectiveKind,
    MissionSpec,
    MissionSpecError,
)
from skypilot.regions import Region, RegionError

Complete = Callable[[str], str]
MAX_REPLY_CHARS = 20_000

_CELL = {"type": "array", "items": {"type": "integer"}, "minItems": 2, "maxItems": 2}
_REGION = {
    "type": "object",
    "description": "exactly one key",
    "properties": {
        "quadrant": {"type": "integer", "minimum": 1, "maximum": 4},
        "half": {"enum": ["north", "south", "east", "west"]},
        "rows": {"type": "array", "items": {"type": "integer"}, "minItems": 2, "maxItems": 2},
        "columns": {"type": "array", "items": {"type": "integer"}, "minItems": 2, "maxItems": 2},
        "rect": {"type": "array", "items": _CELL, "minItems": 2, "maxItems": 2},
        "cells": {"type": "array", "items": _CELL, "minItems": 1},
        "all": {"const": True},
        "centre": {"const": True},
        # the n outermost rows / columns on a side; the n x n block in a corner
        "edge": {"type": "array", "prefixItems": [{"enum": ["north", "south", "east", "west"]},
                                                  {"type": "integer", "minimum": 1}]},
        "corner": {"type": "array", "prefixItems": [{"enum": ["ne", "nw", "se", "sw"]},
                                                    {"type": "integer", "minimum": 1}]},
        # ["y>", 6]: every cell with y > 6 ("north of y = 6"); also <, >=, <= and x
        "beyond": {"type": "array", "prefixItems": [{"enum": [a + o for a in "xy" for o in (">", "<", ">=", "<=")]},
                                                    {"type": "integer"}]},
        "except": {"description": "the whole field without this (one-key) region"},
    },
    "minProperties": 1,
    "maxProperties": 1,
    "additionalProperties": False,
}
SCHEMA: dict[str, Any] = {
    "type": "object",
    "required": ["directives"],
    "additionalProperties": False,
    "properties": {
        "directives": {
            "type": "array",
            "items": {
                "type": "object",
                "required": ["kind", "region"],
                "additionalProperties": False,
                "properties": {
                    "kind": {"enum": [k.value for k in DirectiveKind]},
                    "region": _REGION,
                    "order": {"type": ["integer", "null"], "minimum": 0},
                    "focus_factor": {"type": "integer", "minimum": 2, "maximum": MAX_FOCUS_FACTOR},
                },
            },
        },
        "start": {"oneOf": [_REGION, {"type": "null"}]},
        "end": {"oneOf": [_REGION, {"type": "null"}]},
        "only": {"type": "boolean"},
        "return_home": {"type": "boolean"},
        "unparsed": {"type": "array", "items": {"type": "string"}},
    },
}

_PROMPT = """You turn a drone operator's instruction into JSON. Answer with one JSON object only.
Field: {width} x {height} cells, (x, y) with x east (0..{xmax}) and y north from the south edge (0..{ymax}).
Quadrants: 1 = top-right, 2 = top-left, 3 = bottom-left, 4 = bottom-right. "Top" is north.
Kinds: cover (sweep), focus (search carefully, dense), rapid (pass quickly), avoid (no-fly, never enter),
skip (need not be covered). "order" is the step (0 first) when the operator orders the tasks.
Put words you cannot map into "unparsed"; never invent regions. JSON schema:
{schema}
Instruction: {text}
JSON:"""


def build_prompt(text: str, width: int, height: int) -> str:
    return _PROMPT.format(width=width, height=height, xmax=width - 1, ymax=height - 1,
                          schema=json.dumps(SCHEMA, separators=(",", ":")), text=json.dumps(text))


def extract_json(reply: str) -> Any:
    """The first balanced JSON object in the reply (models like to add prose or fences)."""
    if not isinstance(reply, str):
        raise InstructionError("LLM reply is not text")
    if len(reply) > MAX_REPLY_CHARS:
        raise InstructionError(f"LLM reply too long ({len(reply)} characters)")
    start = reply.find("{")
    while start != -1:
        try:
            obj, _ = json.JSONDecoder().raw_decode(reply[start:])
            return obj
        except (json.JSONDecodeError, RecursionError):
            start = reply.find("{", start + 1)
    raise InstructionError("LLM reply holds no JSON object")


def _int(v: Any, what: str) -> int:
    if not isinstance(v, int) or isinstance(v, bool):
        raise InstructionError(f"LLM output: {what} must be an integer, got {v!r}")
    return v


def _cell(v: Any, what: str) -> tuple[int, int]:
    if not isinstance(v, list) or len(v) != 2:
        raise InstructionError(f"LLM output: {what} must be [x, y], got {v!r}")
    return (_int(v[0], what), _int(v[1], what))


def region_from_json(data: Any, width: int, height: int) -> Region:
    """A named region of the schema -> cells, with the same errors as the rule parser."""
    if not isinstance(data, dict) or len(data) != 1:
        raise InstructionError(f"LLM output: a region must be an object with exactly one key, got {data!r}")
    (key, v), = data.items()
    try:
        if key == "quadrant":
            return R.quadrant(_int(v, "quadrant"), width, height)
        if key == "half":
            if v not in R.SIDES:
                raise InstructionError(f"LLM output: bad half {v!r}")
            return R.half(v, width, height)
        if key in ("rows", "columns"):
            lo, hi = _cell(v, key)
            return (R.rows if key == "rows" else R.columns)(lo, hi, width, height)
        if key == "rect":
            if not isinstance(v, list) or len(v) != 2:
                raise InstructionError("LLM output: rect must be [[x0, y0], [x1, y1]]")
            return R.rectangle(_cell(v[0], "rect"), _cell(v[1], "rect"), width, height)
        if key == "cells":
            if not isinstance(v, list) or not v or len(v) > width * height:
                raise InstructionError("LLM output: cells must be a non-empty list of [x, y]")
            cells = [_cell(c, "cell") for c in v]
            return R.union([R.cell(c, width, height) for c in dict.fromkeys(cells)])
        if key in ("edge", "corner", "beyond"):
            return _relative_region(key, v, width, height)
        if key == "except":
            inner = region_from_json(v, width, height)
            rest = R.whole(width, height).cells - inner.cells
            if not rest:
                raise InstructionError(f"LLM output: everything except {inner.name} is empty")
            return Region(f"everything except {inner.name}", rest)
        if key == "all" and v is True:
            return R.whole(width, height)
        if key == "centre" and v is True:
            return R.center(width, height)
    except RegionError as exc:
        raise InstructionError(f"LLM output: {exc}") from None
    raise InstructionError(f"LLM output: unknown region {data!r}")


def _relative_region(key: str, v: Any, width: int, height: int) -> Region:
    """``edge`` [side, n], ``corner`` [ne|nw|se|sw, n] (an n x n block) and ``beyond`` ["y>", 6]."""
    if not isinstance(v, list) or len(v) != 2 or not isinstance(v[0], str):
        raise InstructionError(f"LLM output: {key} must be [name, number], got {v!r}")
    name, n = v[0], _int(v[1], key)
    if key == "edge":
        if name not in R.SIDES:
            raise InstructionError(f"LLM output: bad edge side {name!r}")
        return R.edge_rows(name, n, width, height)
    if key == "corner":
        return R.corner_block(name, n, n, width, height)
    return R.beyond(name[:1], name[1:], n, width, height)


def spec_from_json(data: Any, width: int, height: int, text: str = "",
                   focus_factor: int = DEFAULT_FOCUS_FACTOR) -> MissionSpec:
    """Check the model's JSON against :data:`SCHEMA` and build a validated spec."""
    if not isinstance(data, dict):
        raise InstructionError("LLM output must be a JSON object")
    extra = set(data) - set(SCHEMA["properties"])
    if extra:
        raise InstructionError(f"LLM output has unknown fields {sorted(extra)}")
    raw = data.get("directives")
    if not isinstance(raw, list):
        raise InstructionError("LLM output: 'directives' must be a list")
    directives = []
    for i, item in enumerate(raw):
        if not isinstance(item, dict) or set(item) - {"kind", "region", "order", "focus_factor"}:
            raise InstructionError(f"LLM output: directive {i} is malformed: {item!r}")
        try:
            kind = DirectiveKind(item.get("kind"))
        except ValueError:
            raise InstructionError(f"LLM output: directive {i} has unknown kind {item.get('kind')!r}") from None
        region = region_from_json(item.get("region"), width, height)
        order = item.get("order")
        if order is not None and (_int(order, "order") < 0 or kind not in (DirectiveKind.COVER, DirectiveKind.FOCUS, DirectiveKind.RAPID)):
            raise InstructionError(f"LLM output: directive {i}: order must be >= 0 and only on tasks")
        factor = 1
        if kind is DirectiveKind.FOCUS:
            factor = _int(item.get("focus_factor", focus_factor), "focus_factor")
        elif "focus_factor" in item:
            raise InstructionError(f"LLM output: directive {i}: only focus takes a focus_factor")
        directives.append(Directive(kind, region, order, factor, f"llm: {kind.value} {region.name}"))
    ends = []
    for key in ("start", "end"):
        v = data.get(key)
        ends.append(None if v is None else region_from_json(v, width, height))
    flags = {}
    for key in ("only", "return_home"):
        v = data.get(key, False)
        if not isinstance(v, bool):
            raise InstructionError(f"LLM output: '{key}' must be true or false")
        flags[key] = v
    unparsed = data.get("unparsed", [])
    if not isinstance(unparsed, list) or not all(isinstance(u, str) for u in unparsed):
        raise InstructionError("LLM output: 'unparsed' must be a list of strings")
    if not directives and ends == [None, None] and not flags["return_home"]:
        raise InstructionError("the model found nothing to do in the instruction")
    spec = MissionSpec(
        width, height, tuple(directives),
        DirectiveKind.SKIP if flags["only"] else DirectiveKind.COVER,
        ends[0], ends[1], flags["return_home"], text, tuple(u[:200] for u in unparsed[:20]),
        ("parsed by an LLM and validated",),
    )
    try:
        return spec.validate()
    except MissionSpecError as exc:
        raise ContradictionError(str(exc)) from None


def parse_with_llm(text: str | bytes, width: int, height: int, complete: Complete, *,
                   focus_factor: int = DEFAULT_FOCUS_FACTOR, strict: bool = False) -> MissionSpec:
    """Like :func:`skypilot.instruction.parse_instruction`, with ``complete`` doing the reading."""
    try:
        R.check_field(width, height)
    except RegionError as exc:
        raise InstructionError(str(exc)) from None
    clean = sanitize(text)
    check_unsafe(clean)  # the model never sees an injection attempt
    try:
        reply = complete(build_prompt(clean, width, height))
    except Exception as exc:  # a backend failure is the operator's to see, not a crash
        raise InstructionError(f"LLM backend failed: {type(exc).__name__}: {exc}") from None
    spec = spec_from_json(extract_json(reply), width, height, clean, focus_factor)
    if strict and spec.unparsed:
        raise InstructionError("did not understand: " + "; ".join(f"'{u}'" for u in spec.unparsed))
    return spec


def parse_with_reader(text: str | bytes, width: int, height: int, read: Callable[[str], str], *,
                      focus_factor: int = DEFAULT_FOCUS_FACTOR) -> MissionSpec:
    """Like :func:`parse_with_llm` for a reader that answers in the region language
    (:mod:`skypilot.instruction.reader_dsl`, the local model of :mod:`skypilot.instruction.reader`): the same
    screening before, the same schema checks after."""
    try:
        R.check_field(width, height)
    except RegionError as exc:
        raise InstructionError(str(exc)) from None
    clean = sanitize(text)
    check_unsafe(clean)
    try:
        answer = read(clean)
    except Exception as exc:  # a cancelled or failed read is the operator's to see, not a crash
        raise InstructionError(f"instruction reader failed: {type(exc).__name__}: {exc}") from None
    spec = spec_from_json(to_schema(answer), width, height, clean, focus_factor)
    return replace(spec, notes=(*spec.notes, f"reader answer: {answer}"))


# --- wired to the backends and to the planner ---------------------------------------------------
PARSER_MODES = ("rules", "llm", "rules_then_llm")
# The CLI's and the planner node's reader, chosen by `skypilot bench instructions --reader` on the
# unseen sets: rules_then_llm read as many or more than the rules on all four of sessions 18-19
# (heldout17-20: 130 / 116 / 124 / 126 of 150 against 130 / 115 / 122 / 121), 0 safety errors.
DEFAULT_READER = "rules_then_llm"
# Reading an instruction is not creative: greedy, with room for a dozen directives.
READ_PARAMS = GenerationParams(max_new_tokens=512, temperature=0.0, top_p=1.0, top_k=0, seed=0)


def complete_from_backend(backend: LLMBackend, params: GenerationParams = READ_PARAMS) -> Complete:
    """``complete(prompt) -> text`` over any :class:`~skypilot.llm.backend.LLMBackend` (one user
    turn; an LLMError propagates and :func:`parse_with_llm` turns it into an InstructionError)."""

    def complete(prompt: str) -> str:
        out = backend.chat([ChatMessage("user", prompt)], params)
        if out.finish_reason == "length":
            raise InstructionError(f"LLM answer cut off after {out.completion_tokens} tokens")
        return out.text

    complete.backend = backend  # type: ignore[attr-defined]
    return complete


@dataclass
class InstructionReader:
    """Reads an operator's instruction in one of :data:`PARSER_MODES`:

    * ``rules``: :func:`skypilot.instruction.parse_instruction` only;
    * ``llm``: the model only (the same checks);
    * ``rules_then_llm``: the rule parser first; the model reads the whole instruction too when
      :func:`model_reasons` finds a reason (the rules left words unread):
      the rules' reading is kept and every cell the model avoids is avoided too
      (:func:`reconcile`; other differences noted); a model failure keeps the rules' spec (with a
      note). Where the rules refused for lack of a region ("which row?") the model's reading is
      used; an injection, a contradiction or gibberish is refused and never shown to the model.

    The model is ``local`` (``text -> answer`` in the region language: the built-in reader,
    :mod:`skypilot.instruction.reader`) or ``complete`` (``prompt -> JSON`` from any backend). Whatever
    reads, a text with a prohibition or hazard must come out with something avoided
    (:func:`check_prohibition`). Called as ``reader(text, width=, height=)`` like
    ``parse_instruction``; the caller still merges the configured hard limits on top.
    ``last_source`` says whose reading the last spec is (``rules`` / ``llm``)."""

    mode: str = "rules"
    complete: Complete | None = None
    focus_factor: int = DEFAULT_FOCUS_FACTOR
    local: Callable[[str], str] | None = None
    # ask the model too when the rules read the text but left words unread (reconcile). Off for the
    # built-in 135M reader: on heldout15 it turned 16 of the rules' exact readings into misses there
    # (docs/instruction_reader.md, session 18); it then reads only what the rules refused softly.
    model_on_unread: bool = True
    # the soft refusals the model reads (their message); None = every one (a server's model). The
    # built-in reader: MODEL_REFUSALS (measured)
    model_refusals: re.Pattern[str] | None = None
    last_source: str = field(default="", init=False)
    llm_calls: int = field(default=0, init=False)

    def __post_init__(self) -> None:
        if self.mode not in PARSER_MODES:
            raise InstructionError(f"instruction_parser must be one of {', '.join(PARSER_MODES)}, got {self.mode!r}")
        if self.mode != "rules" and self.complete is None and self.local is None:
            raise InstructionError(f"instruction_parser {self.mode} needs an LLM backend")

    def _llm(self, text: str | bytes, width: int, height: int) -> MissionSpec:
        self.llm_calls += 1
        if self.local is not None:
            spec = parse_with_reader(text, width, height, self.local, focus_factor=self.focus_factor)
        else:
            spec = parse_with_llm(text, width, height, self.complete, focus_factor=self.focus_factor)  # type: ignore[arg-type]
        self.last_source = "llm"
        return spec

    def __call__(self, text: str | bytes, width: int, height: int) -> MissionSpec:
        if self.mode == "llm":
            spec = self._llm(text, width, height)
        else:
            spec = self._rules_first(text, width, height)
        return check_prohibition(spec.text, spec)

    def _rules_stage(self, text: str | bytes, width: int, height: int) -> tuple[MissionSpec | None, str, list[str]]:
        """The rules' reading, or (None) their refusal that the model may reconsider, and why the
        model reads too ([]: it is not asked). A refusal never shown to a model is raised."""
        try:
            return self._rules_read(text, width, height)
        except (UnsafeInstructionError, ContradictionError, NotUnderstoodError, UnreadShapeError):
            # injection, contradiction, gibberish, a forbidden place whose extent was not read:
            # refused, not handed to a model to reconsider
            raise
        except InstructionError as rule_exc:
            only = self.model_refusals
            if self.mode == "rules" or only is not None and not only.search(str(rule_exc)):
                raise  # a refusal the model is not asked about: the rules' own message
            try:
                forbids = FORBIDS.search(prohibitions_respelled(sanitize(text)))  # "avoiid" forbids too
            except InstructionError:
                raise rule_exc from None  # not even text: nothing for a model to read
            if forbids:
                # the model alone never decides where a prohibition lies: it read "power line along
                # y = 5, never fly there" as y > 5 (dev set), which flies over row 5
                raise InstructionError(f"{rule_exc} ('{forbids.group(0)}' forbids a place the rules could not "
                                       "read; it is not left to the model alone)") from None
            return None, str(rule_exc), ["the rules refused it"]

    def _rules_read(self, text: str | bytes, width: int, height: int) -> tuple[MissionSpec | None, str, list[str]]:
        rules = parse_instruction(text, width, height, focus_factor=self.focus_factor)
        return rules, "", [] if self.mode == "rules" or not self.model_on_unread else model_reasons(rules.text, rules)

    def rules_suffice(self, text: str | bytes, width: int, height: int) -> bool:
        """Whether the rules alone decide ``text``: their reading with no reason to ask the model,
        or a refusal never shown to one. One rule parse (milliseconds): the planner node reads such
        a text in its callback and sends only the rest to its reader thread."""
        if self.mode == "llm":
            return False
        try:
            return not self._rules_stage(text, width, height)[2]
        except Exception:  # noqa: BLE001 - refused by the rules alone; the read itself reports why
            return True

    def _rules_first(self, text: str | bytes, width: int, height: int) -> MissionSpec:
        rules, refusal, why = self._rules_stage(text, width, height)
        if rules is None:  # the model's reading alone: its avoids must hold the places the text leaves alone,
            try:  # and it must account for the text's numbers and manners (model_checks)
                return check_model_reading(check_model_binding(self._llm(text, width, height)))
            except InstructionError as llm_exc:
                raise InstructionError(f"{refusal} (the LLM could not read it either: {llm_exc})") from None
        self.last_source = "rules"
        if not why:
            return rules
        try:
            model = self._llm(text, width, height)
        except InstructionError as exc:
            self.last_source = "rules"
            return replace(rules, notes=(*rules.notes, f"LLM fallback refused ({'; '.join(why)}): {str(exc)[:200]}"))
        # the rules' reading (the better measured, bench/results/instruction-reading/), with every
        # cell the model avoids avoided too
        self.last_source = "rules"
        merged = reconcile(rules, model, ("rules", "model"))
        return replace(merged, notes=(*merged.notes, f"read by the model too: {'; '.join(why)}"))


__all__ = ["DEFAULT_READER", "FORBIDS", "MODEL_REFUSALS", "PARSER_MODES", "PROHIBITION", "SCHEMA", "Complete", "InstructionReader",
           "build_prompt", "check_prohibition", "complete_from_backend", "extract_json",
           "model_reasons", "parse_with_llm", "parse_with_reader", "reconcile", "region_from_json", "spec_from_json"]
