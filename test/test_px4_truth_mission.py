"""scripts/px4_truth.py reads the map and the no-fly cells of a demo run from its mission.json
(so a user checks a SIH demo by SIH's truth with one follow-up command); bad input is one line."""

from __future__ import annotations

import importlib.util
import json
import sys
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]


def _truth():
    spec = importlib.util.spec_from_file_location("px4_truth_cli", REPO / "scripts" / "px4_truth.py")
    module = sys.modules.setdefault("px4_truth_cli", importlib.util.module_from_spec(spec))
    spec.loader.exec_module(module)  # registered first: its dataclasses look their module up
    return module


def test_the_mission_file_gives_the_map_and_no_fly_cells_and_bad_ones_are_one_line(tmp_path, capsys):
    truth = _truth()
    good = tmp_path / "mission.json"
    good.write_text(json.dumps({"map": str(REPO / "config" / "maps" / "sample_field.yaml"),
                                "no_fly": [[6, 1]]}))

    class Args:
        mission, map = str(good), None
    assert truth._mission(Args) == (str(REPO / "config" / "maps" / "sample_field.yaml"), {(6, 1)})
    for text, words in (("{}", "not a demo mission.json"), ("[1, 2", "not a demo mission.json")):
        bad = tmp_path / "bad.json"
        bad.write_text(text)
        assert truth.main(["x.ulg", "--mission", str(bad), "--origin", "47.39,8.54"]) == 2
        err = capsys.readouterr().err
        assert words in err and "Traceback" not in err and err.count("\n") == 1, err
    assert truth.main(["x.ulg", "--origin", "47.39,8.54"]) == 2
    assert "give --map FILE or --mission" in capsys.readouterr().err
