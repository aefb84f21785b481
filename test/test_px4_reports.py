"""PX4 explains itself (issue 21 item 4): STATUSTEXT chunks joined, EVENTs decoded to their id,
name and arguments, and the reasons reach command outcomes and the bridge's log."""

from __future__ import annotations

import logging
import struct

import pytest
from pymavlink.dialects.v20 import common as mavlink2

from skypilot.mavlink import events_wire, px4
from skypilot.mavlink import px4_events as ev
from skypilot.mavlink.autopilot_reports import AutopilotReports, explain
from skypilot.mavlink.commands import CommandClient
from skypilot.mavlink.statustext import TextAssembler

from test_mavlink_support import BOOTED, RANGE_HEIGHT, start_bridge, start_link, start_sim, wait_until

_tx = mavlink2.MAVLink(None, 1, 1)
_rx = mavlink2.MAVLink(None, 2, 2)


def _wire(msg):
    """Through real frames: what the link would deliver."""
    out = _rx.parse_buffer(msg.pack(_tx))
    assert out and len(out) == 1
    return out[0]


def _chunk(text: bytes, text_id: int, seq: int, severity: int = 2):
    return _wire(_tx.statustext_encode(severity, text, text_id, seq))


# --- STATUSTEXT chunks ------------------------------------------------------------------------

def test_px4s_arming_refusal_in_two_chunks_is_one_sentence():
    # what PX4 sent (seen on real PX4 by MAVSDK users): 50 characters, then "t" and its tab
    text = b"Arming denied: Resolve system health failures first\t"
    asm = TextAssembler()
    assert asm.add(_chunk(text[:50], 7, 0), now=0.0) == []
    out = asm.add(_chunk(text[50:], 7, 1), now=0.0)
    assert [t.text for t in out] == ["Arming denied: Resolve system health failures first"]


def test_a_first_text_with_id_0_and_a_single_chunk_is_not_delayed():
    asm = TextAssembler()
    assert [t.text for t in asm.add(_chunk(b"Takeoff detected", 0, 0, 6), now=0.0)] == ["Takeoff detected"]


def test_a_text_of_exactly_50_characters_comes_out_after_the_flush_time():
    asm = TextAssembler(flush_after_s=0.5)
    text = b"x" * 50
    assert asm.add(_chunk(text, 3, 0), now=10.0) == []
    assert asm.flush(now=10.2) == []
    assert [t.text for t in asm.flush(now=10.6)] == ["x" * 50]


def test_a_lost_middle_chunk_is_marked_and_a_new_id_closes_the_old_text():
    asm = TextAssembler()
    assert asm.add(_chunk(b"a" * 50, 4, 0), now=0.0) == []
    assert [t.text for t in asm.add(_chunk(b"tail", 4, 2), now=0.0)] == ["a" * 50 + "tail [...]"]
    assert asm.add(_chunk(b"b" * 50, 5, 0), now=0.0) == []
    out = asm.add(_chunk(b"next", 6, 0), now=0.0)  # text 5 never finished
    assert [t.text for t in out] == ["b" * 50, "next"]


# --- EVENT ------------------------------------------------------------------------------------

@pytest.mark.parametrize("name, measured", [
    ("commander_arm_denied_resolve_failures", 133277), ("check_rc_dl_no_dllink", 6801787),
    ("check_modes_offboard_signal", 3087815), ("commander_arming_check_summary", 11047904),
    ("check_estimator_heading_not_stable", 16642797), ("check_modes_mission", 377561)])
def test_event_ids_are_px4s_hash_of_the_name(name, measured):
    assert ev.event_id(name) == (1 << 24) | measured


def test_events_messages_decode_through_pymavlink_with_the_specs_crc_extra():
    assert events_wire.EventMessage.crc_extra == 160  # MAVLINK_MSG_ID_EVENT_CRC
    args = ev.encode_arguments("commander_failsafe_enter", 0x04030000, 6, 2)
    msg = _wire(events_wire.EventMessage(0, 0, ev.event_id("commander_failsafe_enter"), 1000, 42,
                                         ev.log_levels(2, 4), args))
    event = ev.decode_event_message(msg)
    assert event.name == "commander_failsafe_enter" and event.sequence == 42
    assert event.values == (0x04030000, 6, 2) and event.level_name == "critical"
    assert event.text() == "GCS connection loss: switching to RTL"


def test_unknown_events_still_give_their_id_level_and_arguments():
    event = ev.decode_event(0x07123456, 1, ev.log_levels(4), bytes([1, 2]) + bytes(38))
    assert event.text() == "event 7:0x123456 (warning) args 0102"


def test_check_events_carry_modes_and_health_component():
    raw = struct.pack("<IB", 1 << 14, 12) + bytes(35)
    event = ev.decode_event(ev.event_id("check_rc_dl_no_dllink"), 9, ev.log_levels(3), raw)
    assert event.values == (1 << 14, 12) and event.text() == "No connection to the ground control station"


