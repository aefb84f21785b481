"""Hostile input to the ``skypilot`` CLI (issue 9): every bad map file, flag or bag is one line
on stderr and exit 2, never a traceback, never a plan through an obstacle.

The per-defect tests name the issue's item; ``test_fuzz_*`` throw a few hundred generated bad
inputs at the CLI in-process (``skypilot.cli.main``); a handful run as real subprocesses.
"""

from __future__ import annotations

import json
import gc
import random
import sqlite3
import subprocess
import sys
from pathlib import Path

import pytest
from skypilot.bags import BagError, BagWriter, bag_topics, read_bag, skypilot_typestore
from skypilot.cli import main
from skypilot.grid import GridError, load_map
from skypilot.validation import SizeLimits, ValidationError, check_cell, check_int, check_number

REPO = Path(__file__).resolve().parents[1]
SAMPLE = REPO / "config" / "maps" / "sample_field.yaml"
BASE_YAML = ("image: field.pgm\nmode: trinary\nresolution: 2.0\norigin: [0.0, 0.0, 0.0]\nnegate: 0\n"
             "occupied_thresh: 0.65\nfree_thresh: 0.196\n")


def cli(capsys, *argv: str) -> tuple[int, str, str]:
    try:
        rc = main([str(a) for a in argv])
    except SystemExit as exc:  # argparse
        rc = exc.code if isinstance(exc.code, int) else 2
    out = capsys.readouterr()
    return rc, out.out, out.err


def assert_refused(result: tuple[int, str, str], *needles: str) -> str:
    rc, out, err = result
    lines = err.strip().splitlines()
    assert rc == 2 and len(lines) == 1 and "Traceback" not in err, (rc, out[-300:], err[-2000:])
    for n in needles:
        assert n in err, err
    return err


@pytest.fixture
def field(tmp_path) -> Path:
    """A copy of the sample field (YAML + PGM) to break, as ``field.yaml`` / ``field.pgm``."""
    (tmp_path / "field.pgm").write_bytes((SAMPLE.parent / "sample_field.pgm").read_bytes())
    (tmp_path / "field.yaml").write_text(BASE_YAML)
    return tmp_path / "field.yaml"


def edited_yaml(changes: dict[str, str | None]) -> str:
    """BASE_YAML with each key set to its value (None: the key left out)."""
    text = BASE_YAML
    for key, value in changes.items():
        lines = [ln for ln in text.splitlines() if not ln.startswith(f"{key}:")]
        if value is not None:
            lines.append(f"{key}: {value}")
        text = "\n".join(lines) + "\n"
    return text


def write_yaml(field: Path, name: str, **changes: str) -> Path:
    path = field.parent / name
    path.write_text(edited_yaml(changes))
    return path


# --- item 4: thresholds and origin ----------------------------------------------------------------
@pytest.mark.parametrize("key,value", [("occupied_thresh", ".nan"), ("occupied_thresh", "1.5"),
                                       ("free_thresh", ".nan"), ("free_thresh", "1.5"), ("free_thresh", "-0.1"),
                                       ("free_thresh", "0.9")])
def test_item4_bad_thresholds_never_free_the_obstacles(field, capsys, key, value):
    bad = write_yaml(field, "bad.yaml", **{key: value})
    with pytest.raises(GridError, match="thresh"):
        load_map(bad)
    # before the fix these loaded with every obstacle free and planned "valid" through them
    assert_refused(cli(capsys, "plan", "--map", bad, "--start", "0,0"), "thresh")


@pytest.mark.parametrize("origin", ["[.nan, 0.0, 0.0]", "[0.0, .inf, 0.0]", "[1e300, 0, 0]", "[true, 0, 0]"])
def test_item4_non_finite_origin_is_refused_by_the_loader(field, capsys, origin):
    bad = write_yaml(field, "bad.yaml", origin=origin)
    with pytest.raises(GridError, match="origin"):
        load_map(bad)
    assert_refused(cli(capsys, "plan", "--map", bad, "--start", "0,0"), "origin")


