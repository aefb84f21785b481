"""colcon test for skypilot_localization: the project's tests of this package (test/package_tests.py)."""

import runpy
from pathlib import Path


def test_the_project_tests_of_this_package_pass():
    runpy.run_path(str(Path(__file__).resolve().parents[2] / "test" / "package_tests.py"))["run"]("skypilot_localization")
