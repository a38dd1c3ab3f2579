"""The one assembly of a simulator (sim/assembly.py), shared by the heli_sim node and the runner."""
import math

import pytest

from heli_sim_pkg.aircraft.profile import load_profile
from heli_sim_pkg.plant import load_params
from heli_sim_pkg.sim.assembly import assemble


def test_the_flapping_lag_precedence_then_the_overrides():
    file_tau = load_params().tau_flap_s
    real = load_profile('realistic')
    a = assemble(None, 'realistic', 200.0, 1000.0, (0.0, 0.0, -10.0), 0.0)
    assert a.profile.name == 'realistic' and a.params.tau_flap_s == real.flapping_time_constant_s
    assert a.params.tau_flap_s != file_tau
    b = assemble(load_params(), real, 200.0, 1000.0, (0.0, 0.0, -10.0), 0.0,
                 flapping_time_constant_s=0.08, plant_overrides={'mass_kg': 31.0})
    assert b.params.tau_flap_s == 0.08 and b.params.mass_kg == 31.0
    assert b.sim.params is b.params
    ideal = assemble(None, None, 200.0, 1000.0, (0.0, 0.0, -10.0), math.radians(30.0))
    assert ideal.profile.name == 'ideal' and ideal.params.tau_flap_s == file_tau
    assert ideal.sim.layer is None


def test_the_simulator_keywords_pass_through():
    a = assemble(None, 'ideal', 200.0, 1000.0, [1.0, 2.0, -10.0], 0.0, reject_limit_rad=0.3,
                 ground_height_m=0.0, seed=5)
    assert a.sim.reject_limit_rad == 0.3
    with pytest.raises(ValueError, match='below the ground'):
        assemble(None, 'ideal', 200.0, 1000.0, (0.0, 0.0, 1.0), 0.0, ground_height_m=0.0)
