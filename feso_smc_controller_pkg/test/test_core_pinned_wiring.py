"""The cascade's wiring with a different gain set on every channel (issue 12: the compiled
attitude and position steps index their channels' rows; a swapped row or axis must fail).

Each controller is compared, step by step and bit for bit, with standalone ChannelControllers
wired by hand as docs/control.md describes (Euler rates, continuous yaw, K and trim; NED to
north-east-up, the rate modes, the tilt rotation). Every axis gets its own gains, limits, state
and reference, so no two channels could stand in for each other.
"""

import math

import numpy as np
import pytest

from feso_smc_controller_pkg.core import (AttitudeController, AttitudeSetpoint, ChannelController,
                                          ChannelGains, FuzzyConfig, LoopGains, PositionConfig,
                                          PositionVelocityController, Reference, VehicleState,
                                          euler_rates, wrap_pi)
from feso_smc_controller_pkg.core.cascade import G_M_S2
from feso_smc_controller_pkg.core.gains import AttitudeConfig


def _gains(name, i, ctype, b0):
    f = FuzzyConfig(e_scale=0.05 * (i + 1), de_scale=0.5 + i, delta_scale=(0.5 + i, 2.0, 1.0 + i))
    return ChannelGains(name=name, c=1.5 + 0.7 * i, epsilon=0.2 + 0.1 * i, k=4.0 + 1.3 * i,
                        b0=b0, d_lower=-0.5 - 0.2 * i, d_upper=0.4 + 0.3 * i,
                        beta1=60.0, beta2=300.0, beta3=90.0 + 10 * i, zeta=0.02 + 0.01 * i,
                        u_min=-0.3 - 0.1 * i, u_max=0.25 + 0.1 * i, u_rate_max=20.0 + 5 * i,
                        boundary_layer=0.05 if ctype == 'smc_bl' else 0.0, fuzzy=f)


TYPES = ['smc', 'feso_smc', 'feso_smc_gyro', 'smc_bl', 'eso_smc']


@pytest.mark.parametrize('ctype', TYPES)
def test_attitude_channels_each_with_its_own_gains_against_a_hand_wired_loop(ctype):
    chans = tuple(_gains(f'attitude.{n}', i, ctype, 20.0 + 15 * i)
                  for i, n in enumerate(('roll', 'pitch', 'yaw')))
    K, trim = (0.9, 1.3, 0.7), (0.01, -0.02, 0.03)
    ctl = AttitudeController(AttitudeConfig(LoopGains('attitude', ctype, chans), K, trim))
    ref = [ChannelController(g, ctype) for g in chans]
    rng = np.random.default_rng(17)
    yaw_raw = yaw_cont = None
    dt = 0.005
    for k in range(60):
        eul = (0.1 * math.sin(0.1 * k), -0.08 * math.cos(0.13 * k), wrap_pi(0.2 * k))
        rates = tuple(float(x) for x in rng.normal(0.0, 0.3, 3))
        sp = AttitudeSetpoint(*(float(x) for x in rng.normal(0.0, 0.1, 9)), collective_rad=0.12)
        r = ctl.step(VehicleState((0.0,) * 3, (0.0,) * 3, eul, rates), sp, dt)
        rr = euler_rates(eul, rates)
        yaw_cont = eul[2] if yaw_raw is None else yaw_cont + wrap_pi(eul[2] - yaw_raw)
        yaw_raw = eul[2]
        yaw_g = yaw_cont + wrap_pi(sp.yaw - yaw_cont)
        goals = ((sp.roll, sp.roll_rate, sp.roll_acc), (sp.pitch, sp.pitch_rate, sp.pitch_acc),
                 (yaw_g, sp.yaw_rate, sp.yaw_acc))
        ys = (eul[0], eul[1], yaw_cont)
        us, tel = [], []
        for ch, g, y, yd in zip(ref, goals, ys, rr):
            u, t = ch.step(*g, y, yd, dt)
            us.append(u)
            tel.append(t)
        assert r.fault == '' and r.telemetry == tuple(tel), k
        assert tuple(r.command) == (0.12, trim[1] + K[1] * us[1], trim[0] + K[0] * us[0],
                                    trim[2] + K[2] * us[2]), k
        assert ctl._yaw_cont == yaw_cont
        assert [c.u for c in ctl.channels] == us


@pytest.mark.parametrize('po,vo', [('velocity', 'tilt'), ('velocity_rate', 'tilt'),
                                   ('velocity', 'tilt_rate'), ('velocity_rate', 'tilt_rate')])
