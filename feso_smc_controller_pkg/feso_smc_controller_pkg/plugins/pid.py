"""``pid``: the autopilot-style PID cascade, the first type written against the plugin contract.

It follows the structure of ArduPilot's traditional-helicopter controllers (public source:
ArduPilot/ardupilot, libraries/AC_AttitudeControl/AC_AttitudeControl_Heli.cpp
``rate_bf_to_motor_roll_pitch`` / ``rate_bf_to_motor_yaw``, libraries/AC_PID/AC_PID.cpp
``update_all`` and AC_HELI_PID.cpp ``update_leaky_i``, libraries/AC_AttitudeControl/
AC_PosControl.cpp): an angle P loop feeding a rate PID on the gyro with rate feed-forward and a
leaky integrator; a position P loop feeding a velocity PID on the navigation filter's velocity
with acceleration feed-forward; integrator limits; first-order filters on the target, the error
and the derivative. The laws, in SI units and blade-pitch radians, and where they depart from
ArduPilot's are derived in docs/control.md ("pid").
"""

import math
import os

from ..core.cascade import AttitudeSetpoint
from .contract import AttitudeOutput, Gain, channel

__all__ = ['PID_TYPE', 'PidType', 'RatePid', 'lowpass_alpha', 'PidAttitudeLaw',
           'PidPositionLaw', 'G_M_S2']

G_M_S2 = 9.80665
_T = (0.25, 4.0)             # the project's tuning rule: multipliers in [1/4, 4] (docs/campaigns.md)
_POS = (0.0, math.inf)


def lowpass_alpha(cutoff_hz, dt):
    """The first-order low-pass's weight α = dt / (dt + 1/(2π f)) (AC_PID's filter,
    ``calc_lowpass_alpha_dt``); 1 (no filter) when ``cutoff_hz`` is 0."""
    if cutoff_hz <= 0.0:
        return 1.0
    return dt / (dt + 1.0 / (2.0 * math.pi * cutoff_hz))


class RatePid:
    """One PID channel with AC_PID's order of operations (docs/control.md, "pid").

    Per step (``dt`` s, ``target`` and ``measured`` in the same unit):

    1. target filter: T ← T + α_T·(target − T)        (the first step takes target itself)
    2. error filter:  E ← E + α_E·((T − measured) − E) (likewise)
    3. derivative:    D ← D + α_D·((E − E_prev)/dt − D) (0 on the first step)
    4. leak (AC_HELI_PID.update_leaky_i, when ``leak_per_s`` > 0): if |I| > I_min,
       I ← I − (I − sign(I)·I_min)·min(1, leak_per_s·dt)
    5. integrator: I ← clamp(I + ki·E·dt, ±imax), skipped while the previous output was at a
       limit and E would push it further (AC_PID's ``limit`` argument)
    6. output = kp·E + I + kd·D + kff·T
    """

    __slots__ = ('kp', 'ki', 'kd', 'kff', 'imax', 'leak_min', 'leak_per_s', 'ft', 'fe', 'fd',
                 'T', 'E', 'D', 'I', 'started', 'limited')

    def __init__(self, kp, ki, kd, kff, imax, leak_min=0.0, leak_per_s=0.0, filt_t_hz=0.0,
                 filt_e_hz=0.0, filt_d_hz=0.0):
        self.kp, self.ki, self.kd, self.kff, self.imax = kp, ki, kd, kff, imax
        self.leak_min, self.leak_per_s = leak_min, leak_per_s
        self.ft, self.fe, self.fd = filt_t_hz, filt_e_hz, filt_d_hz
        self.reset()

    def reset(self):
        self.T = self.E = self.D = self.I = 0.0
        self.started = False
        self.limited = 0          # sign of the limit the last output met (0: none)

    def update(self, target, measured, dt):
        """The output (P + I + D + FF) for this step; ``limited`` is set by the caller."""
        if not self.started:
            self.started = True
            self.T = target
            self.E = target - measured
            self.D = 0.0
        else:
            self.T += lowpass_alpha(self.ft, dt) * (target - self.T)
            e_prev = self.E
            self.E += lowpass_alpha(self.fe, dt) * ((self.T - measured) - self.E)
            self.D += lowpass_alpha(self.fd, dt) * ((self.E - e_prev) / dt - self.D)
        if self.leak_per_s > 0.0 and self.ki != 0.0:
            f = min(1.0, self.leak_per_s * dt)
            if self.I > self.leak_min:
                self.I -= (self.I - self.leak_min) * f
            elif self.I < -self.leak_min:
                self.I -= (self.I + self.leak_min) * f
        if not (self.limited and self.limited * self.E > 0.0):
            self.I = max(-self.imax, min(self.imax, self.I + self.ki * self.E * dt))
        return self.kp * self.E + self.I + self.kd * self.D + self.kff * self.T


