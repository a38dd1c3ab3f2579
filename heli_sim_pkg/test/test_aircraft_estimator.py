"""Flight estimator (aircraft/estimator.py) on a truth trajectory of the real plant.

The trajectory: HeliPlant from trim_hover, held by a simple truth-feedback stabiliser (PD on
attitude, position and height, only to make the aircraft move and tilt: +-3 m, +-6 deg, yaw
+-30 deg); sensors with the ADIS16448-class / RTK figures of docs/sensors.md.

Bounds (derivations in docs/sensors.md, "Accuracy"):
* roll/pitch: an accelerometer bias b tilts any attitude estimate by ~b/g (unobservable in
  near-hover); after removing that predicted tilt the error floor is the GNSS velocity noise
  through the tilt correction, ~k_P T sigma_v / (T g) = 0.09 deg, plus the gyro-bias transient;
  bound 0.35 deg. Yaw: heading noise 0.3 deg * sqrt(k_P T / 2) = 0.05 deg + bias transient: 0.5 deg.
* position: of the order of the GNSS sigma (1 cm horizontal, 2 cm vertical); velocity below 0.6x
  the GNSS velocity sigma (3 cm/s; the steady-state Kalman filter predicts 1.2 cm/s).
* body rate: the gyro's white noise through the 40 Hz Butterworth (equivalent noise bandwidth
  1.11 f_c) plus the filter lag.
"""

import math
from types import SimpleNamespace as NS

import numpy as np
import pytest

from heli_sim_pkg.aircraft.estimator import EstimatorSpec, FlightEstimator, quaternion_to_euler
from heli_sim_pkg.aircraft.estimator import euler_to_quaternion
from heli_sim_pkg.aircraft.sensors import Altimeter, Gnss, Imu, make_rng, specific_force_body
from heli_sim_pkg.plant import HeliPlant, load_params, plant_outputs, trim_hover

RATE_HZ = 200.0
PARAMS = load_params()
TRIM = trim_hover(PARAMS)
G = PARAMS.gravity_m_s2

IMU = NS(rate_hz=RATE_HZ,
         gyro=NS(noise_density=3.4e-4, bias_random_walk=3.9e-5, bias_correlation_time_s=1000.0,
                 turn_on_bias_sigma=8.7e-3),
         accel=NS(noise_density=4.0e-3, bias_random_walk=6.0e-3, bias_correlation_time_s=300.0,
                  turn_on_bias_sigma=0.196))
GNSS = NS(rate_hz=10.0, latency_s=0.05, horizontal_sigma_m=0.01, vertical_sigma_m=0.02,
          velocity_sigma_m_s=0.03, vertical_velocity_sigma_m_s=0.05,
          heading_sigma_rad=math.radians(0.3))
ALT = NS(rate_hz=50.0, latency_s=0.02, sigma_m=0.05)
_Z = dict(noise_density=0.0, bias_random_walk=0.0, bias_correlation_time_s=1.0,
          turn_on_bias_sigma=0.0)
IMU_PERFECT = NS(rate_hz=RATE_HZ, gyro=NS(**_Z), accel=NS(**_Z))
GNSS_PERFECT = NS(**dict(vars(GNSS), horizontal_sigma_m=0.0, vertical_sigma_m=0.0,
                         velocity_sigma_m_s=0.0, vertical_velocity_sigma_m_s=0.0,
                         heading_sigma_rad=0.0))
ALT_PERFECT = NS(**dict(vars(ALT), sigma_m=0.0))


def _stabiliser(out, t, phi0):
    """Truth-feedback PD that flies a slow Lissajous with yaw swings (test trajectory only)."""
    pn, pe, pd = out['position_ned_m']
    vn, ve, vd = out['velocity_ned_m_s']
    phi, th, psi = out['euler_rad']
    p, q, r = out['body_rates_rad_s']
    an = 1.44 * (3.0 * math.sin(0.4 * t) - pn) - 1.92 * vn
    ae = 1.44 * (2.0 * math.sin(0.3 * t) - pe) - 1.92 * ve
    ad = 4.0 * (-0.5 * math.sin(0.25 * t) - pd) - 3.2 * vd
    c, s = math.cos(psi), math.sin(psi)
    th_ref = -(c * an + s * ae) / G
    phi_ref = phi0 + (-s * an + c * ae) / G
    e_psi = math.remainder(0.5 * math.sin(0.15 * t) - psi, 2.0 * math.pi)
    u = TRIM.inputs
    return (u[0] - ad / 108.6,                                  # b_real of docs/plant.md
            u[1] + (64.0 * (th_ref - th) - 11.2 * q) / 308.4,
            u[2] + (64.0 * (phi_ref - phi) - 11.2 * p) / 417.3,
            u[3] + (16.0 * e_psi - 5.6 * r) / 175.5)


