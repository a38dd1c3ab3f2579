"""The world a run flies in: the scenario loader (``scenario``, its CLI ``scenario_cli``) and the
disturbance library (``disturbances``). No rclpy."""
