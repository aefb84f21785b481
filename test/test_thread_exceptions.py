"""test/conftest.py makes a thread that dies of an exception fail its test: a spinner thread ends
when its executor re-raises a callback's error, and pytest alone only warns of that in the summary
(a CI run failed on a spinner found dead later, its cause lost)."""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]

PROBE = """
import threading

import pytest


def die(name):
    t = threading.Thread(target=lambda: 1 / 0, name=name)
    t.start()
    t.join()


@pytest.fixture
def dies_in_teardown():
    yield
    die("closing")


def test_a_thread_dies_of_an_exception():
    die("spinner")


def test_no_thread_dies():
    assert True


def test_a_thread_dies_while_the_graph_is_taken_down(dies_in_teardown):
    assert True
"""


def _run(tmp_path: Path, *plugin: str) -> subprocess.CompletedProcess:
    probe = tmp_path / "test_probe.py"
    probe.write_text(PROBE)
    return subprocess.run([sys.executable, "-m", "pytest", "-q", "-p", "no:cacheprovider", *plugin,
                           "-c", str(REPO / "pyproject.toml"), "--rootdir", str(REPO), str(probe)],
                          capture_output=True, text=True, timeout=120, cwd=REPO,
                          env={**os.environ, "PYTHONPATH": str(REPO / "test")})


def test_a_thread_that_dies_of_an_exception_fails_the_test_it_died_in_not_its_teardown(tmp_path):
    out = _run(tmp_path, "-p", "conftest")  # the suite's conftest, as a plugin
    assert out.returncode == 1, out.stdout + out.stderr
    assert "1 failed, 2 passed, 1 warning" in out.stdout, out.stdout
    assert "FAILED" in out.stdout and "test_a_thread_dies_of_an_exception" in out.stdout
    assert "ZeroDivisionError" in out.stdout and "Exception in thread spinner" in out.stdout  # the cause, named
    # in teardown (an executor shut down under its thread): a warning with its traceback
    assert "test_a_thread_dies_while_the_graph_is_taken_down" in out.stdout and "Exception in thread closing" in out.stdout


def test_without_the_conftest_pytest_only_warns(tmp_path):
    # the control: what the conftest changes
    out = _run(tmp_path)
    assert out.returncode == 0, out.stdout + out.stderr
    assert "3 passed, 2 warnings" in out.stdout and "PytestUnhandledThreadExceptionWarning" in out.stdout, out.stdout
