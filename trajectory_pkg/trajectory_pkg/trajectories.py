"""Reference trajectories for the cascade (position) and attitude-only tests.

Pure core: imports numpy and the standard library only (no rclpy). The ``trajectory``
node samples these objects; the scenario loader builds them with :func:`make_trajectory`.

Frames and units follow docs/conventions.md: positions in NED (m, z down, so a climb has a
negative z velocity), angles in rad, SI everywhere. Scenario specs (dicts from YAML) give
angles in degrees in fields whose name ends in ``_deg``; the objects themselves take rad.

Every trajectory has analytic first and second derivatives (no numeric differencing).

Sampling conventions
--------------------
* Steps are half-open in time: a step at ``t_i`` is in the reference for ``t >= t_i``.
* Before ``t = 0`` (or before the first waypoint) the reference holds its start value with
  zero derivatives.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any, Mapping, Optional, Sequence, Tuple

import numpy as np

__all__ = [
    'ReferenceSample',
    'AttitudeReferenceSample',
    'TrajectorySpecError',
    'HoverHold',
    'Figure8Climb',
    'Helix',
    'StepSequence',
    'Waypoints',
    'AttitudeStep',
    'make_trajectory',
    'normalize_trajectory_spec',
    'TRAJECTORY_TYPES',
    'wrap_angle_rad',
]


def wrap_angle_rad(angle_rad: float) -> float:
    """Wrap an angle to the interval (-pi, pi]."""
    wrapped = math.remainder(float(angle_rad), 2.0 * math.pi)  # in [-pi, pi]
    if wrapped <= -math.pi:
        wrapped += 2.0 * math.pi
    return wrapped


@dataclass(frozen=True)
class ReferenceSample:
    """Position/yaw reference at one instant (NED, SI).

    Attributes
    ----------
    position_ned : numpy.ndarray, shape (3,)
        Reference position (m), NED (z down).
    velocity_ned : numpy.ndarray, shape (3,)
        Its analytic time derivative (m/s).
    accel_ned : numpy.ndarray, shape (3,)
        Its analytic second time derivative (m/s^2).
    yaw_rad : float
        Yaw reference (rad), wrapped to (-pi, pi].
    yaw_rate_rad_s : float
        d(yaw)/dt (rad/s).
    yaw_acc_rad_s2 : float
        d^2(yaw)/dt^2 (rad/s^2).
    """

    position_ned: np.ndarray
    velocity_ned: np.ndarray
    accel_ned: np.ndarray
    yaw_rad: float
    yaw_rate_rad_s: float
    yaw_acc_rad_s2: float


@dataclass(frozen=True)
class AttitudeReferenceSample:
    """Attitude reference at one instant (Z-Y-X Euler angles, rad).

    Attributes
    ----------
    roll_rad, pitch_rad, yaw_rad : float
        Euler angles phi, theta, psi (rad).
    rates_rad_s : numpy.ndarray, shape (3,)
        Euler-angle rates (d phi/dt, d theta/dt, d psi/dt) in rad/s (NOT body rates p, q, r).
    accels_rad_s2 : numpy.ndarray, shape (3,)
        Euler-angle accelerations (rad/s^2).
    """

    roll_rad: float
    pitch_rad: float
    yaw_rad: float
    rates_rad_s: np.ndarray
    accels_rad_s2: np.ndarray


class TrajectorySpecError(ValueError):
    """Invalid trajectory spec; ``field`` is the offending field's name (or '' for the type)."""

    def __init__(self, field_name: str, reason: str):
        self.field = field_name
        self.reason = reason
        super().__init__(f'{field_name}: {reason}' if field_name else reason)


# --------------------------------------------------------------------------------------
# Smooth-transition helpers (analytic)
# --------------------------------------------------------------------------------------

def _min_jerk(s: float) -> Tuple[float, float, float]:
    """Quintic minimum-jerk blend h(s) = 10s^3 - 15s^4 + 6s^5 and dh/ds, d2h/ds2.

    h(0)=0, h(1)=1, first and second derivatives zero at both ends. ``s`` is clipped to [0, 1].
    """
    if s <= 0.0:
        return 0.0, 0.0, 0.0
    if s >= 1.0:
        return 1.0, 0.0, 0.0
    s2 = s * s
    h = s2 * s * (10.0 - 15.0 * s + 6.0 * s2)
    dh = 30.0 * s2 * (1.0 - 2.0 * s + s2)
    ddh = 60.0 * s * (1.0 - 3.0 * s + 2.0 * s2)
    return h, dh, ddh


def _vec3(value: Any, name: str) -> np.ndarray:
    arr = np.asarray(value, dtype=float)
    if arr.shape != (3,):
        raise ValueError(f'{name}: expected 3 numbers, got {value!r}')
    if not np.all(np.isfinite(arr)):
        raise ValueError(f'{name}: values must be finite, got {value!r}')
    return arr


