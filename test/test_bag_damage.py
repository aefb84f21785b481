"""Damaged bags (issue 23 items 7, 8, 14): read as far as they go with a note saying what was
lost, recovered into a new bag, or refused in one line naming the file, never a Python error;
nothing the user gave is changed."""

from __future__ import annotations

import multiprocessing
import random
import shutil
import sqlite3
from pathlib import Path

import pytest

from skypilot.bags import BagError, BagWriter, bag_damage, bag_topics, read_bag, read_layout, recover_bag, slice_bag
from skypilot.cli import main

GOLDEN = Path(__file__).resolve().parent / "bags" / "demo_mission"
INTERNALS = ("NoneType", "subscriptable", "object has no attribute", "invalid literal", "Traceback", "unpack",
             "codec can't", "list indices")


def _snapshot(folder: Path) -> dict[str, bytes]:
    return {p.name: p.read_bytes() for p in sorted(folder.iterdir())}


def _refused(capsys, argv: list[str], *needles: str) -> str:
    assert main(argv) == 2, argv
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and not any(s in err for s in INTERNALS), err
    assert all(n in err for n in needles), err
    return err


@pytest.fixture
def golden(tmp_path) -> Path:
    dst = tmp_path / "golden"
    shutil.copytree(GOLDEN, dst)
    return dst


