"""The node shells of heli_sim_pkg (``heli_sim``, ``disturbance``, ``recorder``, ``composed``):
each turns messages and parameters into calls of the pure code in the other subpackages."""
