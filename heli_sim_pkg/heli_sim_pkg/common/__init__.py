"""What every layer of heli_sim_pkg may use: the caches (``memo``) and the one validation error
(``errors.ValidationError``). Imports nothing of the package."""
