"""Tests of heli_sim_pkg.world.disturbances: timing, payloads, winds, Dryden spectrum and repeatability."""

import math

import numpy as np
import pytest
from scipy.signal import welch

from heli_sim_pkg.world.disturbances import (Dryden, DisturbanceSchedule, DisturbanceSpecError, Gust1Cos,
                                             PayloadRamp, PayloadStep, Pulse, SteadyWind, dryden_parameters,
                                             dryden_psd, make_event)


def test_pulse_is_on_in_half_open_interval_exactly_in_sim_time():
    sch = DisturbanceSchedule([Pulse(5.0, 1.0, moment_body_nm=(10, 10, 10))])
    assert np.all(sch.sample(4.999999).moment_body_nm == 0)
    np.testing.assert_array_equal(sch.sample(5.0).moment_body_nm, [10, 10, 10])
    np.testing.assert_array_equal(sch.sample(5.999999).moment_body_nm, [10, 10, 10])
    assert np.all(sch.sample(6.0).moment_body_nm == 0)
    assert np.all(sch.sample(5.5).force_body_n == 0)


def test_pulses_add_and_scalar_axes_form():
    a = make_event({'type': 'pulse', 'start_s': 1, 'width_s': 2, 'moment_nm': 10, 'axes': ['x', 'z']})
    b = make_event({'type': 'pulse', 'start_s': 2, 'width_s': 2, 'moment_nm': [1, 2, 3],
                    'force_n': 5, 'axes': ['y']})
    sch = DisturbanceSchedule([a, b])
    np.testing.assert_array_equal(sch.sample(1.5).moment_body_nm, [10, 0, 10])
    np.testing.assert_array_equal(sch.sample(2.5).moment_body_nm, [11, 2, 13])
    np.testing.assert_array_equal(sch.sample(2.5).force_body_n, [0, 5, 0])


def test_payload_step_holds_from_start():
    sch = DisturbanceSchedule([PayloadStep(5.0)])
    assert sch.sample(4.99).mass_override_kg is None and sch.sample(4.99).inertia_override_kg_m2 is None
    s = sch.sample(5.0)
    assert s.mass_override_kg == 15.0
    np.testing.assert_allclose(s.inertia_override_kg_m2, [0.42, 0.57, 0.91])
    assert sch.sample(1000.0).mass_override_kg == 15.0


def test_payload_ramp_mass_and_inertia_interpolation():
    r = PayloadRamp(10.0, flow_rate_kg_s=0.5)  # 30 -> 15 kg in 30 s
    assert r.end_s == pytest.approx(40.0)
    sch = DisturbanceSchedule([r])
    assert sch.sample(9.9).mass_override_kg is None
    assert sch.sample(10.0).mass_override_kg == pytest.approx(30.0)
    mid = sch.sample(25.0)
    assert mid.mass_override_kg == pytest.approx(22.5)
    np.testing.assert_allclose(mid.inertia_override_kg_m2, [(0.51 + 0.42) / 2, (0.69 + 0.57) / 2,
                                                            (1.26 + 0.91) / 2])
    end = sch.sample(100.0)
    assert end.mass_override_kg == pytest.approx(15.0)
    np.testing.assert_allclose(end.inertia_override_kg_m2, [0.42, 0.57, 0.91])


def test_overlapping_payload_events_are_refused():
    with pytest.raises(DisturbanceSpecError, match=r'disturbances\[1\]\.start_s.*overlap'):
        DisturbanceSchedule([PayloadRamp(10.0, 0.5), PayloadStep(20.0)])
    with pytest.raises(DisturbanceSpecError, match='overlap'):
        DisturbanceSchedule([PayloadStep(5.0), PayloadStep(5.0)])
    DisturbanceSchedule([PayloadRamp(10.0, 0.5), PayloadStep(40.0)])  # after the ramp: fine


def test_event_after_end_of_run_is_refused():
    with pytest.raises(DisturbanceSpecError, match=r'disturbances\[0\]\.start_s'):
        DisturbanceSchedule([Pulse(12.0, 1.0, moment_body_nm=(1, 0, 0))], horizon_s=10.0)


