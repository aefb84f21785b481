"""Several drones over one field: the fleet_coordinator node."""
