"""ROS-side helpers shared by the Skypilot nodes: QoS profiles and /diagnostics health."""