def test_winds_add_steady_and_1cos_gust_shape():
    g = Gust1Cos([4.0, 0.0, -2.0], start_s=2.0, duration_s=2.0)
    sch = DisturbanceSchedule([SteadyWind([1.0, 2.0, 0.0]), g])
    np.testing.assert_allclose(sch.sample(1.0).wind_ned_m_s, [1, 2, 0])
    np.testing.assert_allclose(sch.sample(3.0).wind_ned_m_s, [5, 2, -2])  # peak at mid-time
    np.testing.assert_allclose(sch.sample(2.5).wind_ned_m_s, [1 + 2, 2, -1])
    np.testing.assert_allclose(sch.sample(4.0).wind_ned_m_s, [1, 2, 0])
    ramp = Gust1Cos([4.0, 0.0, 0.0], 2.0, 2.0, shape='ramp')
    assert ramp.wind(3.0)[0] == pytest.approx(2.0) and ramp.wind(10.0)[0] == 4.0


def test_dryden_parameters_low_altitude_formulas():
    lengths, sigmas = dryden_parameters(altitude_m=20 * 0.3048, wind_speed_20ft_m_s=7.7)
    den = 0.177 + 0.000823 * 20
    np.testing.assert_allclose(lengths, [20 / den ** 1.2 * 0.3048] * 2 + [20 * 0.3048])
    np.testing.assert_allclose(sigmas, [0.77 / den ** 0.4] * 2 + [0.77])


def test_dryden_spectrum_matches_model_psd():
    """Welch PSD of a long seeded sample vs the model PSD.

    3000 s at 50 Hz (T_u = L_u/V = 2.4 s, T_w = 0.33 s), Welch with 4096-point segments;
    PSD averaged over five log-spaced bands 0.2-5 Hz (well below the 25 Hz Nyquist), each
    within 12 % of the model; standard deviations within 5 % of sigma.
    """
    dt = 0.02
    d = Dryden(airspeed_m_s=15.0, altitude_m=5.0, wind_speed_20ft_m_s=10.0, dt_s=dt)
    uvw = d.generate_components(int(3000 / dt), np.random.default_rng(1234))
    for j, comp in enumerate('uvw'):
        f, p = welch(uvw[:, j], fs=1.0 / dt, nperseg=4096)
        model = 2.0 * math.pi * dryden_psd(2.0 * math.pi * f, d.lengths_m[j], d.sigmas_m_s[j],
                                           d.airspeed_m_s, comp)  # per Hz, one-sided
        edges = np.logspace(np.log10(0.2), np.log10(5.0), 6)
        for lo, hi in zip(edges, edges[1:]):
            band = (f >= lo) & (f < hi)
            ratio = p[band].mean() / model[band].mean()
            assert abs(ratio - 1.0) < 0.12, (comp, lo, hi, ratio)
        assert np.std(uvw[:, j]) == pytest.approx(d.sigmas_m_s[j], rel=0.05)


def test_dryden_schedule_repeats_bit_for_bit_and_is_order_independent():
    spec = {'type': 'dryden', 'airspeed_m_s': 5.0, 'altitude_m': 10.0, 'wind_speed_20ft_m_s': 7.7}
    a = DisturbanceSchedule([make_event(spec)], seed=7, horizon_s=30.0)
    b = DisturbanceSchedule([make_event(spec)], seed=7, horizon_s=30.0)
    c = DisturbanceSchedule([make_event(spec)], seed=8, horizon_s=30.0)
    ts = np.linspace(0.0, 29.99, 997)
    wa = np.array([a.sample(t).wind_ned_m_s for t in ts])
    wb = np.array([b.sample(t).wind_ned_m_s for t in ts[::-1]])[::-1]  # reversed order
    assert np.array_equal(wa, wb)
    assert not np.array_equal(wa, np.array([c.sample(t).wind_ned_m_s for t in ts]))
    assert np.all(a.sample(30.0).wind_ned_m_s == 0)  # off at the end (half-open)
    assert np.any(wa != 0)


