"""The ROS 2 conventions a user's tools expect: TF frames, the reference pose, diagnostics.

No rclpy (message classes only), like :mod:`heli_graph.convert`: the simulator and the
controllers call these to build the messages, the tests call them to check the bags.

Frames (REP 103/105, docs/conventions.md "ROS frames"):

* ``map``: the world, ENU (x east, y north, z up), origin at the NED origin of the scenario;
* ``base_link``: the body of the TRUE state, FLU (x forward, y left, z up) at the CG;
* ``base_link_estimate``: the body where the estimator puts it (the state the controllers fly on;
  the same as ``base_link`` with the ideal profile);
* ``base_link_frd``: the NED/FRD body of HeliState (static: a half turn about x from base_link);
* ``imu_link``, ``gnss_link``: the sensors, at the CG without lever arm (docs/sensors.md), static.

No ``odom`` frame: the simulator's truth is drift-free, so ``map`` -> ``base_link`` is published
directly (REP 105 allows a world-fixed ``map`` without ``odom`` when nothing drifts).
"""
import math

from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus, KeyValue
from geometry_msgs.msg import PoseStamped, TransformStamped
from tf2_msgs.msg import TFMessage

from .convert import _set_stamp, enu_pose

TOPIC_TF = '/tf'
TOPIC_TF_STATIC = '/tf_static'
TOPIC_DIAGNOSTICS = '/diagnostics'
TOPIC_REFERENCE_POSE = '/heli/reference_pose'

FRAME_MAP = 'map'
FRAME_BASE = 'base_link'
FRAME_ESTIMATE = 'base_link_estimate'
FRAME_FRD = 'base_link_frd'
FRAME_IMU = 'imu_link'
FRAME_GNSS = 'gnss_link'

# diagnostic_msgs/DiagnosticStatus levels (bytes in rclpy)
OK, WARN, ERROR, STALE = 0, 1, 2, 3
LEVEL_NAMES = {OK: 'OK', WARN: 'WARN', ERROR: 'ERROR', STALE: 'STALE'}


def transform(stamp_ns, parent, child, xyz=(0.0, 0.0, 0.0), wxyz=(1.0, 0.0, 0.0, 0.0)):
    """geometry_msgs/TransformStamped ``parent`` -> ``child`` (translation, rotation w x y z)."""
    t = TransformStamped()
    _set_stamp(t.header.stamp, stamp_ns)
    t.header.frame_id = parent
    t.child_frame_id = child
    tr, q = t.transform.translation, t.transform.rotation
    tr.x, tr.y, tr.z = (float(v) for v in xyz)
    q.w, q.x, q.y, q.z = (float(v) for v in wxyz)
    return t


def body_transform(out, child=FRAME_BASE):
    """Simulator.outputs() / estimate() dict -> ``map`` -> ``child`` at its stamp."""
    xyz, q = enu_pose(out['position_ned_m'], out['euler_rad'])
    return transform(out['stamp_ns'], FRAME_MAP, child, xyz, q)


def tf_message(truth, estimate=None):
    """/tf of one state step: map -> base_link (truth) and map -> base_link_estimate.

    ``estimate`` None (the ideal profile: the controllers fly on the truth) gives the estimate
    frame the truth's pose, so the frame always exists for a viewer.
    """
    est = dict(estimate if estimate is not None else truth)
    est['stamp_ns'] = truth['stamp_ns']
    return TFMessage(transforms=[body_transform(truth, FRAME_BASE),
                                 body_transform(est, FRAME_ESTIMATE)])


def static_tf_message(stamp_ns=0):
    """/tf_static: base_link -> base_link_frd (a half turn about x), imu_link, gnss_link."""
    return TFMessage(transforms=[
        transform(stamp_ns, FRAME_BASE, FRAME_FRD, wxyz=(0.0, 1.0, 0.0, 0.0)),
        transform(stamp_ns, FRAME_BASE, FRAME_IMU),
        transform(stamp_ns, FRAME_BASE, FRAME_GNSS),
    ])


