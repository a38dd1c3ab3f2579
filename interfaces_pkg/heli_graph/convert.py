"""Conversions between the graph's messages and plain data (dicts and tuples of floats).

No rclpy: the nodes and the in-process runner build byte-identical messages with these, and the
cores (plant, controllers, trajectories) never see a message.
Frames: HeliState is NED/FRD (docs/conventions.md); nav_msgs/Odometry is converted to the
ROS convention (REP 103: ENU world ``map``, FLU body ``base_link``) so RViz shows it upright.
"""
import math

from geometry_msgs.msg import Vector3
from interfaces_pkg.msg import (AttitudeSetpoint, Disturbance, GnssFix, HeliState, ObserverChannel,
                                ObserverState, RotorCommand, RotorInputs, TrajectoryReference)
from nav_msgs.msg import Odometry
from sensor_msgs.msg import Imu

FRAME_NED = 'ned'
_NAN3 = (math.nan,) * 3


def _vec(v):
    return Vector3(x=float(v[0]), y=float(v[1]), z=float(v[2]))


def _set_stamp(stamp, t_ns):
    stamp.sec, stamp.nanosec = divmod(int(t_ns), 1_000_000_000)


def rotor_inputs_msg(inputs):
    """(collective, lon, lat, tail) rad -> interfaces_pkg/RotorInputs."""
    c, lo, la, t = (float(x) for x in inputs)
    return RotorInputs(collective=c, lon_cyclic=lo, lat_cyclic=la, tail_collective=t)


def rotor_inputs_tuple(msg):
    """interfaces_pkg/RotorInputs -> (collective, lon, lat, tail) rad."""
    return (msg.collective, msg.lon_cyclic, msg.lat_cyclic, msg.tail_collective)


def state_msg(out):
    """Simulator.outputs() -> interfaces_pkg/HeliState."""
    msg = HeliState()
    _set_stamp(msg.header.stamp, out['stamp_ns'])
    msg.header.frame_id = FRAME_NED
    msg.step = int(out['step'])
    msg.position = _vec(out['position_ned_m'])
    msg.velocity_body = _vec(out['velocity_body_m_s'])
    msg.velocity_ground = _vec(out['velocity_ned_m_s'])
    msg.roll, msg.pitch, msg.yaw = (float(x) for x in out['euler_rad'])
    msg.angular_velocity = _vec(out['body_rates_rad_s'])
    msg.flap_lon, msg.flap_lat = (float(x) for x in out['flapping_rad'])
    msg.mass = float(out['mass_kg'])
    msg.inertia = _vec(out['inertia_diag_kg_m2'])
    msg.applied_inputs = rotor_inputs_msg(out['applied_inputs'])
    msg.acceleration_ground = _vec(out.get('accel_ned_m_s2', _NAN3))   # NaN: not known
    return msg


def imu_msg(stamp_ns, gyro_frd, accel_frd, gyro_sigma=0.0, accel_sigma=0.0, frame_id='base_link'):
    """An IMU sample (FRD body axes, rad/s and m/s^2) -> sensor_msgs/Imu in FLU ``base_link``.

    REP 145/103: body axes forward-left-up, so y and z change sign. No orientation (a raw IMU):
    ``orientation_covariance[0] = -1``. The diagonal covariances are the white-noise variances.
    """
    msg = Imu()
    _set_stamp(msg.header.stamp, stamp_ns)
    msg.header.frame_id = frame_id
    msg.orientation_covariance[0] = -1.0
    msg.angular_velocity = Vector3(x=float(gyro_frd[0]), y=-float(gyro_frd[1]), z=-float(gyro_frd[2]))
    msg.linear_acceleration = Vector3(x=float(accel_frd[0]), y=-float(accel_frd[1]),
                                      z=-float(accel_frd[2]))
    g2, a2 = float(gyro_sigma) ** 2, float(accel_sigma) ** 2
    for i in (0, 4, 8):
        msg.angular_velocity_covariance[i] = g2
        msg.linear_acceleration_covariance[i] = a2
    return msg