def _finite(value: Any, name: str) -> float:
    try:
        out = float(value)
    except (TypeError, ValueError):
        raise ValueError(f'{name}: expected a number, got {value!r}') from None
    if not math.isfinite(out):
        raise ValueError(f'{name}: must be finite, got {value!r}')
    return out


def _zeros3() -> np.ndarray:
    return np.zeros(3)


# --------------------------------------------------------------------------------------
# Trajectories
# --------------------------------------------------------------------------------------

class HoverHold:
    """Constant position and yaw (hover); all derivatives zero.

    Parameters
    ----------
    position_ned : sequence of 3 float
        Hover position (m), NED.
    yaw_rad : float
        Yaw (rad).
    """

    def __init__(self, position_ned: Sequence[float], yaw_rad: float = 0.0):
        self.position_ned = _vec3(position_ned, 'position_ned')
        self.yaw_rad = wrap_angle_rad(_finite(yaw_rad, 'yaw_rad'))

    def sample(self, t_s: float) -> ReferenceSample:
        """Reference at time ``t_s`` (s): the hover point for every t."""
        return ReferenceSample(self.position_ned.copy(), _zeros3(), _zeros3(),
                               self.yaw_rad, 0.0, 0.0)


class Figure8Climb:
    """Climbing figure-8 (lemniscate of Gerono, rotated) with a smooth ramp-in from hover.

    Path, with path parameter phi (rad) and progress time tau (s), phi = omega * tau::

        x(tau) = x0 + (size_x/2) * sin(phi)
        y(tau) = y0 + (size_y/2) * sin(2 phi)
        z(tau) = z0 - climb_rate * tau          (NED: climbing means z decreasing)

    so the horizontal extent is exactly ``size_x_m`` in x and ``size_y_m`` in y, and the path
    crosses itself at the start point (x0, y0) at phi = 0, pi, 2 pi, ...
    (omega = 2 pi / period).

    Ramp-in: the progress time advances at the rate tau_dot(t) = S(t / ramp_s), with the
    cubic smoothstep S(s) = 3 s^2 - 2 s^3 (S(0)=0, S(1)=1, S'(0)=S'(1)=0), and
    tau_dot = 1 after the ramp. tau(t) = ramp_s * (s^3 - s^4/2) during the ramp and
    tau = t - ramp_s/2 after it. Hence velocity (proportional to tau_dot) and acceleration
    (terms in tau_dot^2 and tau_ddot) are zero at t = 0 and continuous at t = ramp_s:
    the start is hover, with no step in position, velocity or acceleration. For t < 0 the
    reference holds the start point. The climb ramps in with the same tau.

    Yaw: ``yaw_mode='fixed'`` holds ``yaw_rad``; ``yaw_mode='path'`` points the nose along the
    horizontal path tangent, psi = atan2(dy/dphi, dx/dphi) + yaw_rad (yaw_rad is then an
    offset). The tangent never vanishes on this curve (cos phi and cos 2 phi are never zero
    together), so psi is defined even at the start, where the speed is zero; its rate and
    acceleration are analytic (chain rule through phi).

    Parameters
    ----------
    size_x_m, size_y_m : float
        Peak-to-peak extent in x (north) and y (east) (m), > 0.
    period_s : float
        Time for one full figure-8 at full speed (s), > 0.
    climb_rate_m_s : float
        Climb rate at full speed (m/s); positive climbs (z decreases). May be 0 or negative.
    start_ned : sequence of 3 float
        Start (and crossing) point (m), NED.
    ramp_s : float
        Ramp-in duration (s), >= 0 (0 gives an instantaneous start: a velocity step).
    yaw_mode : {'fixed', 'path'}
        See above.
    yaw_rad : float
        Fixed yaw (rad) or the offset added to the path tangent.
    """

    def __init__(self, size_x_m: float = 40.0, size_y_m: float = 20.0, period_s: float = 40.0,
                 climb_rate_m_s: float = 0.3, start_ned: Sequence[float] = (0.0, 0.0, -10.0),
                 ramp_s: float = 5.0, yaw_mode: str = 'fixed', yaw_rad: float = 0.0):
        self.size_x_m = _finite(size_x_m, 'size_x_m')
        self.size_y_m = _finite(size_y_m, 'size_y_m')
        self.period_s = _finite(period_s, 'period_s')
        self.climb_rate_m_s = _finite(climb_rate_m_s, 'climb_rate_m_s')
        self.start_ned = _vec3(start_ned, 'start_ned')
        self.ramp_s = _finite(ramp_s, 'ramp_s')
        self.yaw_rad = _finite(yaw_rad, 'yaw_rad')
        if self.size_x_m <= 0.0:
            raise ValueError(f'size_x_m: must be > 0, got {size_x_m!r}')
        if self.size_y_m <= 0.0:
            raise ValueError(f'size_y_m: must be > 0, got {size_y_m!r}')
        if self.period_s <= 0.0:
            raise ValueError(f'period_s: must be > 0, got {period_s!r}')
        if self.ramp_s < 0.0:
            raise ValueError(f'ramp_s: must be >= 0, got {ramp_s!r}')
        if yaw_mode not in ('fixed', 'path'):
            raise ValueError(f"yaw_mode: must be 'fixed' or 'path', got {yaw_mode!r}")
        self.yaw_mode = yaw_mode
        self.omega_rad_s = 2.0 * math.pi / self.period_s
        self._a = 0.5 * self.size_x_m  # x amplitude (m)
        self._b = 0.5 * self.size_y_m  # y amplitude (m)

    def progress(self, t_s: float) -> Tuple[float, float, float]:
        """Progress time tau (s) and its first/second time derivatives at ``t_s``."""
        t = float(t_s)
        if t <= 0.0:
            return 0.0, 0.0, 0.0
        if self.ramp_s == 0.0:
            return t, 1.0, 0.0
        if t >= self.ramp_s:
            return t - 0.5 * self.ramp_s, 1.0, 0.0
        s = t / self.ramp_s
        tau = self.ramp_s * (s ** 3 - 0.5 * s ** 4)      # integral of smoothstep
        tau_dot = 3.0 * s * s - 2.0 * s ** 3            # smoothstep S(s)
        tau_ddot = (6.0 * s - 6.0 * s * s) / self.ramp_s  # S'(s) / ramp_s
        return tau, tau_dot, tau_ddot

    def max_speed_m_s(self) -> float:
        """Peak 3-D speed after the ramp (m/s), reached at the crossing point."""
        w = self.omega_rad_s
        return math.sqrt((self._a * w) ** 2 + (2.0 * self._b * w) ** 2 + self.climb_rate_m_s ** 2)

    def sample(self, t_s: float) -> ReferenceSample:
        """Reference at time ``t_s`` (s)."""
        pos, vel, acc, yaw, yaw_rate, yaw_acc = self.sample_floats(t_s)
        return ReferenceSample(np.array(pos), np.array(vel), np.array(acc), yaw, yaw_rate,
                               yaw_acc)

    def sample_floats(self, t_s: float):
        """:meth:`sample` as plain floats: (position, velocity, acceleration 3-tuples, yaw,
        yaw rate, yaw acceleration); the same numbers, without building arrays."""
        tau, tau_d, tau_dd = self.progress(t_s)
        w, a, b = self.omega_rad_s, self._a, self._b
        phi = w * tau
        sp, cp = math.sin(phi), math.cos(phi)
        s2p, c2p = math.sin(2.0 * phi), math.cos(2.0 * phi)
        # derivatives of the path with respect to tau
        p = (a * sp, b * s2p, -self.climb_rate_m_s * tau)
        dp = (a * w * cp, 2.0 * b * w * c2p, -self.climb_rate_m_s)
        ddp = (-a * w * w * sp, -4.0 * b * w * w * s2p, 0.0)
        s0, s1, s2 = self.start_ned.tolist()
        pos = (s0 + p[0], s1 + p[1], s2 + p[2])
        vel = (dp[0] * tau_d, dp[1] * tau_d, dp[2] * tau_d)
        acc = tuple(ddp[i] * tau_d * tau_d + dp[i] * tau_dd for i in range(3))
        if self.yaw_mode == 'fixed':
            return pos, vel, acc, wrap_angle_rad(self.yaw_rad), 0.0, 0.0
        # heading of the horizontal tangent, derivatives with respect to phi
        x1, y1 = a * cp, 2.0 * b * c2p             # d/dphi
        x2, y2 = -a * sp, -4.0 * b * s2p           # d2/dphi2
        x3, y3 = -a * cp, -8.0 * b * c2p           # d3/dphi3
        num = x1 * y2 - y1 * x2
        den = x1 * x1 + y1 * y1
        dpsi = num / den                            # dpsi/dphi
        dnum = x1 * y3 - y1 * x3
        dden = 2.0 * (x1 * x2 + y1 * y2)
        ddpsi = (dnum * den - num * dden) / (den * den)
        phi_d = w * tau_d
        phi_dd = w * tau_dd
        yaw = wrap_angle_rad(math.atan2(y1, x1) + self.yaw_rad)
        yaw_rate = dpsi * phi_d
        yaw_acc = ddpsi * phi_d * phi_d + dpsi * phi_dd
        return pos, vel, acc, yaw, yaw_rate, yaw_acc