def test_reports_skip_protocol_events_and_repeats():
    rep = AutopilotReports()
    summary = _wire(events_wire.EventMessage(0, 0, ev.event_id("commander_arming_check_summary"), 0, 1,
                                             ev.log_levels(ev.LOG_PROTOCOL), bytes(40)))
    denied = _wire(events_wire.EventMessage(0, 0, ev.event_id("commander_arm_denied_resolve_failures"),
                                            0, 2, ev.log_levels(2, 6), bytes(40)))
    assert rep.feed(summary) == []
    first = rep.feed(denied)
    assert [r.text for r in first] == ["Arming denied: Resolve system health failures first"]
    assert rep.feed(denied) == []  # re-sent on request: reported once
    assert explain(first + first) == ("Arming denied: Resolve system health failures first",)


# --- end to end against the simulated PX4 -----------------------------------------------------

def test_refused_arm_carries_px4s_reason_from_events_alone_without_a_gcs_identity():
    sim = start_sim(params={"NAV_DLL_ACT": 2}, **BOOTED)
    link = start_link(sim, gcs_heartbeat=False)  # no texts for us: events only
    try:
        res = CommandClient(link).arm()
        assert res.result == px4.MAV_RESULT_TEMPORARILY_REJECTED
        # the check report came at boot, before we listened: asked for again (REQUEST_EVENT)
        assert "No connection to the ground control station (AUTO.LOITER)" in res.status_text
        assert "Arming denied: Resolve system health failures first" in res.status_text
    finally:
        link.close()
        sim.stop()


def test_the_bridge_logs_px4s_reasons_joined_and_keeps_the_last(caplog):
    sim = start_sim(estimator_startup_s=3600.0, params=RANGE_HEIGHT)
    bridge = start_bridge(sim, "offboard", param_check="off", link={"gcs_heartbeat": True})  # texts too
    try:
        with caplog.at_level(logging.INFO, logger="skypilot.mavlink.bridge"):
            res = bridge.commands.arm()
            assert not res.ok
            # PX4's refusal says only "Resolve system health failures first"; the reasons
            # come from its arming check report, as on real PX4
            assert "No valid local position estimate (AUTO.LOITER)" in res.status_text
        lines = [r.getMessage() for r in caplog.records if r.name == "skypilot.mavlink.bridge"]
        assert "PX4: Arming denied: Resolve system health failures first" in lines
        assert any(line.startswith("PX4 checks: arming checks failing: No valid attitude estimate")
                   for line in lines), lines
        assert not any(line.endswith("firs") for line in lines)  # never a bare chunk
    finally:
        bridge.close()
        sim.stop()


# --- the parameter advice for a companion-only set-up ----------------------------------------

def test_param_advice_never_pushes_nav_dll_act_that_blocks_arming_without_a_gcs():
    from skypilot.mavlink.params import check_safety_params
    base = {"COM_OF_LOSS_T": 1.0, "COM_OBL_RC_ACT": 0, "GF_ACTION": 2}
    # PX4's default (0) is right for a companion alone: no advice to raise it
    assert check_safety_params({**base, "NAV_DLL_ACT": 0}, gcs_heartbeat=False) == []
    assert check_safety_params({**base, "NAV_DLL_ACT": 0}) == []
    # > 0 without a GCS heartbeat on the link: PX4 will refuse to arm, and the advice says so
    (problem,) = check_safety_params({**base, "NAV_DLL_ACT": 2}, gcs_heartbeat=False)
    assert "refuse to arm" in problem and "NAV_DLL_ACT 0" in problem
    # > 0 with the link heartbeating as a GCS: PX4 takes the companion for its ground station,
    # so a lost real GCS triggers nothing: reported as a safety problem, not silently accepted
    (problem,) = check_safety_params({**base, "NAV_DLL_ACT": 2}, gcs_heartbeat=True)
    assert problem.startswith("SAFETY:") and "watches the companion, not the GCS" in problem
    assert check_safety_params({**base, "NAV_DLL_ACT": 0}, gcs_heartbeat=True) == []


def test_the_bridge_is_no_gcs_by_default_and_warns_when_its_gcs_heartbeat_meets_nav_dll_act(caplog):
    """Safety: by default PX4 never takes the bridge for its ground station; asked to heartbeat
    as one, with NAV_DLL_ACT > 0, the parameter check says PX4's GCS-loss failsafe is blind."""
    sim = start_sim(params={"NAV_DLL_ACT": 2}, **BOOTED)
    try:
        for gcs in (False, True):
            # the defaults (param_check warn), then with the GCS heartbeat asked for
            bridge = start_bridge(sim, "offboard", link={"gcs_heartbeat": True} if gcs else None)
            try:
                assert wait_until(lambda: bridge.params_checked, 5.0)
                warnings = bridge.status().param_warnings
                assert bool(sim.gcs_addresses()) is gcs
                safety = [w for w in warnings if w.startswith("SAFETY:")]
                if gcs:
                    assert len(safety) == 1 and "watches the companion, not the GCS" in safety[0]
                    assert f"PX4 parameter check: {safety[0]}" in caplog.text
                else:
                    assert not safety and any("refuse to arm" in w for w in warnings), warnings
            finally:
                bridge.close()
    finally:
        sim.stop()


def test_with_the_advised_settings_the_sim_arms_without_a_gcs():
    """The advice is tried on the simulated PX4: NAV_DLL_ACT 0 and no GCS identity arms."""
    sim = start_sim(params={"NAV_DLL_ACT": 0}, **BOOTED)
    link = start_link(sim, gcs_heartbeat=False)
    try:
        assert CommandClient(link).arm().ok
    finally:
        link.close()
        sim.stop()