@pytest.mark.parametrize('ctype', ['smc', 'feso_smc'])
def test_position_axes_each_with_its_own_gains_against_a_hand_wired_cascade(po, vo, ctype):
    pos = tuple(_gains(f'position.{n}', i, ctype, 1.0 + 0.5 * i) for i, n in enumerate('xyz'))
    vel = tuple(_gains(f'velocity.{n}', i, ctype, 9.0 + 2.0 * i) for i, n in enumerate('xyz'))
    plim, vlim = (0.6, 0.9, 0.3), (0.05, 0.08, 0.03)
    cfg = PositionConfig(LoopGains('position', ctype, pos), LoopGains('velocity', ctype, vel),
                         collective_trim_rad=0.11, collective_per_u=0.4, position_output=po,
                         velocity_output=vo, position_command_limit=plim,
                         velocity_command_limit=vlim)
    ctl = PositionVelocityController(cfg)
    P = [ChannelController(g, ctype) for g in pos]
    V = [ChannelController(g, ctype) for g in vel]
    up = (1.0, 1.0, -1.0)
    v_cmd, tilt, off, v_prev = [0.0] * 3, [0.0, 0.0], 0.0, None
    rng = np.random.default_rng(23)
    dt = 0.01
    for k in range(50):
        st = VehicleState(*(tuple(float(x) for x in rng.normal(0.0, s, 3)) for s in (2, 1, 0.2, 0.3)))
        rf = Reference(*(tuple(float(x) for x in rng.normal(0.0, s, 3)) for s in (2, 1, 0.5)),
                       yaw_rad=float(rng.normal()), yaw_rate_rad_s=float(rng.normal()))
        r = ctl.step(st, rf, dt)
        p = [up[i] * st.position_ned[i] for i in range(3)]
        v = [up[i] * st.velocity_ned[i] for i in range(3)]
        pr = [up[i] * rf.position_ned[i] for i in range(3)]
        vr = [up[i] * rf.velocity_ned[i] for i in range(3)]
        ar = [up[i] * rf.accel_ned[i] for i in range(3)]
        acc = [0.0] * 3 if v_prev is None else [(v[i] - v_prev[i]) / dt for i in range(3)]
        v_prev = v
        vc, vdc = [], []
        for i in range(3):
            u, _ = P[i].step(pr[i], vr[i], ar[i], p[i], v[i], dt)
            if po == 'velocity_rate':
                old, b0 = v_cmd[i], pos[i].b0
                new = min(max(old + b0 * u * dt, -plim[i]), plim[i])
                v_cmd[i] = new
                P[i].set_applied((new - old) / (b0 * dt))
                vc.append(new)
                vdc.append((new - old) / dt)
            else:
                vc.append(u)
                vdc.append(ar[i])
        uv = [V[i].step(vc[i], vdc[i], 0.0, v[i], acc[i], dt)[0] for i in range(3)]
        psi = st.euler_rad[2]
        if vo == 'tilt_rate':
            rates = []
            for i in range(2):
                kk = vel[i].b0 / G_M_S2
                old = tilt[i]
                new = min(max(old + kk * uv[i] * dt, -vlim[i]), vlim[i])
                tilt[i] = new
                V[i].set_applied((new - old) / (kk * dt))
                rates.append((new - old) / dt)
            old = off
            off = min(max(old + 0.4 * uv[2] * dt, -vlim[2]), vlim[2])
            V[2].set_applied((off - old) / (0.4 * dt))
            roll, pitch = PositionVelocityController.tilt_to_attitude(tilt[0], tilt[1], psi)
            rr, rp = PositionVelocityController.tilt_to_attitude(rates[0], rates[1], psi)
            coll, tl = 0.11 + off, tuple(tilt)
        else:
            roll, pitch = PositionVelocityController.tilt_to_attitude(uv[0], uv[1], psi)
            rr = rp = 0.0
            coll, tl = 0.11 + 0.4 * uv[2], (uv[0], uv[1])
        sp = r.setpoint
        assert r.fault == '', k
        assert r.velocity_command == tuple(vc) and r.tilt_command_ned == tl, k
        assert (sp.roll, sp.pitch, sp.roll_rate, sp.pitch_rate, sp.collective_rad) == \
            (roll, pitch, rr, rp, coll), k
        assert (sp.yaw, sp.yaw_rate) == (rf.yaw_rad, rf.yaw_rate_rad_s)
        assert r.position_telemetry == tuple(c.telemetry for c in P), k
        assert r.velocity_telemetry == tuple(c.telemetry for c in V), k
        assert [c.u for c in ctl.position + ctl.velocity] == [c.u for c in P + V], k
        assert ctl._v_prev == v