class Helix(Figure8Climb):
    """Circle (helix when climbing) with a vertical wave, ramped in from hover like the figure-8.

    With the progress time tau of :class:`Figure8Climb` (same smoothstep ramp-in) and
    phi = omega * tau (omega = 2 pi / period)::

        x(tau) = x0 + R * sin(phi)
        y(tau) = y0 + d * R * (1 - cos(phi))          (d = +1 turns right (clockwise seen from
                                                        above, NED), -1 left)
        z(tau) = z0 - climb_rate * tau - A_z * sin(phi)   (NED: climbing means z decreasing)

    The path starts at (x0, y0, z0) heading north with zero speed; the circle's centre is R to
    the right (d = +1) or left. Speed after the ramp: sqrt((R omega)^2 + (climb + A_z omega
    cos phi)^2); horizontal acceleration R omega^2 (centripetal). A training path (issue 22):
    a curve at constant turn rate, unlike the figure-8's alternating turns.

    Parameters
    ----------
    radius_m : float
        Circle radius R (m), > 0.
    period_s : float
        Time of one turn at full speed (s), > 0.
    climb_rate_m_s : float
        Mean climb rate (m/s), positive climbs; may be 0 or negative.
    vertical_amplitude_m : float
        Amplitude A_z of the vertical wave (m, one period per turn), >= 0 (0: a plain helix).
    direction : {'right', 'left'}
    start_ned, ramp_s, yaw_rad
        As :class:`Figure8Climb` (yaw fixed).
    """

    def __init__(self, radius_m: float = 10.0, period_s: float = 20.0,
                 climb_rate_m_s: float = 0.0, vertical_amplitude_m: float = 0.0,
                 direction: str = 'right', start_ned: Sequence[float] = (0.0, 0.0, -10.0),
                 ramp_s: float = 5.0, yaw_rad: float = 0.0):
        r = _finite(radius_m, 'radius_m')
        if r <= 0.0:
            raise ValueError(f'radius_m: must be > 0, got {radius_m!r}')
        super().__init__(2.0 * r, 1.0, period_s, climb_rate_m_s, start_ned, ramp_s, 'fixed',
                         yaw_rad)
        self.radius_m = r
        self.vertical_amplitude_m = _finite(vertical_amplitude_m, 'vertical_amplitude_m')
        if self.vertical_amplitude_m < 0.0:
            raise ValueError(f'vertical_amplitude_m: must be >= 0, got {vertical_amplitude_m!r}')
        if direction not in ('right', 'left'):
            raise ValueError(f"direction: must be 'right' or 'left', got {direction!r}")
        self.direction = direction
        self._d = 1.0 if direction == 'right' else -1.0

    def max_speed_m_s(self) -> float:
        """Upper bound of the 3-D speed after the ramp (m/s)."""
        w = self.omega_rad_s
        return math.hypot(self.radius_m * w,
                          abs(self.climb_rate_m_s) + self.vertical_amplitude_m * w)

    def sample_floats(self, t_s: float):
        """:meth:`sample` as plain floats (see :meth:`Figure8Climb.sample_floats`)."""
        tau, tau_d, tau_dd = self.progress(t_s)
        w, r, d, az = self.omega_rad_s, self.radius_m, self._d, self.vertical_amplitude_m
        phi = w * tau
        sp, cp = math.sin(phi), math.cos(phi)
        p = (r * sp, d * r * (1.0 - cp), -self.climb_rate_m_s * tau - az * sp)
        dp = (r * w * cp, d * r * w * sp, -self.climb_rate_m_s - az * w * cp)
        ddp = (-r * w * w * sp, d * r * w * w * cp, az * w * w * sp)
        s0, s1, s2 = self.start_ned.tolist()
        pos = (s0 + p[0], s1 + p[1], s2 + p[2])
        vel = (dp[0] * tau_d, dp[1] * tau_d, dp[2] * tau_d)
        acc = tuple(ddp[i] * tau_d * tau_d + dp[i] * tau_dd for i in range(3))
        return pos, vel, acc, wrap_angle_rad(self.yaw_rad), 0.0, 0.0


