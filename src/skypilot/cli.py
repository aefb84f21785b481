"""``skypilot`` command line: one sub-command family per core area.

Each area owns a module with ``register(subparsers)``; this file only collects them, so areas
can grow without touching each other.
"""

from __future__ import annotations

import argparse
import importlib
import sys
import traceback
from collections.abc import Sequence
from typing import NoReturn

from skypilot.errors import EXIT_ERROR, EXIT_FAULT, SkypilotError

# module path -> registers one or more sub-commands
COMMAND_MODULES = (
    "skypilot.commands.plan",
    "skypilot.commands.bench",
    "skypilot.commands.instruction",
    "skypilot.commands.mavlink",
    "skypilot.commands.sim",
    "skypilot.commands.bag",
    "skypilot.commands.collect",  # stage 1: MCTS episodes -> JSONL training set
    "skypilot.commands.train",  # stage 2: full-parameter SFT
    "skypilot.commands.regress",  # rosbag regression: replay a bag through the nodes, compare
)


class _Parser(argparse.ArgumentParser):
    """argparse with the CLI's error form: one line on stderr, exit 2 (sub-parsers inherit it)."""

    def error(self, message: str) -> NoReturn:
        self.exit(2, f"{self.prog}: error: {message} (see {self.prog} --help)\n")


def build_parser() -> argparse.ArgumentParser:
    parser = _Parser(prog="skypilot", description=__doc__.splitlines()[0])
    sub = parser.add_subparsers(dest="command", metavar="COMMAND")
    sub.required = True
    for name in COMMAND_MODULES:
        try:
            module = importlib.import_module(name)
        except ModuleNotFoundError as exc:
            if exc.name == name:  # area not built yet
                continue
            raise
        module.register(sub)
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    parser = build_parser()
    args = parser.parse_args(argv)
    try:
        return int(args.func(args) or 0)
    except KeyboardInterrupt:
        return 130
    except SkypilotError as exc:  # refused, infeasible, unavailable: say what, no traceback
        print(f"skypilot {args.command}: error: {exc.one_line()}", file=sys.stderr)
        return EXIT_ERROR
    except OSError as exc:  # a file or port the user named that the OS refuses: their input
        text = " ".join(str(exc).split()) or type(exc).__name__
        print(f"skypilot {args.command}: error: {text}", file=sys.stderr)
        return EXIT_ERROR
    except Exception:  # noqa: BLE001 - a fault (a bug), never a refusal: the traceback, a distinct status
        traceback.print_exc()
        print(f"skypilot {args.command}: internal error (a bug, not your input); exit {EXIT_FAULT}", file=sys.stderr)
        return EXIT_FAULT


if __name__ == "__main__":
    sys.exit(main())
