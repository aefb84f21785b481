"""Lint and type check: ruff and mypy on the core (src/skypilot) and on the ROS packages, with the
pyproject.toml config.

They run from this interpreter's environment (the venv that `make test` sets up with the pins
in requirements/core.txt), so a violation fails `make test`. The planted-violation tests show
that the check really reads the project's config and fails: a clean result is not vacuous.
docs/lint.md says which rules and settings are used and why.
"""

from __future__ import annotations

import importlib.util
import subprocess
import sys
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[1]
CONFIG = REPO / "pyproject.toml"


def _tool(module: str, *args: str, timeout: float = 600) -> subprocess.CompletedProcess[str]:
    if importlib.util.find_spec(module) is None:
        pytest.fail(f"{module} is not installed in {sys.prefix}: run `make setup` (it is pinned in requirements/core.txt)")
    return subprocess.run([sys.executable, "-m", module, *args], cwd=REPO, capture_output=True, text=True,
                          timeout=timeout, check=False)


def _report(proc: subprocess.CompletedProcess[str]) -> str:
    return f"rc {proc.returncode}\n--- stdout ---\n{proc.stdout}\n--- stderr ---\n{proc.stderr}"


def test_ruff_passes_on_the_core():
    proc = _tool("ruff", "check", "--no-fix", "src/skypilot")
    assert proc.returncode == 0, "ruff found violations in src/skypilot:\n" + _report(proc)


def _ros_packages() -> list[str]:
    """The ROS packages' folders (each has a package.xml), relative to the repository."""
    packages = sorted(str(p.relative_to(REPO)) for p in REPO.glob("skypilot_*") if (p / "package.xml").exists())
    assert len(packages) >= 7, packages
    return packages


def test_ruff_passes_on_the_ros_packages():
    # the nodes are thin adapters, but adapters too: the same rules as the core
    proc = _tool("ruff", "check", "--no-fix", *_ros_packages())
    assert proc.returncode == 0, "ruff found violations in the ROS packages:\n" + _report(proc)


def test_mypy_passes_on_the_core():
    # files, strictness and the cache (.mypy_cache, incremental) come from pyproject.toml
    proc = _tool("mypy")
    assert proc.returncode == 0, "mypy found errors in src/skypilot:\n" + _report(proc)
    assert "Success: no issues found" in proc.stdout


def test_mypy_passes_on_the_ros_packages():
    # A second invocation with explicit paths, so `files` in pyproject.toml stays the core's and
    # each cold check stays short. All packages at once: one checked alone finds the others in
    # install/ as installed packages without py.typed. Messages are Any (pyproject.toml's ROS
    # override), rclpy's own annotations are checked.
    python_packages = [f"{p}/{Path(p).name}" for p in _ros_packages() if (REPO / p / Path(p).name).is_dir()]
    assert len(python_packages) >= 7, python_packages  # skypilot_msgs has no Python package of its own
    launch_files = sorted(str(f.relative_to(REPO)) for f in REPO.glob("skypilot_*/launch/*.py"))
    assert launch_files, "no launch files found"
    proc = _tool("mypy", *python_packages, *launch_files)
    assert proc.returncode == 0, "mypy found errors in the ROS packages:\n" + _report(proc)
    assert "Success: no issues found" in proc.stdout


def test_ruff_catches_a_planted_violation(tmp_path):
    bad = tmp_path / "planted.py"
    # F401 (pyflakes, on by default) and B006 (bugbear: on only through the project's rule set)
    bad.write_text('import os\n\n\ndef f(x=[]):\n    return x\n')
    proc = _tool("ruff", "check", "--no-fix", "--no-cache", "--config", str(CONFIG), str(bad))
    assert proc.returncode == 1, _report(proc)
    assert "F401" in proc.stdout and "B006" in proc.stdout, _report(proc)


def test_mypy_catches_a_planted_type_error(tmp_path):
    bad = tmp_path / "planted.py"
    # an unannotated function: its body is checked only with check_untyped_defs, so this also
    # shows that the project's config is the one in force
    bad.write_text('def f():\n    total: int = 0\n    total = "many"\n    return total\n')
    proc = _tool("mypy", "--config-file", str(CONFIG), "--cache-dir", str(tmp_path / "cache"), str(bad))
    assert proc.returncode == 1, _report(proc)
    assert "planted.py:3: error: Incompatible types in assignment" in proc.stdout, _report(proc)
    assert "[assignment]" in proc.stdout, _report(proc)


def test_mypy_reads_ros_messages_as_any_and_still_checks_rclpy(tmp_path):
    bad = tmp_path / "planted_node.py"
    # the messages (std_msgs without py.typed; skypilot_msgs, which from the repository root is the
    # interface sources' folder) must not be errors, a wrong argument to rclpy must
    bad.write_text("from rclpy.node import Node\nfrom skypilot_msgs.msg import CoverageMap\n"
                   "from std_msgs.msg import String\n\n\ndef f(node: Node) -> None:\n"
                   "    node.create_publisher(String, 'spec', 10).publish(String(data=str(CoverageMap().width)))\n"
                   "    node.create_timer('soon', lambda: None)\n")
    proc = _tool("mypy", "--config-file", str(CONFIG), "--cache-dir", str(tmp_path / "cache"), str(bad))
    assert proc.returncode == 1, _report(proc)
    assert 'planted_node.py:8: error: Argument 1 to "create_timer" of "Node" has incompatible type "str"' \
        in proc.stdout, _report(proc)
    assert "Found 1 error in 1 file" in proc.stdout, _report(proc)
