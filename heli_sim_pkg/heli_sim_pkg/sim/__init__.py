"""The simulator (plant + aircraft layer + ground, one lockstep step at a time), shared by the
``heli_sim`` node and the in-process runner. No rclpy."""