def reference_pose_msg(stamp_ns, position_ned, yaw_rad, attitude_rad=None):
    """The reference as geometry_msgs/PoseStamped in ``map`` (ENU/FLU), for the viewers.

    Position references carry a yaw only (roll and pitch 0); attitude references their attitude.
    """
    roll, pitch = (0.0, 0.0) if attitude_rad is None else (attitude_rad[0], attitude_rad[1])
    yaw = yaw_rad if attitude_rad is None else attitude_rad[2]
    xyz, q = enu_pose(position_ned, (roll, pitch, yaw))
    msg = PoseStamped()
    _set_stamp(msg.header.stamp, stamp_ns)
    msg.header.frame_id = FRAME_MAP
    p, o = msg.pose.position, msg.pose.orientation
    p.x, p.y, p.z = xyz
    o.w, o.x, o.y, o.z = q
    return msg


# ---------------------------------------------------------------------- diagnostics
_SIM_COUNTERS = ('missed_commands', 'late_commands', 'rejected_commands', 'missed_disturbances',
                 'rejected_disturbances', 'stale_messages', 'foreign_messages', 'sim_stalls')


def sim_level(status, previous=None):
    """(level, message) of the simulator from its /heli/sim_status dict.

    ERROR: the run stopped on an error, or the watchdog holds the trim (a dead controller).
    WARN: the watchdog holds the last command, another simulator publishes on the domain, or a
    fault counter (missed / late / rejected commands or disturbances, stale or foreign messages,
    the simulator's own stalls) grew since ``previous`` (the status of the last report; None: since the start, for the
    report at the end of a run). OK otherwise.
    """
    if status.get('error'):
        return ERROR, str(status['error'])
    if status.get('failsafe') == 'trim':
        return ERROR, 'watchdog: no rotor commands, trim inputs held'
    grown = [k for k in _SIM_COUNTERS
             if status.get(k, 0) > (previous or {}).get(k, 0)]
    if status.get('failsafe') == 'hold':
        return WARN, 'watchdog: rotor commands late, last command held'
    if status.get('other_state_publishers', 0):
        return WARN, 'another publisher of /heli/state on the domain'
    if grown:
        return WARN, ', '.join(f'{k.replace("_", " ")} {status[k]}' for k in grown)
    return OK, 'finished' if status.get('finished') else 'running'


def _kv(data):
    out = []
    for key in sorted(data):
        value = data[key]
        if isinstance(value, float):
            text = f'{value:.6g}'
        elif value is None:
            text = ''
        else:
            text = str(value)
        out.append(KeyValue(key=str(key), value=text))
    return out


def diagnostic_status(name, level, message, data, hardware_id='heli_sim'):
    """diagnostic_msgs/DiagnosticStatus with the key-values of ``data`` (sorted by key)."""
    return DiagnosticStatus(level=bytes([int(level)]), name=name, message=message,
                            hardware_id=hardware_id, values=_kv(data))


def diagnostic_array(stamp_ns, statuses):
    """diagnostic_msgs/DiagnosticArray of ``statuses`` at ``stamp_ns`` (sim time)."""
    msg = DiagnosticArray(status=list(statuses))
    _set_stamp(msg.header.stamp, stamp_ns)
    return msg


def level_of(status_msg):
    """The level of a DiagnosticStatus as an int (rclpy gives bytes, rosbags an int)."""
    level = status_msg.level
    return level[0] if isinstance(level, (bytes, bytearray)) else int(level)