@pytest.mark.parametrize('ctype', TYPES)
def test_every_bad_input_is_named_at_once(ctype):
    ch = ChannelController(_gains('attitude.roll', 0, ctype, 20.0), ctype)
    nan, inf = math.nan, math.inf
    _, t = ch.step(nan, inf, -inf, nan, nan, nan)
    rate = ',ydot' if ctype in ('smc', 'smc_bl', 'feso_smc_gyro') else ''
    assert t.fault == f'attitude.roll: non-finite x_g,xd_g,xdd_g,y,dt{rate}'
    _, t = ch.step(0.1, nan, 0.0, nan, 0.0, 0.01)   # (x_g, xd_g, xdd_g, y, ydot, dt)
    assert t.fault == 'attitude.roll: non-finite xd_g,y'
    _, t = ch.step(nan, 0.0, nan, 0.0, 0.0, 0.01)
    assert t.fault == 'attitude.roll: non-finite x_g,xdd_g'
    _, t = ch.step(0.0, 0.0, 0.0, 0.0, nan, inf)
    assert t.fault == f'attitude.roll: non-finite dt{rate}'
    _, t = ch.step(0.0, 0.0, 0.0, 0.0, 0.0, -0.01)
    assert t.fault == 'attitude.roll: non-finite dt'
    assert ch.fault_count == 5 and ch.u == 0.0
    u, t = ch.step(0.1, 0.0, 0.0, 0.0, 0.0, 0.01)
    assert t.fault == '' and ch.fault_count == 5 and u == t.u


@pytest.mark.parametrize('error', ['innovation', 'tracking'])
def test_disabled_tuners_keep_the_nominal_gains(error):
    from feso_smc_controller_pkg.core import ESO, FESO, FuzzyGainTuner, ReducedESO
    r = ReducedESO(1.0, 8.0, 1.0, e_scale=0.5, de_scale=0.5, delta_scale3=2.0, enabled=False,
                   error=error)
    on = ReducedESO(1.0, 8.0, 1.0, e_scale=0.5, de_scale=0.5, delta_scale3=2.0, error=error)
    f = FESO(1.0, 4.0, 4.0, 2.0, 1.0, e_scale=0.5, de_scale=0.5, delta_scale=(1.0, 1.0, 1.0),
             enabled=False, error=error)
    e = ESO(1.0, 4.0, 4.0, 2.0, 1.0)
    for k, y in enumerate((0.0, 0.4, -0.3, 0.9)):
        r.update(y, 0.2 * k, 0.1, 0.05, x_g=0.0)
        on.update(y, 0.2 * k, 0.1, 0.05, x_g=0.0)
        assert f.update(y, 0.1, 0.05, x_g=0.0) == e.update(y, 0.1, 0.05)
    assert r.beta3 == 8.0 and on.beta3 != 8.0 and f.beta == [4.0, 4.0, 2.0]
    assert FuzzyGainTuner(method='centroid').method == 'centroid'
    assert FuzzyGainTuner().method == 'weighted_average'


def test_a_channel_fault_inside_the_cascade_is_named_and_counted():
    """A rate that overflows to inf in the Euler-rate map (θ near 90°, q = 1e308) is a fault of
    the channels that read it (smc reads ẏ), named in their telemetry; the loop itself is fine."""
    chans = tuple(_gains(f'attitude.{n}', i, 'smc', 20.0) for i, n in enumerate(('roll', 'pitch',
                                                                                 'yaw')))
    cfg = AttitudeConfig(LoopGains('attitude', 'smc', chans), (1.0, 1.0, 1.0), (0.0, 0.0, 0.0))
    ctl = AttitudeController(cfg)
    assert ctl.config is cfg
    r = ctl.step(VehicleState((0.0,) * 3, (0.0,) * 3, (0.0, 1.5, 0.0), (0.0, 1e308, 1e308)),
                 AttitudeSetpoint(), 0.005)
    assert r.fault == ''
    faults = [t.fault for t in r.telemetry]
    assert faults[0] == 'attitude.roll: non-finite ydot' and faults[2] == 'attitude.yaw: non-finite ydot'
    assert [c.fault_count for c in ctl.channels] == [1, faults[1] != '', 1]
    assert ctl.channels[0].telemetry.fault == faults[0]
    r = ctl.step(VehicleState((0.0,) * 3, (0.0,) * 3, (0.0, 0.1, 0.0), (0.0, 0.1, 0.0)),
                 AttitudeSetpoint(), 0.005)
    assert [t.fault for t in r.telemetry] == ['', '', '']


def test_none_inputs_count_once_each_and_hold_the_output():
    ch = ChannelController(_gains('attitude.roll', 0, 'feso_smc', 20.0), 'feso_smc')
    u, t = ch.step(0.1, 0.0, 0.0, 0.05, None, 0.01)       # ydot unused by feso_smc: fine
    assert t.fault == '' and ch.fault_count == 0
    for n in (1, 2):
        u2, t2 = ch.step(None, 0.0, 0.0, 0.05, None, 0.01)
        assert (u2, t2.u, ch.fault_count) == (u, u, n)
        assert t2.fault == 'attitude.roll: non-finite x_g'
    cfg = PositionConfig(LoopGains('position', 'smc', tuple(_gains(f'position.{n}', i, 'smc', 1.0)
                                                             for i, n in enumerate('xyz'))),
                         LoopGains('velocity', 'smc', tuple(_gains(f'velocity.{n}', i, 'smc', 9.0)
                                                             for i, n in enumerate('xyz'))))
    assert PositionVelocityController(cfg).config is cfg