def _clip(x, lo, hi):
    """(clipped x, -1/0/+1 the limit met)."""
    if x > hi:
        return hi, 1
    if x < lo:
        return lo, -1
    return x, 0


def _wrap(a):
    return (a + math.pi) % (2.0 * math.pi) - math.pi


class PidAttitudeLaw:
    """Angle P -> body-rate PID on the gyro, per axis (roll, pitch, yaw).

    Euler-rate target α̇_t = α̇_sp + angle_p·wrap(α_sp − α), clipped to ±rate_max; body-rate
    target ω_t = E(φ, θ)⁻¹·α̇_t; output δ = trim + PID(ω_t, ω_gyro), clipped to the limits
    (roll -> lateral cyclic, pitch -> longitudinal cyclic, yaw -> tail collective)."""

    def __init__(self, gains, limits):
        a = gains['attitude']
        self.angle_p, self.rate_max, self.trim = a['angle_p'], a['rate_max'], a['trim_rad']
        self.pids = [RatePid(a['rate_p'][i], a['rate_i'][i], a['rate_d'][i], a['rate_ff'][i],
                             a['rate_imax'][i], a['i_leak_min'][i], a['i_leak_per_s'][i],
                             a['filt_t_hz'][i], a['filt_e_hz'][i], a['filt_d_hz'][i])
                     for i in range(3)]
        lim = limits
        self.bounds = ((-lim.lat_cyclic_rad, lim.lat_cyclic_rad),
                       (-lim.lon_cyclic_rad, lim.lon_cyclic_rad), tuple(lim.tail_rad))

    def reset(self):
        for p in self.pids:
            p.reset()

    def step(self, setpoint, estimate, dt, limits):
        phi, theta, psi = estimate.euler_rad
        sp = setpoint
        err = (sp.roll - phi, sp.pitch - theta, _wrap(sp.yaw - psi))
        ff = (sp.roll_rate, sp.pitch_rate, sp.yaw_rate)
        eul_t = []
        for i in range(3):
            r = ff[i] + self.angle_p[i] * err[i]
            m = self.rate_max[i]
            eul_t.append(max(-m, min(m, r)))
        sf, cf = math.sin(phi), math.cos(phi)
        st, ct = math.sin(theta), math.cos(theta)
        dphi, dth, dpsi = eul_t
        body_t = (dphi - st * dpsi, cf * dth + sf * ct * dpsi, -sf * dth + cf * ct * dpsi)
        out, tel = [], []
        names = ('roll', 'pitch', 'yaw')
        meas = (phi, theta, psi)
        for i in range(3):
            pid = self.pids[i]
            u = pid.update(body_t[i], estimate.body_rates[i], dt)
            lo, hi = self.bounds[i]
            d, pid.limited = _clip(self.trim[i] + u, lo, hi)
            out.append(d)
            tel.append(channel(names[i], meas[i] + err[i], meas[i], d - self.trim[i], s=pid.E,
                               x1_hat=pid.T, x2_hat=estimate.body_rates[i], x3_hat=pid.I))
        return AttitudeOutput(out[1], out[0], out[2]), tel


