"""Simulation stand-ins: the PX4-like vehicle (``skypilot.sim.vehicle``) and friends."""
