"""Bags as tests: every rosbag2 bag folder in test/bags/ is one regression test.

Drop a bag recorded by a mission (``make demo`` leaves one in out/demo/bag) into this folder
and pytest collects it: ``skypilot regress`` replays its inputs through the nodes and the test
fails with the list of regressions (topic, figure, tolerance). An optional ``regress.yaml``
beside the bag's metadata.yaml sets ``nodes``, ``rate``, ``tolerances`` (NAME: VALUE),
``expect`` (pass | fail | refused: a bag that must be turned down, e.g. one without the
inputs), ``timings: true`` (judge the wall-clock figures too; off by default: a shared test
machine's load is not a regression) and ``slow: true`` (only in the long tier).
"""

from __future__ import annotations

from pathlib import Path

import pytest
import yaml

HERE = Path(__file__).resolve().parent


def pytest_collect_file(parent, file_path: Path):
    if file_path.name == "metadata.yaml" and file_path.parent.parent == HERE:
        return BagFile.from_parent(parent, path=file_path)
    return None


class BagFile(pytest.File):
    def collect(self):
        yield BagRegression.from_parent(self, name=f"regress[{self.path.parent.name}]")


class BagRegression(pytest.Item):
    def __init__(self, **kwargs) -> None:
        super().__init__(**kwargs)
        self.bag = self.path.parent
        settings = self.bag / "regress.yaml"
        self.settings = yaml.safe_load(settings.read_text()) if settings.is_file() else {}
        self.add_marker(pytest.mark.ros)
        if self.settings.get("slow"):
            self.add_marker(pytest.mark.slow)

    def runtest(self) -> None:
        pytest.importorskip("rclpy", reason="bag regressions replay through the nodes: run them through scripts/run.sh")
        from skypilot.commands.regress import DEFAULT_NODES, run_regression  # noqa: PLC0415
        from skypilot.regress import Tolerances  # noqa: PLC0415
        from skypilot.errors import SkypilotError  # noqa: PLC0415

        s = self.settings
        nodes = [n.strip() for n in str(s.get("nodes", DEFAULT_NODES)).split(",")]
        tolerances = dict(s.get("tolerances") or {})
        if not s.get("timings"):
            tolerances.setdefault("latency_slack_s", 60.0)
        tol = Tolerances.from_overrides(tolerances)
        out = Path(self.config._tmp_path_factory.mktemp(f"regress-{self.bag.name}"))  # noqa: SLF001
        expect = s.get("expect", "pass")
        try:
            passed, regressions = run_regression(str(self.bag), out, nodes, float(s.get("rate", 8.0)), [], tol)
        except SkypilotError as exc:
            if expect == "refused":
                return
            raise BagRegressionFailed(f"{self.bag.name}: refused: {exc}") from None
        if expect == "refused":
            raise BagRegressionFailed(f"{self.bag.name}: expected to be refused, but it replayed")
        if passed != (expect == "pass"):
            lines = "\n".join(f"  REGRESSED {r}" for r in regressions) or "  (nothing regressed)"
            raise BagRegressionFailed(f"{self.bag.name}: expected {expect}, report {out / 'report.md'}\n{lines}")

    def repr_failure(self, excinfo, style=None):
        if isinstance(excinfo.value, BagRegressionFailed):
            return str(excinfo.value)
        return super().repr_failure(excinfo)

    def reportinfo(self):
        return self.path, 0, f"bag regression: {self.bag.name}"


class BagRegressionFailed(AssertionError):
    """A bag regressed (or was refused): the message lists topic, figure and tolerance."""