def fly(duration_s, seed=1, imu=IMU, gnss=GNSS, alt=ALT, spec=None):
    """Truth, estimate and sensor biases of one flight (arrays, one row per state step)."""
    plant = HeliPlant(PARAMS, 400.0, TRIM.state)
    sensors = (Imu(imu, 1.0 / RATE_HZ, make_rng(seed, 'imu')),
               Gnss(gnss, RATE_HZ, make_rng(seed, 'gnss')),
               Altimeter(alt, RATE_HZ, make_rng(seed, 'altimeter')))
    n = int(round(duration_s * RATE_HZ))
    keys = ('position_ned_m', 'velocity_ned_m_s', 'euler_rad', 'body_rates_rad_s',
            'velocity_body_m_s')
    truth, est = np.empty((n, 15)), np.empty((n, 15))
    bias, bias_hat, f_true = np.empty((n, 6)), np.empty((n, 3)), np.empty((n, 3))
    acc_meas, acc_bias_hat, acc_true = np.empty((n, 3)), np.empty((n, 3)), np.empty((n, 3))
    inputs, estimator, outputs = TRIM.inputs, None, []
    for k in range(n):
        out = plant_outputs(plant.state, plant.mass_kg, plant.inertia_diag_kg_m2)
        deriv = plant.derivative(plant.state, inputs)
        f = specific_force_body(plant.state, deriv, G)
        gyro, accel = sensors[0].sample(out['body_rates_rad_s'], f)
        fix = sensors[1].step(k, out['position_ned_m'], out['velocity_ned_m_s'], out['euler_rad'][2])
        reading = sensors[2].step(k, out['position_ned_m'][2])
        if estimator is None:
            estimator = FlightEstimator(spec, imu, gnss, alt, 1.0 / RATE_HZ, out, G,
                                        gyro_turn_on_bias_rad_s=sensors[0].gyro_turn_on_bias)
        e = estimator.update(k, gyro, accel, fix, reading)
        outputs.append(e)
        truth[k] = sum((out[key] for key in keys), ())
        est[k] = sum((e[key] for key in keys), ())
        bias[k] = sensors[0].gyro_bias + sensors[0].accel_bias
        bias_hat[k] = estimator.gyro_bias_estimate
        f_true[k] = f
        acc_meas[k] = accel
        acc_bias_hat[k] = estimator.accel_bias_estimate_ned
        # the true ground acceleration: the NED velocity's derivative, R (v_b' + w x v_b)
        st, w = plant.state, np.array(plant.state[9:12])
        R = _rotation(*st[6:9])
        acc_true[k] = R @ (np.array(deriv[3:6]) + np.cross(w, np.array(st[3:6])))
        inputs = _stabiliser(out, k / RATE_HZ, TRIM.state[6])
        plant.advance(1.0 / RATE_HZ, inputs)
    err = est - truth
    err[:, 8] = np.remainder(err[:, 8] + math.pi, 2.0 * math.pi) - math.pi
    # the tilt an accelerometer bias b imposes on any estimate (unobservable near hover): the
    # small body rotation that takes the measured specific force onto the true one
    f_meas = f_true + bias[:, 3:]
    tilt = np.cross(f_meas, f_true) / np.sum(f_true * f_true, axis=1)[:, None]
    return NS(truth=truth, est=est, err=err, bias=bias, bias_hat=bias_hat, tilt=tilt[:, :2],
              estimator=estimator, outputs=outputs, acc_meas=acc_meas, acc_bias_hat=acc_bias_hat,
              acc_true=acc_true)


def _rotation(phi, theta, psi):
    """Body (FRD) -> NED rotation of Z-Y-X Euler angles, Rz(psi) Ry(theta) Rx(phi) (numpy)."""
    cf, sf, ct, st, cp, sp = (math.cos(phi), math.sin(phi), math.cos(theta), math.sin(theta),
                              math.cos(psi), math.sin(psi))
    Rz = np.array([[cp, -sp, 0.0], [sp, cp, 0.0], [0.0, 0.0, 1.0]])
    Ry = np.array([[ct, 0.0, st], [0.0, 1.0, 0.0], [-st, 0.0, ct]])
    Rx = np.array([[1.0, 0.0, 0.0], [0.0, cf, -sf], [0.0, sf, cf]])
    return Rz @ Ry @ Rx


def rms(x, axis=0):
    return np.sqrt(np.mean(np.square(x), axis=axis))


@pytest.fixture(scope='module')
def flight():
    return fly(30.0, seed=1)


SETTLED = int(15 * RATE_HZ)      # statistics over 15-30 s (the gyro-bias loop has settled)


def test_the_trajectory_moves_and_tilts(flight):
    tr = flight.truth
    assert np.ptp(tr[:, 0]) > 4.0 and np.ptp(tr[:, 1]) > 3.0
    assert np.degrees(np.ptp(tr[:, 7])) > 4.0 and np.degrees(np.ptp(tr[:, 8])) > 40.0


def test_roll_pitch_error_is_the_accelerometer_bias_tilt_plus_a_small_residual(flight):
    err = flight.err[SETTLED:, 6:8]
    residual = err - flight.tilt[SETTLED:]
    assert np.all(np.degrees(rms(residual)) < 0.35)
    assert np.all(np.degrees(rms(err)) < np.degrees(rms(flight.tilt[SETTLED:])) + 0.35)


def test_yaw_error_is_below_half_a_degree(flight):
    assert np.degrees(rms(flight.err[SETTLED:, 8])) < 0.5


def test_position_and_velocity_errors_are_of_the_order_of_the_gnss_sigma(flight):
    e = rms(flight.err[SETTLED:])
    assert e[0] < 1.5 * GNSS.horizontal_sigma_m and e[1] < 1.5 * GNSS.horizontal_sigma_m
    assert e[2] < GNSS.vertical_sigma_m
    # the accelerometer-driven filter smooths the GNSS velocity noise (steady-state KF: 1.2 cm/s)
    assert np.all(e[3:5] < 0.6 * GNSS.velocity_sigma_m_s)
    assert e[5] < 0.6 * GNSS.vertical_velocity_sigma_m_s
    assert np.all(e[12:15] < GNSS.vertical_velocity_sigma_m_s)          # body velocity


