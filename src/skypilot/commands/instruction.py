"""``skypilot instruction parse "TEXT" --width W --height H [--json]``: show how words are understood.

Exit codes: 0 parsed, 2 user error (the message says why; printed by ``skypilot.cli``).
"""

from __future__ import annotations

import argparse
import json
import sys

from skypilot.errors import RefusedInputError
from skypilot.instruction import InstructionError, parse_instruction
from skypilot.instruction.echo import said_back
from skypilot.instruction.llm_parser import DEFAULT_READER, PARSER_MODES, InstructionReader
from skypilot.instruction.reader_factory import make_instruction_reader
from skypilot.llm.reader_model import ReaderModelError
from skypilot.mission import DEFAULT_FOCUS_FACTOR, MAX_FOCUS_FACTOR
from skypilot.mission_limits import merge_with_hard_limits
from skypilot.validation import SizeLimits, check_int, check_map_size


def _cells(text: str, width: int, height: int) -> list[tuple[int, int]]:
    """``"3,4;5,6"`` -> [(3, 4), (5, 6)] for --no-fly; a cell off the field is an error (a
    no-fly cell silently dropped is a fence not enforced)."""
    out = []
    for part in filter(None, (p.strip() for p in text.replace(" ", "").split(";"))):
        try:
            x, y = (int(v) for v in part.strip("()[]").split(","))
        except ValueError:
            raise RefusedInputError(f"--no-fly: bad cell {part[:40]!r}, expected 'x,y;x,y'") from None
        if not (0 <= x < width and 0 <= y < height):
            raise RefusedInputError(f"--no-fly: cell ({x}, {y}) is outside the {width} x {height} field")
        out.append((x, y))
    return out


def register(subparsers: argparse._SubParsersAction) -> None:
    p = subparsers.add_parser("instruction", help="operator instructions -> MissionSpec")
    sub = p.add_subparsers(dest="instruction_command", metavar="ACTION")
    sub.required = True
    parse = sub.add_parser("parse", help="parse an instruction and print the mission spec")
    parse.add_argument("text", help="the instruction; '-' reads it from stdin")
    parse.add_argument("--width", type=int, default=10, help="field width in cells (default 10)")
    parse.add_argument("--height", type=int, default=10, help="field height in cells (default 10)")
    parse.add_argument("--json", action="store_true", help="print the spec as JSON")
    parse.add_argument("--strict", action="store_true", help="fail on any word not understood")
    parse.add_argument("--focus-factor", type=int, default=DEFAULT_FOCUS_FACTOR,
                       help=f"sub-cells per cell side for 'carefully' (default {DEFAULT_FOCUS_FACTOR})")
    parse.add_argument("--no-fly", default="", metavar="CELLS",
                       help="configured hard no-fly cells 'x,y;x,y' (never lifted by the text)")
    parse.add_argument("--reader", choices=PARSER_MODES, default=None,
                       help=f"who reads: the rules, the local model (llm), or the model when the rules need it "
                            f"(default {DEFAULT_READER}, the best measured: docs/instruction_reader.md; without "
                            "the model, `make reader-base`, the default reads with the rules and says so)")
    parse.set_defaults(func=_parse)


def _reader(asked: str | None) -> InstructionReader:
    """The reader asked for; by default DEFAULT_READER, or the rules (said on stderr) where its
    model is missing, as the planner node does. An explicit --reader whose model is missing is
    the one-line error naming the make target (exit 2)."""
    try:
        return make_instruction_reader(asked or DEFAULT_READER, "local")
    except ReaderModelError as exc:
        if asked:
            raise
        print(f"warning: reader {DEFAULT_READER} unavailable ({exc}); read by the rules alone", file=sys.stderr)
        return make_instruction_reader("rules")


def _parse(args: argparse.Namespace) -> int:
    check_map_size(args.width, args.height, SizeLimits.load(), what="--width x --height:")
    check_int("--focus-factor", args.focus_factor, 2, MAX_FOCUS_FACTOR)
    no_fly = _cells(args.no_fly, args.width, args.height)
    text: str | bytes = args.text
    if text == "-":
        text = sys.stdin.buffer.read(64 * 1024)
    # every reader, the rules included, through InstructionReader: the node's path, with the same
    # prohibition guard (check_prohibition), so the CLI never prints a reading the node would refuse
    reader = _reader(args.reader)
    if args.strict and reader.mode != "llm":
        # the rules' own strict refusal first, for every reader that reads with the rules (the default
        # rules_then_llm, and the rules it falls back to): --strict asks that nothing be guessed, so a
        # text the rules refuse ("which row?") is not handed to the model (V1 session 20 item 11)
        parse_instruction(text, args.width, args.height, focus_factor=args.focus_factor, strict=True)
    reader.focus_factor = args.focus_factor
    spec = reader(text, args.width, args.height)
    if args.strict and spec.unparsed:
        raise InstructionError("did not understand: " + "; ".join(f"'{u}'" for u in spec.unparsed))
    if args.no_fly:
        spec = merge_with_hard_limits(spec, no_fly)
    if args.json:
        print(json.dumps({**spec.to_dict(), "said": said_back(spec)}, indent=2))
    else:
        print(f"understood: {said_back(spec)}")
        print(spec.summary())
        for u in spec.unparsed:
            print(f"not understood: {u}", file=sys.stderr)
        for n in spec.notes:
            print(f"note: {n}", file=sys.stderr)
    return 0
