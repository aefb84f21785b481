"""Mission protocol against the simulated PX4 over real UDP on loopback."""

import math
import threading
import time

import pytest

from skypilot.mavlink import px4
from skypilot.mavlink.mission import (MissionClient, MissionItem, MissionProgress,
                                      MissionTimeouts, missions_equal, waypoint_mission)
from skypilot.sim.faults import FaultConfig

from test_mavlink_support import start_link, start_sim

HOME = (47.397742, 8.545594)


def hundred_items() -> list[MissionItem]:
    pts = [(HOME[0] + 1e-6 * i, HOME[1] + 2e-6 * (i % 10)) for i in range(100)]
    return waypoint_mission(pts, altitude_m=0.8, acceptance_radius_m=0.3, hold_s=0.5)


@pytest.fixture
def sim():
    s = start_sim()
    yield s
    s.stop()


def test_100_items_upload_and_read_back_identical(sim):
    link = start_link(sim)
    try:
        client = MissionClient(link)
        items = hundred_items()
        up = client.upload(items)
        down, got = client.download()
        assert up.ok, up.message
        assert down.ok, down.message
        assert missions_equal(got, items)
        assert missions_equal(sim.snapshot()["mission"], items)
        # the wire format is what PX4 accepts: GLOBAL_RELATIVE_ALT_INT waypoints, radius < half a cell
        assert {it.frame for it in got} == {px4.MAV_FRAME_GLOBAL_RELATIVE_ALT_INT}
        assert all(it.command == 16 and it.param2 == pytest.approx(0.3) and math.isnan(it.param4)
                   for it in got)
    finally:
        link.close()


def test_upload_completes_with_20_percent_loss_each_way():
    # loopback-tuned timers (the protocol's 250 ms item timeout as 100 ms on both sides)
    sim = start_sim(FaultConfig(drop_in=0.2, drop_out=0.2, seed=7), mission_rerequest_s=0.1)
    link = start_link(sim, timeout_s=10.0)
    try:
        client = MissionClient(link, MissionTimeouts(initial_s=0.5, item_s=0.1, retries=8))
        items = hundred_items()
        up = client.upload(items)
        assert up.ok, up.message
        assert up.resends > 0  # losses really happened and were recovered
        assert sim.transport.counters.dropped_in > 10 and sim.transport.counters.dropped_out > 10
        assert missions_equal(sim.snapshot()["mission"], items)
    finally:
        link.close()
        sim.stop()


@pytest.mark.slow
def test_upload_with_20_percent_loss_at_px4_default_timers():
    sim = start_sim(FaultConfig(drop_in=0.2, drop_out=0.2, seed=3))
    link = start_link(sim, timeout_s=10.0)
    try:
        client = MissionClient(link)
        up = client.upload(hundred_items())
        assert up.ok, up.message
        down, got = client.download()
        assert down.ok and missions_equal(got, hundred_items()), down.message
        print(f"lossy at PX4 default timers: upload {up.elapsed_s:.1f} s ({up.resends} resends), "
              f"download {down.elapsed_s:.1f} s")
    finally:
        link.close()
        sim.stop()


def test_duplicates_and_reordering_do_not_corrupt_the_mission():
    sim = start_sim(FaultConfig(duplicate=0.3, reorder=0.3, seed=11))
    link = start_link(sim)
    try:
        client = MissionClient(link)
        items = hundred_items()
        assert client.upload(items).ok
        down, got = client.download()
        assert down.ok and missions_equal(got, items)
        assert sim.transport.counters.duplicated > 0 and sim.transport.counters.reordered > 0
    finally:
        link.close()
        sim.stop()


def test_concurrent_second_upload_refused_locally(sim):
    link = start_link(sim)
    try:
        client = MissionClient(link)
        results = {}
        t = threading.Thread(target=lambda: results.setdefault("first", client.upload(hundred_items())))
        sim.faults.delay_s = 0.005  # slow the first transfer enough to overlap
        t.start()
        # the first upload has started: the vehicle heard its MISSION_COUNT
        assert wait_for(lambda: sim.received["MISSION_COUNT"] >= 1, 5.0)
        second = client.upload(hundred_items()[:3])
        t.join(timeout=10)
        assert not second.ok and "in progress" in second.message
        assert results["first"].ok
        assert len(sim.snapshot()["mission"]) == 100
    finally:
        link.close()