def test_item4_gridmap_itself_refuses_a_nan_origin():
    import numpy as np
    from skypilot.grid import GridMap

    with pytest.raises(GridError, match="origin x"):
        GridMap(np.zeros((3, 3), dtype=bool), origin=(float("nan"), 0.0))


# --- item 5: sizes ----------------------------------------------------------------------------------
def test_item5_a_200_x_200_map_is_refused_by_the_memory_limit(tmp_path, capsys):
    (tmp_path / "big.pgm").write_bytes(b"P5\n200 200\n255\n" + bytes([254]) * 40_000)
    (tmp_path / "big.yaml").write_text(BASE_YAML.replace("field.pgm", "big.pgm"))
    # before: 180 s and 12.6 GB; now refused before planning, naming the limit, whenever the
    # plan needs the n^2 closure (an instruction; the plain covering walk takes the grid kernel,
    # linear in memory: test/test_session_large.py)
    assert_refused(cli(capsys, "plan", "--map", tmp_path / "big.yaml", "--start", "0,0",
                       "--instruction", "search quadrant II carefully"), "max_memory_mb")


def test_item5_limits_come_from_config_and_a_file_of_ours(tmp_path, field, capsys, monkeypatch):
    assert SizeLimits.load() == SizeLimits()  # config/limits.yaml holds the defaults
    (tmp_path / "limits.yaml").write_text("limits:\n  max_cells_per_side: 8\n")
    monkeypatch.setenv("SKYPILOT_LIMITS", str(tmp_path / "limits.yaml"))
    assert_refused(cli(capsys, "plan", "--map", field, "--start", "0,0"), "width must be an integer in [1, 8]")
    (tmp_path / "limits.yaml").write_text("limits:\n  max_cells: .nan\n")
    assert_refused(cli(capsys, "plan", "--map", field, "--start", "0,0"), "max_cells")


@pytest.mark.parametrize("header,pixels", [(b"P5\n100000 100000\n255\n", 16), (b"P5\n2000 1\n255\n", 2000)])
def test_item5_pgm_header_sizes_are_checked_before_pixels_are_read(tmp_path, header, pixels):
    (tmp_path / "f.pgm").write_bytes(header + b"\xfe" * pixels)
    (tmp_path / "f.yaml").write_text(BASE_YAML.replace("field.pgm", "f.pgm"))
    with pytest.raises(ValidationError, match="exceeds|width"):
        load_map(tmp_path / "f.yaml")


@pytest.mark.parametrize("resolution", ["1000.0", "1e-6"])
def test_item5_resolutions_outside_the_limits_are_refused(field, resolution):
    with pytest.raises(GridError, match="resolution"):
        load_map(write_yaml(field, "r.yaml", resolution=resolution))


# --- item 6: --c1 / --c2 ------------------------------------------------------------------------------
@pytest.mark.parametrize("flag,value", [("--c1", "nan"), ("--c2", "nan"), ("--c1", "inf"), ("--c2", "-inf"),
                                        ("--c2", "-1"), ("--c1", "0")])
def test_item6_nan_and_inf_weights_are_refused(capsys, flag, value):
    err = assert_refused(cli(capsys, "plan", "--map", SAMPLE, "--start", "0,0", "--planner", "grounded",
                             flag, value), flag)
    assert "NaN" not in err and "Infinity" not in err


