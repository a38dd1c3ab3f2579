"""Dynamics of the 6-DOF plant: free fall, rigid body, signs, RK4, mass change, wind."""

import math

import numpy as np
import pytest

from heli_sim_pkg.plant import (STATE_SIZE, HeliPlant, check_envelope, inflow_thrust,
                                load_params, plant_outputs, rotation_body_to_ned, trim_hover)

PARAMS = load_params()
TRIM = trim_hover(PARAMS)
NO_DRAG = PARAMS.replace(fuselage_area_x_m2=0.0, fuselage_area_y_m2=0.0, fuselage_area_z_m2=0.0)


def test_free_fall_with_rotors_off_matches_g():
    plant = HeliPlant(NO_DRAG, physics_rate_hz=500.0, rotors_on=False)
    d = plant.derivative(plant.state, TRIM.inputs)
    assert d[5] == pytest.approx(PARAMS.gravity_m_s2, rel=1e-15)
    plant.advance(1.0, TRIM.inputs)
    g = PARAMS.gravity_m_s2
    assert plant.state[5] == pytest.approx(g, rel=1e-12)          # w = g t
    assert plant.state[2] == pytest.approx(0.5 * g, rel=1e-12)    # down = g t^2 / 2
    assert abs(plant.state[0]) < 1e-12 and abs(plant.state[1]) < 1e-12
    # with fuselage drag the fall is slower than g t but the start is still g
    drag = HeliPlant(PARAMS, rotors_on=False)
    assert drag.derivative(drag.state, TRIM.inputs)[5] == pytest.approx(PARAMS.gravity_m_s2)
    drag.advance(1.0, TRIM.inputs)
    assert 0.8 * g < drag.state[5] < g


def _angular_momentum_ned(plant):
    s = plant.state
    inertia = plant.inertia_diag_kg_m2
    h_body = np.array([inertia[0] * s[9], inertia[1] * s[10], inertia[2] * s[11]])
    return np.array(rotation_body_to_ned(s[6], s[7], s[8])) @ h_body


def test_torque_free_rotation_conserves_angular_momentum_and_energy():
    plant = HeliPlant(NO_DRAG, physics_rate_hz=1000.0, rotors_on=False)
    s0 = [0.0] * STATE_SIZE
    s0[9], s0[10], s0[11] = 0.4, -0.3, 3.0     # near the stable major-axis spin
    plant.set_state(s0)
    h0 = _angular_momentum_ned(plant)
    i = plant.inertia_diag_kg_m2
    e0 = 0.5 * (i[0] * 0.4 ** 2 + i[1] * 0.3 ** 2 + i[2] * 9.0)
    for _ in range(5):
        plant.advance(1.0, TRIM.inputs)
    s = plant.state
    h1 = _angular_momentum_ned(plant)
    e1 = 0.5 * (i[0] * s[9] ** 2 + i[1] * s[10] ** 2 + i[2] * s[11] ** 2)
    # stated tolerance: 1e-9 relative over 5 s at 1000 Hz
    assert np.linalg.norm(h1 - h0) / np.linalg.norm(h0) < 1e-9
    assert abs(e1 - e0) / e0 < 1e-9


@pytest.mark.parametrize('channel, state_index, sign', [
    (0, 5, -1.0),    # collective up -> w_dot < 0 -> w < 0 (climb)
    (1, 10, 1.0),    # lon cyclic -> q > 0 (nose up)
    (2, 9, 1.0),     # lat cyclic -> p > 0 (right roll)
    (3, 11, 1.0),    # tail collective -> r > 0 (nose right)
])
def test_input_sign_conventions(channel, state_index, sign):
    for delta in (0.01, -0.01):
        plant = HeliPlant(PARAMS, physics_rate_hz=1000.0, state=TRIM.state)
        u = list(TRIM.inputs)
        u[channel] += delta
        plant.advance(0.05, u)          # 10 flapping time constants
        moved = plant.state[state_index]
        assert sign * math.copysign(1.0, delta) * moved > 1e-3, (channel, delta, moved)