def test_body_rate_error_is_the_filtered_gyro_noise(flight):
    # white noise sigma * sqrt(ENBW / Nyquist), ENBW of a 2nd-order Butterworth = 1.11 f_c
    fc = EstimatorSpec().gyro_filter_hz
    sigma = IMU.gyro.noise_density * math.sqrt(RATE_HZ)
    expected = sigma * math.sqrt((math.pi / 4.0) / math.sin(math.pi / 4.0) * fc / (RATE_HZ / 2.0))
    e = rms(flight.err[SETTLED:, 9:12])
    assert np.all(e > 0.8 * expected) and np.all(e < 1.3 * expected)


def test_gyro_turn_on_bias_is_estimated_out(flight):
    for t_s, tol in ((20.0, 0.25), (30.0, 0.25)):
        i = int(t_s * RATE_HZ) - 1
        true, est = flight.bias[i, :3], flight.bias_hat[i]
        assert np.linalg.norm(est - true) < tol * np.linalg.norm(true)
    assert np.all(flight.bias_hat[0] == 0.0)


def test_outputs_are_tuples_of_floats_with_wrapped_yaw(flight):
    for e in flight.outputs[::500]:
        assert set(e) == {'position_ned_m', 'velocity_ned_m_s', 'velocity_body_m_s', 'euler_rad',
                          'body_rates_rad_s', 'accel_ned_m_s2'}
        for v in e.values():
            assert type(v) is tuple and len(v) == 3 and all(type(x) is float for x in v)
        assert -math.pi < e['euler_rad'][2] <= math.pi


def test_acceleration_is_the_accelerometer_rotated_by_the_published_attitude(flight):
    """accel_ned_m_s2 (HeliState.acceleration_ground of the estimate, issue 22 F) against an
    independent computation: each step's accelerometer sample rotated to NED with a rotation
    matrix built from the published Euler angles, plus (0, 0, g), minus the estimator's
    acceleration-bias states; and against the truth: within the accelerometer's noise and
    the bias estimate's error."""
    got = np.array([e['accel_ned_m_s2'] for e in flight.outputs])
    mine = np.array([_rotation(*e['euler_rad']) @ a for e, a in zip(flight.outputs,
                                                                       flight.acc_meas)])
    mine += np.array([0.0, 0.0, G]) - flight.acc_bias_hat
    np.testing.assert_allclose(got, mine, rtol=0, atol=1e-12)
    # against the truth (after the bias loop settled): the white noise (4e-3 * sqrt(200) =
    # 0.057 m/s^2 per sample; measured 0.06) and what the bias states have not yet taken out
    err = rms(got[SETTLED:] - flight.acc_true[SETTLED:])
    sigma = IMU.accel.noise_density * math.sqrt(RATE_HZ)
    assert np.all(err > 0.9 * sigma) and np.all(err < 2.0 * sigma), err
    # the difference of the estimated velocity over a 100-Hz period is noisier (0.23-0.25)
    v = flight.est[SETTLED::2, 3:6]
    dv = np.diff(v, axis=0) / 0.01
    a2 = flight.acc_true[SETTLED + 2::2][:len(dv)]
    assert np.all(rms(dv - a2) > err), (rms(dv - a2), err)


def test_current_state_equals_the_horizon_state_repropagated(flight):
    est = flight.estimator
    again = est.repropagated_current()
    np.testing.assert_allclose(again, [list(x) for x in est._xc], rtol=0, atol=1e-9)
    assert est.fixes_used > 0 and est.late_measurements == 0


def test_perfect_sensors_give_the_truth_despite_latency_and_manoeuvres():
    # a GNSS fused at its arrival instead of its measured step would be 50 ms x 1 m/s = 5 cm off;
    # an uncompensated tilt correction would lean by the manoeuvre's acceleration / g
    run = fly(10.0, imu=IMU_PERFECT, gnss=GNSS_PERFECT, alt=ALT_PERFECT)
    assert np.max(np.abs(run.err[:, 0:3])) < 1e-4
    assert np.max(np.abs(run.err[:, 3:6])) < 1e-3
    assert np.degrees(np.max(np.abs(run.err[:, 6:9]))) < 1e-3


def test_linear_acceleration_compensation_matters():
    spec = EstimatorSpec(linear_accel_compensation=False)
    plain = fly(15.0, imu=IMU_PERFECT, gnss=GNSS_PERFECT, alt=ALT_PERFECT, spec=spec)
    assert np.degrees(np.max(np.abs(plain.err[:, 6:8]))) > 0.5      # leans with the manoeuvre


def test_estimates_repeat_bit_for_bit_and_depend_on_the_seed():
    a, b, c = fly(1.0, seed=4), fly(1.0, seed=4), fly(1.0, seed=5)
    assert np.array_equal(a.est, b.est)
    assert not np.array_equal(a.est, c.est)


