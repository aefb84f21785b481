"""The simulated PX4's offboard signal, as PX4 9ececfd judges it (commander offboardCheck.cpp):
a setpoint heard less than COM_OF_LOSS_T ago, stamped when it arrived (PX4's MAVLink receiver
thread), whatever the simulator's own loop was doing. On a loaded machine the bridge and the
simulator share one interpreter: both stall together, and the old rule (a setpoint in the last
0.5 s and a second of unbroken stream) refused the take-off after every stall (issue 21)."""

from __future__ import annotations

import time

from test_mavlink_support import ready_sim, start_link, wait_until

from skypilot.mavlink import px4
from skypilot.mavlink.commands import CommandClient
from skypilot.mavlink.offboard import OffboardConfig, OffboardStreamer


def _setpoint(link, ned=(0.0, 0.0, -1.0)) -> None:
    """One SET_POSITION_TARGET_LOCAL_NED (position + yaw), as the bridge's stream sends it."""
    link.send(link.mav.set_position_target_local_ned_encode(
        0, link.target_system, link.target_component, px4.MAV_FRAME_LOCAL_NED,
        px4.TYPE_MASK_POSITION_YAW, *ned, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0))


def test_offboard_needs_a_setpoint_heard_within_com_of_loss_t_not_a_second_of_stream():
    sim = ready_sim()
    link = start_link(sim)
    try:
        cmd = CommandClient(link)
        streamer = OffboardStreamer(link)
        streamer.start((0.0, 0.0, -1.0))
        assert wait_until(lambda: sim.setpoints_received >= 30, 10.0)
        streamer.stop()
        # the companion stalls for longer than COM_OF_LOSS_T (1 s): no offboard signal
        assert wait_until(lambda: not sim.offboard_signal_ok(), 10.0)
        assert cmd.set_mode("offboard").result == px4.MAV_RESULT_TEMPORARILY_REJECTED
        # it wakes: one setpoint, then the mode request, the order a stalled bridge sends them
        # in. PX4 takes it; the old simulator refused (the stream "restarted" 0 s ago)
        n = sim.setpoints_received
        _setpoint(link)
        assert wait_until(lambda: sim.setpoints_received > n, 5.0)
        res = cmd.set_mode("offboard")
        assert res.ok, res
        assert wait_until(lambda: sim.snapshot()["mode"] == "OFFBOARD", 5.0)
    finally:
        link.close()
        sim.stop()


def test_the_offboard_window_is_com_of_loss_t():
    # 5 s: a request 1.2 s after the last setpoint is still heard (the old 0.5 s refused it)
    sim = ready_sim(params={"COM_OF_LOSS_T": 5.0})
    link = start_link(sim)
    try:
        _setpoint(link)
        assert wait_until(lambda: sim.setpoints_received == 1, 5.0)
        last = sim.last_setpoint
        assert wait_until(lambda: time.monotonic() - last > 1.2, 5.0)
        assert CommandClient(link).set_mode("offboard").ok
    finally:
        link.close()
        sim.stop()


def test_a_setpoint_is_stamped_when_it_arrived_not_when_the_loop_read_it():
    sim = ready_sim()
    link = start_link(sim)
    try:
        with sim._lock:  # the simulator's loop is kept from handling anything (a busy machine)
            _setpoint(link)
            sent = time.monotonic()
            time.sleep(0.3)  # the stall itself (the input of this test, not a wait for a result)
        assert wait_until(lambda: sim.setpoints_received == 1, 5.0)
        # the old simulator stamped it when its loop got to it, >= 0.3 s later
        assert sim.last_setpoint <= sent + 0.05, sim.last_setpoint - sent
    finally:
        link.close()
        sim.stop()


def test_a_stalled_loop_hears_the_queued_stream_before_it_judges_the_offboard_loss():
    # the vehicle in OFFBOARD; the simulator's loop is stalled for longer than COM_OF_LOSS_T
    # while the companion goes on streaming: PX4 (its receiver heard every setpoint) keeps
    # OFFBOARD. The old loop ran its failsafe check before reading what had queued up
    sim = ready_sim()
    link = start_link(sim)
    streamer = OffboardStreamer(link)
    try:
        cmd = CommandClient(link)
        streamer.start((0.0, 0.0, 0.0))
        assert wait_until(sim.offboard_signal_ok, 5.0)
        assert cmd.set_mode("offboard").ok and cmd.arm().ok
        with sim._lock:
            link.send(link.mav.heartbeat_encode(18, 8, 0, 0, 4))  # first in the queue: no setpoint
            sent = streamer.sent
            assert wait_until(lambda: streamer.sent >= sent + 30, 10.0)  # 1.5 s at 20 Hz > 1 s
            queued = sim.setpoints_received
        assert wait_until(lambda: sim.setpoints_received >= queued + 30, 5.0)
        snap = sim.snapshot()
        assert snap["mode"] == "OFFBOARD" and snap["failsafe"] == "", snap
    finally:
        streamer.stop()
        link.close()
        sim.stop()


def test_px4s_land_from_a_moving_vehicle_carries_it_on_as_it_brakes():
    # PX4 SIH (docs/px4.md section 10): AUTO.LAND commanded at 1.6-1.8 m/s carried the vehicle
    # 1.2-1.5 m on before it came down (about 1 m/s^2); the old simulator stopped it dead
    sim = ready_sim(max_speed_m_s=2.0, max_climb_m_s=10.0)
    link = start_link(sim)
    try:
        assert sim.config.land_brake_m_s2 == 1.0
        cmd = CommandClient(link)
        streamer = OffboardStreamer(link, OffboardConfig(max_speed_m_s=2.0))
        streamer.start((0.0, 0.0, -1.0))
        assert wait_until(lambda: sim.offboard_signal_ok(), 10.0)
        assert cmd.arm(True).ok and cmd.set_mode("offboard").ok
        assert wait_until(lambda: sim.snapshot()["pos_ned"][2] < -0.9, 10.0)
        streamer.set_target((40.0, 0.0, -1.0))  # north at 2 m/s
        assert wait_until(lambda: sim.snapshot()["pos_ned"][0] > 6.0, 20.0)
        streamer.stop()
        assert cmd.set_mode("land").ok
        at = sim.snapshot()["pos_ned"]
        assert wait_until(lambda: not sim.snapshot()["armed"], 30.0)
        speed = [v for name, v in sim.mode_change_speeds if name == "AUTO.LAND"][0]
        drift = sim.snapshot()["pos_ned"][0] - at[0]
        assert speed > 1.5  # it was flying on
        assert abs(drift - speed * speed / 2.0) < 0.3, (speed, drift)  # v^2 / (2 x 1 m/s^2)
    finally:
        link.close()
        sim.stop()