def controller_level(status, previous=None):
    """(level, message) of a controller node from its status dict (:class:`ControllerStatus`).

    WARN when the fault count (non-finite inputs, output held) grew since ``previous``; OK
    otherwise. A controller that answers nothing publishes nothing: a monitor shows it STALE,
    and the simulator's report turns WARN (late commands, watchdog) or ERROR (dead controller).
    """
    grown = status.get('fault_count', 0) - (previous or {}).get('fault_count', 0)
    if grown > 0:
        return WARN, f'{grown} non-finite input(s), output held (fault count {status["fault_count"]})'
    return OK, f'answering (step {status.get("step", 0)})'


# ---------------------------------------------------------------------- GNSS as users read it
TOPIC_NAVSAT = '/heli/gnss/fix'
TOPIC_GNSS_VELOCITY = '/heli/gnss/velocity'
DEFAULT_GEODETIC_ORIGIN = (30.0, 120.0, 10.0)
"""[ours] Latitude (deg), longitude (deg), WGS-84 ellipsoidal height (m) of the NED origin: the
paper gives no site; the simulator's parameter ``geodetic_origin`` sets another (docs/sensors.md)."""

WGS84_A = 6378137.0
WGS84_F = 1.0 / 298.257223563
WGS84_E2 = WGS84_F * (2.0 - WGS84_F)


def _ecef(lat_rad, lon_rad, h):
    n = WGS84_A / math.sqrt(1.0 - WGS84_E2 * math.sin(lat_rad) ** 2)
    return ((n + h) * math.cos(lat_rad) * math.cos(lon_rad),
            (n + h) * math.cos(lat_rad) * math.sin(lon_rad),
            (n * (1.0 - WGS84_E2) + h) * math.sin(lat_rad))


def check_geodetic_origin(origin, name='geodetic_origin'):
    """(lat deg, lon deg, h m) checked: 3 finite numbers, |lat| < 90, |lon| <= 180."""
    vals = [float(x) for x in origin]
    if len(vals) != 3 or not all(math.isfinite(x) for x in vals):
        raise ValueError(f'parameter {name} = {list(origin)} must be 3 finite numbers '
                         '[latitude deg, longitude deg, ellipsoidal height m]')
    if not -90.0 < vals[0] < 90.0 or not -180.0 <= vals[1] <= 180.0:
        raise ValueError(f'parameter {name} = {vals}: latitude must be in (-90, 90) deg and '
                         'longitude in [-180, 180] deg')
    return tuple(vals)


def ned_to_geodetic(ned, origin=DEFAULT_GEODETIC_ORIGIN):
    """A NED position (m) about ``origin`` (lat deg, lon deg, h m) -> (lat deg, lon deg, h m).

    Exact on WGS-84 (NED -> ECEF by the origin's rotation, ECEF -> geodetic by fixed-point
    iteration on the latitude, to far below a millimetre).
    """
    lat0, lon0 = math.radians(origin[0]), math.radians(origin[1])
    x0, y0, z0 = _ecef(lat0, lon0, origin[2])
    n, e, d = (float(v) for v in ned)
    sl, cl, so, co = math.sin(lat0), math.cos(lat0), math.sin(lon0), math.cos(lon0)
    x = x0 - sl * co * n - so * e - cl * co * d
    y = y0 - sl * so * n + co * e - cl * so * d
    z = z0 + cl * n - sl * d
    lon = math.atan2(y, x)
    p = math.hypot(x, y)
    lat = math.atan2(z, p * (1.0 - WGS84_E2))
    for _ in range(8):
        nn = WGS84_A / math.sqrt(1.0 - WGS84_E2 * math.sin(lat) ** 2)
        h = p / math.cos(lat) - nn
        lat = math.atan2(z, p * (1.0 - WGS84_E2 * nn / (nn + h)))
    nn = WGS84_A / math.sqrt(1.0 - WGS84_E2 * math.sin(lat) ** 2)
    h = p / math.cos(lat) - nn
    return math.degrees(lat), math.degrees(lon), h