def imu_frd(msg):
    """sensor_msgs/Imu (FLU) -> (gyro, accel) in FRD, the inverse of :func:`imu_msg`."""
    w, a = msg.angular_velocity, msg.linear_acceleration
    return (w.x, -w.y, -w.z), (a.x, -a.y, -a.z)


def gnss_msg(fix, delivered_step, step_ns):
    """A delivered ``heli_sim_pkg.aircraft.sensors.GnssFix`` -> interfaces_pkg/GnssFix."""
    msg = GnssFix()
    _set_stamp(msg.header.stamp, int(fix.measured_step) * int(step_ns))
    msg.header.frame_id = FRAME_NED
    msg.measured_step = int(fix.measured_step)
    msg.delivered_step = int(delivered_step)
    msg.position = _vec(fix.position_ned_m)
    msg.velocity = _vec(fix.velocity_ned_m_s)
    msg.heading = float(fix.heading_rad)
    return msg


def quat_zyx(roll, pitch, yaw):
    """Quaternion (w, x, y, z) of R = Rz(yaw) Ry(pitch) Rx(roll)."""
    cr, sr = math.cos(roll / 2), math.sin(roll / 2)
    cp, sp = math.cos(pitch / 2), math.sin(pitch / 2)
    cy, sy = math.cos(yaw / 2), math.sin(yaw / 2)
    return (cr * cp * cy + sr * sp * sy, sr * cp * cy - cr * sp * sy,
            cr * sp * cy + sr * cp * sy, cr * cp * sy - sr * sp * cy)


def enu_pose(position_ned, euler_ned_frd):
    """A NED position and NED/FRD Euler angles -> ((x, y, z) ENU, (w, x, y, z) of FLU in ENU).

    NED -> ENU swaps x and y and negates z; FRD -> FLU negates y and z, so the ENU/FLU attitude
    is roll' = roll, pitch' = -pitch, yaw' = pi/2 - yaw (/heli/odom, and /tf in
    heli_graph.conventions).
    """
    n, e, d = (float(x) for x in position_ned)
    roll, pitch, yaw = (float(x) for x in euler_ned_frd)
    return (e, n, -d), quat_zyx(roll, -pitch, math.pi / 2 - yaw)


def odometry_msg(out, world_frame='map', body_frame='base_link'):
    """Simulator.outputs() -> nav_msgs/Odometry in ENU (world) / FLU (body).

    NED -> ENU swaps x and y and negates z; FRD -> FLU negates y and z. The ENU/FLU attitude
    is therefore roll' = roll, pitch' = -pitch, yaw' = pi/2 - yaw.
    """
    msg = Odometry()
    _set_stamp(msg.header.stamp, out['stamp_ns'])
    msg.header.frame_id = world_frame
    msg.child_frame_id = body_frame
    (x, y, z), (w, qx, qy, qz) = enu_pose(out['position_ned_m'], out['euler_rad'])
    msg.pose.pose.position.x, msg.pose.pose.position.y, msg.pose.pose.position.z = x, y, z
    q = msg.pose.pose.orientation
    q.w, q.x, q.y, q.z = w, qx, qy, qz
    u, v, wb = out['velocity_body_m_s']
    msg.twist.twist.linear = _vec((u, -v, -wb))
    p, qr, r = out['body_rates_rad_s']
    msg.twist.twist.angular = _vec((p, -qr, -r))
    return msg


def state_from_msg(msg):
    """interfaces_pkg/HeliState -> dict of tuples (what the controllers and analysis read)."""
    return {
        'step': msg.step,
        'stamp_ns': msg.header.stamp.sec * 1_000_000_000 + msg.header.stamp.nanosec,
        'position_ned_m': (msg.position.x, msg.position.y, msg.position.z),
        'velocity_body_m_s': (msg.velocity_body.x, msg.velocity_body.y, msg.velocity_body.z),
        'velocity_ned_m_s': (msg.velocity_ground.x, msg.velocity_ground.y, msg.velocity_ground.z),
        'euler_rad': (msg.roll, msg.pitch, msg.yaw),
        'body_rates_rad_s': (msg.angular_velocity.x, msg.angular_velocity.y, msg.angular_velocity.z),
        'mass_kg': msg.mass,
        'inertia_diag_kg_m2': (msg.inertia.x, msg.inertia.y, msg.inertia.z),
        'accel_ned_m_s2': (msg.acceleration_ground.x, msg.acceleration_ground.y,
                           msg.acceleration_ground.z),
    }