class _Segments:
    """Piecewise minimum-jerk interpolation of a 4-vector (x, y, z, yaw) between knots.

    Between knots (t_i, q_i) and (t_{i+1}, q_{i+1}) the value is
    q_i + (q_{i+1} - q_i) h((t - t_i)/T_i) with the quintic h of :func:`_min_jerk` and
    T_i = t_{i+1} - t_i, so velocity and acceleration are zero at every knot.
    """

    def __init__(self, times: np.ndarray, values: np.ndarray):
        self.times = times
        self.values = values

    def evaluate(self, t: float) -> Tuple[np.ndarray, np.ndarray, np.ndarray]:
        times, values = self.times, self.values
        if t <= times[0]:
            return values[0].copy(), np.zeros(4), np.zeros(4)
        if t >= times[-1]:
            return values[-1].copy(), np.zeros(4), np.zeros(4)
        i = int(np.searchsorted(times, t, side='right')) - 1
        dt = times[i + 1] - times[i]
        h, dh, ddh = _min_jerk((t - times[i]) / dt)
        dq = values[i + 1] - values[i]
        return values[i] + dq * h, dq * dh / dt, dq * ddh / (dt * dt)


class Waypoints:
    """Timed waypoints joined by quintic minimum-jerk segments.

    Each segment starts and ends at rest (velocity and acceleration zero at every waypoint),
    so the reference is C2 and stops briefly at each waypoint: a simple, predictable shape
    for tests and user missions. Yaw is interpolated the same way on the values as given
    (not shortest-way: 0 -> 3.5 rad turns through +3.5 rad) and reported wrapped to
    (-pi, pi]. Before the first waypoint's time the first waypoint is held, after the last
    the last.

    Parameters
    ----------
    waypoints : sequence of (t_s, position_ned (3), yaw_rad)
        At least one; times strictly increasing.
    """

    def __init__(self, waypoints: Sequence[Tuple[float, Sequence[float], float]]):
        if len(waypoints) < 1:
            raise ValueError('waypoints: need at least one waypoint')
        times, values = [], []
        for i, wp in enumerate(waypoints):
            if len(wp) != 3:
                raise ValueError(f'waypoints[{i}]: expected (t_s, position_ned, yaw_rad), got {wp!r}')
            t = _finite(wp[0], f'waypoints[{i}].t_s')
            pos = _vec3(wp[1], f'waypoints[{i}].position_ned')
            yaw = _finite(wp[2], f'waypoints[{i}].yaw_rad')
            if times and t <= times[-1]:
                raise ValueError(f'waypoints[{i}].t_s: times must increase strictly, '
                                 f'got {t} after {times[-1]}')
            times.append(t)
            values.append([pos[0], pos[1], pos[2], yaw])
        self._seg = _Segments(np.array(times), np.array(values, dtype=float))

    def sample(self, t_s: float) -> ReferenceSample:
        """Reference at time ``t_s`` (s)."""
        q, dq, ddq = self._seg.evaluate(float(t_s))
        return ReferenceSample(q[:3], dq[:3], ddq[:3], wrap_angle_rad(q[3]), float(dq[3]),
                               float(ddq[3]))