def test_concurrent_upload_from_another_partner_refused_by_vehicle(sim):
    # a companion and a GCS (255/190) upload at once: PX4 serves one, tells the other ERROR
    companion = start_link(sim)
    gcs = start_link(sim, sysid=255, compid=190)
    try:
        sim.faults.delay_s = 0.005
        first = {}
        t = threading.Thread(target=lambda: first.setdefault(
            "r", MissionClient(companion).upload(hundred_items())))
        t.start()
        assert wait_for(lambda: sim._upload is not None, 2.0)
        second = MissionClient(gcs).upload(hundred_items()[:5])
        t.join(timeout=10)
        assert not second.ok and second.code == px4.MAV_MISSION_ERROR, second
        assert "MAV_MISSION_ERROR" in second.message
        assert first["r"].ok, first["r"].message  # the first transfer was not disturbed
        assert missions_equal(sim.snapshot()["mission"], hundred_items())
    finally:
        companion.close()
        gcs.close()


def wait_for(pred, timeout_s):
    deadline = time.monotonic() + timeout_s
    while time.monotonic() < deadline:
        if pred():
            return True
        time.sleep(0.002)
    return False


def test_local_ned_item_rejected_unsupported_frame_and_old_mission_kept(sim):
    link = start_link(sim)
    try:
        client = MissionClient(link)
        good = hundred_items()[:4]
        assert client.upload(good).ok
        bad = list(hundred_items()[:4])
        bad[2] = MissionItem(seq=2, command=16, frame=px4.MAV_FRAME_LOCAL_NED, x=1, y=2, z=-0.8)
        res = client.upload(bad)
        assert not res.ok and res.code == px4.MAV_MISSION_UNSUPPORTED_FRAME
        assert "UNSUPPORTED_FRAME" in res.message
        assert missions_equal(sim.snapshot()["mission"], good)  # atomic: old mission intact
    finally:
        link.close()


def test_injected_nack_is_reported_with_its_code(sim):
    link = start_link(sim)
    try:
        sim.faults.mission_nack = px4.MAV_MISSION_NO_SPACE
        res = MissionClient(link).upload(hundred_items()[:3])
        assert not res.ok and res.code == px4.MAV_MISSION_NO_SPACE and res.code_name == "MAV_MISSION_NO_SPACE"
    finally:
        link.close()


def test_legacy_mission_request_is_answered_with_item_int():
    sim = start_sim(legacy_mission_request=True)
    link = start_link(sim)
    try:
        items = hundred_items()[:10]
        assert MissionClient(link).upload(items).ok
        assert missions_equal(sim.snapshot()["mission"], items)
        assert sim.received["MISSION_ITEM_INT"] >= 10 and sim.received["MISSION_ITEM"] == 0
    finally:
        link.close()
        sim.stop()


def test_timeout_when_vehicle_silent_reports_what_it_waited_for(sim):
    link = start_link(sim)
    try:
        sim.faults.link_cut = True
        res = MissionClient(link, MissionTimeouts(initial_s=0.1, item_s=0.05, retries=2)).upload(
            hundred_items()[:3])
        assert not res.ok and "first request" in res.message and res.resends == 2
    finally:
        link.close()


def test_clear_and_empty_count(sim):
    link = start_link(sim)
    try:
        client = MissionClient(link)
        assert client.upload(hundred_items()[:5]).ok
        assert client.clear().ok
        assert sim.snapshot()["mission"] == []
        assert client.upload(hundred_items()[:2]).ok
        assert client.upload([]).ok  # count 0 clears too
        assert sim.snapshot()["mission"] == []
    finally:
        link.close()


def test_set_current_accepted_and_out_of_range_denied(sim):
    link = start_link(sim, gcs_heartbeat=True)  # the refusal's reason is a text: GCS only
    try:
        client = MissionClient(link)
        assert client.upload(hundred_items()[:5]).ok
        assert client.set_current(3).ok
        assert sim.snapshot()["mission_current"] == 3
        bad = client.set_current(9)
        assert bad.result == px4.MAV_RESULT_DENIED and any("invalid" in t for t in bad.status_text)
    finally:
        link.close()


class _Msg:
    def __init__(self, mtype, **kw):
        self._t = mtype
        self.__dict__.update(kw)

    def get_type(self):
        return self._t


def test_progress_dedupes_repeated_item_reached():
    p = MissionProgress()
    p.reset(total=4, first_waypoint_seq=1)
    assert p.on_message(_Msg("MISSION_ITEM_REACHED", seq=1))
    assert not p.on_message(_Msg("MISSION_ITEM_REACHED", seq=1))  # PX4 repeats it
    assert p.on_message(_Msg("MISSION_CURRENT", seq=2, total=4))
    assert not p.on_message(_Msg("MISSION_CURRENT", seq=2, total=4))
    assert p.cells_reached == 1 and not p.done
    p.on_message(_Msg("MISSION_ITEM_REACHED", seq=3))
    assert p.done and p.cells_reached == 2