def test_update_at_the_first_step_returns_the_initial_truth():
    out = plant_outputs(TRIM.state, PARAMS.mass_kg, PARAMS.inertia_diag_kg_m2)
    est = FlightEstimator(EstimatorSpec(), IMU, GNSS, ALT, 1.0 / RATE_HZ, out, G)
    e = est.update(0, out['body_rates_rad_s'], (0.0, 0.0, -G), None, None)
    for key in ('position_ned_m', 'velocity_ned_m_s', 'body_rates_rad_s'):
        np.testing.assert_allclose(e[key], out[key], atol=1e-12)
    np.testing.assert_allclose(e['euler_rad'], out['euler_rad'], atol=1e-12)
    with pytest.raises(ValueError, match='every state step'):
        est.update(2, out['body_rates_rad_s'], (0.0, 0.0, -G), None, None)


def test_an_altimeter_reading_without_an_altimeter_is_refused_naming_the_field():
    out = plant_outputs(TRIM.state, PARAMS.mass_kg, PARAMS.inertia_diag_kg_m2)
    est = FlightEstimator(EstimatorSpec(), IMU, GNSS, None, 1.0 / RATE_HZ, out, G)
    est.update(0, out['body_rates_rad_s'], (0.0, 0.0, -G), None, None)
    with pytest.raises(ValueError, match=r'step 1, .*no altimeter \(sensors\.altimeter\)'):
        est.update(1, out['body_rates_rad_s'], (0.0, 0.0, -G), None, _reading(1, 10.0))
    # with one, the same reading is taken
    est = FlightEstimator(EstimatorSpec(), IMU, GNSS, ALT, 1.0 / RATE_HZ, out, G)
    est.update(0, out['body_rates_rad_s'], (0.0, 0.0, -G), None, None)
    est.update(1, out['body_rates_rad_s'], (0.0, 0.0, -G), None, _reading(1, 10.0))


def test_quaternion_euler_round_trip():
    for eul in ((0.1, -0.2, 3.0), (-1.0, 1.2, -3.1), (0.0, 0.0, math.pi)):
        np.testing.assert_allclose(quaternion_to_euler(*euler_to_quaternion(*eul)), eul, atol=1e-12)


# ---------------------------------------------------------------- EstimatorSpec
def test_estimator_spec_defaults_and_round_trip():
    assert EstimatorSpec.from_mapping({}) == EstimatorSpec() == EstimatorSpec.from_mapping(None)
    spec = EstimatorSpec.from_mapping({'gyro_filter_hz': 30, 'linear_accel_compensation': False})
    assert spec.gyro_filter_hz == 30.0 and type(spec.gyro_filter_hz) is float
    assert EstimatorSpec.from_mapping(spec.to_dict()) == spec


@pytest.mark.parametrize('mapping,field,reason', [
    ({'tilt_kp': 0.5}, 'estimator.tilt_kp', "did you mean 'tilt_kp_per_s'"),
    ({'gyro_filter_hz': -1.0}, 'estimator.gyro_filter_hz', '>= 0'),
    ({'tilt_kp_per_s': 0.0}, 'estimator.tilt_kp_per_s', '> 0'),
    ({'tilt_kp_per_s': 'fast'}, 'estimator.tilt_kp_per_s', 'expected a number'),
    ({'heading_ki_per_s2': math.nan}, 'estimator.heading_ki_per_s2', 'not finite'),
    ({'accel_noise_m_s2_sqrt_hz': 50.0}, 'estimator.accel_noise_m_s2_sqrt_hz', 'above'),
    ({'linear_accel_compensation': 1}, 'estimator.linear_accel_compensation', 'true or false'),
    ({'initial_gyro_bias': 'calibrated'}, 'estimator.initial_gyro_bias', 'zero, converged'),
])
def test_estimator_spec_errors_name_the_field(mapping, field, reason):
    with pytest.raises(ValueError) as info:
        EstimatorSpec.from_mapping(mapping, 'estimator')
    msg = str(info.value)
    assert msg.startswith(f'{field}: ') and reason in msg


def test_a_converged_start_has_no_gyro_bias_transient():
    """``initial_gyro_bias: converged`` (the realistic profiles since the eighth session): the
    bias estimate starts at the gyro's turn-on bias, so the first seconds carry no bias-loop
    transient: on the same sensor draws, over 2-8 s (the gust family's window), the attitude
    error (after the accelerometer bias's unobservable tilt) is smaller than with the zero start,
    and the yaw error stays at the heading noise's level (the zero start: up to 1.3 deg)."""
    spec = EstimatorSpec.from_mapping({'initial_gyro_bias': 'converged'})
    late = slice(int(2.0 * RATE_HZ), None)
    for seed in (1, 3, 4):
        zero, conv = fly(8.0, seed=seed), fly(8.0, seed=seed, spec=spec)
        np.testing.assert_allclose(conv.bias_hat[0], conv.bias[0, :3], atol=1e-9)
        assert np.array_equal(zero.truth, conv.truth) and np.array_equal(zero.bias, conv.bias)

        def worst(r):
            return (np.degrees(np.abs(r.err[late, 6:8] - r.tilt[late])).max(),
                    np.degrees(np.abs(r.err[late, 8])).max())
        (tilt_z, yaw_z), (tilt_c, yaw_c) = worst(zero), worst(conv)
        assert tilt_c < tilt_z and yaw_c < min(yaw_z, 0.2), (seed, tilt_z, tilt_c, yaw_z, yaw_c)


def test_a_converged_start_without_the_gyro_bias_is_refused():
    out = plant_outputs(TRIM.state, PARAMS.mass_kg, PARAMS.inertia_diag_kg_m2)
    with pytest.raises(ValueError, match='estimator.initial_gyro_bias: converged needs'):
        FlightEstimator(EstimatorSpec(initial_gyro_bias='converged'), IMU, GNSS, ALT,
                        1.0 / RATE_HZ, out, G)