class StepSequence:
    """Steps in position and/or yaw at given times.

    With ``smoothing_s = 0`` (default) the reference steps: it takes the new value for
    ``t >= t_step`` (half-open) and all derivatives are zero everywhere (the derivative of
    a step is not fed forward). With ``smoothing_s > 0`` each step is a quintic
    minimum-jerk transition from the previous value, starting at ``t_step`` and lasting
    ``smoothing_s``, with analytic velocity and acceleration (so the step reaches its value
    at ``t_step + smoothing_s``). Steps must be at least ``smoothing_s`` apart. Yaw moves
    between the values as given, as in :class:`Waypoints` (170 -> -170 deg turns 340 deg; 190
    deg is the 20-deg turn), and is reported wrapped to (-pi, pi].

    Parameters
    ----------
    initial_position_ned : sequence of 3 float
        Reference before the first step (m), NED.
    initial_yaw_rad : float
        Yaw before the first step (rad).
    steps : sequence of (t_s, position_ned or None, yaw_rad or None)
        None keeps the previous value of that part. Times strictly increasing.
    smoothing_s : float
        Transition time (s), >= 0.
    """

    def __init__(self, initial_position_ned: Sequence[float], initial_yaw_rad: float,
                 steps: Sequence[Tuple[float, Optional[Sequence[float]], Optional[float]]],
                 smoothing_s: float = 0.0):
        pos = _vec3(initial_position_ned, 'initial_position_ned')
        yaw = _finite(initial_yaw_rad, 'initial_yaw_rad')
        self.smoothing_s = _finite(smoothing_s, 'smoothing_s')
        if self.smoothing_s < 0.0:
            raise ValueError(f'smoothing_s: must be >= 0, got {smoothing_s!r}')
        times = []
        values = [np.array([pos[0], pos[1], pos[2], yaw])]
        for i, st in enumerate(steps):
            if len(st) != 3:
                raise ValueError(f'steps[{i}]: expected (t_s, position_ned, yaw_rad), got {st!r}')
            t = _finite(st[0], f'steps[{i}].t_s')
            if times and (t <= times[-1] or t < times[-1] + self.smoothing_s):
                raise ValueError(f'steps[{i}].t_s: steps must be increasing and at least '
                                 f'smoothing_s={self.smoothing_s} apart, got {t} after {times[-1]}')
            new = values[-1].copy()
            if st[1] is not None:
                new[:3] = _vec3(st[1], f'steps[{i}].position_ned')
            if st[2] is not None:
                new[3] = _finite(st[2], f'steps[{i}].yaw_rad')
            times.append(t)
            values.append(new)
        self._times = np.array(times)
        self._values = np.array(values)

    def sample(self, t_s: float) -> ReferenceSample:
        """Reference at time ``t_s`` (s)."""
        t = float(t_s)
        n = int(np.searchsorted(self._times, t, side='right'))  # steps with t_i <= t
        if n == 0:
            q, dq, ddq = self._values[0], np.zeros(4), np.zeros(4)
        elif self.smoothing_s == 0.0 or t >= self._times[n - 1] + self.smoothing_s:
            q, dq, ddq = self._values[n], np.zeros(4), np.zeros(4)
        else:
            h, dh, ddh = _min_jerk((t - self._times[n - 1]) / self.smoothing_s)
            delta = self._values[n] - self._values[n - 1]
            q = self._values[n - 1] + delta * h
            dq = delta * dh / self.smoothing_s
            ddq = delta * ddh / self.smoothing_s ** 2
        return ReferenceSample(np.array(q[:3]), np.array(dq[:3]), np.array(ddq[:3]),
                               wrap_angle_rad(q[3]), float(dq[3]), float(ddq[3]))


