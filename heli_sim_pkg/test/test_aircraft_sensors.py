"""Sensor models (aircraft/sensors.py): noise statistics against the spec, seeds, latency, bad specs."""

import math
from types import SimpleNamespace as NS

import numpy as np
import pytest
from scipy import signal

from heli_sim_pkg.aircraft.sensors import (Altimeter, AltimeterReading, DelayLine, Gnss, GnssFix,
                                           Imu, make_rng, specific_force_body, wrap_pi)
from heli_sim_pkg.plant import HeliPlant, load_params, trim_hover

RATE_HZ = 200.0
DT_S = 1.0 / RATE_HZ
# ADIS16448-class figures (docs/sensors.md, realism-figures.md)
GYRO = dict(noise_density=3.4e-4, bias_random_walk=3.9e-5, bias_correlation_time_s=1000.0,
            turn_on_bias_sigma=8.7e-3)
ACCEL = dict(noise_density=4.0e-3, bias_random_walk=6.0e-3, bias_correlation_time_s=300.0,
             turn_on_bias_sigma=0.196)


def imu_spec(gyro=None, accel=None, rate_hz=RATE_HZ):
    return NS(rate_hz=rate_hz, gyro=NS(**dict(GYRO, **(gyro or {}))),
              accel=NS(**dict(ACCEL, **(accel or {}))))


def gnss_spec(**kw):
    base = dict(rate_hz=10.0, latency_s=0.05, horizontal_sigma_m=0.01, vertical_sigma_m=0.02,
                velocity_sigma_m_s=0.03, vertical_velocity_sigma_m_s=0.05, heading_sigma_rad=0.005)
    base.update(kw)
    return NS(**base)


def alt_spec(**kw):
    base = dict(rate_hz=50.0, latency_s=0.02, sigma_m=0.05)
    base.update(kw)
    return NS(**base)


WHITE_ONLY = dict(bias_random_walk=0.0, turn_on_bias_sigma=0.0)


def imu_errors(spec, n, seed=0):
    """(n, 6) measurement errors (gyro xyz, accel xyz) of an IMU at rest and their true biases."""
    imu = Imu(spec, DT_S, make_rng(seed, 'imu'))
    err = np.empty((n, 6))
    bias = np.empty((n, 6))
    zero, f = (0.0, 0.0, 0.0), (0.0, 0.0, -9.80665)
    for i in range(n):
        g, a = imu.sample(zero, f)
        err[i, :3] = g
        err[i, 3:] = (a[0] - f[0], a[1] - f[1], a[2] - f[2])
        bias[i, :3] = imu.gyro_bias
        bias[i, 3:] = imu.accel_bias
    return err, bias


def overlapping_allan_deviation(y, dt_s, m_list):
    """Overlapping Allan deviation of rate samples ``y`` (IEEE Std 952 / 1554 form)."""
    theta = np.concatenate(([0.0], np.cumsum(y) * dt_s))
    out = []
    for m in m_list:
        tau = m * dt_s
        d = theta[2 * m:] - 2.0 * theta[m:-m] + theta[:-2 * m]
        out.append(math.sqrt(np.mean(d * d) / (2.0 * tau * tau)))
    return np.array(out)


def loglog_slope(x, y):
    return np.polyfit(np.log(x), np.log(y), 1)[0]


# ---------------------------------------------------------------- white noise
@pytest.fixture(scope='module')
def white():
    spec = imu_spec(gyro=WHITE_ONLY, accel=WHITE_ONLY)
    err, _ = imu_errors(spec, 2 ** 15, seed=3)
    return err


def test_white_noise_sigma_is_density_times_sqrt_rate(white):
    expected = [GYRO['noise_density'] * math.sqrt(RATE_HZ)] * 3 + \
               [ACCEL['noise_density'] * math.sqrt(RATE_HZ)] * 3
    sigma = white.std(axis=0)
    np.testing.assert_allclose(sigma, expected, rtol=0.10)
    assert np.all(np.abs(white.mean(axis=0)) < 4.0 * np.array(expected) / math.sqrt(len(white)))