def test_estimator_refuses_a_gyro_filter_above_nyquist_and_a_missing_gnss():
    out = plant_outputs(TRIM.state, PARAMS.mass_kg, PARAMS.inertia_diag_kg_m2)
    with pytest.raises(ValueError, match='estimator.gyro_filter_hz'):
        FlightEstimator(EstimatorSpec(gyro_filter_hz=150.0), IMU, GNSS, ALT, 1.0 / RATE_HZ, out, G)
    with pytest.raises(ValueError, match='gnss'):
        FlightEstimator(EstimatorSpec(), IMU, None, ALT, 1.0 / RATE_HZ, out, G)
    with pytest.raises(ValueError, match='gnss.latency_s'):
        FlightEstimator(None, IMU, NS(**dict(vars(GNSS), latency_s=0.0525)), ALT, 1.0 / RATE_HZ,
                        out, G)


def test_the_shipped_realistic_profile_builds_an_estimator_with_the_defaults():
    """The realistic profiles keep every estimator default but the gyro-bias start (converged,
    eighth session)."""
    from heli_sim_pkg.aircraft.profile import load_profile
    for name in ('realistic', 'realistic_ap'):
        prof = load_profile(name)
        assert prof.estimator == EstimatorSpec(initial_gyro_bias='converged'), name
    out = plant_outputs(TRIM.state, PARAMS.mass_kg, PARAMS.inertia_diag_kg_m2)
    est = FlightEstimator(prof.estimator, prof.imu, prof.gnss, prof.altimeter,
                          1.0 / prof.imu.rate_hz, out, G, gyro_turn_on_bias_rad_s=(0.0, 0.0, 0.0))
    assert est.horizon_steps == 10 and est.gnss_decimation == 20


# --- pinned pieces (issue 24, mutation testing of the verdict path): each on a case whose
# answer is written out here, not read off the filter

LEVEL = {'position_ned_m': (0.0, 0.0, -10.0), 'velocity_ned_m_s': (0.0, 0.0, 0.0),
         'euler_rad': (0.0, 0.0, 0.0), 'body_rates_rad_s': (0.0, 0.0, 0.0)}


def _estimator(initial=LEVEL, spec=None):
    return FlightEstimator(spec or EstimatorSpec(), IMU_PERFECT, GNSS_PERFECT, ALT_PERFECT,
                           1.0 / RATE_HZ, initial, G)


def test_the_horizon_prediction_is_f_p_ft_plus_q_and_f_x_plus_g_a():
    est = _estimator()
    dt = est.dt_s
    F = np.array([[1.0, dt, -0.5 * dt * dt], [0.0, 1.0, -dt], [0.0, 0.0, 1.0]])
    Q = np.array([[est._q_pp, est._q_pv, 0.0], [est._q_pv, est._q_vv, 0.0],
                  [0.0, 0.0, est._q_bb]])
    rng = np.random.default_rng(3)
    mats = []
    for name in ('_p_h', '_p_v'):
        A = rng.normal(size=(3, 3))
        P = A @ A.T + np.eye(3)
        getattr(est, name)[:] = [P[0, 0], P[0, 1], P[0, 2], P[1, 1], P[1, 2], P[2, 2]]
        mats.append(P)
    xs = [[1.0, -2.0, 0.3], [0.5, 0.25, -0.1], [-10.0, 1.5, 0.05]]
    est._xh = [list(x) for x in xs]
    abar = (0.7, -1.1, 2.3)
    est._predict_horizon(abar)
    for name, P in zip(('_p_h', '_p_v'), mats):
        want = F @ P @ F.T + Q
        got = getattr(est, name)
        np.testing.assert_allclose(got, [want[0, 0], want[0, 1], want[0, 2], want[1, 1],
                                         want[1, 2], want[2, 2]], rtol=1e-12, atol=1e-15)
    for x, x0, a in zip(est._xh, xs, abar):
        want = F @ np.array(x0) + np.array([0.5 * dt * dt, dt, 0.0]) * a
        np.testing.assert_allclose(x, want, rtol=1e-13, atol=1e-15)


def _reading(m, height):
    return NS(measured_step=m, height_m=height)


def test_late_measurements_are_counted_one_each():
    """A reading measured before the filter's horizon is fused late and counted, once."""
    est = _estimator()
    assert est.horizon_steps == 10
    for k in range(40):
        r = None
        if k == 30:
            r = _reading(5, 10.0)        # horizon at k = 30 is step 20: late
        elif k == 32:
            r = _reading(28, 10.0)       # on time
        elif k == 35:
            r = _reading(3, 10.0)        # late again
        est.update(k, (0.0, 0.0, 0.0), (0.0, 0.0, -G), None, r)
        assert est.late_measurements == (0 if k < 30 else 1 if k < 35 else 2), k


def _fix(m, yaw=0.0, pos=(0.0, 0.0, -10.0)):
    return NS(measured_step=m, position_ned_m=pos, velocity_ned_m_s=(0.0, 0.0, 0.0),
              heading_rad=yaw)


def _fly_at_rest(est, n, yaw=0.0, pos=(0.0, 0.0, -10.0)):
    """n steps at rest, level, with the GNSS fixes a perfect receiver delivers."""
    dec, lat = est.gnss_decimation, est.gnss_delay_steps
    for k in range(n):
        m = k - lat
        fix = _fix(m, yaw, pos) if m >= 0 and m % dec == 0 else None
        yield k, fix