@pytest.mark.parametrize("cut", ["half", "last_200_bytes"])
def test_a_truncated_mcap_is_read_up_to_its_last_whole_record_with_a_warning(golden, capsys, cut):
    (storage,) = golden.glob("*.mcap")
    total = len(list(read_bag(golden)))  # the shipped bag whole (922 messages since 2ea0f72)
    data = storage.read_bytes()
    storage.write_bytes(data[: len(data) // 2] if cut == "half" else data[:-200])
    before = _snapshot(golden)
    got = list(read_bag(golden))
    (note,) = bag_damage(golden)
    assert "truncated MCAP (no footer)" in note
    if cut == "last_200_bytes":  # only the index at the end is gone: every message is there
        assert len(got) == total and f"all {total} messages read" in note and "summary" in note
    else:
        assert f"of {len(data) // 2} bytes" in note
        assert total // 4 < len(got) < total and "lost" in note
    assert [m.timestamp_ns for m in got] == sorted(m.timestamp_ns for m in got)
    assert main(["bag", "info", str(golden)]) == 0
    out = capsys.readouterr().out
    assert f"{len(got)} messages" in out and "warning: damaged: demo_mission.mcap: truncated MCAP" in out, out
    assert _snapshot(golden) == before  # read, never repaired in place


def test_bad_metadata_and_bit_flips_are_one_line_naming_the_file(tmp_path, capsys):
    meta_cases = {"empty": "", "list": "- 1\n- 2\n", "scalar_info": "rosbag2_bagfile_information: 3\n",
                  "text_times": ("rosbag2_bagfile_information:\n  relative_file_paths: [b.mcap]\n"
                                 "  starting_time: {nanoseconds_since_epoch: 'yesterday'}\n")}
    for name, text in meta_cases.items():
        bag = tmp_path / name
        shutil.copytree(GOLDEN, bag)
        (bag / "demo_mission.mcap").rename(bag / "b.mcap")
        (bag / "metadata.yaml").write_text(text)
        _refused(capsys, ["bag", "info", str(bag)], str(bag / "metadata.yaml"))
    # text timestamps inside a sqlite3 file
    bag = tmp_path / "sqlite_text"
    with BagWriter(bag, "sqlite3") as w:
        for i in range(3):
            w.write("/t", "std_msgs/msg/String", i, b"\x00\x01\x00\x00\x02\x00\x00\x00a\x00")
    con = sqlite3.connect(next(bag.glob("*.db3")))
    con.execute("UPDATE messages SET timestamp = 'noon' WHERE id = 2")
    con.commit()
    con.close()
    _refused(capsys, ["bag", "info", str(bag)], "sqlite_text.db3", "timestamp")
    # bit flips in an MCAP (its start, anywhere, its summary at the end): read (the flip may land in
    # message bytes, or in the index, which the data section stands in for) or one clear line naming
    # the file (before: "cannot read BAG: Truncated record at offset 31: expected 1995364 bytes",
    # an offset inside a buffer, for 25 of 120 flips in the summary)
    rng = random.Random(7)
    small = tmp_path / "small"
    slice_bag(GOLDEN, small, end_s=2.0)  # the golden bag's first 2 s (its kinds of record, fewer of them)
    data = (small / "small.mcap").read_bytes()
    for i in range(30):
        bag = tmp_path / f"flip{i}"
        shutil.copytree(small, bag)
        flipped = bytearray(data)
        pos = (rng.randrange(400), rng.randrange(len(data)), len(data) - 1 - rng.randrange(min(len(data), 6_000)))[i % 3]
        flipped[pos] ^= 1 << rng.randrange(8)
        (bag / "small.mcap").write_bytes(bytes(flipped))
        rc = main(["bag", "info", str(bag)])
        captured = capsys.readouterr()
        assert rc in (0, 2), (pos, captured)
        if rc == 2:
            err = captured.err.strip()
            assert len(err.splitlines()) == 1 and "small.mcap" in err, (pos, err)
            assert not any(s in err for s in INTERNALS), (pos, err)


def test_a_sqlite3_bag_without_metadata_is_named_and_recovered_in_place(tmp_path, capsys):
    # what `ros2 bag record` leaves when killed: the db3, no metadata.yaml
    bag = tmp_path / "killed"
    with BagWriter(bag, "sqlite3") as w:
        for i in range(5):
            w.write("/t", "std_msgs/msg/String", 1_000 + i, b"\x00\x01\x00\x00\x02\x00\x00\x00a\x00")
    (bag / "metadata.yaml").unlink()
    db = _snapshot(bag)
    _refused(capsys, ["bag", "info", str(bag)], "no metadata.yaml", "killed.db3", "skypilot bag recover")
    assert main(["bag", "recover", str(bag), "--in-place"]) == 0
    assert "5 messages on 1 topics" in capsys.readouterr().out
    assert bag_topics(bag) == {"/t": ("std_msgs/msg/String", 5)}
    assert {k: v for k, v in _snapshot(bag).items() if k != "metadata.yaml"} == db  # the db3 untouched
    with pytest.raises(BagError, match="nothing to repair in place"):
        recover_bag(bag, in_place=True)


def _killed_mid_transaction(db_dir: str) -> None:
    """A writer that committed 10 rows, then died inside a transaction big enough to spill."""
    bag = Path(db_dir) / "bag"
    w = BagWriter(bag, "sqlite3", flush_every_s=1e9, flush_every_messages=10**9)
    w.__enter__()
    for i in range(10):
        w.write("/t", "std_msgs/msg/String", i, b"\x00\x01\x00\x00\x02\x00\x00\x00a\x00")
    w.flush()
    w._writer.storage.conn.execute("PRAGMA cache_size = 2")
    for i in range(3000):
        w.write("/t", "std_msgs/msg/String", 100 + i, b"\x00\x01\x00\x00\x02\x00\x00\x00a\x00" + b"x" * 200)
    import os

    os._exit(0)  # no commit, no close: what SIGKILL leaves


def test_a_sqlite3_write_interrupted_mid_transaction_reads_as_of_its_last_commit(tmp_path):
    proc = multiprocessing.get_context("fork").Process(target=_killed_mid_transaction, args=(str(tmp_path),))
    proc.start()
    proc.join(60)
    bag = tmp_path / "bag"
    assert (bag / "bag.db3-journal").stat().st_size > 0 and read_layout(bag).in_progress
    before = _snapshot(bag)
    assert bag_topics(bag) == {"/t": ("std_msgs/msg/String", 10)}
    assert [m.timestamp_ns for m in read_bag(bag)] == list(range(10))
    notes = bag_damage(bag)
    assert any("did not close" in n for n in notes) and any("as of its last commit" in n for n in notes), notes
    assert _snapshot(bag) == before  # rolled back in a copy, never in the bag
    done = recover_bag(bag)
    assert done.messages == 10 and bag_topics(done.out)["/t"][1] == 10 and not read_layout(done.out).in_progress
    assert _snapshot(bag) == before
    # asked to, it repairs the bag itself: the journal rolled back, metadata.yaml rebuilt
    recover_bag(bag, in_place=True)
    assert not (bag / "bag.db3-journal").exists() and not read_layout(bag).in_progress
    assert bag_damage(bag) == [] and bag_topics(bag)["/t"][1] == 10


def test_recover_in_place_rewrites_a_truncated_mcap_whole_only_when_asked(golden, capsys):
    (storage,) = golden.glob("*.mcap")
    data = storage.read_bytes()
    storage.write_bytes(data[: len(data) // 2])
    kept = len(list(read_bag(golden)))
    assert main(["bag", "recover", str(golden), "--out", str(golden.parent / "copy")]) == 0
    out = capsys.readouterr().out
    assert "lost: demo_mission.mcap: truncated MCAP" in out and f"{kept} messages" in out, out
    assert storage.read_bytes() == data[: len(data) // 2]  # the copy is beside it; the bag unchanged
    assert bag_damage(golden.parent / "copy") == []
    assert main(["bag", "recover", str(golden), "--in-place"]) == 0
    capsys.readouterr()
    assert bag_damage(golden) == [] and storage.read_bytes().endswith(b"\x89MCAP0\r\n")
    assert len(list(read_bag(golden))) == kept and sorted(p.name for p in golden.iterdir()) == [
        "demo_mission.mcap", "metadata.yaml"]


@pytest.mark.parametrize("name", ["mcap_talker", "mcap_cdr_test"])
def test_real_rosbag2_mcap_files_scan_as_rosbags_reads_them_and_read_when_cut(name, real_data, tmp_path):
    from skypilot.bags.mcap_scan import scan_mcap

    src = real_data / "rosbag2" / name
    if not src.is_dir():
        pytest.skip(f"{src} not present")
    (file,) = src.glob("*.mcap")
    whole = [(m.topic, m.timestamp_ns, m.raw) for m in read_bag(src)]
    scan = scan_mcap(file)
    assert scan.complete and scan.ends_whole
    scanned = sorted(((scan.topic_of(m.channel_id) or ("", ""))[0], m.log_time, m.data) for m in scan.messages)
    assert scanned == sorted(whole)
    data = file.read_bytes()
    for cut in (200, len(data) // 2):
        bag = tmp_path / f"{name}_{cut}"
        shutil.copytree(src, bag)
        (bag / file.name).write_bytes(data[:-cut])
        got = [(m.topic, m.timestamp_ns, m.raw) for m in read_bag(bag)]
        (note,) = bag_damage(bag)
        assert "truncated MCAP" in note and got and got == whole[: len(got)], (cut, note)


@pytest.mark.parametrize("storage", ["mcap", "sqlite3"])
def test_a_bag_whose_writer_died_before_its_first_flush_reads_as_what_it_is(tmp_path, capsys, storage):
    # before: a 0-byte MCAP (or an uncommitted db3) and no metadata.yaml: "not a rosbag2 bag"
    bag = tmp_path / "bag"
    w = BagWriter(bag, storage, flush_every_s=1e9, flush_every_messages=10**9)
    w.__enter__()  # opened, never flushed nor closed (the process is the test's: the bytes stay as written)
    try:
        w.write("/t", "std_msgs/msg/String", 5, b"\x00\x01\x00\x00\x02\x00\x00\x00a\x00")  # pending, not flushed
        assert read_layout(bag).in_progress and bag_topics(bag) in ({}, {"/t": ("std_msgs/msg/String", 0)})
        assert main(["bag", "info", str(bag)]) == 0
        assert "0 messages" in capsys.readouterr().out
        w.flush()
        assert bag_topics(bag) == {"/t": ("std_msgs/msg/String", 1)}
    finally:
        w.close()
    assert not read_layout(bag).in_progress and bag_damage(bag) == []
