"""The one metrics engine's core (analysis/tracking.py) on numbers worked out by hand.

The verdicts rest on these two functions (every RunResult.metrics, the bag metrics, the campaign
tables): each property is pinned on a small case whose answer is written in the test, and the
target of ``scripts/mutation.sh analysis``."""
import math

import numpy as np
import pytest

from heli_sim_pkg.analysis.tracking import (AXES_ATT, AXES_POS, tracking_errors, window_stats,
                                            wrap_pi)


def test_wrap_pi_is_half_open_at_minus_pi():
    x = np.array([0.0, math.pi, -math.pi, 3 * math.pi / 2, -3 * math.pi / 2, 2 * math.pi, 1.0])
    got = wrap_pi(x)
    assert got[0] == 0.0 and got[1] == -math.pi and got[2] == -math.pi
    assert got[3] == pytest.approx(-math.pi / 2) and got[4] == pytest.approx(math.pi / 2)
    assert got[5] == pytest.approx(0.0, abs=1e-15) and got[6] == 1.0


def test_tracking_errors_state_minus_setpoint_in_degrees_yaw_wrapped():
    euler = np.array([[0.1, -0.2, 3.0], [0.0, 0.0, -3.0]])
    sp = np.array([[0.0, 0.1, -3.0], [0.2, -0.3, 3.0]])
    errs = tracking_errors(euler, sp)
    assert set(errs) == {'attitude_deg'}
    att, axes = errs['attitude_deg']
    assert axes == AXES_ATT == ('roll', 'pitch', 'yaw')
    want_yaw = [math.degrees(6.0 - 2 * math.pi), math.degrees(-6.0 + 2 * math.pi)]
    np.testing.assert_allclose(att[:, 0], [math.degrees(0.1), math.degrees(-0.2)], rtol=1e-14)
    np.testing.assert_allclose(att[:, 1], [math.degrees(-0.3), math.degrees(0.3)], rtol=1e-14)
    np.testing.assert_allclose(att[:, 2], want_yaw, rtol=1e-12)
    # roll and pitch are not wrapped: an error beyond pi stays as it is
    big = tracking_errors(np.array([[4.0, 4.0, 0.0]]), np.zeros((1, 3)))['attitude_deg'][0]
    assert big[0, 0] == pytest.approx(math.degrees(4.0)) and big[0, 1] == big[0, 0]
    # the inputs are not changed (the yaw column is wrapped in a copy)
    assert euler[0, 2] == 3.0 and sp[0, 2] == -3.0


def test_control_error_is_estimate_minus_setpoint_and_the_truth_error_is_it_plus_the_estimators():
    """The attitude control error (eighth session): the estimate the law flew on minus the
    setpoint, deg, yaw wrapped as the truth error; the truth error minus it is the estimator's
    error (estimate minus truth, negated), worked out by hand here."""
    euler = np.array([[0.10, -0.20, 3.10], [0.00, 0.05, -3.10]])
    est = np.array([[0.12, -0.20, -3.10], [-0.01, 0.05, 3.10]])
    sp = np.array([[0.10, -0.10, 3.00], [0.00, 0.00, 3.00]])
    errs = tracking_errors(euler, sp, estimate_euler_rad=est)
    assert set(errs) == {'attitude_deg', 'attitude_control_deg'}
    ctl, axes = errs['attitude_control_deg']
    assert axes == AXES_ATT
    np.testing.assert_allclose(ctl[:, 0], [math.degrees(0.02), math.degrees(-0.01)], atol=1e-12)
    np.testing.assert_allclose(ctl[:, 1], [math.degrees(-0.10), math.degrees(0.05)], atol=1e-12)
    # -3.10 - 3.00 = -6.10 rad wraps to 2 pi - 6.10; 3.10 - 3.00 = 0.10
    np.testing.assert_allclose(ctl[:, 2], [math.degrees(2 * math.pi - 6.10), math.degrees(0.10)],
                               atol=1e-9)
    truth = errs['attitude_deg'][0]
    # truth - control = truth - estimate (roll, pitch; yaw modulo 360)
    np.testing.assert_allclose(truth[:, :2] - ctl[:, :2], np.degrees(euler - est)[:, :2], atol=1e-12)
    # the estimate equal to the truth (the ideal profile): the two errors are the same numbers
    same = tracking_errors(euler, sp, estimate_euler_rad=euler.copy())
    assert np.array_equal(same['attitude_control_deg'][0], same['attitude_deg'][0])
    assert est[0, 2] == -3.10 and sp[0, 2] == 3.00


def test_tracking_errors_position_in_metres_when_given():
    pos = np.array([[1.0, 2.0, -3.0], [0.5, 0.0, -1.0]])
    ref = np.array([[0.5, 2.5, -2.0], [0.5, 1.0, -1.0]])
    errs = tracking_errors(np.zeros((2, 3)), np.zeros((2, 3)), pos, ref)
    e, axes = errs['position_m']
    assert axes == AXES_POS == ('x', 'y', 'z')
    np.testing.assert_array_equal(e, [[0.5, -0.5, -1.0], [0.0, -1.0, 0.0]])
    # lists are taken as arrays
    e2, _ = tracking_errors([[0.0, 0.0, 0.0]], [[0.0, 0.0, 0.0]], [[1, 2, 3]], [[0, 0, 0]])['position_m']
    assert e2.dtype == float and e2.tolist() == [[1.0, 2.0, 3.0]]


def _errors(col):
    """One error named 'e' whose three axes are col, 2 col, -col."""
    col = np.asarray(col, float)
    return {'e': (np.stack([col, 2 * col, -col], axis=1), ('a', 'b', 'c'))}


