"""The reference as plain data (no rclpy, no messages).

The trajectory node and the in-process runner both go trajectory → :func:`reference_at` (plain
floats) → controller, so they feed the controller the same numbers.
"""
_ZERO3 = (0.0, 0.0, 0.0)


def _t3(v):
    return (float(v[0]), float(v[1]), float(v[2]))


def reference_at(trajectory, t_s):
    """Sample ``trajectory`` at ``t_s`` into the reference dict the position loop takes.

    Keys: ``position_ned, velocity_ned, accel_ned`` (m, m/s, m/s², NED), ``yaw_rad,
    yaw_rate_rad_s, yaw_acc_rad_s2``, ``attitude_mode`` (bool) and, for attitude references,
    ``attitude_rad, attitude_rate_rad_s, attitude_acc_rad_s2`` (Euler angles and their rates).
    """
    if hasattr(trajectory, 'sample_attitude'):
        a = trajectory.sample_attitude(t_s)
        att = (float(a.roll_rad), float(a.pitch_rad), float(a.yaw_rad))
        return {'position_ned': _ZERO3, 'velocity_ned': _ZERO3, 'accel_ned': _ZERO3,
                'yaw_rad': att[2], 'yaw_rate_rad_s': float(a.rates_rad_s[2]),
                'yaw_acc_rad_s2': float(a.accels_rad_s2[2]), 'attitude_mode': True,
                'attitude_rad': att, 'attitude_rate_rad_s': _t3(a.rates_rad_s),
                'attitude_acc_rad_s2': _t3(a.accels_rad_s2)}
    fast = getattr(trajectory, 'sample_floats', None)
    if fast is not None:             # the same numbers as sample(), without numpy arrays
        pos, vel, acc, yaw, yaw_rate, yaw_acc = fast(t_s)
    else:
        r = trajectory.sample(t_s)
        pos, vel, acc = _t3(r.position_ned), _t3(r.velocity_ned), _t3(r.accel_ned)
        yaw, yaw_rate, yaw_acc = r.yaw_rad, r.yaw_rate_rad_s, r.yaw_acc_rad_s2
    return {'position_ned': pos, 'velocity_ned': vel, 'accel_ned': acc,
            'yaw_rad': float(yaw), 'yaw_rate_rad_s': float(yaw_rate),
            'yaw_acc_rad_s2': float(yaw_acc), 'attitude_mode': False,
            'attitude_rad': _ZERO3, 'attitude_rate_rad_s': _ZERO3, 'attitude_acc_rad_s2': _ZERO3}