# --- item 7: tracebacks ------------------------------------------------------------------------------
def test_item7_map_files_that_used_to_raise_tracebacks(field, capsys):
    d = field.parent
    (d / "empty.pgm").write_bytes(b"")
    (d / "text.pgm").write_text("hello, not an image\n")
    (d / "trunc.pgm").write_bytes(b"P5\n10")
    (d / "notes.txt").write_text("hello\n")
    (d / "sub").mkdir()
    cases = {
        "empty PGM": write_yaml(field, "a.yaml", image="empty.pgm"),
        "non-image PGM": write_yaml(field, "b.yaml", image="text.pgm"),
        "truncated PGM": write_yaml(field, "c.yaml", image="trunc.pgm"),
        "image is a text file": write_yaml(field, "d.yaml", image="notes.txt"),
        "image is a directory": write_yaml(field, "e.yaml", image="sub"),
        "image is a number": write_yaml(field, "f.yaml", image="3"),
        "image is a list": write_yaml(field, "g.yaml", image="[a, b]"),
        "origin is text": write_yaml(field, "h.yaml", origin="abc"),
        "origin too short": write_yaml(field, "i.yaml", origin="[1]"),
        "resolution is a list": write_yaml(field, "j.yaml", resolution="[2]"),
        "resolution is text": write_yaml(field, "k.yaml", resolution="two"),
        "negate is 2": write_yaml(field, "l.yaml", negate="2"),
    }
    (d / "broken.yaml").write_text("image: [field.pgm\nresolution: {\n")
    cases["broken YAML"] = d / "broken.yaml"
    (d / "binary.yaml").write_bytes(bytes(range(256)))
    cases["binary YAML"] = d / "binary.yaml"
    json_docs = {"list": [1, 2], "rows of numbers": {"rows": [1, 2]}, "rows a string": {"rows": "..#"},
                 "origin a dict": {"rows": ["..", ".."], "origin": {"x": 1}},
                 "resolution text": {"rows": ["..", ".."], "resolution": "fine"},
                 "ragged": {"rows": ["...", ".."]}, "bad char": {"rows": [".x", ".."]}}
    for i, (name, doc) in enumerate(json_docs.items()):
        (d / f"j{i}.json").write_text(json.dumps(doc))
        cases[f"JSON {name}"] = d / f"j{i}.json"
    (d / "deep.json").write_text("[" * 200_000 + "]" * 200_000)
    cases["deeply nested JSON"] = d / "deep.json"
    (d / "nan.json").write_text('{"rows": ["..", ".."], "origin": [NaN, 0]}')
    cases["NaN origin JSON"] = d / "nan.json"
    (d / "dir.json").mkdir()
    cases["map is a directory"] = d / "dir.json"
    for name, path in cases.items():
        rc, out, err = cli(capsys, "plan", "--map", path, "--start", "0,0")
        assert rc == 2 and len(err.strip().splitlines()) == 1 and "Traceback" not in err, (name, err[-1500:])


# --- item 9: smaller ---------------------------------------------------------------------------------
def test_item9_out_of_bounds_no_fly_cells_are_an_error(capsys):
    assert_refused(cli(capsys, "plan", "--map", SAMPLE, "--start", "0,0", "--no-fly", "3,4;12,3"), "(12, 3)", "outside")
    assert_refused(cli(capsys, "instruction", "parse", "cover the field", "--no-fly", "10,0"), "outside")


def test_item9_an_end_region_on_an_obstacle_is_refused(capsys):
    # (1, 1) is an obstacle of the sample field
    assert_refused(cli(capsys, "plan", "--map", SAMPLE, "--start", "0,0", "--instruction",
                       "cover the whole field and end at (1, 1)"), "end region")
    rc, out, _ = cli(capsys, "plan", "--map", SAMPLE, "--start", "0,0", "--instruction",
                     "cover the whole field and end at (0, 9)", "--json")
    assert rc == 0 and json.loads(out)["valid"]  # a free end cell is fine


def test_item9_plan_cells_refuse_booleans_and_infinity():
    with pytest.raises(ValidationError, match="integer"):
        check_cell("cell 0", [True, False])
    with pytest.raises(ValidationError, match="finite"):
        check_cell("cell 0", [float("inf"), 0])
    assert check_cell("cell 0", {"x": 3, "y": 4.0}) == (3, 4)


def _sqlite_bag(path: Path, n: int = 5) -> Path:
    store = skypilot_typestore()
    String = store.types["std_msgs/msg/String"]
    with BagWriter(path, storage="sqlite3") as w:
        for i in range(n):
            w.write("/t", "std_msgs/msg/String", i, String(data=f"m{i}"))
    return path


def _meta_with_files(bag: Path, files: list[str]) -> None:
    meta = bag / "metadata.yaml"
    text = meta.read_text()
    import yaml

    doc = yaml.safe_load(text)
    doc["rosbag2_bagfile_information"]["relative_file_paths"] = files
    meta.write_text(yaml.safe_dump(doc))


