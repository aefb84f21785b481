"""Layering: the core never needs ROS, and nodes use only the core's public modules."""

from __future__ import annotations

import ast
import os
import subprocess
import sys
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
CORE = REPO / "src" / "skypilot"
NODE_PACKAGES = ("skypilot_common", "skypilot_planner", "skypilot_localization", "skypilot_bridge", "skypilot_bringup")


def imported_modules(path: Path) -> set[str]:
    tree = ast.parse(path.read_text(), filename=str(path))
    names: set[str] = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            names.update(alias.name for alias in node.names)
        elif isinstance(node, ast.ImportFrom) and node.module and node.level == 0:
            names.add(node.module)
            names.update(f"{node.module}.{alias.name}" for alias in node.names)
    return names


def test_core_source_never_imports_ros():
    ros_roots = {"rclpy", "rosidl_runtime_py", "std_msgs", "geometry_msgs", "nav_msgs", "sensor_msgs",
                 "skypilot_msgs", "diagnostic_msgs", "std_srvs"}
    offenders = {
        str(path.relative_to(REPO)): sorted(m for m in imported_modules(path) if m.split(".")[0] in ros_roots)
        for path in CORE.rglob("*.py")
    }
    assert {k: v for k, v in offenders.items() if v} == {}


def test_import_skypilot_works_without_rclpy_on_the_path(tmp_path):
    # A clean interpreter that sees only src/ and site-packages without ROS: every core module
    # must import, and rclpy must stay out of sys.modules.
    code = (
        "import importlib, pkgutil, sys, skypilot\n"
        "for m in pkgutil.walk_packages(skypilot.__path__, 'skypilot.'):\n"
        "    importlib.import_module(m.name)\n"
        "assert 'rclpy' not in sys.modules, 'rclpy was imported'\n"
        "print('ok', len(sys.modules))\n"
    )
    env = {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH", "AMENT_PREFIX_PATH", "LD_LIBRARY_PATH")}
    env["PYTHONPATH"] = str(REPO / "src")
    # Block rclpy even if the venv has it: a meta-path finder that refuses ROS packages.
    blocker = tmp_path / "sitecustomize.py"
    blocker.write_text(
        "import sys\n"
        "class _NoROS:\n"
        "    def find_spec(self, name, path=None, target=None):\n"
        "        if name.split('.')[0] in ('rclpy', 'skypilot_msgs', 'std_msgs'):\n"
        "            raise ModuleNotFoundError(f'ROS blocked in this test: {name}')\n"
        "sys.meta_path.insert(0, _NoROS())\n"
    )
    env["PYTHONPATH"] = f"{tmp_path}{os.pathsep}{env['PYTHONPATH']}"
    result = subprocess.run([sys.executable, "-c", code], env=env, capture_output=True, text=True, timeout=120)
    assert result.returncode == 0, result.stderr
    assert result.stdout.startswith("ok")


def test_nodes_import_no_private_core_module():
    offenders = {}
    for package in NODE_PACKAGES:
        for path in (REPO / package).rglob("*.py"):
            private = sorted(m for m in imported_modules(path)
                             if m.startswith("skypilot.") and any(part.startswith("_") for part in m.split(".")[1:]))
            if private:
                offenders[str(path.relative_to(REPO))] = private
    assert offenders == {}


def test_private_import_detector_catches_one(tmp_path):
    # The layering check itself must be able to fail.
    bad = tmp_path / "bad.py"
    bad.write_text("from skypilot._internal import thing\nimport skypilot.planners._search\n")
    names = imported_modules(bad)
    assert "skypilot._internal" in names and "skypilot.planners._search" in names
