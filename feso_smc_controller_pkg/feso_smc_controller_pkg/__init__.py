"""feso_smc_controller_pkg."""
