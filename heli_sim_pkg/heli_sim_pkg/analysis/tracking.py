"""The one metrics engine's core: tracking errors and their statistics per window (numpy only).

:func:`tracking_errors` is the one definition of the errors a verdict rests on, and
:func:`window_stats` the one statistic of them. The in-process runner
(:mod:`heli_sim_pkg.run.inprocess`: ``RunResult.metrics``, the campaign tables) passes its
arrays; a bag (:func:`heli_sim_pkg.analysis.metrics.compute_metrics`, metrics.json; and
:func:`~heli_sim_pkg.analysis.metrics.bag_tracking_stats`, the same form as ``RunResult.metrics``)
passes its /heli/state, /heli/attitude_setpoint and /heli/reference aligned by step. Kept apart
from the bag reader so that a run imports no rosbags.
"""
import numpy as np

from ..common.layout import ATT_CHANNELS, POS_AXES

__all__ = ['AXES_ATT', 'AXES_POS', 'wrap_pi', 'tracking_errors', 'window_stats']

AXES_ATT = ATT_CHANNELS
AXES_POS = POS_AXES


def wrap_pi(angle_rad):
    """Wrap to [-pi, pi) rad."""
    return (angle_rad + np.pi) % (2.0 * np.pi) - np.pi


def _attitude_error_deg(euler_rad, setpoint_rad):
    att = np.asarray(euler_rad, dtype=float) - np.asarray(setpoint_rad, dtype=float)
    att[:, 2] = wrap_pi(att[:, 2])
    return np.degrees(att)


def tracking_errors(euler_rad, setpoint_rad, position_ned_m=None, reference_position_ned_m=None,
                    estimate_euler_rad=None):
    """The tracking errors of a run, the one definition for runs and bags.

    Parameters
    ----------
    euler_rad, setpoint_rad : ndarray (N, 3)
        State roll, pitch, yaw and the attitude setpoint answering each step (rad; NaN rows:
        no setpoint).
    position_ned_m, reference_position_ned_m : ndarray (N, 3), optional
        State position and the reference answering each step (NED, m); omitted (attitude-only
        runs): no position error.
    estimate_euler_rad : ndarray (N, 3), optional
        The attitude estimate the controllers flew on at each step (/heli/state_estimate; NaN
        rows: none); omitted: no control error.

    Returns
    -------
    dict
        ``attitude_deg``: ((N, 3) state minus setpoint, deg, yaw wrapped to [-180, 180),
        AXES_ATT); ``position_m``: ((N, 3) state minus reference, m, AXES_POS) when given;
        ``attitude_control_deg``: ((N, 3) estimate minus setpoint, deg, as ``attitude_deg``)
        when the estimate is given: the error the control law sees and acts on. The truth
        error is this plus the estimator's error (estimate minus truth), which no control law
        can remove (docs/analysis.md, "Control error and estimation error").
    """
    errors = {'attitude_deg': (_attitude_error_deg(euler_rad, setpoint_rad), AXES_ATT)}
    if position_ned_m is not None:
        errors['position_m'] = (np.asarray(position_ned_m, dtype=float)
                                - np.asarray(reference_position_ned_m, dtype=float), AXES_POS)
    if estimate_euler_rad is not None:
        errors['attitude_control_deg'] = (_attitude_error_deg(estimate_euler_rad, setpoint_rad),
                                          AXES_ATT)
    return errors


def _axis_stats(err, mask, axes):
    if not mask.any():
        return {a: {'max_abs': float('nan'), 'rms': float('nan'), 'ptp': float('nan')} for a in axes}
    e = err[mask]
    out = {}
    for i, a in enumerate(axes):
        x = e[:, i]
        out[a] = {'max_abs': float(np.max(np.abs(x))), 'rms': float(np.sqrt(np.mean(x * x))),
                  'ptp': float(np.ptp(x))}
    return out


def window_stats(t_s, errors, windows, drift_span_s=1.0, samples=False):
    """Max abs, RMS, peak-to-peak and drift per axis, per window: the one statistic.

    Parameters
    ----------
    t_s : ndarray (N,)
    errors : dict
        name -> (ndarray (N, 3), axis names) (:func:`tracking_errors`); rows with a NaN are
        ignored.
    windows : dict
        name -> (start_s, end_s), half-open [start, end).
    drift_span_s : float
        ``drift`` = mean error over the window's last ``drift_span_s`` minus the mean over
        the ``drift_span_s`` before the window (NaN if the window starts at 0).
    samples : bool
        Also give each error's number of counted steps per window (``'samples'`` beside the
        axes).

    Returns
    -------
    dict
        window -> error name -> axis -> {max_abs, rms, ptp, drift} (NaN without a step).
    """
    out = {}
    for wname, (a, b) in windows.items():
        w = {}
        for ename, (err, axes) in errors.items():
            valid = np.all(np.isfinite(err), axis=1)
            mask = valid & (t_s >= a) & (t_s < b)
            st = _axis_stats(err, mask, axes)
            last = valid & (t_s >= b - drift_span_s) & (t_s < b)
            before = valid & (t_s >= a - drift_span_s) & (t_s < a)
            for i, ax in enumerate(axes):
                if last.any() and before.any():
                    st[ax]['drift'] = float(np.mean(err[last, i]) - np.mean(err[before, i]))
                else:
                    st[ax]['drift'] = float('nan')
            if samples:
                st['samples'] = int(np.count_nonzero(mask))
            w[ename] = st
        out[wname] = w
    return out
