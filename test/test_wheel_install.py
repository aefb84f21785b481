"""A wheel built from the repository, installed with the core requirements into a fresh venv with
no source tree, plans on the sample map and finds its package data (skypilot.resources)."""

from __future__ import annotations

import shutil
import subprocess
import sys
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[1]
pytestmark = pytest.mark.slow  # a venv and the core requirements: about a minute from pip's cache

PROBE = """
import skypilot, skypilot.planners.mcts as mcts, skypilot.data.collect as collect
from skypilot.bags.messages import skypilot_typestore
from skypilot.validation import SizeLimits
print(skypilot.__file__)
# the packaged defaults are the repository's files (a missing file silently gave the dataclass defaults)
print(mcts.MCTSConfig.load() == mcts.MCTSConfig.load({config!r} + "/mcts.yaml"))
print(collect.CollectConfig.load() == collect.CollectConfig.load({config!r} + "/collect.yaml"))
print(SizeLimits.load() == SizeLimits.load({config!r} + "/limits.yaml"))
print("skypilot_msgs/msg/Cell" in skypilot_typestore().fielddefs)
"""


def _run(cmd: list[str], cwd: Path, env: dict[str, str] | None = None) -> str:
    done = subprocess.run(cmd, cwd=cwd, env=env, capture_output=True, text=True, timeout=600)
    assert done.returncode == 0, f"{' '.join(map(str, cmd))}\n{done.stdout[-2000:]}\n{done.stderr[-3000:]}"
    return done.stdout


def test_a_wheel_in_a_clean_venv_plans_on_the_sample_map(tmp_path):
    tree = tmp_path / "tree"  # what the wheel is built from: the repository's, links followed
    shutil.copytree(REPO / "src", tree / "src", ignore=shutil.ignore_patterns("__pycache__", "*.egg-info", "lib"))
    for name in ("pyproject.toml", "README.md"):
        shutil.copy(REPO / name, tree / name)
    _run([sys.executable, "-m", "pip", "wheel", "-q", "--no-deps", "--no-build-isolation", "-w", str(tmp_path / "dist"),
          str(tree)], tmp_path)
    wheel = next((tmp_path / "dist").glob("skypilot-*.whl"))
    shutil.rmtree(tree)
    venv = tmp_path / "venv"
    _run([sys.executable, "-m", "venv", str(venv)], tmp_path)
    _run([str(venv / "bin" / "pip"), "install", "-q", "-c", str(REPO / "requirements" / "lock.txt"),
          "-r", str(REPO / "requirements" / "core.txt"), str(wheel)], tmp_path)
    env = {"PATH": f"{venv / 'bin'}:/usr/bin:/bin", "HOME": str(tmp_path)}  # no PYTHONPATH, no ROS
    out = _run([str(venv / "bin" / "skypilot"), "plan", "--map", str(REPO / "config" / "maps" / "sample_field.yaml"),
                "--start", "0,0"], tmp_path, env)
    cells = next(line for line in out.splitlines() if line.startswith("cells: ")).split()[1:]
    assert len(set(cells) | {"0,0"}) == 86, out  # every free cell of the sample field
    probe = _run([str(venv / "bin" / "python"), "-c", PROBE.format(config=str(REPO / "config"))],
                 tmp_path, env).split()
    assert Path(probe[0]).is_relative_to(venv), probe  # the installed copy, not the source tree
    assert probe[1:] == ["True"] * 4, probe
