"""What `colcon test` runs for each ament_python package: the project's tests under test/ that
import the package, run from the repository (its conftest gives each pytest process a DDS domain
of its own, its pyproject the markers and the fast tier), so the tests live in one place and
`make test` runs them once. Each package's test/test_project_tests.py points here.

Not collected by pytest itself (the name matches no test pattern)."""

from __future__ import annotations

import os
import re
import subprocess
import sys
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]


def package_test_files(package: str) -> list[str]:
    """Test files (repository-relative) that import ``package`` at module level."""
    pattern = re.compile(rf"^(?:from|import) {re.escape(package)}\b", re.M)
    return sorted(p.relative_to(REPO).as_posix() for p in (REPO / "test").rglob("test_*.py")
                  if pattern.search(p.read_text()))


def run(package: str) -> None:
    """Run the package's tests; AssertionError with the tail of pytest's output when one fails."""
    files = package_test_files(package)
    assert files, f"no test under {REPO / 'test'} imports {package}"
    # colcon's PYTEST_ADDOPTS (its junit file, its cache) belong to the outer run
    env = {k: v for k, v in os.environ.items() if k != "PYTEST_ADDOPTS"}
    done = subprocess.run([sys.executable, "-m", "pytest", "-q", "-p", "no:cacheprovider", *files],
                          cwd=REPO, env=env, capture_output=True, text=True)
    assert done.returncode == 0, f"{package}: {' '.join(files)}\n{done.stdout[-4000:]}\n{done.stderr[-2000:]}"
