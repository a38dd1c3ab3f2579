"""What every layer of heli_sim_pkg may use: the caches (``memo``). Imports nothing above it."""
