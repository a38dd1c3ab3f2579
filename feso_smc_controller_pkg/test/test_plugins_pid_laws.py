"""``pid``'s laws pinned by an independent computation (issue 25, docs/control.md "pid").

The expected numbers are recomputed here from the documented equations with other means: the
body-rate target by solving the core's own Euler-rate map E(φ, θ)·ω = α̇ numerically (numpy),
the filters as explicit arithmetic over two steps, the lean angles from the heading rotation
written as a matrix."""

import math

import numpy as np
import pytest

from feso_smc_controller_pkg.core.cascade import AttitudeSetpoint, euler_rates
from feso_smc_controller_pkg.plugins.contract import DEFAULT_LIMITS, Estimate, PositionReference
from feso_smc_controller_pkg.plugins.pid import PidAttitudeLaw, PidPositionLaw, RatePid

G = 9.80665


def att_gains(**over):
    a = {'angle_p': (5.0, 4.0, 3.0), 'rate_max': (2.0, 2.0, 2.0), 'rate_p': (0.06, 0.08, 0.14),
         'rate_i': (0.3, 0.4, 0.7), 'rate_d': (0.002, 0.003, 0.001), 'rate_ff': (0.01, 0.02, 0.03),
         'rate_imax': (0.05, 0.05, 0.1), 'i_leak_min': (0.001, 0.002, 0.0),
         'i_leak_per_s': (8.0, 8.0, 0.0), 'filt_t_hz': (10.0, 0.0, 5.0),
         'filt_e_hz': (30.0, 20.0, 0.0), 'filt_d_hz': (20.0, 15.0, 10.0),
         'trim_rad': (0.011, -0.002, 0.165)}
    a.update(over)
    return {'attitude': a}


def body_target(euler, eul_rate_target):
    """ω with E(φ, θ)·ω = α̇: E's columns from the core's map of unit body rates."""
    E = np.column_stack([euler_rates(euler, tuple(np.eye(3)[j])) for j in range(3)])
    return np.linalg.solve(E, np.asarray(eul_rate_target))


def alpha(f, dt):
    return 1.0 if f == 0 else dt / (dt + 1.0 / (2.0 * math.pi * f))


