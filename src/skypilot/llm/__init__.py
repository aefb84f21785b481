"""Language models for Skypilot: instruction parsing under a schema (and, later, the planner backends)."""