def geodetic_to_ned(lla, origin=DEFAULT_GEODETIC_ORIGIN):
    """The inverse of :func:`ned_to_geodetic` (what a test or a user's tool does with a fix)."""
    lat0, lon0 = math.radians(origin[0]), math.radians(origin[1])
    x0, y0, z0 = _ecef(lat0, lon0, origin[2])
    x, y, z = _ecef(math.radians(lla[0]), math.radians(lla[1]), lla[2])
    dx, dy, dz = x - x0, y - y0, z - z0
    sl, cl, so, co = math.sin(lat0), math.cos(lat0), math.sin(lon0), math.cos(lon0)
    return (-sl * co * dx - sl * so * dy + cl * dz, -so * dx + co * dy,
            -cl * co * dx - cl * so * dy - sl * dz)


def navsat_msg(fix, sigmas, step_ns, origin=DEFAULT_GEODETIC_ORIGIN, frame_id=FRAME_GNSS):
    """A delivered GNSS fix -> sensor_msgs/NavSatFix (beside the project's GnssFix).

    Stamp: the measurement's sim time, as GnssFix. Status: GBAS_FIX (the simulated receiver is an
    RTK one, docs/sensors.md), service GPS. Covariance: diagonal known, in the ENU tangent plane
    (the message's convention): (sigma_east^2, sigma_north^2, sigma_up^2) from the receiver's
    1-sigma ``sigmas`` (north, east, down, v_n, v_e, v_d, heading).
    """
    from sensor_msgs.msg import NavSatFix, NavSatStatus
    msg = NavSatFix()
    _set_stamp(msg.header.stamp, int(fix.measured_step) * int(step_ns))
    msg.header.frame_id = frame_id
    msg.status.status = NavSatStatus.STATUS_GBAS_FIX
    msg.status.service = NavSatStatus.SERVICE_GPS
    msg.latitude, msg.longitude, msg.altitude = ned_to_geodetic(fix.position_ned_m, origin)
    sn, se, sd = (float(s) for s in sigmas[:3])
    cov = [0.0] * 9
    cov[0], cov[4], cov[8] = se * se, sn * sn, sd * sd
    msg.position_covariance = cov
    msg.position_covariance_type = NavSatFix.COVARIANCE_TYPE_DIAGONAL_KNOWN
    return msg


def gnss_twist_msg(fix, sigmas, step_ns, frame_id=FRAME_MAP):
    """A delivered GNSS fix's velocity -> geometry_msgs/TwistWithCovarianceStamped.

    Linear velocity in ``map`` (ENU: v_east, v_north, v_up), covariance diagonal from the
    receiver's velocity sigmas; the angular part is unknown (variance -1 on its diagonal is not a
    ROS convention, so a large 1e6 rad^2/s^2 is given, as robot_localization reads it).
    """
    from geometry_msgs.msg import TwistWithCovarianceStamped
    msg = TwistWithCovarianceStamped()
    _set_stamp(msg.header.stamp, int(fix.measured_step) * int(step_ns))
    msg.header.frame_id = frame_id
    vn, ve, vd = (float(v) for v in fix.velocity_ned_m_s)
    lin = msg.twist.twist.linear
    lin.x, lin.y, lin.z = ve, vn, -vd
    svn, sve, svd = (float(s) for s in sigmas[3:6])
    cov = [0.0] * 36
    cov[0], cov[7], cov[14] = sve * sve, svn * svn, svd * svd
    cov[21] = cov[28] = cov[35] = 1e6
    msg.twist.covariance = cov
    return msg


def reference_pose_from_msg(ref):
    """interfaces_pkg/TrajectoryReference -> PoseStamped in ``map`` at the reference's stamp."""
    stamp = ref.header.stamp.sec * 1_000_000_000 + ref.header.stamp.nanosec
    p, a = ref.position, ref.attitude
    return reference_pose_msg(stamp, (p.x, p.y, p.z), ref.yaw,
                              (a.x, a.y, a.z) if ref.attitude_mode else None)
