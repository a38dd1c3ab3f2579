"""The reference as plain data and as interfaces_pkg/TrajectoryReference (no rclpy).

The trajectory node and the in-process runner both go trajectory → :func:`reference_at` (plain
floats) → controller, so they feed the controller the same numbers.
"""
from geometry_msgs.msg import Vector3
from interfaces_pkg.msg import TrajectoryReference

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
    r = trajectory.sample(t_s)
    return {'position_ned': _t3(r.position_ned), 'velocity_ned': _t3(r.velocity_ned),
            'accel_ned': _t3(r.accel_ned), 'yaw_rad': float(r.yaw_rad),
            'yaw_rate_rad_s': float(r.yaw_rate_rad_s), 'yaw_acc_rad_s2': float(r.yaw_acc_rad_s2),
            'attitude_mode': False, 'attitude_rad': _ZERO3, 'attitude_rate_rad_s': _ZERO3,
            'attitude_acc_rad_s2': _ZERO3}


def _vec(v):
    return Vector3(x=v[0], y=v[1], z=v[2])


def reference_msg(ref):
    """Reference dict -> TrajectoryReference (header and state fields left to the caller)."""
    msg = TrajectoryReference()
    msg.position = _vec(ref['position_ned'])
    msg.velocity = _vec(ref['velocity_ned'])
    msg.acceleration = _vec(ref['accel_ned'])
    msg.yaw = ref['yaw_rad']
    msg.yaw_rate = ref['yaw_rate_rad_s']
    msg.yaw_acceleration = ref['yaw_acc_rad_s2']
    msg.attitude_mode = bool(ref['attitude_mode'])
    msg.attitude = _vec(ref['attitude_rad'])
    msg.attitude_rate = _vec(ref['attitude_rate_rad_s'])
    msg.attitude_acceleration = _vec(ref['attitude_acc_rad_s2'])
    return msg


def _f3(v):
    return (v.x, v.y, v.z)


def reference_from_msg(msg):
    """TrajectoryReference -> reference dict (exact inverse of :func:`reference_msg`)."""
    return {'position_ned': _f3(msg.position), 'velocity_ned': _f3(msg.velocity),
            'accel_ned': _f3(msg.acceleration), 'yaw_rad': msg.yaw, 'yaw_rate_rad_s': msg.yaw_rate,
            'yaw_acc_rad_s2': msg.yaw_acceleration, 'attitude_mode': msg.attitude_mode,
            'attitude_rad': _f3(msg.attitude), 'attitude_rate_rad_s': _f3(msg.attitude_rate),
            'attitude_acc_rad_s2': _f3(msg.attitude_acceleration)}