@pytest.mark.parametrize('spec, path', [
    ({'type': 'pulse', 'start_s': 5, 'width_s': -1, 'moment_nm': 10}, 'disturbances[3].width_s'),
    ({'type': 'pulse', 'start_s': -5, 'width_s': 1, 'moment_nm': 10}, 'disturbances[3].start_s'),
    ({'type': 'pulse', 'start_s': 5, 'width_s': 1}, 'disturbances[3].moment_nm'),
    ({'type': 'pulse', 'start_s': 5, 'width_s': 1, 'moment_nm': 1, 'axes': ['q']},
     'disturbances[3].axes'),
    ({'type': 'pulse', 'start_s': 5, 'width_s': 1, 'moment': 10}, 'disturbances[3].moment'),
    ({'type': 'tornado', 'start_s': 5}, 'disturbances[3].type'),
    ({'type': 'dryden', 'airspeed_m_s': 5, 'altitude_m': 10}, 'disturbances[3].wind_speed_20ft_m_s'),
    ({'type': 'payload_ramp', 'start_s': 1, 'flow_rate_kg_s': '1 kg/s'},
     'disturbances[3].flow_rate_kg_s'),
    ({'type': 'gust_1cos', 'amplitude_ned_m_s': [1, 0, 0], 'start_s': 1},
     'disturbances[3].duration_s'),
])
def test_event_spec_errors_name_the_field(spec, path):
    with pytest.raises(DisturbanceSpecError) as info:
        make_event(spec, index=3)
    assert info.value.path == path
    assert str(info.value).startswith(path)


def _bits_equal(a, b):
    a, b = np.asarray(a, dtype=float), np.asarray(b, dtype=float)
    return a.shape == b.shape and a.tobytes() == b.tobytes()


def test_sample_table_is_sample_at_every_time_bit_for_bit():
    """The compiled runner's disturbance table: every event kind, overlapping pulses, negative
    amplitudes, a payload step after a ramp, times on the events' edges."""
    events = [make_event(s, i) for i, s in enumerate([
        {'type': 'pulse', 'start_s': 0.5, 'width_s': 1.0, 'moment_nm': [10.0, -3.0, 0.0]},
        {'type': 'pulse', 'start_s': 1.0, 'width_s': 0.25, 'force_n': -7.5, 'axes': ['x', 'z']},
        {'type': 'steady_wind', 'wind_ned_m_s': [-2.0, 1.0, 0.0], 'start_s': 0.2, 'end_s': 2.0},
        {'type': 'gust_1cos', 'amplitude_ned_m_s': [-4.0, 0.0, 1.5], 'start_s': 0.3,
         'duration_s': 0.6, 'shape': 'ramp'},
        {'type': 'dryden', 'airspeed_m_s': 5.0, 'altitude_m': 10.0, 'wind_speed_20ft_m_s': 7.7,
         'start_s': 0.1, 'end_s': 2.2},
        {'type': 'payload_ramp', 'start_s': 0.4, 'flow_rate_kg_s': 10.0},
        {'type': 'payload_step', 'start_s': 2.5, 'mass_kg': 20.0},
    ])]
    sched = DisturbanceSchedule(events, seed=3, horizon_s=3.0)
    t = np.arange(601, dtype=np.int64) * 5_000_000 * 1e-9
    t = np.concatenate([t, [0.5, 1.5, 1.25, 2.0, 0.9, 2.5]])
    wind, force, moment, mass, inertia = sched.sample_table(t)
    for k, tk in enumerate(t):
        d = sched.sample(float(tk))
        assert _bits_equal(wind[k], d.wind_ned_m_s), tk
        assert _bits_equal(force[k], d.force_body_n), tk
        assert _bits_equal(moment[k], d.moment_body_nm), tk
        if d.mass_override_kg is None:
            assert np.isnan(mass[k]) and np.all(np.isnan(inertia[k])), tk
        else:
            assert _bits_equal(mass[k], d.mass_override_kg), tk
            assert _bits_equal(inertia[k], d.inertia_override_kg_m2), tk
    # the table covers what it claims: both pulses on together, the ramp, then the step
    assert np.any((force[:, 0] != 0.0) & (moment[:, 0] != 0.0))
    assert len(np.unique(mass[~np.isnan(mass)])) > 50 and mass[-1] == 20.0
    assert np.all(wind[:20, 0] == 0.0) and np.any(wind[:, 0] < -2.0)