def test_trim_is_an_equilibrium_of_the_integrator():
    plant = HeliPlant(PARAMS, physics_rate_hz=1000.0, state=TRIM.state)
    plant.advance(1.0, TRIM.inputs)
    assert max(abs(a - b) for a, b in zip(plant.state, TRIM.state)) < 1e-9


def test_rk4_deterministic_bit_identical():
    rng = np.random.default_rng(7)
    seq = [(TRIM.inputs[0] + 0.01 * rng.normal(), 0.01 * rng.normal(),
            TRIM.inputs[2] + 0.01 * rng.normal(), TRIM.inputs[3] + 0.02 * rng.normal())
           for _ in range(400)]
    wind = [tuple(rng.normal(size=3)) for _ in range(400)]
    runs = []
    for _ in range(2):
        plant = HeliPlant(PARAMS, physics_rate_hz=1000.0, state=TRIM.state)
        for u, w in zip(seq, wind):
            plant.advance(0.005, u, w, (1.0, 0.0, 0.0), (0.0, 0.5, 0.0))
        runs.append(list(plant.state))
    assert runs[0] == runs[1]


def test_advance_equals_repeated_steps():
    a = HeliPlant(PARAMS, physics_rate_hz=1000.0, state=TRIM.state)
    b = HeliPlant(PARAMS, physics_rate_hz=1000.0, state=TRIM.state)
    u = (0.13, 0.01, 0.0, 0.2)
    a.advance(0.005, u, n_substeps=5)
    for _ in range(5):
        b.step(u)
    assert a.state == b.state
    assert a.time_s == pytest.approx(b.time_s)


def _final_state(params, rate_hz, duration_s, state, inputs, rotors_on=True):
    plant = HeliPlant(params, physics_rate_hz=rate_hz, state=state, rotors_on=rotors_on)
    plant.advance(duration_s, inputs)
    return np.array(plant.state)


def test_rk4_convergence_order_about_four():
    # smooth case: full plant with a slow rotor (tau = 0.05 s), off-trim inputs and wind-free
    params = PARAMS.replace(flapping_time_constant_s=0.05)
    s0 = list(TRIM.state)
    s0[3], s0[9], s0[11] = 2.0, 0.2, -0.3
    u = (0.125, 0.01, 0.005, 0.17)
    ref = _final_state(params, 3200.0, 0.4, s0, u)
    errs = [np.max(np.abs(_final_state(params, r, 0.4, s0, u) - ref)) for r in (100.0, 200.0, 400.0)]
    orders = [math.log2(errs[i] / errs[i + 1]) for i in range(2)]
    assert all(3.5 < o < 4.6 for o in orders), (errs, orders)


def test_mass_change_takes_effect():
    plant = HeliPlant(PARAMS, physics_rate_hz=1000.0, state=TRIM.state)
    d_before = plant.derivative(plant.state, TRIM.inputs)
    assert abs(d_before[5]) < 1e-6
    plant.set_mass_properties(15.0, (0.42, 0.57, 0.91))
    assert plant.mass_kg == 15.0
    out = {}
    d_after = plant.derivative(plant.state, TRIM.inputs, out=out)
    fz = out['force_total_n'][2] + 0.0
    g = PARAMS.gravity_m_s2
    expected = fz / 15.0 + g * math.cos(TRIM.state[6]) * math.cos(TRIM.state[7])
    assert d_after[5] == pytest.approx(expected, rel=1e-12)
    assert d_after[5] < -9.0          # half the mass, same thrust: ~ -g upward
    # moments act on the new inertia
    u = list(TRIM.inputs)
    plant.set_mass_properties(15.0, (0.51 / 2.0, 0.69, 1.26))
    plant.set_state(TRIM.state)
    mom = {}
    d = plant.derivative(plant.state, u, moment_body_nm=(1.0, 0.0, 0.0), out=mom)
    assert d[9] == pytest.approx(mom['moment_total_nm'][0] / (0.51 / 2.0), rel=1e-12)
    with pytest.raises(ValueError, match='mass_kg'):
        plant.set_mass_properties(0.0, (1.0, 1.0, 1.0))
    with pytest.raises(ValueError, match='Iyy'):
        plant.set_mass_properties(1.0, (1.0, -1.0, 1.0))


