"""The aircraft layer inside the Simulator: delays, servos, sensing, seeds, the ideal identity."""
import math

import numpy as np
import pytest

from heli_sim_pkg.aircraft.layer import is_ideal, resolve_params
from heli_sim_pkg.aircraft.profile import load_profile, profile_from_dict
from heli_sim_pkg.run.inprocess import run_scenario
from heli_sim_pkg.plant import load_params
from heli_sim_pkg.sim.simulator import Simulator


def _profile(**changes):
    doc = load_profile('realistic').to_dict()
    doc['name'] = 'test'
    for key, value in changes.items():
        doc[key] = value
    return profile_from_dict(doc)


def test_ideal_profile_estimate_is_the_truth():
    params = load_params()
    sim = Simulator(params, profile=load_profile('ideal'))
    assert sim.layer is None and is_ideal(sim.profile)
    for _ in range(3):
        sim.apply_command(sim.trim_inputs)
        sim.advance()
        assert sim.estimate() == sim.outputs()


@pytest.mark.parametrize('delay_steps', [1, 3])
def test_a_command_delay_of_d_steps_reaches_the_rotor_d_steps_later(delay_steps):
    prof = _profile(servos=None, sensors=None, estimator=None,
                    timing={'command_delay_s': delay_steps * 0.005})
    sim = Simulator(resolve_params(load_params(), prof), profile=prof)
    trim = sim.trim_inputs
    sent = [tuple(trim[i] + 0.001 * (k + 1) * (i + 1) for i in range(4)) for k in range(8)]
    applied = []
    for cmd in sent:
        sim.apply_command(cmd)   # the answer to state k
        sim.advance()            # k -> k+1: what the rotor held over this period
        applied.append(sim.applied_inputs)
    for k in range(8):
        expect = trim if k < delay_steps else sent[k - delay_steps]
        assert applied[k] == expect, (k, applied[k], expect)


def test_servos_ramp_at_their_rate_limit_through_the_simulator():
    prof = _profile(sensors=None, estimator=None, timing={'command_delay_s': 0.0})
    sim = Simulator(resolve_params(load_params(), prof), profile=prof)
    rate = prof.servos['swashplate'].rate_limit_rad_s
    cmd = list(sim.trim_inputs)
    cmd[1] = sim.trim_inputs[1] + 0.1   # a 0.1 rad lon-cyclic step: 25 ms at 3.93 rad/s
    lon = []
    for _ in range(4):
        sim.apply_command(tuple(cmd))
        sim.advance()
        lon.append(sim.applied_inputs[1] - sim.trim_inputs[1])
    # the servo position after each 5 ms period: never faster than the rate limit
    steps = np.diff([0.0] + lon)
    assert np.all(steps <= rate * 0.005 * (1 + 1e-9))
    assert steps[0] == pytest.approx(rate * 0.005, rel=1e-9)   # far from the target: at the limit
    assert lon[-1] < 0.1


def test_flapping_lag_precedence_aircraft_then_profile_then_scenario():
    params = load_params()
    prof = load_profile('realistic')
    assert resolve_params(params, None).tau_flap_s == params.tau_flap_s
    assert resolve_params(params, load_profile('ideal')).tau_flap_s == params.tau_flap_s
    assert resolve_params(params, prof).tau_flap_s == prof.flapping_time_constant_s == 0.05
    assert resolve_params(params, prof, 0.03).tau_flap_s == 0.03


def _estimates(seed):
    r = run_scenario('realistic_attitude_gust', 'feso_smc', duration_s=0.5, seed=seed)
    return r


def test_sensor_noise_repeats_bit_for_bit_for_a_seed_and_differs_between_seeds():
    a, b, c = _estimates(0), _estimates(0), _estimates(1)
    for key in ('euler_rad', 'body_rates_rad_s', 'position_ned_m'):
        assert np.array_equal(a.estimate[key], b.estimate[key]), key
        assert not np.array_equal(a.estimate[key][1:], c.estimate[key][1:]), key
    assert np.array_equal(a.command, b.command) and not np.array_equal(a.command, c.command)
    # the truth starts from the same trim; the estimate starts aligned on it
    assert np.array_equal(a.estimate['euler_rad'][0], a.euler_rad[0])
    # and the controllers flew on the estimate: it is not the truth
    assert np.max(np.abs(a.estimate['body_rates_rad_s'][1:] - a.body_rates_rad_s[1:])) > 1e-4


def test_imu_rate_must_equal_the_state_rate():
    prof = load_profile('realistic')
    with pytest.raises(ValueError, match='sensors.imu.rate_hz'):
        Simulator(resolve_params(load_params(), prof), state_rate_hz=400.0, physics_rate_hz=2000.0,
                  profile=prof)


def test_command_delay_must_be_whole_state_steps():
    prof = _profile(timing={'command_delay_s': 0.0075})
    with pytest.raises(ValueError, match='command_delay_s'):
        Simulator(resolve_params(load_params(), prof), profile=prof)
    assert math.isclose(prof.command_delay_s, 0.0075)