@pytest.mark.parametrize('compensation', [True, False])
def test_at_rest_and_level_the_fixes_leave_the_attitude_level(compensation):
    """The reference of the tilt correction at rest is gravity alone ((0, 0, -g) without the
    linear-acceleration compensation; dv/dt - g = the same with it): nothing to correct."""
    est = _estimator(spec=EstimatorSpec(linear_accel_compensation=compensation))
    for k, fix in _fly_at_rest(est, 120):
        e = est.update(k, (0.0, 0.0, 0.0), (0.0, 0.0, -G), fix, None)
    assert est.fixes_used >= 4
    assert max(abs(e['euler_rad'][0]), abs(e['euler_rad'][1])) < 1e-12
    assert max(abs(b) for b in est.gyro_bias_estimate) < 1e-12


def test_a_tilt_correction_is_a_left_multiplied_horizontal_rotation():
    """A wrong pitch estimate (0.05 rad) at rest: the fix's correction rotates the attitude about
    a horizontal NED axis only (q <- r q, r about (cx, cy, heading error ~ 0)), towards level."""
    from scipy.spatial.transform import Rotation
    init = dict(LEVEL, euler_rad=(0.0, 0.0, 0.7))
    est = _estimator(initial=dict(init, euler_rad=(0.0, 0.05, 0.7)))
    accel = (0.0, 0.0, -G)                      # the truth is level: yaw 0.7 only
    seen = 0
    for k, fix in _fly_at_rest(est, 80, yaw=0.7):
        q_before = est._q
        est.update(k, (0.0, 0.0, 0.0), accel, fix, None)
        if fix is None or seen == 0:
            seen += fix is not None
            continue
        seen += 1

        def rot(q):
            return Rotation.from_quat([q[1], q[2], q[3], q[0]])
        rv = (rot(est._q) * rot(q_before).inv()).as_rotvec()
        assert abs(rv[2]) < 1e-12 and math.hypot(rv[0], rv[1]) > 1e-6, rv
    assert seen >= 3
    assert 0.0 < quaternion_to_euler(*est._q)[1] < 0.05        # pitched back towards level


@pytest.mark.parametrize('fc, fs', [(40.0, 200.0), (10.0, 1000.0), (90.0, 200.0)])
def test_the_gyro_filter_is_scipys_second_order_butterworth(fc, fs):
    from scipy import signal
    from heli_sim_pkg.aircraft.estimator import _biquad_coefficients
    b0, b1, b2, a1, a2 = _biquad_coefficients(fc, fs)
    b, a = signal.butter(2, fc, fs=fs)
    np.testing.assert_allclose([b0, b1, b2], b, rtol=1e-12)
    np.testing.assert_allclose([1.0, a1, a2], a, rtol=1e-12, atol=1e-15)


def test_a_heading_correction_turns_about_the_vertical_and_moves_the_yaw_rate_bias():
    """A yaw estimate 0.05 rad short of the heading fixes, at rest and level: each correction is
    a rotation about NED down only (towards the heading), and the z gyro bias estimate moves
    against the error (b_dot = -k_I w_mes); roll and pitch stay level."""
    from scipy.spatial.transform import Rotation
    est = _estimator(initial=dict(LEVEL, euler_rad=(0.0, 0.0, 0.65)))

    def rot(q):
        return Rotation.from_quat([q[1], q[2], q[3], q[0]])
    seen = 0
    for k, fix in _fly_at_rest(est, 80, yaw=0.7):
        q_before = est._q
        e = est.update(k, (0.0, 0.0, 0.0), (0.0, 0.0, -G), fix, None)
        if fix is None:
            continue
        seen += 1
        rv = (rot(est._q) * rot(q_before).inv()).as_rotvec()
        assert abs(rv[0]) < 1e-12 and abs(rv[1]) < 1e-12 and rv[2] > 1e-6, rv
    assert seen >= 3
    assert 0.65 < e['euler_rad'][2] < 0.7 and max(map(abs, e['euler_rad'][:2])) < 1e-12
    bx, by, bz = est.gyro_bias_estimate
    assert bz < 0.0 and abs(bx) < 1e-15 and abs(by) < 1e-15