def test_item9_a_storage_file_listed_twice_is_refused(tmp_path, capsys):
    bag = _sqlite_bag(tmp_path / "bag")
    assert bag_topics(bag)["/t"] == ("std_msgs/msg/String", 5)
    name = next(bag.glob("*.db3")).name
    _meta_with_files(bag, [name, name])  # before: 10 messages counted and replayed
    with pytest.raises(BagError, match="listed twice"):
        bag_topics(bag)
    assert_refused(cli(capsys, "bag", "info", bag), "listed twice")


def test_item9_a_topic_id_that_points_nowhere_is_an_error(tmp_path, capsys):
    bag = _sqlite_bag(tmp_path / "bag")
    con = sqlite3.connect(next(bag.glob("*.db3")))
    con.execute("UPDATE messages SET topic_id = 42 WHERE id > 2")
    con.commit()
    con.close()
    with pytest.raises(BagError, match="points nowhere"):
        bag_topics(bag)  # before: {'/t': 2}, the other 3 silently gone
    with pytest.raises(BagError, match="points nowhere"):
        list(read_bag(bag))
    assert_refused(cli(capsys, "bag", "info", bag), "points nowhere")


@pytest.mark.parametrize("escape", ["../outside/x.db3", "/etc/hostname", "sub/../../outside/x.db3"])
def test_item9_a_storage_path_escaping_the_bag_is_refused(tmp_path, capsys, escape):
    outside = _sqlite_bag(tmp_path / "outside")
    (outside / "x.db3").write_bytes(next(outside.glob("outside*.db3")).read_bytes())
    bag = _sqlite_bag(tmp_path / "bag")
    _meta_with_files(bag, [escape])
    with pytest.raises(BagError, match="outside the bag folder"):
        list(read_bag(bag))
    assert_refused(cli(capsys, "bag", "info", bag), "outside the bag folder")


# --- the validation layer itself ------------------------------------------------------------------
def test_validation_names_the_setting_and_the_range():
    with pytest.raises(ValidationError, match=r"speed must be a finite number in \(0, 20\], got nan"):
        check_number("speed", float("nan"), 0, 20, lo_open=True)
    with pytest.raises(ValidationError, match="got True"):
        check_number("speed", True)
    with pytest.raises(ValidationError, match=r"retries must be an integer in \[0, 10\], got -1"):
        check_int("retries", -1, 0, 10)
    assert check_int("n", 3.0) == 3 and check_number("x", "2.5") == 2.5


# --- fuzz -------------------------------------------------------------------------------------------
BAD_NUMBERS = [".nan", ".inf", "-.inf", "-1", "1.5", "abc", "[1]", "null", "true", "{a: 1}", "1e400", "''"]
BAD_ORIGINS = ["[.nan, 0, 0]", "[0, .inf]", "abc", "[1]", "[1, 2, 3, 4]", "{x: 1}", "null", "[true, 0]",
               "[a, b]", "[1e308, 1e308, 0]", "[0, 0, 0.5]", "[0, 0, .nan]"]
BAD_RES = ["0", "-2", ".nan", ".inf", "1e-6", "1000", "x", "[]", "{}", "null", "true"]


def _junk_pgms(d: Path, rng: random.Random) -> list[str]:
    blobs = [b"", b"P5", b"P5\n", b"P5\n-1 3\n255\n", b"P5\n3 3\n0\n", b"P5\n3 3\n65535\n" + b"\0" * 18,
             b"P5\n99999 99999\n255\n", b"P2\n2 2\n255\n1 2 x 4\n", b"P5\n4 4\n255\n\0\0", b"P5\n# c\n", b"P2\n2 2\n",
             b"\x89PNG\r\n\x1a\n" + b"\0" * 40, b"GIF89a" + b"\0" * 20, b"BM" + b"\xff" * 30]
    blobs += [bytes(rng.randrange(256) for _ in range(rng.randrange(1, 200))) for _ in range(8)]
    blobs += [b"P5\n" + bytes(rng.randrange(256) for _ in range(rng.randrange(1, 60))) for _ in range(8)]
    names = []
    for i, blob in enumerate(blobs):
        (d / f"junk{i}.pgm").write_bytes(blob)
        names.append(f"junk{i}.pgm")
    return names


