"""Bring-up of the whole Skypilot graph: launch files and the simulated mission."""
