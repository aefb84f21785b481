"""No function in the core (src/skypilot) or a ROS package (skypilot_*/, its launch files and
tests too) is longer than 80 lines unless a comment says why.

A function's length runs from its first decorator (or its def) to its last line, docstring and
nested functions included; a nested function is measured on its own too. A function may be longer
when the line right above its def (or above its first decorator) is a comment `# long: <reason>`
with a non-empty reason. The planted-module tests show the checker fails where it should, so a
clean result is not vacuous.
"""

from __future__ import annotations

import ast
from dataclasses import dataclass
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[1]
CORE = REPO / "src" / "skypilot"
ROS_PACKAGES = sorted(p for p in REPO.glob("skypilot_*") if (p / "package.xml").exists())
MAX_LINES = 80
REASON_PREFIX = "# long:"

@dataclass(frozen=True)
class LongFunction:
    path: str       # relative to the root that was walked
    name: str
    line: int       # first line (decorator or def)
    length: int

    def __str__(self) -> str:
        return f"{self.path}:{self.line} {self.name} ({self.length} lines)"


def _has_reason(lines: list[str], first_line: int) -> bool:
    """True if the line above `first_line` (1-based) is `# long: <something>`."""
    if first_line < 2:
        return False
    above = lines[first_line - 2].strip()
    return above.startswith(REASON_PREFIX) and bool(above[len(REASON_PREFIX):].strip())


def long_functions(root: Path, max_lines: int = MAX_LINES) -> list[LongFunction]:
    """Every function under `root` over `max_lines` lines without a `# long:` reason above it."""
    found: list[LongFunction] = []
    for path in sorted(root.rglob("*.py")):
        text = path.read_text(encoding="utf-8")
        lines = text.splitlines()
        for node in ast.walk(ast.parse(text, filename=str(path))):
            if not isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef)):
                continue
            first = min([node.lineno, *(d.lineno for d in node.decorator_list)])
            assert node.end_lineno is not None
            length = node.end_lineno - first + 1
            # the reason sits above the def, or above its decorators
            if length > max_lines and not (_has_reason(lines, first) or _has_reason(lines, node.lineno)):
                found.append(LongFunction(path.relative_to(root).as_posix(), node.name, first, length))
    return found


def test_no_core_function_over_80_lines_without_a_reason():
    bad = long_functions(CORE)
    assert not bad, (f"functions over {MAX_LINES} lines without a `{REASON_PREFIX} <reason>` comment "
                     "on the line above: split them or say why\n" + "\n".join(map(str, bad)))


def test_no_ros_package_function_over_80_lines_without_a_reason():
    assert len(ROS_PACKAGES) >= 8, ROS_PACKAGES  # the seven Python packages and skypilot_msgs
    bad = [f"{pkg.name}/{f}" for pkg in ROS_PACKAGES for f in long_functions(pkg)]
    assert not bad, (f"functions over {MAX_LINES} lines without a `{REASON_PREFIX} <reason>` comment "
                     "on the line above: split them or say why\n" + "\n".join(bad))


def _body(n: int, indent: int = 4) -> str:
    return "".join(" " * indent + f"x{i} = {i}\n" for i in range(n))


def test_a_planted_long_function_is_caught(tmp_path):
    pkg = tmp_path / "pkg"
    pkg.mkdir()
    # 1 def line + 80 body lines = 81 lines: one over the limit; 80 lines exactly is fine
    (pkg / "planted.py").write_text(
        "def too_long():\n" + _body(80) + "\n\n"
        "def just_fits():\n" + _body(79) + "\n\n"
        "class C:\n    @staticmethod\n    def method():\n" + _body(79, 8) + "\n\n"
        "def outer():\n    def inner():\n" + _body(85, 8) + "    return inner\n")
    found = {(f.name, f.line, f.length) for f in long_functions(tmp_path)}
    # the decorator counts (1 decorator + 1 def + 79 body = 81 lines); a nested function is
    # caught on its own as well as inside its parent
    names = {name for name, _, _ in found}
    assert names == {"too_long", "method", "outer", "inner"}, found
    assert ("too_long", 1, 81) in found
    assert [str(f) for f in long_functions(tmp_path) if f.name == "too_long"] == ["pkg/planted.py:1 too_long (81 lines)"]


def test_a_reason_comment_allows_it_and_an_empty_or_distant_one_does_not(tmp_path):
    (tmp_path / "reasons.py").write_text(
        "# long: a hot loop kept in one frame\n"
        "def allowed():\n" + _body(90) + "\n\n"
        "# long:\n"
        "def empty_reason():\n" + _body(90) + "\n\n"
        "# long: the comment is not right above\n\n"
        "def distant():\n" + _body(90) + "\n\n"
        "# long: above the decorator counts\n"
        "@staticmethod\n"
        "def decorated():\n" + _body(90) + "\n\n"
        "@staticmethod\n"
        "# long: between the decorator and the def counts too\n"
        "def decorated_below():\n" + _body(90) + "\n\n"
        "# long: a reason for another function\n"
        "x = 1\n"
        "def after_code():\n" + _body(90))
    assert {f.name for f in long_functions(tmp_path)} == {"empty_reason", "distant", "after_code"}