def disturbance_msg(sample):
    """heli_sim_pkg.world.disturbances.DisturbanceSample -> interfaces_pkg/Disturbance (no stamp)."""
    msg = Disturbance()
    msg.force = _vec(sample.force_body_n)
    msg.moment = _vec(sample.moment_body_nm)
    msg.wind = _vec(sample.wind_ned_m_s)
    if sample.mass_override_kg is not None:
        msg.override_mass_properties = True
        msg.mass = float(sample.mass_override_kg)
        msg.inertia = _vec(sample.inertia_override_kg_m2)
    return msg


def disturbance_args(msg):
    """interfaces_pkg/Disturbance -> keyword arguments of Simulator.apply_disturbance."""
    args = {'force_body_n': (msg.force.x, msg.force.y, msg.force.z),
            'moment_body_nm': (msg.moment.x, msg.moment.y, msg.moment.z),
            'wind_ned_m_s': (msg.wind.x, msg.wind.y, msg.wind.z)}
    if msg.override_mass_properties:
        args['mass_kg'] = msg.mass
        args['inertia_diag'] = (msg.inertia.x, msg.inertia.y, msg.inertia.z)
    return args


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


SETPOINT_FIELDS = ('roll', 'pitch', 'yaw', 'roll_rate', 'pitch_rate', 'yaw_rate', 'roll_acc',
                   'pitch_acc', 'yaw_acc', 'collective_rad')


def setpoint_msg(sp):
    """An attitude setpoint (any object with :data:`SETPOINT_FIELDS`) -> AttitudeSetpoint msg."""
    msg = AttitudeSetpoint()
    msg.roll, msg.pitch, msg.yaw = float(sp.roll), float(sp.pitch), float(sp.yaw)
    msg.rate = _vec((sp.roll_rate, sp.pitch_rate, sp.yaw_rate))
    msg.acceleration = _vec((sp.roll_acc, sp.pitch_acc, sp.yaw_acc))
    msg.collective = float(sp.collective_rad)
    return msg


def setpoint_fields(msg):
    """AttitudeSetpoint msg -> dict keyed by :data:`SETPOINT_FIELDS` (the core's dataclass fields)."""
    return {'roll': msg.roll, 'pitch': msg.pitch, 'yaw': msg.yaw,
            'roll_rate': msg.rate.x, 'pitch_rate': msg.rate.y, 'yaw_rate': msg.rate.z,
            'roll_acc': msg.acceleration.x, 'pitch_acc': msg.acceleration.y,
            'yaw_acc': msg.acceleration.z, 'collective_rad': msg.collective}


def rotor_command_msg(cmd):
    """A rotor command (collective_rad, lon_cyclic_rad, lat_cyclic_rad, tail_collective_rad) -> msg."""
    msg = RotorCommand()
    msg.inputs = rotor_inputs_msg((cmd.collective_rad, cmd.lon_cyclic_rad, cmd.lat_cyclic_rad,
                                   cmd.tail_collective_rad))
    return msg


def observer_state_msg(controller_type, telemetry, fault_count):
    """Channel telemetry (objects with the ObserverChannel field names) -> ObserverState msg."""
    msg = ObserverState()
    msg.controller_type = controller_type
    msg.fault_count = int(fault_count)
    msg.channels = [ObserverChannel(
        name=t.name, reference=float(t.reference), measurement=float(t.measurement),
        x1_hat=float(t.x1_hat), x2_hat=float(t.x2_hat), x3_hat=float(t.x3_hat),
        beta1=float(t.beta1), beta2=float(t.beta2), beta3=float(t.beta3), s=float(t.s), u=float(t.u))
        for t in telemetry]
    return msg