class PidPositionLaw:
    """Position P -> velocity PID on the navigation filter's velocity -> lean angles and
    collective.

    v_t = vel_ff·v_ref + pos_p·(p_ref − p) (horizontal norm ≤ speed_h, vertical ≤ speed_v);
    a_t = accel_ff·a_ref + PID(v_t, v) per axis (NED north, east; up); horizontal a_t in heading
    axes (forward a_f, right a_r) -> pitch = atan(−a_f/g), roll = atan(a_r·cos(pitch)/g)
    (AC_AttitudeControl's accel_to_lean_angles), each clipped to ±tilt; collective =
    trim + per_accel·a_up, clipped to the collective limits."""

    def __init__(self, gains, limits):
        p, v, c = gains['position'], gains['velocity'], gains['collective']
        self.pos_p, self.vel_ff, self.acc_ff = p['pos_p'], p['vel_ff'], v['accel_ff']
        self.pids = [RatePid(v['vel_p'][i], v['vel_i'][i], v['vel_d'][i], 0.0, v['vel_imax'][i],
                             0.0, 0.0, 0.0, v['filt_e_hz'][i], v['filt_d_hz'][i])
                     for i in range(3)]
        self.trim, self.per_accel = c['trim_rad'][0], c['per_accel'][0]
        self.limits = limits

    def reset(self):
        for p in self.pids:
            p.reset()

    def step(self, reference, estimate, dt, limits):
        up = (1.0, 1.0, -1.0)       # channels x north, y east, z up
        pos = [up[i] * estimate.position_ned[i] for i in range(3)]
        vel = [up[i] * estimate.velocity_ned[i] for i in range(3)]
        rp = [up[i] * reference.position_ned[i] for i in range(3)]
        rv = [up[i] * reference.velocity_ned[i] for i in range(3)]
        ra = [up[i] * reference.accel_ned[i] for i in range(3)]
        vt = [self.vel_ff[i] * rv[i] + self.pos_p[i] * (rp[i] - pos[i]) for i in range(3)]
        h = math.hypot(vt[0], vt[1])
        if h > limits.speed_h_m_s:
            vt[0] *= limits.speed_h_m_s / h
            vt[1] *= limits.speed_h_m_s / h
        vt[2] = max(-limits.speed_v_m_s, min(limits.speed_v_m_s, vt[2]))
        at = [self.acc_ff[i] * ra[i] + self.pids[i].update(vt[i], vel[i], dt) for i in range(3)]
        psi = estimate.euler_rad[2]
        c, s = math.cos(psi), math.sin(psi)
        a_f = c * at[0] + s * at[1]
        a_r = -s * at[0] + c * at[1]
        tilt = limits.tilt_rad
        pitch, lp = _clip(math.atan(-a_f / G_M_S2), -tilt, tilt)
        roll, lr = _clip(math.atan(a_r * math.cos(pitch) / G_M_S2), -tilt, tilt)
        # a lean limit stops the integrators that would push further (in NED axes: the
        # heading-axis limit signs rotated back; forward accel = −pitch)
        lf, lrt = -lp, lr
        self.pids[0].limited = int(math.copysign(1, c * lf - s * lrt)) if (lf or lrt) else 0
        self.pids[1].limited = int(math.copysign(1, s * lf + c * lrt)) if (lf or lrt) else 0
        lo, hi = limits.collective_rad
        col, self.pids[2].limited = _clip(self.trim + self.per_accel * at[2], lo, hi)
        sp = AttitudeSetpoint(roll=roll, pitch=pitch, yaw=reference.yaw_rad, roll_rate=0.0,
                              pitch_rate=0.0, yaw_rate=reference.yaw_rate_rad_s, roll_acc=0.0,
                              pitch_acc=0.0, yaw_acc=reference.yaw_acc_rad_s2,
                              collective_rad=col)
        tel = [channel(n, rp[i], pos[i], vt[i], s=rp[i] - pos[i]) for i, n in enumerate('xyz')]
        tel += [channel(n, vt[i], vel[i], at[i], s=self.pids[i].E, x3_hat=self.pids[i].I)
                for i, n in enumerate(('vx', 'vy', 'vz'))]
        return sp, tel


