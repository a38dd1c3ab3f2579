"""Hover trim and control effectiveness (heli_sim_pkg.plant.trim, .effectiveness)."""

import math

import pytest

from heli_sim_pkg.plant import HeliPlant, control_effectiveness, load_params, trim_hover

PARAMS = load_params()


@pytest.mark.parametrize('kwargs', [
    {},
    {'yaw_rad': 1.0, 'position_ned': (3.0, -2.0, -10.0)},
    {'wind_ned': (-5.0, 2.0, 0.0)},
    {'mass_kg': 15.0},
])
def test_hover_trim_residual_below_1e6_of_weight(kwargs):
    trim = trim_hover(PARAMS, **kwargs)
    assert trim.relative_residual < 1e-6
    mass = kwargs.get('mass_kg', PARAMS.mass_kg)
    plant = HeliPlant(PARAMS, state=trim.state)
    plant.set_mass_properties(mass, PARAMS.inertia_diag_kg_m2)
    d = plant.derivative(trim.state, trim.inputs, wind_ned=kwargs.get('wind_ned', (0, 0, 0)))
    weight = mass * PARAMS.gravity_m_s2
    assert max(abs(mass * d[i]) for i in (3, 4, 5)) < 1e-6 * weight
    inertia = PARAMS.inertia_diag_kg_m2
    assert max(abs(inertia[k] * d[9 + k]) for k in range(3)) < 1e-6 * weight
    assert abs(trim.state[8] - kwargs.get('yaw_rad', 0.0)) == 0.0


def test_trim_attitude_is_not_level_and_loads_are_plausible():
    trim = trim_hover(PARAMS)
    phi = trim.state[6]
    # tail rotor pushes the tail left -> the helicopter hovers rolled right
    assert math.radians(0.5) < phi < math.radians(8.0)
    assert trim.tail_rotor_thrust_n > 0.0
    weight = PARAMS.mass_kg * PARAMS.gravity_m_s2
    assert weight < trim.main_rotor_thrust_n < 1.1 * weight     # + fuselage download
    assert trim.main_rotor_torque_nm == pytest.approx(trim.tail_rotor_thrust_n
                                                      * PARAMS.tail_rotor_arm_m, rel=1e-6)
    assert PARAMS.collective_min_rad < trim.inputs[0] < PARAMS.collective_max_rad
    # headwind -> nose down into the wind
    assert trim_hover(PARAMS, wind_ned=(-5.0, 0.0, 0.0)).state[7] < -0.005


def test_control_effectiveness_signs_and_analytic_values():
    trim = trim_hover(PARAMS)
    eff = control_effectiveness(PARAMS, trim)
    for ch in ('roll', 'pitch', 'yaw', 'vertical'):
        assert eff.quasi_steady[ch] > 0.0
    assert eff.instantaneous['roll'] == 0.0 and eff.instantaneous['pitch'] == 0.0
    k_hub = PARAMS.main_rotor_hub_stiffness_nm_rad + trim.main_rotor_thrust_n * PARAMS.main_rotor_hub_height_m
    assert eff.quasi_steady['roll'] == pytest.approx(k_hub * PARAMS.lat_cyclic_to_flap_rad_rad
                                                     / PARAMS.inertia_xx_kg_m2, rel=0.02)
    assert eff.quasi_steady['pitch'] == pytest.approx(k_hub * PARAMS.lon_cyclic_to_flap_rad_rad
                                                      / PARAMS.inertia_yy_kg_m2, rel=0.02)
    # yaw and vertical act directly (no flapping in between)
    assert eff.instantaneous['yaw'] == pytest.approx(eff.quasi_steady['yaw'], rel=1e-6)
    gains = eff.blade_pitch_gain({'roll': 1.54, 'pitch': 0.39, 'yaw': 0.65})
    assert gains['roll'] == pytest.approx(1.54 / eff.quasi_steady['roll'])
    with pytest.raises(ValueError, match='unknown channel'):
        eff.blade_pitch_gain({'heave': 1.0})


def test_quasi_steady_b_matches_simulated_response():
    trim = trim_hover(PARAMS)
    eff = control_effectiveness(PARAMS, trim)
    plant = HeliPlant(PARAMS, physics_rate_hz=2000.0, state=trim.state)
    u = list(trim.inputs)
    u[2] += 1e-3
    plant.advance(0.04, u)     # 8 tau: flapping settled, rates still small
    d = plant.derivative(plant.state, u)
    b_qs = eff.quasi_steady['roll']
    # settled flapping b1s = B_lat d_lat - tau p: the rotor's rate damping (Gavrilets)
    expected = b_qs * 1e-3 - b_qs * PARAMS.tau_flap_s * plant.state[9] / PARAMS.lat_cyclic_to_flap_rad_rad
    assert d[9] == pytest.approx(expected, rel=0.01)
