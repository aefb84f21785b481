"""The live view inside ``mission_demo`` (``--view``; ``--view-hold`` keeps it up after the mission).

The demo's executor spins the view node with the rest of the graph; the URLs are printed so
the operator can open the console (and Foxglove) while the mission flies.
"""

from __future__ import annotations

import os
import threading

from rclpy.parameter import Parameter

from skypilot_view.live_view_node import LiveViewNode


class DemoView:
    def __init__(self, namespace: str) -> None:
        # the ports: the node's defaults, or SKYPILOT_VIEW_PORT / SKYPILOT_FOXGLOVE_PORT (0 = any free one)
        port = int(os.environ.get("SKYPILOT_VIEW_PORT", "8766"))
        foxglove_port = int(os.environ.get("SKYPILOT_FOXGLOVE_PORT", "8765"))
        self.node = LiveViewNode(namespace=namespace, parameter_overrides=[
            Parameter("port", value=port), Parameter("foxglove_port", value=foxglove_port)])
        print(f"live view: console {self.node.console_url}  Foxglove {self.node.foxglove_url} "
              "(docs/live_view.md)", flush=True)

    def hold_until_interrupt(self) -> None:
        """After the mission: the graph and the console stay up until Ctrl-C."""
        print(f"mission over; the graph and the console ({self.node.console_url}) stay up: Ctrl-C to stop",
              flush=True)
        try:
            threading.Event().wait()
        except KeyboardInterrupt:
            print("", flush=True)

    def close(self) -> None:
        self.node.destroy_node()
