"""Skypilot core: coverage search for a drone, with no ROS dependency.

The ROS 2 nodes (packages ``skypilot_planner``, ``skypilot_localization``, ``skypilot_bridge``)
are thin adapters over this library.
"""

__version__ = "0.1.0"