def _fuzz_maps(d: Path, rng: random.Random) -> list[Path]:
    """Map files each wrong in at least one way that must be refused."""
    (d / "field.pgm").write_bytes((SAMPLE.parent / "sample_field.pgm").read_bytes())
    (d / "adir").mkdir(exist_ok=True)
    (d / "text.txt").write_text("not an image\n")
    junk = _junk_pgms(d, rng)
    maps: list[Path] = []
    for i in range(150):
        changes: dict[str, str | None] = {}
        for _ in range(rng.randint(1, 3)):
            key = rng.choice(["occupied_thresh", "free_thresh", "origin", "resolution", "image", "negate", "drop"])
            if key in ("occupied_thresh", "free_thresh"):
                changes[key] = rng.choice(BAD_NUMBERS)
            elif key == "origin":
                changes[key] = rng.choice(BAD_ORIGINS)
            elif key == "resolution":
                changes[key] = rng.choice(BAD_RES)
            elif key == "negate":
                changes[key] = rng.choice(["2", "-1", "x", "0.5", "[0]"])
            elif key == "image":
                changes[key] = rng.choice(junk + ["adir", "text.txt", "missing.pgm", "3", "[a]", "null", "''", "/"])
            else:
                changes["image"] = None  # no image key at all
        text = edited_yaml(changes)
        if rng.random() < 0.1:  # byte-level damage on top
            raw = bytearray(text.encode())
            for _ in range(rng.randint(1, 5)):
                raw[rng.randrange(len(raw))] = rng.choice(b"[]{}:\x00\xff'\"&*!|>")
            (d / f"m{i}.yaml").write_bytes(bytes(raw))
        else:
            (d / f"m{i}.yaml").write_text(text)
        maps.append(d / f"m{i}.yaml")
    json_docs = [[], {}, {"rows": None}, {"rows": [["."]]}, {"rows": ["..", ".#"], "resolution": None},
                 {"rows": ["..", ".#"], "origin": [None, 0]}, {"rows": ["..", ".#"], "origin": "0,0"},
                 {"rows": ["..", ".#"], "resolution": [1]}, {"rows": ["..", ".#"], "resolution": -1},
                 {"rows": ["", ""]}, {"rows": ["#" * 5000]}, {"rows": [".."] * 3000}, "rows", 3.5, None,
                 {"rows": ["..", ".#"], "origin": [1, 2, 3, 4]}, {"rows": ["..", ".#"], "origin": [True, False]}]
    for j, doc in enumerate(json_docs):
        (d / f"j{j}.json").write_text(json.dumps(doc))
        maps.append(d / f"j{j}.json")
    for k, text in enumerate(["{" * 50_000, '{"rows": [' + "[" * 50_000, "\xff\xfe", '{"rows": ["..", ".."], "resolution": Infinity}',
                              '{"rows": ["..", ".."], "origin": [-Infinity, 0]}', "{\"rows\": [\"..\"]" ]):
        (d / f"raw{k}.json").write_text(text, errors="surrogateescape")
        maps.append(d / f"raw{k}.json")
    return maps


def test_fuzz_map_files(tmp_path, capsys):
    rng = random.Random(9)
    maps = _fuzz_maps(tmp_path, rng)
    assert len(maps) > 150
    for m in maps:
        result = cli(capsys, "plan", "--map", m, "--start", "0,0")
        rc, out, err = result
        assert rc == 2 and len(err.strip().splitlines()) == 1 and "Traceback" not in err, (m.name, m.read_bytes()[:300], err[-1500:])