def test_window_stats_max_rms_ptp_on_a_half_open_window():
    t = np.arange(8) * 0.5                      # 0, 0.5, ..., 3.5
    col = [9.0, 1.0, -3.0, 2.0, 4.0, 100.0, 0.0, 0.0]
    out = window_stats(t, _errors(col), {'w': (0.5, 2.5)})   # steps 1..4: 1, -3, 2, 4
    st = out['w']['e']
    assert st['a']['max_abs'] == 4.0 and st['b']['max_abs'] == 8.0 and st['c']['max_abs'] == 4.0
    assert st['a']['rms'] == pytest.approx(math.sqrt((1 + 9 + 4 + 16) / 4), rel=1e-15)
    assert st['b']['rms'] == pytest.approx(2 * math.sqrt(30 / 4), rel=1e-15)
    assert st['a']['ptp'] == 7.0 and st['b']['ptp'] == 14.0 and st['c']['ptp'] == 7.0
    assert 'samples' not in st
    # the start is in, the end is out
    one = window_stats(t, _errors(col), {'w': (2.5, 3.0)}, samples=True)['w']['e']
    assert one['samples'] == 1 and one['a']['max_abs'] == 100.0 and one['a']['ptp'] == 0.0


def test_window_stats_max_abs_takes_the_largest_magnitude_of_either_sign():
    t = np.arange(4, dtype=float)
    st = window_stats(t, _errors([1.0, -5.0, 3.0, 0.0]), {'w': (0.0, 4.0)})['w']['e']
    assert st['a']['max_abs'] == 5.0 and st['c']['max_abs'] == 5.0
    assert st['a']['ptp'] == 8.0 and st['a']['rms'] == pytest.approx(math.sqrt(35 / 4))


def test_window_stats_skips_rows_with_a_nan_on_any_axis():
    t = np.arange(5, dtype=float)
    err = np.array([[1.0, 1.0, 1.0], [np.nan, 50.0, 50.0], [3.0, 3.0, 3.0], [2.0, np.inf, 2.0],
                    [-1.0, -1.0, -1.0]])
    st = window_stats(t, {'e': (err, ('a', 'b', 'c'))}, {'w': (0.0, 5.0)}, samples=True)['w']['e']
    assert st['samples'] == 3               # rows 0, 2, 4
    assert st['b']['max_abs'] == 3.0 and st['b']['ptp'] == 4.0
    assert st['a']['rms'] == pytest.approx(math.sqrt(11 / 3))


def test_window_stats_drift_is_last_span_mean_minus_the_span_before_the_window():
    t = np.arange(0, 10, 0.5)                   # 20 steps of 0.5 s
    col = np.arange(20, dtype=float)            # error = step index
    out = window_stats(t, _errors(col), {'w': (4.0, 8.0)}, drift_span_s=1.0)['w']['e']
    # last span [7, 8): steps 14, 15; before [3, 4): steps 6, 7
    assert out['a']['drift'] == (14.5 - 6.5) and out['b']['drift'] == 2 * 8.0
    assert out['c']['drift'] == -8.0
    two = window_stats(t, _errors(col), {'w': (4.0, 8.0)}, drift_span_s=2.0)['w']['e']
    # [6, 8): steps 12..15 (mean 13.5); [2, 4): steps 4..7 (mean 5.5)
    assert two['a']['drift'] == 8.0
    # a window that starts at 0 has no span before it: NaN; an empty window: NaN everywhere
    z = window_stats(t, _errors(col), {'w': (0.0, 3.0), 'none': (20.0, 30.0)}, samples=True)
    assert math.isnan(z['w']['e']['a']['drift']) and z['w']['e']['a']['max_abs'] == 5.0
    n = z['none']['e']
    assert n['samples'] == 0
    assert all(math.isnan(n[a][k]) for a in 'abc' for k in ('max_abs', 'rms', 'ptp', 'drift'))


def test_window_stats_drift_ignores_nan_rows_and_uses_the_end_of_the_window():
    t = np.arange(0, 6, 1.0)
    col = np.array([1.0, 2.0, np.nan, 4.0, 8.0, 16.0])
    st = window_stats(t, _errors(col), {'w': (2.0, 5.0)}, drift_span_s=2.0)['w']['e']
    # last [3, 5): 4, 8 -> 6; before [0, 2): 1, 2 -> 1.5
    assert st['a']['drift'] == 4.5
    # the before span reaches only valid rows: [1, 3) holds 2 and a NaN row
    st1 = window_stats(t, _errors(col), {'w': (3.0, 5.0)}, drift_span_s=2.0)['w']['e']
    assert st1['a']['drift'] == 6.0 - 2.0


def test_window_stats_every_window_and_error_with_float_results():
    t = np.arange(10, dtype=float)
    errs = dict(_errors(np.arange(10.0)))
    errs['f'] = (np.ones((10, 3)), ('x', 'y', 'z'))
    out = window_stats(t, errs, {'early': (0.0, 5.0), 'late': (5.0, 10.0)})
    assert list(out) == ['early', 'late'] and list(out['late']) == ['e', 'f']
    assert out['late']['e']['a']['max_abs'] == 9.0 and out['early']['e']['a']['max_abs'] == 4.0
    assert out['late']['f']['y']['rms'] == 1.0 and out['late']['f']['z']['ptp'] == 0.0
    assert out['late']['f']['x']['drift'] == 0.0
    for v in out['late']['e']['a'].values():
        assert type(v) is float