def test_headwind_at_hover_gives_drag_toward_the_wind_direction():
    plant = HeliPlant(PARAMS, state=TRIM.state)
    out = {}
    headwind = (-5.0, 0.0, 0.0)     # air moves south; helicopter faces north (yaw 0)
    d = plant.derivative(TRIM.state, TRIM.inputs, wind_ned=headwind, out=out)
    assert out['air_velocity_body_m_s'][0] == pytest.approx(5.0, rel=1e-2)
    assert out['force_fuselage_n'][0] < -1.0        # fuselage pushed backwards (south)
    assert out['force_main_rotor_n'][0] < 0.0        # rotor flaps back in the flow
    assert d[3] < 0.0
    # crosswind from the west pushes east; yawed 90 deg the same wind is a headwind
    out = {}
    plant.derivative(TRIM.state, TRIM.inputs, wind_ned=(0.0, 5.0, 0.0), out=out)
    assert out['force_fuselage_n'][1] > 1.0
    s = list(TRIM.state)
    s[8] = math.pi / 2.0
    out = {}
    plant.derivative(s, TRIM.inputs, wind_ned=(0.0, -5.0, 0.0), out=out)
    assert out['force_fuselage_n'][0] < -1.0


def test_external_moment_disturbance_acts_on_inertia():
    plant = HeliPlant(PARAMS, state=TRIM.state)
    d0 = plant.derivative(TRIM.state, TRIM.inputs)
    d1 = plant.derivative(TRIM.state, TRIM.inputs, moment_body_nm=(10.0, 0.0, 0.0))
    assert d1[9] - d0[9] == pytest.approx(10.0 / 0.51, rel=1e-12)   # 19.6 rad/s^2


def test_inputs_saturate_at_limits():
    plant = HeliPlant(PARAMS, state=TRIM.state)
    big = plant.derivative(TRIM.state, (TRIM.inputs[0], 0.0, 5.0, TRIM.inputs[3]))
    lim = plant.derivative(TRIM.state, (TRIM.inputs[0], 0.0, PARAMS.lat_cyclic_max_rad,
                                        TRIM.inputs[3]))
    assert big == lim
    with pytest.raises(ValueError, match='collective_rad'):
        plant.step((float('nan'), 0.0, 0.0, 0.0))


@pytest.mark.parametrize('theta, w_axial, v_inplane', [
    (0.12, 0.0, 0.0), (0.12, 3.0, 0.0), (0.12, -3.0, 0.0), (0.10, 0.0, 20.0),
    (-0.15, 0.0, 0.0), (0.05, 1.0, 10.0)])
def test_inflow_iteration_converged(theta, w_axial, v_inplane):
    rho, r, omega = 1.225, 0.923, 195.0
    k = rho * omega * r ** 2 * 5.5 * 2 * 0.075 / 4.0
    c = 2.0 * rho * math.pi * r ** 2
    t, vi = inflow_thrust(k, c, 2.0 / 3.0 * omega * r, theta, w_axial, v_inplane ** 2, 4)
    glauert = c * vi * math.sqrt(v_inplane ** 2 + (vi - w_axial) ** 2)
    assert abs(t - glauert) < 1e-6 * max(1.0, abs(t))


def test_envelope_and_outputs():
    assert check_envelope(TRIM.state) is None
    s = list(TRIM.state)
    s[6] = math.radians(85.0)
    assert 'roll' in check_envelope(s)
    s = list(TRIM.state)
    s[3] = 70.0
    assert 'speed' in check_envelope(s)
    s = list(TRIM.state)
    s[11] = -25.0
    assert 'r_rad_s' in check_envelope(s)
    s = list(TRIM.state)
    s[4] = float('nan')
    assert 'non-finite' in check_envelope(s)
    s = list(TRIM.state)
    s[3], s[8] = 2.0, math.pi / 2.0
    out = plant_outputs(s, 30.0, (0.51, 0.69, 1.26))
    np.testing.assert_allclose(out['velocity_ned_m_s'][:2], (0.0, 2.0 * math.cos(s[7])), atol=1e-9)
    assert out['mass_kg'] == 30.0 and out['euler_rad'][2] == s[8]
