"""The reference as plain data (no rclpy, no messages).

The trajectory node and the in-process runner both go trajectory → :func:`reference_at` (plain
floats) → controller, so they feed the controller the same numbers; the runner's compiled loop
takes the same numbers for a whole run at once from :func:`reference_rows`.
"""
import numpy as np

_ZERO3 = (0.0, 0.0, 0.0)

#: Columns of :func:`reference_rows`: the values of reference_at's keys, flattened.
ROW_FIELDS = ('pn', 'pe', 'pd', 'vn', 've', 'vd', 'an', 'ae', 'ad', 'yaw', 'yaw_rate', 'yaw_acc',
              'roll_a', 'pitch_a', 'yaw_a', 'roll_rate_a', 'pitch_rate_a', 'yaw_rate_a',
              'roll_acc_a', 'pitch_acc_a', 'yaw_acc_a')


def _t3(v):
    return (float(v[0]), float(v[1]), float(v[2]))


def _values(trajectory, t_s):
    """(attitude_mode, position, velocity, accel, yaw, yaw rate, yaw acc, attitude, attitude
    rate, attitude acc) at ``t_s``, as floats and 3-tuples of floats."""
    if hasattr(trajectory, 'sample_attitude'):
        a = trajectory.sample_attitude(t_s)
        att = (float(a.roll_rad), float(a.pitch_rad), float(a.yaw_rad))
        return (True, _ZERO3, _ZERO3, _ZERO3, att[2], float(a.rates_rad_s[2]),
                float(a.accels_rad_s2[2]), att, _t3(a.rates_rad_s), _t3(a.accels_rad_s2))
    fast = getattr(trajectory, 'sample_floats', None)
    if fast is not None:             # the same numbers as sample(), without numpy arrays
        pos, vel, acc, yaw, yaw_rate, yaw_acc = fast(t_s)
    else:
        r = trajectory.sample(t_s)
        pos, vel, acc = _t3(r.position_ned), _t3(r.velocity_ned), _t3(r.accel_ned)
        yaw, yaw_rate, yaw_acc = r.yaw_rad, r.yaw_rate_rad_s, r.yaw_acc_rad_s2
    return (False, pos, vel, acc, float(yaw), float(yaw_rate), float(yaw_acc), _ZERO3, _ZERO3,
            _ZERO3)


def reference_at(trajectory, t_s):
    """Sample ``trajectory`` at ``t_s`` into the reference dict the position loop takes.

    Keys: ``position_ned, velocity_ned, accel_ned`` (m, m/s, m/s², NED), ``yaw_rad,
    yaw_rate_rad_s, yaw_acc_rad_s2``, ``attitude_mode`` (bool) and, for attitude references,
    ``attitude_rad, attitude_rate_rad_s, attitude_acc_rad_s2`` (Euler angles and their rates).
    """
    mode, pos, vel, acc, yaw, yaw_rate, yaw_acc, att, att_rate, att_acc = _values(trajectory, t_s)
    return {'position_ned': pos, 'velocity_ned': vel, 'accel_ned': acc,
            'yaw_rad': yaw, 'yaw_rate_rad_s': yaw_rate, 'yaw_acc_rad_s2': yaw_acc,
            'attitude_mode': mode, 'attitude_rad': att, 'attitude_rate_rad_s': att_rate,
            'attitude_acc_rad_s2': att_acc}


def reference_rows(trajectory, times_s):
    """:func:`reference_at` at every time of ``times_s``: (rows, attitude modes).

    rows : ndarray (N, 21), columns :data:`ROW_FIELDS` (the same floats as the dicts' values);
    modes : ndarray (N,) of bool, the ``attitude_mode`` of each time.
    """
    n = len(times_s)
    rows = np.empty((n, len(ROW_FIELDS)))
    modes = np.empty(n, dtype=bool)
    for k, t in enumerate(times_s):
        mode, pos, vel, acc, yaw, yaw_rate, yaw_acc, att, att_rate, att_acc = _values(
            trajectory, float(t))
        modes[k] = mode
        rows[k] = pos + vel + acc + (yaw, yaw_rate, yaw_acc) + att + att_rate + att_acc
    return rows, modes