class AttitudeStep:
    """Attitude step reference for the attitude-only tests (paper Fig. 6: 0 -> 5 deg at t = 0).

    For ``t < step_time_s`` the reference is ``initial_rad``; for ``t >= step_time_s``
    (half-open) it is ``target_rad``. With ``transition_s = 0`` the rates and accelerations
    are zero (a true step, as in the paper). With ``transition_s > 0`` the change is a
    quintic minimum-jerk blend over [step_time_s, step_time_s + transition_s] with analytic
    Euler-angle rates and accelerations.

    Parameters
    ----------
    target_rad : sequence of 3 float
        Target (roll, pitch, yaw) in rad.
    initial_rad : sequence of 3 float
        Initial (roll, pitch, yaw) in rad.
    step_time_s : float
        Step time (s).
    transition_s : float
        Smooth transition time (s), >= 0.
    """

    def __init__(self, target_rad: Sequence[float], initial_rad: Sequence[float] = (0.0, 0.0, 0.0),
                 step_time_s: float = 0.0, transition_s: float = 0.0):
        self.target_rad = _vec3(target_rad, 'target_rad')
        self.initial_rad = _vec3(initial_rad, 'initial_rad')
        self.step_time_s = _finite(step_time_s, 'step_time_s')
        self.transition_s = _finite(transition_s, 'transition_s')
        if self.transition_s < 0.0:
            raise ValueError(f'transition_s: must be >= 0, got {transition_s!r}')

    def sample_attitude(self, t_s: float) -> AttitudeReferenceSample:
        """Attitude reference at time ``t_s`` (s)."""
        t = float(t_s)
        delta = self.target_rad - self.initial_rad
        if t < self.step_time_s:
            ang, rate, acc = self.initial_rad.copy(), _zeros3(), _zeros3()
        elif self.transition_s == 0.0 or t >= self.step_time_s + self.transition_s:
            ang, rate, acc = self.target_rad.copy(), _zeros3(), _zeros3()
        else:
            h, dh, ddh = _min_jerk((t - self.step_time_s) / self.transition_s)
            ang = self.initial_rad + delta * h
            rate = delta * dh / self.transition_s
            acc = delta * ddh / self.transition_s ** 2
        return AttitudeReferenceSample(float(ang[0]), float(ang[1]), float(ang[2]), rate, acc)


# --------------------------------------------------------------------------------------
# Factory from a scenario's `trajectory` section
# --------------------------------------------------------------------------------------

_REQUIRED = object()