# --- the filter's constants from the aircraft file's figures, term by term (issue 24's last
# round of mutants: a squared variance or a floor of 1 stays inside the flight tests' bounds)
def test_measurement_noise_is_the_squared_sensor_sigmas_floored_at_1e_4():
    spec = EstimatorSpec(accel_noise_m_s2_sqrt_hz=0.03, accel_bias_walk_m_s3_sqrt_hz=0.02,
                         initial_position_sigma_m=0.5, initial_velocity_sigma_m_s=0.25,
                         initial_accel_bias_sigma_m_s2=0.125)
    est = FlightEstimator(spec, IMU, GNSS, ALT, 1.0 / RATE_HZ, LEVEL, G)
    sig = np.array([GNSS.horizontal_sigma_m, GNSS.vertical_sigma_m, GNSS.velocity_sigma_m_s,
                    GNSS.vertical_velocity_sigma_m_s, ALT.sigma_m])
    got = [est._r_pos_h, est._r_pos_v, est._r_vel_h, est._r_vel_v, est._alt_r]
    np.testing.assert_allclose(got, np.square(sig), rtol=1e-12)
    # perfect sensors: the variances are floored at (1e-4)^2 so that S = P + R stays > 0
    est0 = _estimator()
    got0 = [est0._r_pos_h, est0._r_pos_v, est0._r_vel_h, est0._r_vel_v, est0._alt_r]
    np.testing.assert_allclose(got0, [1e-8] * 5, rtol=1e-12)
    # process noise: the integral of e^(F t) G qa G^T e^(F^T t) over one step (white acceleration
    # on [p, v]), and the bias walk's density^2 dt; computed here by quadrature
    dt = 1.0 / RATE_HZ
    t = np.linspace(0.0, dt, 2001)
    phi = np.stack([t, np.ones_like(t)])                # e^(F t) G for the (p, v) block
    qa = 0.03 ** 2
    Q = np.trapezoid(phi[:, None, :] * phi[None, :, :], t, axis=2) * qa
    np.testing.assert_allclose([est._q_pp, est._q_pv, est._q_vv], [Q[0, 0], Q[0, 1], Q[1, 1]],
                               rtol=1e-6)
    assert est._q_bb == pytest.approx(0.02 ** 2 * dt, rel=1e-12)
    # initial covariance: diagonal, the spec's sigmas squared, the same for N/E and D
    want_p = [0.25, 0.0, 0.0, 0.0625, 0.0, 0.015625]
    assert est._p_h == pytest.approx(want_p, rel=1e-12, abs=0.0)
    assert est._p_v == pytest.approx(want_p, rel=1e-12, abs=0.0)


def test_one_scalar_fusion_is_the_kalman_update_of_numpy():
    """_fuse of a position and of a velocity measurement: K = P H^T / (H P H^T + r),
    x <- x + K (z - H x), P <- (I - K H) P, against numpy on a random covariance."""
    rng = np.random.default_rng(11)
    for row in (0, 1):
        est = _estimator()
        A = rng.normal(size=(3, 3))
        P = A @ A.T + 0.5 * np.eye(3)
        est._p_v[:] = [P[0, 0], P[0, 1], P[0, 2], P[1, 1], P[1, 2], P[2, 2]]
        x0 = np.array([-10.0, 0.3, 0.05])
        est._xh[2] = list(x0)
        est._xc[2] = list(x0)
        H = np.eye(3)[row]
        r, z = 0.7, x0[row] + 0.4
        est._fuse(2, est._p_v, row, z, r, 0, shared=False)
        K = P @ H / (H @ P @ H + r)
        np.testing.assert_allclose(est._xh[2], x0 + K * (z - H @ x0), rtol=1e-12, atol=1e-15)
        np.testing.assert_allclose(est._xc[2], x0 + K * (z - H @ x0), rtol=1e-12, atol=1e-15)
        Pn = (np.eye(3) - np.outer(K, H)) @ P
        np.testing.assert_allclose(est._p_v, [Pn[0, 0], Pn[0, 1], Pn[0, 2], Pn[1, 1], Pn[1, 2],
                                              Pn[2, 2]], rtol=1e-12, atol=1e-14)


def test_the_gyro_filter_starts_at_rest_on_the_true_rate_dc_gain_one():
    """Aligned start at a constant true rate: the filtered rate is that rate from the first step
    (the biquad's state is its steady state, DC gain b0+b1+b2 / (1+a1+a2) = 1)."""
    rates = (0.2, -0.3, 0.45)
    est = _estimator(initial=dict(LEVEL, body_rates_rad_s=rates))
    for k in range(30):
        e = est.update(k, rates, (0.0, 0.0, -G), None, None)
        np.testing.assert_allclose(e['body_rates_rad_s'], rates, rtol=1e-12, atol=1e-15)


@pytest.mark.parametrize('fc', [40.0, 0.0])
def test_the_gyro_filter_response_is_lfilter_of_scipys_butterworth(fc):
    """A 25 Hz gyro sine from rest through the estimator: the output rate is
    scipy.signal.lfilter(butter(2, fc)) of the input (fc = 0: no filter, the input itself)."""
    from scipy import signal
    est = _estimator(spec=EstimatorSpec(gyro_filter_hz=fc))
    n = np.arange(80)
    x = 0.3 * np.sin(2.0 * np.pi * 25.0 * n / RATE_HZ)
    out = np.array([est.update(int(k), (x[k], -x[k], 0.5 * x[k]), (0.0, 0.0, -G), None, None)
                    ['body_rates_rad_s'] for k in n])
    y = signal.lfilter(*signal.butter(2, fc, fs=RATE_HZ), x) if fc else x
    np.testing.assert_allclose(out, np.stack([y, -y, 0.5 * y], axis=1), rtol=1e-9, atol=1e-13)
    if fc:       # the steady-state amplitude is |H(25 Hz)| of the design, well below 1 at 40 Hz
        _, h = signal.freqz(*signal.butter(2, fc, fs=RATE_HZ), worN=[25.0], fs=RATE_HZ)
        w = 2.0 * np.pi * 25.0 * n[40:] / RATE_HZ
        ab = np.linalg.lstsq(np.stack([np.sin(w), np.cos(w)], axis=1), out[40:, 0], rcond=None)[0]
        assert math.hypot(*ab) == pytest.approx(0.3 * abs(h[0]), rel=1e-3)


