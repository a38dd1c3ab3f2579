"""The simulator (plant + aircraft layer + ground, one lockstep step at a time) and its one
assembly (``assembly.assemble``: aircraft file, profile, flapping lag, overrides), shared by the
``heli_sim`` node and the in-process runner. No rclpy."""