def test_attitude_law_two_steps_equal_the_documented_equations():
    g = att_gains()
    a = g['attitude']
    law = PidAttitudeLaw(g, DEFAULT_LIMITS)
    dt = 0.005
    sp = AttitudeSetpoint(roll=0.08, pitch=-0.05, yaw=3.1, roll_rate=0.1, pitch_rate=-0.2,
                          yaw_rate=0.05, collective_rad=0.12)
    ests = [Estimate((0, 0, -10), (0, 0, 0), (0.03, 0.02, -3.1), (0.2, -0.1, 0.3)),
            Estimate((0, 0, -10), (0, 0, 0), (0.035, 0.015, -3.09), (0.25, -0.12, 0.28))]
    # the independent recurrence, channel by channel
    T, E, D, Ii = [0.0] * 3, [0.0] * 3, [0.0] * 3, [0.0] * 3   # target, error, derivative, integrator
    for n, est in enumerate(ests):
        phi, th, psi = est.euler_rad
        err = np.array([sp.roll - phi, sp.pitch - th,
                        math.remainder(sp.yaw - psi, 2 * math.pi)])
        assert abs(err[2]) < 0.2          # the yaw error wraps through ±π
        rate_t = np.clip(np.array([sp.roll_rate, sp.pitch_rate, sp.yaw_rate])
                         + np.array(a['angle_p']) * err, -2.0, 2.0)
        w_t = body_target(est.euler_rad, rate_t)
        expect = []
        for i in range(3):
            e_raw = None
            if n == 0:
                T[i] = w_t[i]
                E[i] = w_t[i] - est.body_rates[i]
                D[i] = 0.0
            else:
                T[i] = T[i] + alpha(a['filt_t_hz'][i], dt) * (w_t[i] - T[i])
                e_raw = T[i] - est.body_rates[i]
                e_new = E[i] + alpha(a['filt_e_hz'][i], dt) * (e_raw - E[i])
                D[i] = D[i] + alpha(a['filt_d_hz'][i], dt) * ((e_new - E[i]) / dt - D[i])
                E[i] = e_new
            lm, lr = a['i_leak_min'][i], a['i_leak_per_s'][i]
            if lr > 0 and abs(Ii[i]) > lm:
                Ii[i] = math.copysign(lm, Ii[i]) + (Ii[i] - math.copysign(lm, Ii[i])) * (1 - lr * dt)
            Ii[i] = float(np.clip(Ii[i] + a['rate_i'][i] * E[i] * dt, -a['rate_imax'][i],
                                 a['rate_imax'][i]))
            u = a['rate_p'][i] * E[i] + Ii[i] + a['rate_d'][i] * D[i] + a['rate_ff'][i] * T[i]
            expect.append(a['trim_rad'][i] + u)
        out, tel = law.step(sp, est, dt, DEFAULT_LIMITS)
        got = (out.lat_cyclic_rad, out.lon_cyclic_rad, out.tail_collective_rad)
        assert got == pytest.approx(expect, abs=1e-13, rel=1e-12), n
        assert [t.name for t in tel] == ['roll', 'pitch', 'yaw']
        assert [t.x3_hat for t in tel] == pytest.approx(Ii, abs=1e-15)
        assert [t.u for t in tel] == pytest.approx([x - t for x, t in zip(expect, a['trim_rad'])],
                                                   abs=1e-13)
    law.reset()
    out2, _ = law.step(sp, ests[0], dt, DEFAULT_LIMITS)
    fresh, _ = PidAttitudeLaw(g, DEFAULT_LIMITS).step(sp, ests[0], dt, DEFAULT_LIMITS)
    assert out2 == fresh


def test_the_integrator_stops_at_a_limit_and_leaks_to_its_minimum():
    pid = RatePid(kp=1.0, ki=10.0, kd=0.0, kff=0.0, imax=1.0, leak_min=0.2, leak_per_s=4.0)
    pid.update(1.0, 0.0, 0.01)                   # I = 10·1·0.01 = 0.1
    assert pid.I == pytest.approx(0.1)
    pid.limited = 1                              # the output met its upper limit
    pid.update(1.0, 0.0, 0.01)                   # a positive error would push further: held
    assert pid.I == pytest.approx(0.1)
    pid.update(-1.0, 0.0, 0.01)                  # a negative one brings it back: integrates
    assert pid.I == pytest.approx(0.0, abs=1e-15)
    pid = RatePid(kp=0.0, ki=1e-9, kd=0.0, kff=0.0, imax=10.0, leak_min=0.2, leak_per_s=4.0)
    pid.I = 1.0
    pid.update(0.0, 0.0, 0.01)                   # leak: 1 − (1 − 0.2)·0.04 = 0.968
    assert pid.I == pytest.approx(0.968, abs=1e-12)
    pid.I = -0.1
    pid.update(0.0, 0.0, 0.01)                   # below the leak minimum: kept
    assert pid.I == pytest.approx(-0.1, abs=1e-12)


def pos_gains():
    return {'position': {'pos_p': (0.5, 0.6, 1.0), 'vel_ff': (1.0, 0.9, 1.0)},
            'velocity': {'vel_p': (1.0, 1.1, 2.0), 'vel_i': (0.3, 0.2, 0.5),
                         'vel_d': (0.0, 0.0, 0.0), 'vel_imax': (2.0, 2.0, 4.0),
                         'filt_e_hz': (0.0, 0.0, 0.0), 'filt_d_hz': (5.0, 5.0, 5.0),
                         'accel_ff': (1.0, 0.8, 1.0)},
            'collective': {'trim_rad': (0.1187,), 'per_accel': (0.0092,)}}


