"""ServoBank (heli_sim_pkg.aircraft.servos): step response, deadband, resolution, travel,
ideal channels bit for bit, rate-limit flags. Pure Python, no ROS."""

import math

import numpy as np
import pytest

from heli_sim_pkg.aircraft.profile import ServoSpec, load_profile
from heli_sim_pkg.aircraft.servos import ServoBank
from heli_sim_pkg.plant import clip_inputs, load_params

DT = 0.001
LOWER = (-0.10, -0.15, -0.15, -0.35)
UPPER = (0.30, 0.15, 0.15, 0.35)


def spec(rate=2.0, tau=0.02, deadband=0.0, resolution=0.0):
    return ServoSpec(rate_limit_rad_s=rate, time_constant_s=tau, deadband_rad=deadband,
                     resolution_rad=resolution, speed_s_per_60deg=math.nan,
                     blade_pitch_per_servo_arm=math.nan, bandwidth_hz=math.nan)


def one_channel(s, initial=0.0, ch=1):
    specs = [None] * 4
    specs[ch] = s
    init = [0.11, 0.0, 0.0, 0.15]
    init[ch] = initial
    return ServoBank(specs, LOWER, UPPER, init, DT)


def test_step_response_is_a_rate_limited_ramp_then_the_first_order_lag():
    rate, tau, target = 2.0, 0.02, 0.12
    bank = one_channel(spec(rate, tau))
    alpha = 1.0 - math.exp(-DT / tau)
    pos, flags = [0.0], []
    for _ in range(400):
        out = bank.update((0.11, target, 0.0, 0.15))
        pos.append(out[1])
        flags.append(bank.at_rate_limit[1])
    pos = np.array(pos)
    flags = np.array(flags)
    # ramp: rate-limited while (target - x) * alpha > rate * dt
    n_ramp = int(np.argmin(flags))
    assert n_ramp > 10 and flags[:n_ramp].all() and not flags[n_ramp:].any()
    steps = np.diff(pos[:n_ramp + 1])
    np.testing.assert_allclose(steps, rate * DT, rtol=0, atol=1e-15)  # slope = rate limit exactly
    # the switch happens where the lag asks for less than the rate limit (|e| <= rate dt / alpha)
    assert (target - pos[n_ramp - 1]) * alpha > rate * DT
    assert (target - pos[n_ramp]) * alpha <= rate * DT
    # then the exponential tail: e[k+1] = e[k] exp(-dt/tau), exactly (discretised lag)
    err = target - pos[n_ramp:n_ramp + 100]          # while |e| >> rounding (e > 1e-4)
    assert err[-1] > 1e-4
    np.testing.assert_allclose(err[1:] / err[:-1], math.exp(-DT / tau), rtol=1e-9)
    assert abs(target - pos[-1]) < 1e-6


def test_zero_time_constant_moves_at_the_rate_limit_and_lands_on_the_target():
    bank = one_channel(spec(rate=1.0, tau=0.0))
    out = [bank.update((0.11, 0.0105, 0.0, 0.15))[1] for _ in range(12)]
    np.testing.assert_allclose(np.diff([0.0] + out[:10]), 0.001, atol=1e-15)
    assert out[10] == 0.0105 and out[11] == 0.0105
    assert bank.at_rate_limit == (False, False, False, False)


def test_deadband_holds_small_changes():
    bank = one_channel(spec(rate=10.0, tau=0.0, deadband=0.01))
    for _ in range(5):
        assert bank.update((0.11, 0.009, 0.0, 0.15))[1] == 0.0   # within the deadband: held
    assert bank.targets[1] == 0.0
    bank.update((0.11, 0.02, 0.0, 0.15))                         # beyond: the target moves
    assert bank.targets[1] == 0.02
    for _ in range(5):
        bank.update((0.11, 0.015, 0.0, 0.15))                    # back within 0.01 of 0.02: held
    assert bank.targets[1] == 0.02 and bank.positions[1] == 0.02


def test_resolution_quantises_the_target():
    bank = one_channel(spec(rate=10.0, tau=0.0, resolution=0.01))
    for _ in range(10):
        bank.update((0.11, 0.0234, 0.0, 0.15))
    assert bank.targets[1] == pytest.approx(0.02, abs=1e-15)
    assert bank.positions[1] == bank.targets[1]
    bank.update((0.11, -0.0276, 0.0, 0.15))
    assert bank.targets[1] == pytest.approx(-0.03, abs=1e-15)


def test_quantised_target_stays_inside_the_travel():
    bank = one_channel(spec(rate=10.0, tau=0.0, resolution=0.04))   # 0.15 -> 0.16 by rounding
    for _ in range(100):
        bank.update((0.11, 1.0, 0.0, 0.15))
    assert bank.positions[1] == UPPER[1]


@pytest.mark.parametrize('demand, expect', [(10.0, UPPER[1]), (-math.inf, LOWER[1]),
                                            (math.inf, UPPER[1])])