# type -> {field: (kind, default)}; kinds: 'float', 'float>0', 'float>=0', 'vec3', 'str', 'list'
_SPECS = {
    'hover_hold': {
        'position_ned': ('vec3', None),   # None: the scenario's initial position
        'yaw_deg': ('float', None),       # None: the scenario's initial yaw
    },
    'figure8_climb': {
        'size_x_m': ('float>0', 40.0),
        'size_y_m': ('float>0', 20.0),
        'period_s': ('float>0', 40.0),
        'climb_rate_m_s': ('float', 0.3),
        'start_ned': ('vec3', None),
        'ramp_s': ('float>=0', 5.0),
        'yaw_mode': ('str', 'fixed'),
        'yaw_deg': ('float', None),
    },
    'helix': {
        'radius_m': ('float>0', 10.0),
        'period_s': ('float>0', 20.0),
        'climb_rate_m_s': ('float', 0.0),
        'vertical_amplitude_m': ('float>=0', 0.0),
        'direction': ('str', 'right'),
        'start_ned': ('vec3', None),
        'ramp_s': ('float>=0', 5.0),
        'yaw_deg': ('float', None),
    },
    'step_sequence': {
        'initial_position_ned': ('vec3', None),
        'initial_yaw_deg': ('float', None),
        'steps': ('list', _REQUIRED),     # items: {t_s, position_ned?, yaw_deg?}
        'smoothing_s': ('float>=0', 0.0),
    },
    'waypoints': {
        'waypoints': ('list', _REQUIRED),  # items: {t_s, position_ned, yaw_deg?}
    },
    'attitude_step': {
        'target_deg': ('vec3', [5.0, 5.0, 5.0]),
        'initial_deg': ('vec3', [0.0, 0.0, 0.0]),
        'step_time_s': ('float', 0.0),
        'transition_s': ('float>=0', 0.0),
    },
}

TRAJECTORY_TYPES = tuple(sorted(_SPECS))
"""Names accepted in a spec's ``type`` field."""


def _is_number(v: Any) -> bool:
    return isinstance(v, (int, float)) and not isinstance(v, bool) and math.isfinite(float(v))


def _check_value(kind: str, value: Any, name: str) -> Any:
    if kind.startswith('float'):
        if not _is_number(value):
            raise TrajectorySpecError(name, f'expected a finite number, got {value!r}')
        value = float(value)
        if kind == 'float>0' and value <= 0.0:
            raise TrajectorySpecError(name, f'must be > 0, got {value!r}')
        if kind == 'float>=0' and value < 0.0:
            raise TrajectorySpecError(name, f'must be >= 0 (no negative durations), got {value!r}')
        return value
    if kind == 'vec3':
        if (not isinstance(value, (list, tuple)) or len(value) != 3
                or not all(_is_number(v) for v in value)):
            raise TrajectorySpecError(name, f'expected a list of 3 finite numbers, got {value!r}')
        return [float(v) for v in value]
    if kind == 'str':
        if not isinstance(value, str):
            raise TrajectorySpecError(name, f'expected a string, got {value!r}')
        return value
    if kind == 'list':
        if not isinstance(value, (list, tuple)) or len(value) == 0:
            raise TrajectorySpecError(name, f'expected a non-empty list, got {value!r}')
        return list(value)
    raise AssertionError(kind)


def _check_fields(obj: Any, allowed: Mapping[str, Tuple[str, Any]], prefix: str) -> dict:
    if not isinstance(obj, Mapping):
        raise TrajectorySpecError(prefix, f'expected a mapping, got {obj!r}')
    out = {}
    for key in obj:
        if key not in allowed:
            raise TrajectorySpecError(f'{prefix}.{key}' if prefix else str(key),
                                      f'unknown field (allowed: {", ".join(sorted(allowed))})')
    for key, (kind, default) in allowed.items():
        name = f'{prefix}.{key}' if prefix else key
        if key in obj and obj[key] is not None:
            out[key] = _check_value(kind, obj[key], name)
        elif default is _REQUIRED:
            raise TrajectorySpecError(name, 'required field is missing')
        else:
            out[key] = default
    return out


