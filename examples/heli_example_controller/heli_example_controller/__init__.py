"""``example_pd``: a minimal controller type written against the testbed's plugin contract
(feso_smc_controller_pkg.plugins; docs/plugins.md). A PD cascade without integrators:

- attitude, per axis (roll -> lateral cyclic, pitch -> longitudinal, yaw -> tail):
  δ = trim + kp·(α_sp − α) + kd·(α̇_sp − ω)   (ω: the gyro's body rate), clipped to the limits;
- position (x north, y east, z up): a = a_ref + kp·(p_ref − p) + kd·(v_ref − v); horizontal a
  in heading axes -> pitch = −a_f/g, roll = a_r/g (small angles), clipped to ±tilt;
  collective = trim + per_accel·a_up, clipped.

Everything it needs from the testbed is the contract's public names.
"""

import math
import os

from feso_smc_controller_pkg.core.cascade import AttitudeSetpoint
from feso_smc_controller_pkg.plugins import AttitudeOutput, Gain, channel

G = 9.80665
POS = (0.0, math.inf)


def _clip(x, lo, hi):
    return lo if x < lo else hi if x > hi else x


class _Attitude:
    def __init__(self, gains, limits):
        a = gains['attitude']
        self.kp, self.kd, self.trim = a['kp'], a['kd'], a['trim_rad']
        self.bounds = ((-limits.lat_cyclic_rad, limits.lat_cyclic_rad),
                       (-limits.lon_cyclic_rad, limits.lon_cyclic_rad), tuple(limits.tail_rad))

    def reset(self):
        pass                      # no state

    def step(self, sp, est, dt, limits):
        ang = est.euler_rad
        err = (sp.roll - ang[0], sp.pitch - ang[1],
               (sp.yaw - ang[2] + math.pi) % (2.0 * math.pi) - math.pi)
        rate_sp = (sp.roll_rate, sp.pitch_rate, sp.yaw_rate)
        out, tel = [], []
        for i, name in enumerate(('roll', 'pitch', 'yaw')):
            u = self.kp[i] * err[i] + self.kd[i] * (rate_sp[i] - est.body_rates[i])
            out.append(_clip(self.trim[i] + u, *self.bounds[i]))
            tel.append(channel(name, ang[i] + err[i], ang[i], u, s=err[i]))
        return AttitudeOutput(out[1], out[0], out[2]), tel


class _Position:
    def __init__(self, gains, limits):
        p, c = gains['position'], gains['collective']
        self.kp, self.kd = p['kp'], p['kd']
        self.trim, self.per_accel = c['trim_rad'][0], c['per_accel'][0]

    def reset(self):
        pass

    def step(self, ref, est, dt, limits):
        up = (1.0, 1.0, -1.0)
        e = [up[i] * (ref.position_ned[i] - est.position_ned[i]) for i in range(3)]
        de = [up[i] * (ref.velocity_ned[i] - est.velocity_ned[i]) for i in range(3)]
        a = [up[i] * ref.accel_ned[i] + self.kp[i] * e[i] + self.kd[i] * de[i] for i in range(3)]
        c, s = math.cos(est.euler_rad[2]), math.sin(est.euler_rad[2])
        a_f, a_r = c * a[0] + s * a[1], -s * a[0] + c * a[1]
        t = limits.tilt_rad
        lo, hi = limits.collective_rad
        sp = AttitudeSetpoint(roll=_clip(a_r / G, -t, t), pitch=_clip(-a_f / G, -t, t),
                              yaw=ref.yaw_rad, yaw_rate=ref.yaw_rate_rad_s,
                              yaw_acc=ref.yaw_acc_rad_s2,
                              collective_rad=_clip(self.trim + self.per_accel * a[2], lo, hi))
        tel = [channel(n, up[i] * ref.position_ned[i], up[i] * est.position_ned[i], a[i], s=e[i])
               for i, n in enumerate('xyz')]
        tel += [channel(n, up[i] * ref.velocity_ned[i], up[i] * est.velocity_ned[i], a[i], s=de[i])
                for i, n in enumerate(('vx', 'vy', 'vz'))]
        return sp, tel


class ExamplePd:
    name = 'example_pd'
    description = 'example plugin: a PD cascade without integrators (heli-example-controller)'
    gains = {
        'attitude': (Gain('kp', 3, None, POS, (0.25, 4.0), 'rad/rad', 'angle P'),
                     Gain('kd', 3, None, POS, (0.25, 4.0), 'rad per rad/s', 'rate D (gyro)'),
                     Gain('trim_rad', 3, (0.0, 0.0, 0.0), (-1.0, 1.0), None, 'rad', 'trims')),
        'position': (Gain('kp', 3, None, POS, (0.25, 4.0), '1/s^2', 'position P'),
                     Gain('kd', 3, None, POS, (0.25, 4.0), '1/s', 'velocity D')),
        'collective': (Gain('trim_rad', 1, None, (-1.0, 1.0), None, 'rad', 'hover collective'),
                       Gain('per_accel', 1, None, POS, None, 'rad s^2/m', 'collective per m/s^2')),
    }
    default_gains = os.path.join(os.path.dirname(os.path.abspath(__file__)),
                                 'gains_default_example_pd.yaml')
    gain_dirs = (os.path.dirname(os.path.abspath(__file__)),)

    def attitude_law(self, gains, limits):
        return _Attitude(gains, limits)

    def position_law(self, gains, limits):
        return _Position(gains, limits)


EXAMPLE_PD = ExamplePd()