def test_travel_limits(demand, expect):
    bank = one_channel(spec(rate=5.0, tau=0.005))
    trace = [bank.update((0.11, demand, 0.0, 0.15))[1] for _ in range(300)]
    assert max(trace) <= UPPER[1] and min(trace) >= LOWER[1]
    assert bank.targets[1] == expect
    assert trace[-1] == pytest.approx(expect, abs=1e-9)


def test_ideal_channels_equal_the_clipped_demand_bit_for_bit():
    params = load_params()
    lower = (params.collective_min_rad, -params.lon_cyclic_max_rad,
             -params.lat_cyclic_max_rad, params.tail_collective_min_rad)
    upper = (params.collective_max_rad, params.lon_cyclic_max_rad,
             params.lat_cyclic_max_rad, params.tail_collective_max_rad)
    ideal = ServoBank([None] * 4, lower, upper, (0.11, 0.0, 0.0, 0.15), DT)
    mixed = ServoBank([None, spec(), None, spec()], lower, upper, (0.11, 0.0, 0.0, 0.15), DT)
    rng = np.random.default_rng(12)
    demands = rng.normal(0.0, 0.3, size=(2000, 4))
    demands[::50] = 1e9                   # beyond the travel
    edge = [(-0.0, -0.0, 0.0, -0.0), tuple(lower), tuple(upper),
            tuple(np.float64(v) for v in (0.1, -0.2, 0.2, -0.0))]
    for row in list(demands) + edge:
        ref = clip_inputs(params, row)
        got = ideal.update(row)
        assert got == ref and all(type(v) is float for v in got)
        assert [v.hex() for v in got] == [v.hex() for v in ref]
        m = mixed.update(row)
        assert (m[0], m[2]) == (ref[0], ref[2])
    assert ideal.at_rate_limit == (False,) * 4


def test_at_rate_limit_flags_follow_the_channel():
    bank = ServoBank([spec(rate=1.0, tau=0.01)] * 4, LOWER, UPPER, (0.11, 0.0, 0.0, 0.15), DT)
    bank.update((0.11, 0.1, 0.0, 0.15))
    assert bank.at_rate_limit == (False, True, False, False)
    bank.update((0.2, 0.1, -0.1, 0.15))
    assert bank.at_rate_limit == (True, True, True, False)
    for _ in range(1000):
        bank.update((0.2, 0.1, -0.1, 0.15))
    assert bank.at_rate_limit == (False,) * 4


def test_steady_demand_at_the_initial_position_holds_it_bit_for_bit():
    p = load_profile('realistic')
    init = (0.1123456789, 0.0012345, -0.00321, 0.151234)
    bank = ServoBank([p.servo_for_channel(i) for i in range(4)], LOWER, UPPER, init, DT)
    for _ in range(100):
        assert bank.update(init) == init


def test_nan_demand_and_bad_specs_are_refused():
    bank = one_channel(spec())
    with pytest.raises(ValueError, match='lon is NaN'):
        bank.update((0.11, math.nan, 0.0, 0.15))
    ideal = ServoBank([None] * 4, LOWER, UPPER, (0.11, 0.0, 0.0, 0.15), DT)
    with pytest.raises(ValueError, match='tail is NaN'):
        ideal.update((0.11, 0.0, 0.0, math.nan))
    with pytest.raises(ValueError, match='rate_limit_rad_s'):
        one_channel(spec(rate=0.0))
    with pytest.raises(ValueError, match='time_constant_s'):
        one_channel(spec(tau=-1.0))
    with pytest.raises(ValueError, match='lower < upper'):
        ServoBank([None] * 4, UPPER, LOWER, (0.0,) * 4, DT)
    with pytest.raises(ValueError, match='dt_s'):
        ServoBank([None] * 4, LOWER, UPPER, (0.0,) * 4, 0.0)
    with pytest.raises(ValueError, match='expected 4'):
        ServoBank([None] * 3, LOWER, UPPER, (0.0,) * 4, DT)


@pytest.mark.parametrize('which', ['specs', 'lower', 'upper', 'initial'])
def test_a_bank_of_three_values_names_the_argument(which):
    args = {'specs': [None] * 4, 'lower': list(LOWER), 'upper': list(UPPER),
            'initial': [0.11, 0.0, 0.0, 0.15]}
    args[which] = args[which][:3]
    with pytest.raises(ValueError, match=rf'^ServoBank: {which}: expected 4 values .*got 3$'):
        ServoBank(args['specs'], args['lower'], args['upper'], args['initial'], DT)


def test_a_travel_of_zero_width_is_refused():
    upper = list(UPPER)
    upper[2] = LOWER[2]
    with pytest.raises(ValueError, match=r'lower < upper'):
        ServoBank([None] * 4, LOWER, upper, (0.11, 0.0, LOWER[2], 0.15), DT)