def normalize_trajectory_spec(spec: Mapping[str, Any],
                              initial_position_ned: Optional[Sequence[float]] = None,
                              initial_yaw_deg: Optional[float] = None) -> dict:
    """Validate a trajectory spec and return it with every default filled in.

    Parameters
    ----------
    spec : mapping
        ``{'type': <one of TRAJECTORY_TYPES>, <fields>...}`` (angles in ``_deg`` fields).
    initial_position_ned : sequence of 3 float, optional
        Default for the start/hold position fields (the scenario's initial position);
        [0, 0, -10] if not given.
    initial_yaw_deg : float, optional
        Default for the yaw fields (the scenario's initial yaw); 0 if not given.

    Returns
    -------
    dict
        The complete spec (plain Python types, JSON-serialisable).

    Raises
    ------
    TrajectorySpecError
        (a ValueError) naming the field (e.g. ``period_s`` or ``steps[1].t_s``) and the reason.
    """
    if not isinstance(spec, Mapping):
        raise TrajectorySpecError('', f'trajectory spec must be a mapping, got {spec!r}')
    ttype = spec.get('type')
    if ttype is None:
        raise TrajectorySpecError('type', f'required field is missing (one of {", ".join(TRAJECTORY_TYPES)})')
    if ttype not in _SPECS:
        raise TrajectorySpecError('type', f'unknown trajectory type {ttype!r} '
                                          f'(known: {", ".join(TRAJECTORY_TYPES)})')
    fields = {k: v for k, v in spec.items() if k != 'type'}
    out = _check_fields(fields, _SPECS[ttype], '')
    pos0 = [float(v) for v in (initial_position_ned if initial_position_ned is not None
                               else (0.0, 0.0, -10.0))]
    yaw0 = float(initial_yaw_deg) if initial_yaw_deg is not None else 0.0
    for key in ('position_ned', 'start_ned', 'initial_position_ned'):
        if key in out and out[key] is None:
            out[key] = list(pos0)
    for key in ('yaw_deg', 'initial_yaw_deg'):
        if key in out and out[key] is None:
            out[key] = yaw0
    if ttype == 'figure8_climb' and out['yaw_mode'] not in ('fixed', 'path'):
        raise TrajectorySpecError('yaw_mode', f"must be 'fixed' or 'path', got {out['yaw_mode']!r}")
    if ttype == 'helix' and out['direction'] not in ('right', 'left'):
        raise TrajectorySpecError('direction', f"must be 'right' or 'left', got {out['direction']!r}")
    if ttype == 'step_sequence':
        items = []
        for i, st in enumerate(out['steps']):
            item = _check_fields(st, {'t_s': ('float', _REQUIRED), 'position_ned': ('vec3', None),
                                      'yaw_deg': ('float', None)}, f'steps[{i}]')
            if items and (item['t_s'] <= items[-1]['t_s']
                          or item['t_s'] < items[-1]['t_s'] + out['smoothing_s']):
                raise TrajectorySpecError(f'steps[{i}].t_s', 'steps must be in increasing time and at '
                                          f'least smoothing_s={out["smoothing_s"]} apart, got '
                                          f'{item["t_s"]} after {items[-1]["t_s"]}')
            items.append(item)
        out['steps'] = items
    if ttype == 'waypoints':
        items = []
        for i, wp in enumerate(out['waypoints']):
            item = _check_fields(wp, {'t_s': ('float', _REQUIRED), 'position_ned': ('vec3', _REQUIRED),
                                      'yaw_deg': ('float', 0.0)}, f'waypoints[{i}]')
            if items and item['t_s'] <= items[-1]['t_s']:
                raise TrajectorySpecError(f'waypoints[{i}].t_s', 'times must increase strictly, got '
                                          f'{item["t_s"]} after {items[-1]["t_s"]}')
            items.append(item)
        out['waypoints'] = items
    return {'type': ttype, **out}


def make_trajectory(spec: Mapping[str, Any],
                    initial_position_ned: Optional[Sequence[float]] = None,
                    initial_yaw_deg: Optional[float] = None):
    """Build a trajectory object from a scenario's ``trajectory`` section.

    Parameters
    ----------
    spec : mapping
        ``type`` (``hover_hold``, ``figure8_climb``, ``helix``, ``step_sequence``, ``waypoints``,
        ``attitude_step``) and that type's fields; see docs/scenarios.md.
    initial_position_ned, initial_yaw_deg : optional
        Defaults for missing position/yaw fields (see :func:`normalize_trajectory_spec`).

    Returns
    -------
    HoverHold or Figure8Climb or StepSequence or Waypoints or AttitudeStep
        ``attitude_step`` gives an object with ``sample_attitude``; all others ``sample``.

    Raises
    ------
    TrajectorySpecError
        (a ValueError) naming the field and the reason.
    """
    s = normalize_trajectory_spec(spec, initial_position_ned, initial_yaw_deg)
    r = math.radians
    t = s['type']
    if t == 'hover_hold':
        return HoverHold(s['position_ned'], r(s['yaw_deg']))
    if t == 'figure8_climb':
        return Figure8Climb(s['size_x_m'], s['size_y_m'], s['period_s'], s['climb_rate_m_s'],
                            s['start_ned'], s['ramp_s'], s['yaw_mode'], r(s['yaw_deg']))
    if t == 'helix':
        return Helix(s['radius_m'], s['period_s'], s['climb_rate_m_s'], s['vertical_amplitude_m'],
                     s['direction'], s['start_ned'], s['ramp_s'], r(s['yaw_deg']))
    if t == 'step_sequence':
        steps = [(st['t_s'], st['position_ned'],
                  None if st['yaw_deg'] is None else r(st['yaw_deg'])) for st in s['steps']]
        return StepSequence(s['initial_position_ned'], r(s['initial_yaw_deg']), steps,
                            s['smoothing_s'])
    if t == 'waypoints':
        return Waypoints([(w['t_s'], w['position_ned'], r(w['yaw_deg'])) for w in s['waypoints']])
    if t == 'attitude_step':
        return AttitudeStep([r(v) for v in s['target_deg']], [r(v) for v in s['initial_deg']],
                            s['step_time_s'], s['transition_s'])
    raise AssertionError(t)
