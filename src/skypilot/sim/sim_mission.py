"""``SimVehicle``'s side of the MAVLink mission protocol: upload, download, clear, set current."""

from __future__ import annotations

import math
import time

from skypilot.mavlink import px4
from skypilot.mavlink.mission import MissionItem

from .sim_config import DO_COMMANDS, GLOBAL_FRAMES, NAV_COMMANDS, _Upload


class MissionProtocolMixin:
    """The mission protocol as PX4 implements it (mixed into ``SimVehicle``)."""

    # declared for the type checker (SimVehicle.__init__ sets them); no class defaults
    _upload: _Upload | None
    _last_upload: tuple[tuple[int, int], int, float] | None
    _wp_hold_until: float | None
    _leg_from: list[float] | None

    # --- mission protocol (vehicle side) ---
    def _request_item(self, up: _Upload, now: float) -> None:
        seq = len(up.items)
        if self.config.legacy_mission_request:
            self._send(self.mav.mission_request_encode(up.partner[0], up.partner[1], seq, 0))
        else:
            self._send(self.mav.mission_request_int_encode(up.partner[0], up.partner[1], seq, 0))
        up.last_request = now

    def _on_mission_count(self, msg, src) -> None:
        now = time.monotonic()
        if getattr(msg, "mission_type", 0) != 0:
            self._mission_ack(src, px4.MAV_MISSION_UNSUPPORTED, msg.mission_type)
            return
        up = self._upload
        if up is not None:
            if up.partner == src and not up.items and msg.count == up.count:
                self._request_item(up, now)  # our first request was lost
                return
            self._text("Mission upload busy: transfer in progress")
            self._mission_ack(src, px4.MAV_MISSION_ERROR)
            return
        if self.faults.mission_nack is not None:
            code, self.faults.mission_nack = self.faults.mission_nack, None
            self._text(f"sim: injected mission NACK {code}")
            self._mission_ack(src, code)
            return
        if msg.count == 0:
            self._set_mission([])
            self._mission_ack(src, px4.MAV_MISSION_ACCEPTED)
            return
        if msg.count > self.config.max_mission_items:
            self._text(f"Mission rejected: {msg.count} items, max {self.config.max_mission_items}")
            self._mission_ack(src, px4.MAV_MISSION_NO_SPACE)
            return
        self._upload = _Upload(src, msg.count, last_activity=now)
        self._request_item(self._upload, now)

    def _on_mission_item(self, msg, src) -> None:
        # deprecated float item: PX4 still accepts it; treat lat/lon as degrees
        if msg.frame in (px4.MAV_FRAME_GLOBAL, px4.MAV_FRAME_GLOBAL_RELATIVE_ALT):
            x, y = int(round(msg.x * 1e7)), int(round(msg.y * 1e7))
        else:
            x, y = int(msg.x), int(msg.y)
        item = MissionItem(msg.seq, msg.command, msg.frame, msg.param1, msg.param2, msg.param3,
                           msg.param4, x, y, msg.z, msg.autocontinue, msg.current,
                           getattr(msg, "mission_type", 0))
        self._receive_item(item, src)

    def _on_mission_item_int(self, msg, src) -> None:
        self._receive_item(MissionItem.from_msg(msg), src)

    def _receive_item(self, item: MissionItem, src) -> None:
        now = time.monotonic()
        up = self._upload
        if up is None:
            last = self._last_upload
            if last and last[0] == src and item.seq == last[1] - 1 and now - last[2] < 10.0:
                self._mission_ack(src, px4.MAV_MISSION_ACCEPTED)  # our ACK was lost
            return
        if src != up.partner or item.mission_type != 0:
            return  # PX4 only listens to its transfer partner
        expected = len(up.items)
        if item.seq < expected:
            return  # a duplicate of an item we have: ignore (re-requesting would echo it)
        if item.seq > expected:
            self._request_item(up, now)  # out of order: drop and ask again
            return
        error = self._check_item(item)
        if error is not None:
            self._text(f"Mission item {item.seq} rejected: code {error}")
            self._mission_ack(src, error)
            self._upload = None  # the old mission stays
            return
        up.items.append(item)
        up.last_activity = now
        if len(up.items) < up.count:
            self._request_item(up, now)
            return
        self._upload = None
        self._set_uploaded(up.items)
        self._last_upload = (src, up.count, now)
        self._mission_ack(src, px4.MAV_MISSION_ACCEPTED)
        self._text(f"Mission accepted: {up.count} items", 6)

    @staticmethod
    def _check_item(item: MissionItem) -> int | None:
        if not math.isfinite(item.z):
            return 12  # MAV_MISSION_INVALID_PARAM7
        if item.command in NAV_COMMANDS:
            if item.frame not in GLOBAL_FRAMES:
                return px4.MAV_MISSION_UNSUPPORTED_FRAME
            if item.frame in GLOBAL_FRAMES and not (-90e7 <= item.x <= 90e7 and -180e7 <= item.y <= 180e7):
                return 10  # MAV_MISSION_INVALID_PARAM5_X
            return None
        if item.command in DO_COMMANDS:
            if item.frame not in GLOBAL_FRAMES | {px4.MAV_FRAME_MISSION}:
                return px4.MAV_MISSION_UNSUPPORTED_FRAME
            return None
        return px4.MAV_MISSION_UNSUPPORTED

    def _set_uploaded(self, items: list[MissionItem]) -> None:
        """A complete upload, as PX4 9ececfd takes it: a mission equal to the one in force
        changes nothing, not even its current item (``mavlink_mission.cpp`` 1254-1257: PX4
        publishes a mission only when its CRC changed, and the CRC leaves the current mark out);
        otherwise the item marked current (the last one so marked) is current, and with none
        marked PX4 keeps the number of its current item, clamped to the new mission
        (``mission_base.cpp`` 100-101): in flight it then flew the new mission's item of the old
        number from where it was (s18 m2, 1.2 s until the bridge set another)."""
        if self.mission and len(items) == len(self.mission) and all(
                a.same_as(b) for a, b in zip(items, self.mission)):
            self._send_mission_current()
            return
        marked = [it.seq for it in items if it.current]
        keep = min(max(self.mission_current, 0), len(items) - 1)
        self._set_mission(items, current=marked[-1] if marked else keep)

    def _set_mission(self, items: list[MissionItem], current: int = 0) -> None:
        self.mission = list(items)
        self.mission_current, self.mission_done = current, False
        self._wp_hold_until = None
        self._leg_from = self._switch_point()
        if not items and self.mode.name == "AUTO.MISSION":
            self._set_mode("AUTO.LOITER", "mission cleared")
        self._send_mission_current()

    def _on_mission_request_list(self, msg, src) -> None:
        mt = getattr(msg, "mission_type", 0)
        count = len(self.mission) if mt == 0 else 0
        self._send(self.mav.mission_count_encode(src[0], src[1], count, mt))

    def _on_mission_request_int(self, msg, src) -> None:
        if getattr(msg, "mission_type", 0) != 0:
            return
        if not 0 <= msg.seq < len(self.mission):
            self._mission_ack(src, px4.MAV_MISSION_INVALID_SEQUENCE)
            return
        it = self.mission[msg.seq]
        cur = 1 if msg.seq == self.mission_current else 0
        self._send(self.mav.mission_item_int_encode(
            src[0], src[1], it.seq, it.frame, it.command, cur, it.autocontinue, it.param1,
            it.param2, it.param3, it.param4, it.x, it.y, it.z, it.mission_type))

    _on_mission_request = _on_mission_request_int

    def _on_mission_ack(self, msg, src) -> None:
        pass  # end of a download; nothing to keep

    def _on_mission_clear_all(self, msg, src) -> None:
        if getattr(msg, "mission_type", 0) != 0:
            self._mission_ack(src, px4.MAV_MISSION_UNSUPPORTED, msg.mission_type)
            return
        if self._upload is not None:
            self._mission_ack(src, px4.MAV_MISSION_ERROR)
            return
        self._set_mission([])
        self._mission_ack(src, px4.MAV_MISSION_ACCEPTED)

    def _on_mission_set_current(self, msg, src) -> None:
        if 0 <= msg.seq < len(self.mission):
            self.mission_current, self.mission_done = msg.seq, False
            self._leg_from = self._switch_point()
            self._send_mission_current()

    def _switch_point(self) -> list[float] | None:
        """Where the line to an item starts when no item before it was reached (a new mission, a
        set-current): PX4 9ececfd, with no valid previous item in its triplet, takes the vehicle's
        position at the switch (``FlightTaskAuto::_evaluateTriplets``), and a vehicle still moving
        with the old leg drifts off that line (s21 m3: 0.40 m within a second, off track at 0.3 m).
        On the ground: none (the climb comes first)."""
        return None if self.landed or not self.armed else list(self.pos)