def _bad_plan_args(rng: random.Random) -> list[str]:
    good = {"--start": "0,0"}
    bad = {
        "--start": ["", "a,b", "1", "1,2,3", "99,99", "-1,0", "1e400,0", "inf,0", "1,1", "0,10", "nan,nan"],
        "--c1": ["nan", "inf", "-inf", "-1", "0", "x", "1e999"],
        "--c2": ["nan", "inf", "-inf", "-1", "x", "1e7"],
        "--horizon": ["-1", "x", "1.5", "nan"],
        "--no-fly": ["99,99", "a", "1,2,3", "-1,-1", "10,0", "0,0;0,-1", "x,y"],
        "--visited": ["99,99", "1,1", "a,b", "0,-1"],
        "--planner": ["nope", "", "GROUNDED"],
        "--instruction": ["cover the whole field and end at (1, 1)", "never enter (0,0) and end at (0,0)",
                          "\x00\x00", "search quadrant V carefully", "cover row 42"],
    }
    n_bad = rng.randint(1, 3)
    keys = rng.sample(sorted(bad), n_bad)
    args = dict(good)
    for k in keys:
        args[k] = rng.choice(bad[k])
    if ("--c1" in args or "--c2" in args) and rng.random() < 0.8:
        args["--planner"] = "grounded"
    out = ["plan", "--map", str(SAMPLE)]
    for k, v in args.items():
        out += [k, v]  # argparse takes "--x=-1" and "--x -1" alike for negative numbers
    return out


def _bad_instruction_args(rng: random.Random) -> list[str]:
    bad = {"--width": ["0", "-1", "100000", "x", "1.5"], "--height": ["0", "-3", "999999", "nan"],
           "--focus-factor": ["0", "1", "99", "-2", "x"], "--no-fly": ["10,10", "a,b", "-1,0", "3,4,5"]}
    k = rng.choice(sorted(bad))
    return ["instruction", "parse", "cover the field", k, rng.choice(bad[k])]


def _bad_bench_args(rng: random.Random, out: Path) -> list[str]:
    bench = rng.choice(["table1", "instructions"])
    bad = {"--episodes": ["0", "-1", "x", "1e9", "100001"], "--seed": ["-1", "x", "1.5"],
           "--families": ["bogus", ",", "blocks,nope"], "--densities": ["thick", ",,", "sparse,x"]}
    if bench == "table1":
        bad.update({"--size": ["0x0", "1x1", "5000x5000", "axb", "10", "10x", "-5x5", "200x200"],
                    "--jobs": ["0", "-1", "9999", "x"], "--reference-time-limit": ["nan", "-1", "0", "inf", "x"],
                    "--config": [str(out / "missing.yaml"), str(out), str(out / "broken.yaml"), str(out / "list.yaml"),
                                 str(out / "neg.yaml")]})
    keys = rng.sample(sorted(bad), rng.randint(1, 2))
    args = ["bench", bench, "--out", str(out / "results"), "--no-progress"]
    for k in keys:
        args += [k, rng.choice(bad[k])]
    return args


def _bad_bag_args(rng: random.Random, d: Path) -> list[str]:
    if rng.random() < 0.5:
        return ["bag", "info", str(rng.choice(sorted(d.glob("bag_*"))))]
    bad = {"--speed": ["nan", "0", "-1", "inf", "100"], "--rate": ["nan", "0", "-5", "inf", "1e9"],
           "--cells": ["-1", "x"], "--start": ["a", "1,1", "99,0", "1,2,3"],
           "--map": [str(d / "bag_junk"), str(d / "missing.yaml")], "--storage": ["zip"]}
    k = rng.choice(sorted(bad))
    args = {"--map": str(SAMPLE), "--out": str(d / f"flight_{rng.randrange(10**9)}")}
    args[k] = rng.choice(bad[k])
    return ["bag", "flight", *[x for kv in args.items() for x in kv]]


def _junk_bags(d: Path, rng: random.Random) -> None:
    (d / "bag_file").write_text("not a folder")
    (d / "bag_empty").mkdir()
    texts = [": not yaml : [", "rosbag2_bagfile_information: 3", "rosbag2_bagfile_information:\n  relative_file_paths: abc\n",
             "rosbag2_bagfile_information:\n  relative_file_paths: [gone.db3]\n",
             "rosbag2_bagfile_information:\n  relative_file_paths: ['../x.db3']\n",
             "rosbag2_bagfile_information:\n  relative_file_paths: [junk.db3]\n",
             "rosbag2_bagfile_information:\n  relative_file_paths: [junk.mcap]\n",
             "rosbag2_bagfile_information:\n  relative_file_paths: [null, 3]\n", "[" * 10000, "\xff\xfe\x00"]
    for i, text in enumerate(texts):
        bag = d / f"bag_{i}"
        bag.mkdir()
        (bag / "metadata.yaml").write_text(text, errors="surrogateescape")
        (bag / "junk.db3").write_bytes(bytes(rng.randrange(256) for _ in range(300)))
        (bag / "junk.mcap").write_bytes(b"\x89MCAP0\r\n" + bytes(rng.randrange(256) for _ in range(300)))
    (d / "bag_junk").write_text("image: [")