def _g(name, doc, unit='', default=None, bounds=_POS, tune=None, size=3):
    return Gain(name, size, default, bounds, tune, unit, doc)


class PidType:
    """The ``pid`` controller type (the declaration below is its gain files' schema)."""

    name = 'pid'
    description = ('autopilot-style PID cascade (ArduPilot heli: angle P -> rate PID on the gyro '
                   'with FF and a leaky integrator; position P -> velocity PID with acceleration FF)')
    gains = {
        'attitude': (
            _g('angle_p', 'angle P: Euler-rate target per rad of angle error', '1/s', tune=_T),
            _g('rate_max', 'limit of the Euler-rate target', 'rad/s', (2.0, 2.0, 2.0)),
            _g('rate_p', 'rate P', 'rad per rad/s', tune=_T),
            _g('rate_i', 'rate I', 'rad per rad', tune=_T),
            _g('rate_d', 'rate D', 'rad per rad/s^2', (0.0, 0.0, 0.0), tune=_T),
            _g('rate_ff', 'rate feed-forward (on the filtered target)', 'rad per rad/s',
               (0.0, 0.0, 0.0), tune=_T),
            _g('rate_imax', 'integrator limit', 'rad', (0.05, 0.05, 0.1)),
            _g('i_leak_min', 'ILMI: the integrator does not leak below this', 'rad',
               (0.0, 0.0, 0.0)),
            _g('i_leak_per_s', 'leak rate (ArduPilot 0.02 per 400-Hz step = 8/s; 0 = none)',
               '1/s', (8.0, 8.0, 8.0)),
            _g('filt_t_hz', 'target filter (FLTT); 0 = none', 'Hz', (0.0, 0.0, 0.0)),
            _g('filt_e_hz', 'error filter (FLTE); 0 = none', 'Hz', (0.0, 0.0, 0.0)),
            _g('filt_d_hz', 'derivative filter (FLTD); 0 = none', 'Hz', (20.0, 20.0, 20.0)),
            _g('trim_rad', 'blade-pitch trim (lat cyclic, lon cyclic, tail)', 'rad',
               (0.0, 0.0, 0.0), (-1.0, 1.0)),
        ),
        'position': (
            _g('pos_p', 'position P: velocity target per m of error', '1/s', tune=_T),
            _g('vel_ff', 'reference-velocity feed-forward weight', '', (1.0, 1.0, 1.0), (0.0, 2.0)),
        ),
        'velocity': (
            _g('vel_p', 'velocity P', 'm/s^2 per m/s', tune=_T),
            _g('vel_i', 'velocity I', 'm/s^2 per m', tune=_T),
            _g('vel_d', 'velocity D', 'm/s^2 per m/s^2', (0.0, 0.0, 0.0), tune=_T),
            _g('vel_imax', 'integrator limit', 'm/s^2', (2.0, 2.0, 4.0)),
            _g('filt_e_hz', 'error filter; 0 = none', 'Hz', (0.0, 0.0, 0.0)),
            _g('filt_d_hz', 'derivative filter; 0 = none', 'Hz', (5.0, 5.0, 5.0)),
            _g('accel_ff', 'reference-acceleration feed-forward weight', '', (1.0, 1.0, 1.0),
               (0.0, 2.0)),
        ),
        'collective': (
            _g('trim_rad', 'hover collective', 'rad', size=1, bounds=(-1.0, 1.0)),
            _g('per_accel', 'collective per m/s^2 of vertical acceleration demand', 'rad s^2/m',
               size=1),
        ),
    }
    default_gains = os.path.join(os.path.dirname(os.path.dirname(os.path.dirname(
        os.path.realpath(__file__)))), 'config', 'gains_hand_pid.yaml')
    gain_dirs = ()

    def attitude_law(self, gains, limits):
        return PidAttitudeLaw(gains, limits)

    def position_law(self, gains, limits):
        return PidPositionLaw(gains, limits)


PID_TYPE = PidType()