def _tilt_corrections(fix_steps):
    """Pitch estimate 0.05 rad off at rest (true yaw 0.7 = the heading): the size of the
    horizontal rotation each delivered fix applies, keyed by the fix's measured step."""
    from scipy.spatial.transform import Rotation

    def rot(q):
        return Rotation.from_quat([q[1], q[2], q[3], q[0]])
    est = _estimator(initial=dict(LEVEL, euler_rad=(0.0, 0.05, 0.7)))
    lat = est.gnss_delay_steps
    out = {}
    for k in range(max(fix_steps) + lat + 1):
        m = k - lat
        fix = _fix(m, 0.7) if m in fix_steps else None
        q_before = est._q
        est.update(k, (0.0, 0.0, 0.0), (0.0, 0.0, -G), fix, None)
        if fix is not None:
            rv = (rot(est._q) * rot(q_before).inv()).as_rotvec()
            out[m] = math.hypot(rv[0], rv[1])
    return est, out


def test_the_tilt_correction_bridges_one_dropped_fix_but_not_two():
    """The specific-force history holds the latency plus two fix intervals: after one dropped fix
    (2 T since the last) the tilt is still corrected over the longer interval; after two
    (3 T) the previous fix is out of the history and only the heading is compared."""
    est, one = _tilt_corrections({0, 40})           # T = 20 steps; the fix of step 20 dropped
    assert (est.gnss_decimation, est.gnss_delay_steps) == (20, 10)
    assert one[0] == 0.0 and one[40] > 1e-4, one
    _, two = _tilt_corrections({0, 60})             # fixes of steps 20 and 40 dropped
    assert two[0] == 0.0 and two[60] < 1e-12, two
    _, every = _tilt_corrections({0, 20, 40})       # nothing dropped: each fix after the first
    assert every[20] > 1e-4 and every[40] > 1e-4, every


def test_estimator_timing_errors_name_the_sensor_field():
    bad = [(NS(**dict(vars(GNSS), latency_s=0.0525)), ALT, r'^gnss\.latency_s: '),
           (NS(**dict(vars(GNSS), rate_hz=30.0)), ALT, r'^gnss\.rate_hz: '),
           (GNSS, NS(**dict(vars(ALT), latency_s=0.0123)), r'^altimeter\.latency_s: '),
           (GNSS, NS(**dict(vars(ALT), rate_hz=70.0)), r'^altimeter\.rate_hz: ')]
    for gnss, alt, match in bad:
        with pytest.raises(ValueError, match=match):
            FlightEstimator(None, IMU, gnss, alt, 1.0 / RATE_HZ, LEVEL, G)


@pytest.mark.parametrize('euler0', [(0.0, 0.05, 0.7), (0.04, -0.03, 0.7), (0.0, 0.0, 0.65)])
def test_each_correction_steps_the_gyro_bias_by_minus_ki_over_kp_of_its_rotation(euler0):
    """Mahony: the attitude turns by k_P T w_mes (NED) and the bias moves by -k_I T R^T w_mes
    (body): with k_I / k_P equal for tilt and heading (0.0625 / 0.5 by default) every bias step
    is -(k_I / k_P) R^T of the rotation vector the attitude made, on every axis. The first
    heading correction has the size k_P T e_psi (T = the fix interval, e_psi = 0.7 - 0.65)."""
    from scipy.spatial.transform import Rotation

    def rot(q):
        return Rotation.from_quat([q[1], q[2], q[3], q[0]])
    est = _estimator(initial=dict(LEVEL, euler_rad=euler0))
    seen = 0
    for k, fix in _fly_at_rest(est, 80, yaw=0.7):
        q_before, b_before = est._q, np.array(est.gyro_bias_estimate)
        est.update(k, (0.0, 0.0, 0.0), (0.0, 0.0, -G), fix, None)
        if fix is None:
            continue
        # the step's gyro integration first (at rest: the bias estimate alone, body axes)
        q_mid = rot(q_before) * Rotation.from_rotvec(-b_before * est.dt_s)
        rv = (rot(est._q) * q_mid.inv()).as_rotvec()
        if seen == 0 and euler0[:2] == (0.0, 0.0):
            assert rv[2] == pytest.approx(0.5 * 0.1 * 0.05, rel=1e-9)
        seen += 1
        want = -(0.0625 / 0.5) * rot(est._q).inv().apply(rv)
        np.testing.assert_allclose(np.array(est.gyro_bias_estimate) - b_before, want,
                                   rtol=1e-6, atol=1e-15)
    assert seen >= 3
    assert min(map(abs, est.gyro_bias_estimate[:2])) > 0 or euler0[:2] == (0.0, 0.0)


def test_a_mapping_spec_is_read_field_by_field_and_checked():
    """The profile's ``estimator:`` mapping is used as given (not replaced by the defaults)."""
    m = {'gyro_filter_hz': 20.0, 'tilt_kp_per_s': 1.0, 'linear_accel_compensation': False}
    est = FlightEstimator(m, IMU, GNSS, ALT, 1.0 / RATE_HZ, LEVEL, G)
    assert est.spec == EstimatorSpec(gyro_filter_hz=20.0, tilt_kp_per_s=1.0,
                                     linear_accel_compensation=False)
    assert FlightEstimator(None, IMU, GNSS, ALT, 1.0 / RATE_HZ, LEVEL, G).spec == EstimatorSpec()
    with pytest.raises(ValueError, match=r'^estimator\.tilt_kp_per_s: '):
        FlightEstimator({'tilt_kp_per_s': -1.0}, IMU, GNSS, ALT, 1.0 / RATE_HZ, LEVEL, G)
