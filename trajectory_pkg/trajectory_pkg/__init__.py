"""trajectory_pkg."""