def test_position_law_first_step_equals_the_documented_equations():
    g = pos_gains()
    law = PidPositionLaw(g, DEFAULT_LIMITS)
    est = Estimate((1.0, -2.0, -9.5), (0.3, 0.2, 0.1), (0.01, -0.02, 0.7), (0, 0, 0))
    ref = PositionReference((2.0, -1.0, -10.0), (0.5, 0.1, -0.2), (0.2, -0.1, 0.05), 0.7, 0.1, 0.0)
    dt = 0.01
    sp, tel = law.step(ref, est, dt, DEFAULT_LIMITS)
    up = np.array([1.0, 1.0, -1.0])
    p, v = up * est.position_ned, up * est.velocity_ned
    rp, rv, ra = up * ref.position_ned, up * ref.velocity_ned, up * ref.accel_ned
    vt = np.array(g['position']['vel_ff']) * rv + np.array(g['position']['pos_p']) * (rp - p)
    assert math.hypot(vt[0], vt[1]) < DEFAULT_LIMITS.speed_h_m_s
    e = vt - v
    i_term = np.array(g['velocity']['vel_i']) * e * dt
    at = np.array(g['velocity']['accel_ff']) * ra + np.array(g['velocity']['vel_p']) * e + i_term
    psi = est.euler_rad[2]
    R = np.array([[math.cos(psi), math.sin(psi)], [-math.sin(psi), math.cos(psi)]])  # NE -> FR
    a_f, a_r = R @ at[:2]
    pitch = math.atan(-a_f / G)
    roll = math.atan(a_r * math.cos(pitch) / G)
    assert (sp.roll, sp.pitch) == pytest.approx((roll, pitch), abs=1e-14)
    assert sp.collective_rad == pytest.approx(0.1187 + 0.0092 * at[2], abs=1e-15)
    assert (sp.yaw, sp.yaw_rate, sp.roll_rate, sp.pitch_rate) == (0.7, 0.1, 0.0, 0.0)
    assert [t.name for t in tel] == ['x', 'y', 'z', 'vx', 'vy', 'vz']
    assert [t.u for t in tel[3:]] == pytest.approx(list(at), abs=1e-14)


def test_position_law_clips_speed_tilt_and_collective():
    law = PidPositionLaw(pos_gains(), DEFAULT_LIMITS)
    est = Estimate((0.0, 0.0, 0.0), (0.0, 0.0, 0.0), (0.0, 0.0, 0.0), (0, 0, 0))
    ref = PositionReference((100.0, 0.0, -100.0), (0, 0, 0), (0, 0, 0), 0.0, 0.0, 0.0)
    sp, tel = law.step(ref, est, 0.01, DEFAULT_LIMITS)
    assert tel[0].u == pytest.approx(DEFAULT_LIMITS.speed_h_m_s)     # 50 m/s asked, 8 given
    assert tel[2].u == pytest.approx(DEFAULT_LIMITS.speed_v_m_s)
    # 8 m/s of error at vel_p 1: atan(8.02/g) = 0.69 rad asked, the tilt limit given
    assert sp.pitch == -DEFAULT_LIMITS.tilt_rad and sp.roll == 0.0
    ref = PositionReference((100.0, 0.0, -100.0), (0, 0, 0), (0, 0, -50.0), 0.0, 0.0, 0.0)
    sp, _ = law.step(ref, est, 0.01, DEFAULT_LIMITS)      # 56 m/s^2 up asked: the top given
    assert sp.collective_rad == DEFAULT_LIMITS.collective_rad[1]
    # the limited integrators stop: x (forward, at the limit) and z (collective at its top) hold
    i_x, i_z = law.pids[0].I, law.pids[2].I
    law.step(ref, est, 0.01, DEFAULT_LIMITS)
    assert (law.pids[0].I, law.pids[2].I) == (i_x, i_z)
