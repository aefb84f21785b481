"""skypilot.launch.py without launch_ros (not on PyPI): every Node it starts is an installed
executable, and every LaunchConfiguration it reads is a declared argument."""

from __future__ import annotations

import ast
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[1]
LAUNCH = REPO / "skypilot_bringup" / "launch" / "skypilot.launch.py"


def _calls(tree: ast.AST, name: str) -> list[ast.Call]:
    return [n for n in ast.walk(tree) if isinstance(n, ast.Call) and getattr(n.func, "id", None) == name]


def _kw(call: ast.Call, key: str) -> str | None:
    for k in call.keywords:
        if k.arg == key and isinstance(k.value, ast.Constant):
            return str(k.value.value)
    return None


def test_every_launched_node_is_an_installed_executable():
    nodes = [(_kw(c, "package"), _kw(c, "executable")) for c in _calls(ast.parse(LAUNCH.read_text()), "Node")]
    assert ("skypilot_bringup", "coverage_executive") in nodes
    install = REPO / "install"
    if not install.is_dir():
        pytest.skip("no install/ (make setup builds it)")
    missing = [f"{pkg}/{exe}" for pkg, exe in nodes if not (install / pkg / "lib" / pkg / exe).is_file()]
    assert missing == [], f"launched but not installed (entry point in setup.py? make setup?): {missing}"


def test_every_launch_configuration_is_declared():
    tree = ast.parse(LAUNCH.read_text())
    declared = {c.args[0].value for c in _calls(tree, "DeclareLaunchArgument") if isinstance(c.args[0], ast.Constant)}
    used = {c.args[0].value for c in _calls(tree, "LaunchConfiguration") if isinstance(c.args[0], ast.Constant)}
    assert "executive" in declared and used - declared == set()


def test_argument_defaults_that_become_double_parameters_parse_as_numbers():
    """launch_ros reads a substituted parameter value as YAML: "nan" is a string there (a
    double parameter refuses it and the bridge would not start), ".nan" a float."""
    import yaml  # noqa: PLC0415

    tree = ast.parse(LAUNCH.read_text())
    defaults = {c.args[0].value: _kw(c, "default_value") for c in _calls(tree, "DeclareLaunchArgument")}
    for name in ("origin_lat", "origin_lon"):
        assert isinstance(yaml.safe_load(defaults[name]), float), (name, defaults[name])
