"""heli_sim_pkg."""