def test_fuzz_cli_arguments(tmp_path, capsys):
    """A few hundred generated bad command lines: plan, instruction, bench and bag (info and
    flight) with bad flags, plus top-level junk. None may run a bench or write a bag."""
    # rclpy Tasks that earlier ROS tests in this process left with an exception print "The
    # following exception was never retrieved" when collected: the 10,000-deep YAML below
    # triggers a collection mid-capture. Collect them now, outside the CLI's stderr.
    gc.collect()
    capsys.readouterr()
    rng = random.Random(2026)
    _junk_bags(tmp_path, rng)
    (tmp_path / "broken.yaml").write_text("episodes: [")
    (tmp_path / "list.yaml").write_text("- 1\n- 2\n")
    (tmp_path / "neg.yaml").write_text("episodes: -4\n")
    cases: list[list[str]] = [[], ["nope"], ["--bogus"], ["plan"], ["plan", "--map"], ["bag"], ["bench"],
                              ["bench", "table1"], ["instruction", "parse"], ["plan", "--map", str(SAMPLE), "--start"]]
    makers = [lambda: _bad_plan_args(rng), lambda: _bad_instruction_args(rng),
              lambda: _bad_bench_args(rng, tmp_path), lambda: _bad_bag_args(rng, tmp_path)]
    for i in range(320):
        cases.append(makers[i % len(makers)]())
    for argv in cases:
        rc, out, err = cli(capsys, *argv)
        assert rc == 2 and len(err.strip().splitlines()) == 1 and "Traceback" not in err, (argv, out[-200:], err[-1500:])
    assert not (tmp_path / "results").exists(), "a bench ran"
    assert not list(tmp_path.glob("flight_*")), "a flight bag was written"


@pytest.mark.parametrize("argv", [
    ["plan", "--map", "{tmp}/deep.json", "--start", "0,0"],
    ["plan", "--map", str(SAMPLE), "--start", "0,0", "--planner", "grounded", "--c1", "nan"],
    ["nope"],
])
def test_real_subprocesses_print_one_line_and_exit_2(tmp_path, argv):
    (tmp_path / "deep.json").write_text("[" * 100_000)
    argv = [a.replace("{tmp}", str(tmp_path)) for a in argv]
    proc = subprocess.run([sys.executable, "-m", "skypilot.cli", *argv], capture_output=True, text=True, timeout=60)
    assert proc.returncode == 2 and len(proc.stderr.strip().splitlines()) == 1, proc.stderr
    assert "Traceback" not in proc.stderr and proc.stdout == ""


def test_scans_over_the_beam_limit_are_refused():
    import numpy as np
    from skypilot.localization.scan import MAX_BEAMS, Scan, ScanError

    with pytest.raises(ScanError, match="over the limit"):
        Scan(ranges=np.ones(MAX_BEAMS + 1), angle_min=0.0, angle_increment=1e-5)


def test_distance_field_refuses_rasters_over_the_memory_limit():
    import numpy as np
    from skypilot.grid import GridMap
    from skypilot.localization import SignedDistanceField

    grid = GridMap(np.eye(10, dtype=bool), resolution=100.0)  # 10 x 10 cells of 100 m at 0.1 m pixels: 10^8 pixels
    with pytest.raises(ValidationError, match="max_memory_mb"):
        SignedDistanceField.from_grid(grid)
    assert SignedDistanceField.from_grid(GridMap(np.eye(10, dtype=bool), resolution=2.0)).values.size > 0
