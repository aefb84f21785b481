"""sih_truth: PX4 SIH's ground truth as a topic (simulation only).

PX4 SITL with SIH sends its own true state (HIL_STATE_QUATERNION, 25 Hz) to UDP
19410 + instance. This node listens there and publishes the vehicle's true pose,
geometry_msgs/PoseStamped in the field's ENU frame, on ``sim_truth_pose`` (stamped when the
datagram arrived), so radar_sim can ray-cast from where the vehicle is rather than from PX4's
estimate (``pose_topic:=sim_truth_pose``). A datagram that is no frame, another message, or a
truth that is not finite or not on the field is counted and logged, never published; a silent
port is a WARN on /diagnostics. The decoding is ``skypilot.sim.sih_truth``.
"""

from __future__ import annotations

import socket
import threading
import time
from collections import deque

from geometry_msgs.msg import PoseStamped
from rclpy.node import Node
from rclpy.time import Time
from skypilot_common import parameters as P
from skypilot_common.diagnostics import OK, WARN, Health
from skypilot_common.names import node_kwargs
from skypilot_common.qos import SENSOR
from skypilot_common.runner import run_node

from skypilot.errors import RefusedInputError
from skypilot.mavlink.frames import FieldFrame, GeoPoint
from skypilot.sim.sih_truth import SIH_GROUND_ALT_M, SIH_TRUTH_PORT, TruthDecoder, TruthPose, TruthStream
from skypilot.sim.sim_config import PX4_SITL_HOME

PARAMETERS: tuple[P.ParamSpec, ...] = (
    P.ParamSpec("instance", 0, "PX4 SITL instance: listens on UDP 19410 + instance", lo=0, hi=9),
    P.ParamSpec("port", 0, "UDP port to listen on; 0 = 19410 + instance", lo=0, hi=65535),
    P.ParamSpec("bind_address", "127.0.0.1", "address to listen on (PX4 SITL sends to localhost)"),
    P.ParamSpec("origin_lat", PX4_SITL_HOME.lat_deg, "latitude of the field's ENU origin (the bridge's origin_lat)",
                lo=-90.0, hi=90.0),
    P.ParamSpec("origin_lon", PX4_SITL_HOME.lon_deg, "longitude of the field's ENU origin (the bridge's origin_lon)",
                lo=-180.0, hi=180.0),
    P.ParamSpec("ground_alt_m", SIH_GROUND_ALT_M, "AMSL altitude of SIH's ground (SIH_LOC_H0): z 0 of the pose",
                lo=-1000.0, hi=10000.0),
    P.ParamSpec("frame_id", "map", "frame of the published pose"),
    P.ParamSpec("silent_after_s", 1.0, "no truth for this long is a WARN on /diagnostics", lo=0.0, hi=3600.0,
                lo_open=True),
)


class SihTruthNode(Node):
    def __init__(self, **kwargs) -> None:
        super().__init__("sih_truth", **node_kwargs(kwargs))  # namespace "skypilot" unless given
        v = P.declare(self, PARAMETERS)  # ValueError naming a bad setting stops the node
        field = FieldFrame(geo_origin=GeoPoint(v["origin_lat"], v["origin_lon"]))
        self.stream = TruthStream(TruthDecoder(field, ground_alt_m=v["ground_alt_m"]))
        self.frame_id = v["frame_id"]
        self.silent_after_s = v["silent_after_s"]
        self.latest: TruthPose | None = None
        self.track: deque[tuple[int, float, float, float]] = deque(maxlen=100_000)  # (stamp ns, x, y, z) published
        self._last_rx = time.monotonic()
        self._started = self._last_rx
        self.health = Health(self)
        self.pose_pub = self.create_publisher(PoseStamped, "sim_truth_pose", SENSOR)
        port = v["port"] or SIH_TRUTH_PORT + v["instance"]
        self.sock = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
        try:
            self.sock.bind((v["bind_address"], port))
        except OSError as exc:
            self.sock.close()
            raise RefusedInputError(f"sih_truth: cannot listen on UDP {v['bind_address']}:{port} ({exc})") from None
        self.sock.settimeout(0.2)
        self.address = self.sock.getsockname()
        self.health.set(WARN, f"waiting for SIH's truth on UDP {self.address[0]}:{self.address[1]}")
        self._running = True
        self._thread = threading.Thread(target=self._receive, name="sih-truth", daemon=True)
        self._thread.start()
        self.create_timer(1.0, self._publish_health)

    def _receive(self) -> None:
        while self._running:
            try:
                data = self.sock.recv(65536)
            except TimeoutError:
                continue
            except OSError:  # the socket closed under us: the node is going down
                return
            self._last_rx = time.monotonic()
            refused = self.stream.refused
            for pose in self.stream.feed(data):
                self._publish(pose)
            if self.stream.refused > refused:
                self.get_logger().warn(f"truth refused: {self.stream.last_refusal}", throttle_duration_sec=2.0)

    def _publish(self, pose: TruthPose) -> None:
        msg = PoseStamped()
        msg.header.stamp = self.get_clock().now().to_msg()
        msg.header.frame_id = self.frame_id
        p, o = msg.pose.position, msg.pose.orientation
        p.x, p.y, p.z = pose.x, pose.y, pose.z
        o.w, o.x, o.y, o.z = pose.q
        self.latest = pose
        self.track.append((Time.from_msg(msg.header.stamp).nanoseconds, pose.x, pose.y, pose.z))
        self.pose_pub.publish(msg)

    def _publish_health(self) -> None:
        s = self.stream
        silent = time.monotonic() - self._last_rx
        figures = {"poses": s.poses, "refused": s.refused, "other_messages": s.other,
                   "garbage": s.stats.rx_garbage, "bad_frames": s.stats.rx_bad_frames + s.stats.rx_truncated}
        if silent > self.silent_after_s:
            # PX4's truth link streams to the first sender it heard on its own port (19450 + instance),
            # for good: a stray datagram there (s19 s4: DDS discovery of domain 48) takes the truth
            self.health.set(WARN, f"no datagram on UDP {self.address[0]}:{self.address[1]} for {silent:.0f} s "
                            "(is PX4 SIH running? PX4 streams its truth to whoever reached its truth port first)",
                            **figures)
        elif s.refused and self.latest is None:
            self.health.set(WARN, f"truth refused: {s.last_refusal}", **figures)
        else:
            self.health.set(OK, "publishing SIH's truth", **figures)
        self.health.publish()

    def destroy_node(self) -> None:
        self._running = False
        self.sock.close()
        self._thread.join(timeout=1.0)
        super().destroy_node()


def main(args=None) -> None:
    run_node(SihTruthNode, args)


if __name__ == "__main__":
    main()
