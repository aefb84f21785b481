"""Sub-commands of the ``skypilot`` CLI, one module per area."""