def test_white_noise_psd_is_flat_at_the_density(white):
    # one-sided PSD of discrete white noise of a two-sided density N: 2 N^2 at every frequency
    f, pxx = signal.welch(white, fs=RATE_HZ, nperseg=256, axis=0)
    band = (f >= 1.0) & (f <= 90.0)
    for col, dens in enumerate([GYRO['noise_density']] * 3 + [ACCEL['noise_density']] * 3):
        p = pxx[band, col] / (2.0 * dens ** 2)
        assert abs(p.mean() - 1.0) < 0.05
        lo, hi = p[: len(p) // 2].mean(), p[len(p) // 2:].mean()
        assert abs(lo / hi - 1.0) < 0.10          # flat: no slope across the band
        assert np.all(np.abs(p - 1.0) < 0.35)     # every bin (~256 averages)


def test_allan_deviation_of_white_noise_has_slope_minus_half(white):
    m = np.unique(np.logspace(0, 2.7, 12).astype(int))
    tau = m * DT_S
    for col, dens in ((0, GYRO['noise_density']), (4, ACCEL['noise_density'])):
        adev = overlapping_allan_deviation(white[:, col], DT_S, m)
        assert loglog_slope(tau, adev) == pytest.approx(-0.5, abs=0.05)
        # white noise: sigma_A(tau) = N / sqrt(tau)
        np.testing.assert_allclose(adev[:6], dens / np.sqrt(tau[:6]), rtol=0.10)


# ---------------------------------------------------------------- bias
def test_allan_deviation_rises_with_slope_plus_half_for_the_bias_random_walk():
    # random walk K, negligible white noise, correlation time >> record: sigma_A = K sqrt(tau/3)
    k_rw = 1.0e-3
    spec = imu_spec(gyro=dict(noise_density=1e-5, bias_random_walk=k_rw, turn_on_bias_sigma=0.0,
                              bias_correlation_time_s=1.0e6), accel=WHITE_ONLY)
    err, _ = imu_errors(spec, 80_000, seed=5)          # 400 s
    m = np.array([1000, 2000, 4000, 8000])              # tau 5 .. 40 s
    tau = m * DT_S
    for col in range(3):
        adev = overlapping_allan_deviation(err[:, col], DT_S, m)
        assert loglog_slope(tau, adev) == pytest.approx(0.5, abs=0.2)
        np.testing.assert_allclose(adev, k_rw * np.sqrt(tau / 3.0), rtol=0.5)
    # realistic figures: white at short tau, the walk takes over: sigma_A rises at long tau
    err, _ = imu_errors(imu_spec(accel=dict(turn_on_bias_sigma=0.0)), 80_000, seed=6)
    m = np.array([2, 20, 200, 2000, 8000])
    adev = overlapping_allan_deviation(err[:, 3], DT_S, m)
    assert adev[1] < adev[0] and adev[2] < adev[1]     # white region: falling
    assert adev[4] > adev[3] > adev[2]                 # bias random walk region: rising


def test_gauss_markov_bias_has_the_stationary_variance():
    # first-order Gauss-Markov driven by K: stationary sigma = K sqrt(T/2)
    k_rw, tc = 2.0e-3, 0.5
    spec = imu_spec(gyro=dict(noise_density=0.0, bias_random_walk=k_rw, turn_on_bias_sigma=0.0,
                              bias_correlation_time_s=tc), accel=WHITE_ONLY)
    _, bias = imu_errors(spec, 40_000, seed=7)          # 200 s = 400 correlation times
    np.testing.assert_allclose(bias[:, :3].std(axis=0), k_rw * math.sqrt(tc / 2.0), rtol=0.15)
    # lag-1 autocorrelation = exp(-dt/T)
    b = bias[:, 0] - bias[:, 0].mean()
    assert np.dot(b[1:], b[:-1]) / np.dot(b, b) == pytest.approx(math.exp(-DT_S / tc), abs=0.01)


def test_turn_on_bias_is_drawn_once_and_has_the_spec_sigma():
    spec = imu_spec(gyro=dict(noise_density=0.0, bias_random_walk=0.0),
                    accel=dict(noise_density=0.0, bias_random_walk=0.0))
    err, _ = imu_errors(spec, 50, seed=11)
    assert np.all(err == err[0])                        # constant over the run
    imu = Imu(spec, DT_S, make_rng(11, 'imu'))
    np.testing.assert_array_equal(err[0, :3], imu.gyro_turn_on_bias)
    draws = np.array([Imu(spec, DT_S, make_rng(s, 'imu')).gyro_turn_on_bias
                      + Imu(spec, DT_S, make_rng(s, 'imu')).accel_turn_on_bias
                      for s in range(300)])
    np.testing.assert_allclose(draws[:, :3].std(), GYRO['turn_on_bias_sigma'], rtol=0.10)
    np.testing.assert_allclose(draws[:, 3:].std(), ACCEL['turn_on_bias_sigma'], rtol=0.10)


# ---------------------------------------------------------------- determinism
def test_seeds_repeat_bit_for_bit_and_differ_between_seeds_and_streams():
    spec = imu_spec()
    a, _ = imu_errors(spec, 3000, seed=42)
    b, _ = imu_errors(spec, 3000, seed=42)
    c, _ = imu_errors(spec, 3000, seed=43)
    assert np.array_equal(a, b)
    assert not np.any(a == c)
    x = make_rng(42, 'imu').standard_normal(8)
    assert np.array_equal(x, make_rng(42, 'imu').standard_normal(8))
    assert not np.any(x == make_rng(42, 'gnss').standard_normal(8))
    with pytest.raises(ValueError, match='seed'):
        make_rng(-1, 'imu')


def test_gnss_and_altimeter_repeat_bit_for_bit():
    def run(seed):
        g = Gnss(gnss_spec(), RATE_HZ, make_rng(seed, 'gnss'))
        a = Altimeter(alt_spec(), RATE_HZ, make_rng(seed, 'altimeter'))
        out = []
        for k in range(400):
            out.append(g.step(k, (k * 0.01, 1.0, -5.0), (1.0, 0.0, 0.0), 0.2))
            out.append(a.step(k, -5.0))
        return out
    assert run(1) == run(1)
    assert run(1) != run(2)


# ---------------------------------------------------------------- GNSS / altimeter timing
@pytest.mark.parametrize('rate_hz,latency_s', [(10.0, 0.05), (10.0, 0.0), (20.0, 0.15), (5.0, 0.1)])
def test_gnss_latency_of_d_steps_delivers_sample_k_at_step_k_plus_d(rate_hz, latency_s):
    zero = dict(horizontal_sigma_m=0.0, vertical_sigma_m=0.0, velocity_sigma_m_s=0.0,
                vertical_velocity_sigma_m_s=0.0, heading_sigma_rad=0.0)
    gnss = Gnss(gnss_spec(rate_hz=rate_hz, latency_s=latency_s, **zero), RATE_HZ, make_rng(0, 'gnss'))
    dec, d = round(RATE_HZ / rate_hz), round(latency_s * RATE_HZ)
    assert (gnss.decimation, gnss.latency_steps) == (dec, d)
    delivered = {}
    for k in range(7, 500):                    # any first step; consecutive afterwards
        fix = gnss.step(k, (float(k), 2.0 * k, -3.0), (0.5 * k, 0.0, 1.0), 0.001 * k)
        if fix is not None:
            delivered[k] = fix
    expected = [m + d for m in range(7, 500) if m % dec == 0 and m + d < 500]
    assert sorted(delivered) == expected
    for k, fix in delivered.items():
        m = k - d
        assert fix == GnssFix(m, (float(m), 2.0 * m, -3.0), (0.5 * m, 0.0, 1.0), 0.001 * m)


def test_altimeter_latency_and_decimation():
    alt = Altimeter(alt_spec(sigma_m=0.0), RATE_HZ, make_rng(0, 'altimeter'))
    assert (alt.decimation, alt.latency_steps) == (4, 4)
    got = {k: alt.step(k, -0.1 * k) for k in range(100)}
    got = {k: r for k, r in got.items() if r is not None}
    assert sorted(got) == list(range(4, 100, 4))
    assert all(r == AltimeterReading(k - 4, pytest.approx(0.1 * (k - 4))) for k, r in got.items())


def test_gnss_steps_must_be_consecutive():
    gnss = Gnss(gnss_spec(), RATE_HZ, make_rng(0, 'gnss'))
    gnss.step(0, (0, 0, 0), (0, 0, 0), 0.0)
    with pytest.raises(ValueError, match='every state step'):
        gnss.step(2, (0, 0, 0), (0, 0, 0), 0.0)


def test_gnss_noise_sigmas_and_heading_wrap():
    spec = gnss_spec(latency_s=0.0, heading_sigma_rad=0.05)
    gnss = Gnss(spec, RATE_HZ, make_rng(9, 'gnss'))
    err, heading = [], []
    for k in range(0, 40_000):
        fix = gnss.step(k, (1.0, 2.0, -3.0), (0.1, 0.2, 0.3), math.pi - 0.01)
        if fix is not None:
            err.append(np.subtract(fix.position_ned_m + fix.velocity_ned_m_s,
                                   (1.0, 2.0, -3.0, 0.1, 0.2, 0.3)))
            heading.append(fix.heading_rad)
    err, heading = np.array(err), np.array(heading)
    assert len(err) == 2000
    np.testing.assert_allclose(err.std(axis=0), [0.01, 0.01, 0.02, 0.03, 0.03, 0.05], rtol=0.10)
    assert np.all((heading > -math.pi) & (heading <= math.pi))
    assert np.any(heading < 0.0)               # wrapped across +-pi
    dpsi = np.array([wrap_pi(h - (math.pi - 0.01)) for h in heading])
    assert dpsi.std() == pytest.approx(0.05, rel=0.10)
    assert wrap_pi(math.pi) == math.pi and wrap_pi(-math.pi) == math.pi


# ---------------------------------------------------------------- bad specs
@pytest.mark.parametrize('cls,spec,field', [
    (Gnss, gnss_spec(rate_hz=30.0), 'gnss.rate_hz'),
    (Gnss, gnss_spec(rate_hz=400.0), 'gnss.rate_hz'),
    (Gnss, gnss_spec(rate_hz=0.0), 'gnss.rate_hz'),
    (Gnss, gnss_spec(latency_s=0.0525), 'gnss.latency_s'),
    (Gnss, gnss_spec(latency_s=-0.01), 'gnss.latency_s'),
    (Gnss, gnss_spec(horizontal_sigma_m=-1.0), 'gnss.horizontal_sigma_m'),
    (Gnss, gnss_spec(heading_sigma_rad=math.nan), 'gnss.heading_sigma_rad'),
    (Altimeter, alt_spec(rate_hz=70.0), 'altimeter.rate_hz'),
    (Altimeter, alt_spec(latency_s=0.0123), 'altimeter.latency_s'),
    (Altimeter, alt_spec(sigma_m=-0.05), 'altimeter.sigma_m'),
])
def test_bad_sensor_specs_raise_naming_the_field(cls, spec, field):
    with pytest.raises(ValueError, match=field.replace('.', r'\.')):
        cls(spec, RATE_HZ, make_rng(0, 'x'))


@pytest.mark.parametrize('spec,dt,field', [
    (imu_spec(rate_hz=400.0), DT_S, 'imu.rate_hz'),
    (imu_spec(gyro=dict(noise_density=-1e-4)), DT_S, 'imu.gyro.noise_density'),
    (imu_spec(accel=dict(bias_correlation_time_s=0.0)), DT_S, 'imu.accel.bias_correlation_time_s'),
    (imu_spec(accel=dict(turn_on_bias_sigma=math.inf)), DT_S, 'imu.accel.turn_on_bias_sigma'),
])
def test_bad_imu_specs_raise_naming_the_field(spec, dt, field):
    with pytest.raises(ValueError, match=field.replace('.', r'\.')):
        Imu(spec, dt, make_rng(0, 'imu'))


# ---------------------------------------------------------------- delay line, specific force
def test_delay_line_returns_the_item_of_d_pushes_ago():
    line = DelayLine(3, 'init')
    assert [line.push(k) for k in range(6)] == ['init'] * 3 + [0, 1, 2]
    assert [DelayLine(0, None).push(k) for k in range(3)] == [0, 1, 2]
    with pytest.raises(ValueError, match='d_steps'):
        DelayLine(1.5, None)


def test_specific_force_is_the_aerodynamic_force_over_mass():
    params = load_params()
    trim = trim_hover(params)
    plant = HeliPlant(params, 1000.0, trim.state)
    inputs = (trim.inputs[0] + 0.01, 0.02, trim.inputs[2] - 0.01, trim.inputs[3])
    plant.advance(0.3, inputs)                  # moving, rotating, tilted
    out = {}
    d = plant.derivative(plant.state, inputs, out=out)
    f = specific_force_body(plant.state, d, params.gravity_m_s2)
    np.testing.assert_allclose(f, np.array(out['force_total_n']) / params.mass_kg, atol=1e-12)
    # at hover trim: -g along the thrust (body z), about 1 g in magnitude
    d0 = plant.derivative(trim.state, trim.inputs)
    f0 = specific_force_body(trim.state, d0, params.gravity_m_s2)
    assert math.hypot(*f0) == pytest.approx(params.gravity_m_s2, rel=1e-3)
    # free fall without drag: the accelerometer reads zero
    no_drag = params.replace(fuselage_area_x_m2=0.0, fuselage_area_y_m2=0.0, fuselage_area_z_m2=0.0)
    falling = HeliPlant(no_drag, 1000.0, trim.state, rotors_on=False)
    falling.advance(0.2, trim.inputs)
    d = falling.derivative(falling.state, trim.inputs)
    assert max(abs(x) for x in specific_force_body(falling.state, d, params.gravity_m_s2)) < 1e-12


def test_sensors_accept_the_shipped_realistic_profile():
    from heli_sim_pkg.aircraft.profile import load_profile
    prof = load_profile('realistic')
    imu = Imu(prof.imu, 1.0 / prof.imu.rate_hz, make_rng(0, 'imu'))
    gnss = Gnss(prof.gnss, prof.imu.rate_hz, make_rng(0, 'gnss'))
    alt = Altimeter(prof.altimeter, prof.imu.rate_hz, make_rng(0, 'altimeter'))
    assert imu.gyro_sigma == pytest.approx(prof.imu.gyro.noise_density * math.sqrt(prof.imu.rate_hz))
    assert (gnss.decimation, gnss.latency_steps) == (20, 10)
    assert (alt.decimation, alt.latency_steps) == (4, 4)


# ---------------------------------------------------------------- the noise streams, draw by draw
# (issue 24, mutation testing: the statistics above cannot see one noise component read from the
# wrong column or with the wrong sign; these replay the documented stream with numpy directly)
def _stream(seed, name):
    """The documented generator of a stream: PCG64(SeedSequence([seed, crc32(name)]))."""
    import zlib
    return np.random.Generator(np.random.PCG64(np.random.SeedSequence([seed, zlib.crc32(name.encode())])))


def test_imu_samples_are_the_documented_draws_column_by_column():
    """Turn-on biases from 6 normals, then 12 per sample: gyro noise (0-2), gyro bias step (3-5),
    accel noise (6-8), accel bias step (9-11); every axis its own column, added, not subtracted."""
    spec = imu_spec(gyro=dict(bias_correlation_time_s=2.0), accel=dict(bias_correlation_time_s=3.0))
    imu = Imu(spec, DT_S, make_rng(7, 'imu'))
    rng = _stream(7, 'imu')
    on = rng.standard_normal(6)
    rows = rng.standard_normal((1024, 12))
    sig = np.r_[[GYRO['noise_density'] * math.sqrt(RATE_HZ)] * 3,
                [ACCEL['noise_density'] * math.sqrt(RATE_HZ)] * 3]
    tc = np.r_[[2.0] * 3, [3.0] * 3]
    walk = np.r_[[GYRO['bias_random_walk']] * 3, [ACCEL['bias_random_walk']] * 3]
    phi = np.exp(-DT_S / tc)
    sb = walk * np.sqrt(tc / 2.0 * (1.0 - phi ** 2))
    bias = np.r_[GYRO['turn_on_bias_sigma'] * on[:3], ACCEL['turn_on_bias_sigma'] * on[3:]]
    gm = np.zeros(6)
    w, f = np.array([0.1, -0.2, 0.3]), np.array([0.5, -0.7, -9.8])
    for i in range(6):
        gyro, accel = imu.sample(tuple(w), tuple(f))
        n = rows[i]
        want = np.r_[w, f] + bias + gm + sig * np.r_[n[0:3], n[6:9]]
        np.testing.assert_allclose(np.r_[gyro, accel], want, rtol=1e-12, atol=1e-15)
        np.testing.assert_allclose(np.r_[imu.gyro_bias, imu.accel_bias], bias + gm, rtol=1e-12,
                                   atol=1e-15)
        gm = phi * gm + sb * np.r_[n[3:6], n[9:12]]


def test_gnss_fixes_are_the_documented_draws_column_by_column():
    """7 normals per fix: N E D position, N E D velocity, heading (each its own column)."""
    spec = gnss_spec(latency_s=0.0, heading_sigma_rad=0.01)
    gnss = Gnss(spec, RATE_HZ, make_rng(5, 'gnss'))
    rows = _stream(5, 'gnss').standard_normal((1024, 7))
    sig = np.array([0.01, 0.01, 0.02, 0.03, 0.03, 0.05, 0.01])
    p, v, yaw = np.array([1.0, 2.0, -3.0]), np.array([0.4, -0.5, 0.6]), 0.3
    fixes = [f for f in (gnss.step(k, tuple(p), tuple(v), yaw) for k in range(100)) if f is not None]
    assert len(fixes) == 5
    for fix, n in zip(fixes, rows):
        want = np.r_[p, v, yaw] + sig * n
        got = np.r_[fix.position_ned_m, fix.velocity_ned_m_s, fix.heading_rad]
        np.testing.assert_allclose(got, want, rtol=1e-12, atol=1e-15)


def test_sampled_sensor_errors_name_the_parameter():
    with pytest.raises(ValueError, match=r'^gnss state_rate_hz: '):
        Gnss(gnss_spec(), 0.0, make_rng(0, 'gnss'))
    with pytest.raises(ValueError, match=r'^altimeter state_rate_hz: '):
        Altimeter(alt_spec(), -1.0, make_rng(0, 'altimeter'))
    gnss = Gnss(gnss_spec(), RATE_HZ, make_rng(0, 'gnss'))
    with pytest.raises(ValueError, match=r'^gnss step: k = 0\.5 must be an integer$'):
        gnss.step(0.5, (0, 0, 0), (0, 0, 0), 0.0)
    with pytest.raises(ValueError, match=r'^gnss step: k = True must be an integer$'):
        gnss.step(True, (0, 0, 0), (0, 0, 0), 0.0)
    gnss.step(3, (0, 0, 0), (0, 0, 0), 0.0)
    with pytest.raises(ValueError, match=r'^gnss step: k = 5 after k = 3: step\(\) must be called'):
        gnss.step(5, (0, 0, 0), (0, 0, 0), 0.0)
    alt = Altimeter(alt_spec(), RATE_HZ, make_rng(0, 'altimeter'))
    with pytest.raises(ValueError, match=r'^altimeter step: k = 1\.5 must be an integer$'):
        alt.step(1.5, -1.0)


def test_imu_errors_name_the_parameter():
    with pytest.raises(ValueError, match=r'^imu dt_s: '):
        Imu(imu_spec(), 0.0, make_rng(0, 'imu'))
    with pytest.raises(ValueError, match=r'^imu\.rate_hz: '):
        Imu(imu_spec(rate_hz=-200.0), DT_S, make_rng(0, 'imu'))
    with pytest.raises(ValueError, match=r'^imu\.rate_hz: 400\.0 Hz does not match the sample '
                                         r'interval dt_s = 0\.005 s'):
        Imu(imu_spec(rate_hz=400.0), DT_S, make_rng(0, 'imu'))
    for axis, field in [('gyro', 'bias_random_walk'), ('accel', 'noise_density'),
                        ('gyro', 'bias_correlation_time_s'), ('gyro', 'turn_on_bias_sigma'),
                        ('accel', 'bias_random_walk')]:
        with pytest.raises(ValueError, match=rf'^imu\.{axis}\.{field}: '):
            Imu(imu_spec(**{axis: {field: -1.0}}), DT_S, make_rng(0, 'imu'))
