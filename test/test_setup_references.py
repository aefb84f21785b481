"""References that must lead somewhere: every `make X` the scripts and docs name is a target,
every name a bench script imports from the core exists, the code cites documents that are in
the repository, and the Jetson set-up path (ROS_DISTRO=jazzy) installs from the lock file with
the ML requirements."""

from __future__ import annotations

import ast
import importlib
import os
import re
import subprocess
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[1]
# `make X` that are not this Makefile's: PX4-Autopilot's own build (docs/px4.md)
FOREIGN_MAKE = {"px4_sitl"}


def makefile_targets() -> set[str]:
    text = (REPO / "Makefile").read_text()
    return set(re.findall(r"^([A-Za-z0-9_.-]+)\s*:(?!=)", text, re.M))


def test_every_make_target_named_in_scripts_and_docs_exists():
    targets = makefile_targets()
    assert {"setup", "test", "demo"} <= targets
    named = {}
    for path in [*REPO.glob("scripts/*.sh"), *REPO.glob("docs/*.md"), REPO / "Makefile"]:
        for name in re.findall(r"`(?:[A-Z_]+=\S+ )*make ([a-z][a-z0-9_-]*)", path.read_text()):
            named.setdefault(name, path.relative_to(REPO).as_posix())
    missing = {n: where for n, where in named.items() if n not in targets and n not in FOREIGN_MAKE}
    assert missing == {}, f"named but not in the Makefile: {missing}"


def _core_imports(path: Path) -> list[tuple[str, str]]:
    tree = ast.parse(path.read_text())
    return [(node.module, alias.name) for node in ast.walk(tree) if isinstance(node, ast.ImportFrom)
            and node.module and node.module.split(".")[0] == "skypilot" for alias in node.names]


@pytest.mark.parametrize("script", sorted(p.name for p in REPO.glob("src/skypilot/bench/studies/*.py")))
def test_every_core_name_a_bench_script_imports_exists(script):
    """The studies import some names inside functions, so importing them proves nothing: each name is looked up."""
    missing = []
    for module, name in _core_imports(REPO / "src" / "skypilot" / "bench" / "studies" / script):
        mod = importlib.import_module(module)
        if not hasattr(mod, name):
            try:
                importlib.import_module(f"{module}.{name}")
            except ImportError:
                missing.append(f"{module}.{name}")
    assert missing == [], f"skypilot.bench.studies {script} imports names the core does not have: {missing}"


def test_the_code_cites_documents_that_exist():
    cited = []
    for path in [*REPO.glob("src/skypilot/**/*.py"), *REPO.glob("skypilot_*/**/*.py")]:
        for doc in re.findall(r"\b((?:docs/)?[A-Za-z_][\w-]*\.md)\b", path.read_text()):
            if doc.startswith("docs/") and not (REPO / doc).is_file() or doc == "DESIGN.md":
                cited.append(f"{path.relative_to(REPO)}: {doc}")
    assert cited == [], cited


def _jazzy_setup(tmp_path: Path, torch_importable: bool) -> list[str]:
    """scripts/setup_venv.sh's ROS_DISTRO=jazzy branch in a copy of the repository whose venv
    records the pip commands it is given; the lines those commands read, per command."""
    root = tmp_path / "repo"
    (root / "scripts").mkdir(parents=True)
    (root / "scripts" / "setup_venv.sh").write_text((REPO / "scripts" / "setup_venv.sh").read_text())
    (root / "requirements").symlink_to(REPO / "requirements")
    bin_dir = root / ".venv" / "bin"
    bin_dir.mkdir(parents=True)
    log = tmp_path / "pip.log"
    (bin_dir / "pip").write_text(  # each -c / -r file's requirement names, as pip would read them
        "#!/bin/bash\nprev=; for a in \"$@\"; do\n"
        f"  if [ \"$prev\" = -c ] || [ \"$prev\" = -r ]; then echo \"$prev $(grep -v '^#' \"$a\" | cut -d= -f1 | "
        f"tr -d ' ' | sort | tr '\\n' ' ')\" >> {log}; fi\n  prev=$a\ndone\necho END >> {log}\n")
    (bin_dir / "python").write_text("#!/bin/bash\n"
                                    f"case \"$*\" in *'import torch'*) exit {0 if torch_importable else 1};; esac\n"
                                    "echo 'Python 3.12'\n")
    for exe in ("pip", "python"):
        (bin_dir / exe).chmod(0o755)
    env = {**os.environ, "ROS_DISTRO": "jazzy"}
    done = subprocess.run(["bash", str(root / "scripts" / "setup_venv.sh")], env=env, capture_output=True,
                          text=True, timeout=60)
    assert done.returncode == 0, done.stderr
    return log.read_text().split("END\n")[0].splitlines()


@pytest.mark.parametrize("torch_importable", [False, True])
def test_the_jetson_path_installs_from_the_lock_file_with_the_ml_requirements(tmp_path, torch_importable):
    lines = _jazzy_setup(tmp_path, torch_importable)
    constraints = [set(line.split()[1:]) for line in lines if line.startswith("-c ")]
    required = set().union(*(set(line.split()[1:]) for line in lines if line.startswith("-r ")))
    assert len(constraints) == 1 and {"numpy", "pymavlink", "transformers"} <= constraints[0], lines
    assert {"numpy", "pymavlink", "transformers", "peft"} <= required, lines  # core + ml
    # a torch already there (NVIDIA's JetPack wheel) is neither pinned over nor reinstalled
    assert ("torch" in constraints[0] and "torch" in required) is not torch_importable, lines


def test_colcon_test_runs_each_packages_project_tests_with_pytest():
    """colcon test picks pytest only from a test dependency on it that setuptools keeps
    (extras_require test: tests_require is unknown to the setuptools pinned here, and colcon then
    falls back to `setup.py test`, which runs nothing); the pointer finds the package's tests."""
    import runpy  # noqa: PLC0415

    finder = runpy.run_path(str(REPO / "test" / "package_tests.py"))["package_test_files"]
    pointed = sorted(p.parents[1].name for p in REPO.glob("skypilot_*/test/test_project_tests.py"))
    assert {"skypilot_common", "skypilot_localization", "skypilot_planner", "skypilot_bridge",
            "skypilot_bringup"} <= set(pointed)
    for package in pointed:
        setup = (REPO / package / "setup.py").read_text()
        assert re.search(r"extras_require=\{'test': \['pytest'\]\}", setup), f"{package}/setup.py"
        assert f'("{package}")' in (REPO / package / "test" / "test_project_tests.py").read_text()
        assert finder(package), f"no test under test/ imports {package}"


def test_the_readme_is_a_short_front_door_whose_paths_exist():
    readme = (REPO / "README.md").read_text()
    assert len(readme.splitlines()) < 150, "README.md is the front door: results go to docs/results.md"
    assert "┌─ planner node" in readme and "PlanningSession" in readme  # the diagram of a plan request
    paths = set(re.findall(r"`((?:docs|config|scripts|bench|src|test|models|skypilot_\w+)/[\w./-]*)`", readme))
    assert len(paths) >= 20, paths
    missing = sorted(p for p in paths if not (REPO / p.rstrip("/")).exists())
    assert not missing, f"README.md names paths that do not exist: {missing}"
