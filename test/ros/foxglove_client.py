"""A minimal Foxglove WebSocket protocol client for the live view's tests (``websockets``).

Speaks the protocol as the Foxglove app does: the ``foxglove.sdk.v1`` subprotocol, JSON control
messages (serverInfo, advertise, subscribe, client advertise), binary message data (opcode 1:
subscription id, log time, payload) and client message data (opcode 1: channel id, payload).
"""

from __future__ import annotations

import asyncio
import json
import struct
from typing import Any

import websockets

SUBPROTOCOL = "foxglove.sdk.v1"


class FoxgloveClient:
    def __init__(self, ws: Any) -> None:
        self.ws = ws
        self.channels: dict[int, dict[str, Any]] = {}  # server channel id -> its advertisement
        self.subscriptions: dict[int, str] = {}  # subscription id -> topic
        self.latest: dict[str, Any] = {}  # topic -> the last decoded message
        self.counts: dict[str, int] = {}
        self.statuses: list[dict[str, Any]] = []

    @classmethod
    async def connect(cls, url: str) -> FoxgloveClient:
        ws = await websockets.connect(url, subprotocols=[SUBPROTOCOL], max_size=None)
        return cls(ws)

    async def pump(self, timeout_s: float = 0.5) -> None:
        """Read what arrives within ``timeout_s``."""
        loop = asyncio.get_running_loop()
        end = loop.time() + timeout_s
        while (left := end - loop.time()) > 0:
            try:
                raw = await asyncio.wait_for(self.ws.recv(), left)
            except TimeoutError:
                return
            self._take(raw)

    def _take(self, raw: str | bytes) -> None:
        if isinstance(raw, bytes):
            op, sub, _log_time = struct.unpack_from("<BIQ", raw)
            if op == 1 and sub in self.subscriptions:
                topic = self.subscriptions[sub]
                self.latest[topic] = json.loads(raw[13:])  # every channel is JSON: decodable or this raises
                self.counts[topic] = self.counts.get(topic, 0) + 1
            return
        msg = json.loads(raw)
        if msg["op"] == "advertise":
            self.channels.update({c["id"]: c for c in msg["channels"]})
        elif msg["op"] == "status":
            self.statuses.append(msg)

    async def wait_for(self, condition: Any, timeout_s: float = 20.0) -> bool:
        loop = asyncio.get_running_loop()
        end = loop.time() + timeout_s
        while loop.time() < end:
            if condition():
                return True
            await self.pump(0.2)
        return bool(condition())

    async def subscribe_all(self) -> None:
        subs = [{"id": i, "channelId": cid} for i, cid in enumerate(sorted(self.channels))]
        self.subscriptions = {s["id"]: self.channels[s["channelId"]]["topic"] for s in subs}
        await self.ws.send(json.dumps({"op": "subscribe", "subscriptions": subs}))

    async def advertise(self, channel_id: int, topic: str, encoding: str = "json") -> None:
        await self.ws.send(json.dumps({"op": "advertise", "channels": [
            {"id": channel_id, "topic": topic, "encoding": encoding, "schemaName": "std_msgs/String"}]}))

    async def publish(self, channel_id: int, payload: bytes) -> None:
        await self.ws.send(b"\x01" + struct.pack("<I", channel_id) + payload)

    async def close(self) -> None:
        await self.ws.close()
