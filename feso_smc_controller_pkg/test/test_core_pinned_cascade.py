"""Cascade paths pinned (issue 14): start-up results, every bad input group of the attitude and
position/velocity controllers (message, counter, held result), and the rate modes
(velocity_rate, tilt_rate) against a hand-wired re-computation with independent channel
controllers. Written against mutants that survived a mutmut run of core/cascade.py with the
other pinned test files."""

import math

import pytest

from feso_smc_controller_pkg.core import (AttitudeController, AttitudeSetpoint, ChannelController,
                                          ChannelGains, LoopGains, PositionConfig,
                                          PositionVelocityController, Reference, RotorCommand,
                                          VehicleState)
from feso_smc_controller_pkg.core.cascade import G_M_S2
from feso_smc_controller_pkg.core.kernel import all_finite
from feso_smc_controller_pkg.core.gains import AttitudeConfig

HAND = dict(c=2.0, epsilon=0.5, k=3.0, b0=4.0, d_lower=-1.0, d_upper=3.0)
ATT_MSG = 'attitude: non-finite or invalid input (state, setpoint or dt)'
POS_MSG = 'position: non-finite or invalid input (state, reference or dt)'


def att_ctl():
    chans = tuple(ChannelGains(name=f'attitude.{n}', **HAND) for n in ('roll', 'pitch', 'yaw'))
    return AttitudeController(AttitudeConfig(LoopGains('attitude', 'smc', chans),
                                             (0.1, 0.2, 0.3), (0.01, 0.02, 0.03)))


def pos_cfg(position_output='velocity', velocity_output='tilt', **kw):
    def loop(name, **g):
        chans = tuple(ChannelGains(name=f'{name}.{n}', **dict(HAND, **g)) for n in ('x', 'y', 'z'))
        return LoopGains(name, 'smc', chans)
    return PositionConfig(loop('position'), loop('velocity', b0=G_M_S2),
                          collective_trim_rad=0.1, collective_per_u=0.5,
                          position_output=position_output, velocity_output=velocity_output, **kw)


GOOD_STATE = VehicleState((1.0, -2.0, -10.0), (0.5, 0.25, -0.5), (0.05, -0.02, 0.3),
                          (0.1, -0.1, 0.05))
GOOD_SP = AttitudeSetpoint(0.1, -0.05, 0.2, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.12)
GOOD_REF = Reference((1.5, -1.0, -11.0), (0.25, 0.0, -0.25), (0.1, 0.2, -0.3), 0.3, 0.05)


def test_attitude_start_up_result_is_the_trim():
    ctl = att_ctl()
    r = ctl._last
    assert r.command == RotorCommand(0.0, 0.02, 0.01, 0.03)
    assert (r.fault, r.fault_count) == ('', 0) and len(r.telemetry) == 3
    assert ctl.controller_type == 'smc' and ctl.fault_count == 0 and ctl._yaw_raw is None


@pytest.mark.parametrize('bad', [
    dict(euler_rad=(math.nan, 0.0, 0.0)), dict(euler_rad=(0.0, 0.0, math.inf)),
    dict(body_rates=(0.0, math.nan, 0.0)), dict(body_rates=(0.0, 0.0, None)),
] + [dict(sp={f: math.nan}) for f in ('roll', 'pitch', 'yaw', 'roll_rate', 'pitch_rate',
                                      'yaw_rate', 'roll_acc', 'pitch_acc', 'yaw_acc',
                                      'collective_rad')]
  + [dict(dt=v) for v in (0.0, -0.005, math.nan, math.inf)])
def test_attitude_bad_input_is_a_fault_holding_the_last_command(bad):
    ctl = att_ctl()
    st = GOOD_STATE
    if 'euler_rad' in bad or 'body_rates' in bad:
        st = VehicleState(st.position_ned, st.velocity_ned, bad.get('euler_rad', st.euler_rad),
                          bad.get('body_rates', st.body_rates))
    sp = GOOD_SP
    if 'sp' in bad:
        sp = GOOD_SP._replace(**bad["sp"])
    dt = bad.get('dt', 0.005)
    start = ctl._last
    r0 = ctl.step(st, sp, dt)                      # before any valid step: the trim command
    assert (r0.command, r0.telemetry, r0.fault, r0.fault_count) == \
        (start.command, start.telemetry, ATT_MSG, 1)
    good = ctl.step(GOOD_STATE, GOOD_SP, 0.005)
    assert good.fault == '' and good.fault_count == 1 and good.command != start.command
    r1 = ctl.step(st, sp, dt)
    assert (r1.command, r1.telemetry, r1.fault, r1.fault_count) == \
        (good.command, good.telemetry, ATT_MSG, 2)
    assert ctl.fault_count == 2 and ctl._last is r1


def test_position_start_up_state():
    for po, vo in (('velocity', 'tilt'), ('velocity_rate', 'tilt_rate')):
        ctl = PositionVelocityController(pos_cfg(po, vo))
        assert (ctl.position_rate_mode, ctl.velocity_rate_mode) == (po != 'velocity', vo != 'tilt')
        assert ctl.v_cmd == [0.0, 0.0, 0.0] and ctl.tilt_ned == [0.0, 0.0]
        assert ctl.collective_offset_rad == 0.0 and ctl._v_prev is None and ctl.fault_count == 0
        r = ctl._last
        assert r.setpoint == AttitudeSetpoint(collective_rad=0.1)
        assert (r.velocity_command, r.tilt_command_ned, r.fault, r.fault_count) == \
            ((0.0, 0.0, 0.0), (0.0, 0.0), '', 0)
        assert len(r.position_telemetry) == 3 and len(r.velocity_telemetry) == 3


def _vs(**kw):
    d = dict(position_ned=GOOD_STATE.position_ned, velocity_ned=GOOD_STATE.velocity_ned,
             euler_rad=GOOD_STATE.euler_rad, body_rates=GOOD_STATE.body_rates)
    d.update(kw)
    return VehicleState(**d)


def _rf(**kw):
    d = dict(position_ned=GOOD_REF.position_ned, velocity_ned=GOOD_REF.velocity_ned,
             accel_ned=GOOD_REF.accel_ned, yaw_rad=GOOD_REF.yaw_rad,
             yaw_rate_rad_s=GOOD_REF.yaw_rate_rad_s)
    d.update(kw)
    return Reference(**d)


@pytest.mark.parametrize('st,ref,dt', [
    (_vs(position_ned=(math.nan, 0.0, 0.0)), GOOD_REF, 0.01),
    (_vs(velocity_ned=(0.0, math.inf, 0.0)), GOOD_REF, 0.01),
    (_vs(euler_rad=(0.0, 0.0, math.nan)), GOOD_REF, 0.01),
    (GOOD_STATE, _rf(position_ned=(0.0, 0.0, math.nan)), 0.01),
    (GOOD_STATE, _rf(velocity_ned=(math.nan, 0.0, 0.0)), 0.01),
    (GOOD_STATE, _rf(accel_ned=(0.0, -math.inf, 0.0)), 0.01),
    (GOOD_STATE, _rf(yaw_rad=math.nan), 0.01),
    (GOOD_STATE, _rf(yaw_rate_rad_s=math.inf), 0.01),
    (GOOD_STATE, _rf(position_ned=(0.0, None, 0.0)), 0.01),
    (GOOD_STATE, GOOD_REF, 0.0),
    (GOOD_STATE, GOOD_REF, -0.01),
    (GOOD_STATE, GOOD_REF, math.nan),
    (GOOD_STATE, GOOD_REF, math.inf),
])
def test_position_bad_input_is_a_fault_holding_the_last_result(st, ref, dt):
    ctl = PositionVelocityController(pos_cfg())
    start = ctl._last
    r0 = ctl.step(st, ref, dt)
    assert (r0.setpoint, r0.velocity_command, r0.tilt_command_ned, r0.position_telemetry,
            r0.velocity_telemetry, r0.fault, r0.fault_count) == \
        (start.setpoint, start.velocity_command, start.tilt_command_ned, start.position_telemetry,
         start.velocity_telemetry, POS_MSG, 1)
    good = ctl.step(GOOD_STATE, GOOD_REF, 0.01)
    assert good.fault == '' and good.fault_count == 1
    r1 = ctl.step(st, ref, dt)
    assert (r1.setpoint, r1.velocity_command, r1.tilt_command_ned, r1.position_telemetry,
            r1.velocity_telemetry, r1.fault, r1.fault_count) == \
        (good.setpoint, good.velocity_command, good.tilt_command_ned, good.position_telemetry,
         good.velocity_telemetry, POS_MSG, 2)


def test_finite_helper():
    assert all_finite((1.0, 2.0, 3.0, 4.0)) is True
    assert all_finite((1e308, 1e308, 0.0)) is True          # overflowing sum of finite values
    assert all_finite((1.0, math.nan)) is False and all_finite((math.inf,)) is False
    assert all_finite((-math.inf, 0.0)) is False and all_finite((-1e308, -1e308)) is True


def test_none_in_any_input_is_a_fault_not_an_exception():
    a, p = att_ctl(), PositionVelocityController(pos_cfg())
    st = VehicleState((0.0, 0.0, 0.0), (0.0, 0.0, 0.0), (0.0, None, 0.0), (0.0, 0.0, 0.0))
    assert a.step(st, AttitudeSetpoint(), 0.01).fault == ATT_MSG
    assert a.step(VehicleState((0.0,) * 3, (0.0,) * 3, (0.0,) * 3, (0.0,) * 3),
                  AttitudeSetpoint(roll=None), 0.01).fault == ATT_MSG
    assert p.step(st, Reference((0.0, 0.0, 0.0)), 0.01).fault == POS_MSG
    assert p.step(VehicleState((0.0,) * 3, (0.0,) * 3, (0.0,) * 3, (0.0,) * 3),
                  Reference((0.0, 0.0, 0.0)), None).fault == POS_MSG
    assert (a.fault_count, p.fault_count) == (2, 2)


@pytest.mark.parametrize('po,vo,big', [('velocity_rate', 'tilt', False),
                                       ('velocity', 'tilt_rate', False),
                                       ('velocity_rate', 'tilt_rate', False),
                                       ('velocity_rate', 'tilt_rate', True)])
def test_rate_modes_against_a_hand_wired_cascade(po, vo, big):
    """velocity_rate: v_cmd ← clip(v_cmd + b0·u·dt, ±limit), the channel is told the applied
    (clipped) rate, ẋ_g of the velocity loop = Δv_cmd/dt. tilt_rate: tilt ← clip(tilt +
    (b0/g)·u·dt, ±limit), collective offset ← clip(offset + K_col·u_z·dt, ±limit); roll/pitch and
    their rates from the tilt rotation; collective = trim + offset. Limits small enough to clip."""
    plim, vlim = (0.02, 0.5, 0.01), (0.002, 0.003, 0.001)
    if big:                                  # nothing clips: the integration itself is pinned
        plim, vlim = (100.0, 100.0, 100.0), (100.0, 100.0, 100.0)
    cfg = pos_cfg(po, vo, position_command_limit=plim, velocity_command_limit=vlim)
    ctl = PositionVelocityController(cfg)
    P = [ChannelController(c.gains, 'smc') for c in ctl.position]
    V = [ChannelController(c.gains, 'smc') for c in ctl.velocity]
    up = (1.0, 1.0, -1.0)
    v_cmd, tilt, off = [0.0] * 3, [0.0, 0.0], 0.0
    v_prev = None
    clipped = {'p': 0, 'v': 0}
    states = [GOOD_STATE, _vs(velocity_ned=(0.6, 0.2, -0.4)), _vs(velocity_ned=(0.4, 0.3, -0.6),
                                                                 euler_rad=(0.0, 0.0, 1.1))]
    dt = 0.01
    for st in states:
        r = ctl.step(st, GOOD_REF, dt)
        p = [up[i] * st.position_ned[i] for i in range(3)]
        v = [up[i] * st.velocity_ned[i] for i in range(3)]
        pr = [up[i] * GOOD_REF.position_ned[i] for i in range(3)]
        vr = [up[i] * GOOD_REF.velocity_ned[i] for i in range(3)]
        ar = [up[i] * GOOD_REF.accel_ned[i] for i in range(3)]
        acc = [0.0] * 3 if v_prev is None else [(v[i] - v_prev[i]) / dt for i in range(3)]
        v_prev = v
        vc, vdc = [], []
        for i in range(3):
            u, _ = P[i].step(pr[i], vr[i], ar[i], p[i], v[i], dt)
            if po == 'velocity_rate':
                old = v_cmd[i]
                new = min(max(old + 4.0 * u * dt, -plim[i]), plim[i])
                clipped['p'] += new != old + 4.0 * u * dt
                v_cmd[i] = new
                P[i].set_applied((new - old) / (4.0 * dt))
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
                old = tilt[i]
                new = min(max(old + (G_M_S2 / G_M_S2) * uv[i] * dt, -vlim[i]), vlim[i])
                clipped['v'] += new != old + uv[i] * dt
                tilt[i] = new
                V[i].set_applied((new - old) / dt)
                rates.append((new - old) / dt)
            old = off
            off = min(max(old + 0.5 * uv[2] * dt, -vlim[2]), vlim[2])
            V[2].set_applied((off - old) / (0.5 * dt))
            roll, pitch = PositionVelocityController.tilt_to_attitude(tilt[0], tilt[1], psi)
            rr, pr_ = PositionVelocityController.tilt_to_attitude(rates[0], rates[1], psi)
            coll = 0.1 + off
            tl = tuple(tilt)
        else:
            roll, pitch = PositionVelocityController.tilt_to_attitude(uv[0], uv[1], psi)
            rr = pr_ = 0.0
            coll = 0.1 + 0.5 * uv[2]
            tl = (uv[0], uv[1])
        sp = r.setpoint
        assert r.velocity_command == pytest.approx(tuple(vc), rel=1e-12, abs=1e-15)
        assert r.tilt_command_ned == pytest.approx(tl, rel=1e-12, abs=1e-15)
        assert (sp.roll, sp.pitch, sp.roll_rate, sp.pitch_rate, sp.collective_rad) == \
            pytest.approx((roll, pitch, rr, pr_, coll), rel=1e-12, abs=1e-15)
        assert (sp.yaw, sp.yaw_rate) == (0.3, 0.05)
        if po == 'velocity_rate':
            assert ctl.v_cmd == pytest.approx(v_cmd, rel=1e-12, abs=1e-15)
        if vo == 'tilt_rate':
            assert ctl.tilt_ned == pytest.approx(tilt, rel=1e-12, abs=1e-15)
            assert ctl.collective_offset_rad == pytest.approx(off, rel=1e-12, abs=1e-15)
        for i in range(3):
            assert ctl.position[i].u == pytest.approx(P[i].u, rel=1e-12, abs=1e-15)
            assert ctl.velocity[i].u == pytest.approx(V[i].u, rel=1e-12, abs=1e-15)
    if po == 'velocity_rate':
        assert (clipped['p'] > 0) != big
    if vo == 'tilt_rate':
        assert (clipped['v'] > 0) != big


def test_constructor_messages_and_substep_safety_plumbing():
    from feso_smc_controller_pkg.core import Cascade, load_gains
    from feso_smc_controller_pkg.loops import gain_file
    with pytest.raises(ValueError, match=r"^AttitudeController: config must be AttitudeConfig, "
                                         r"got <class 'dict'>$"):
        AttitudeController({})
    with pytest.raises(ValueError, match=r"^PositionVelocityController: config must be "
                                         r"PositionConfig, got <class 'NoneType'>$"):
        PositionVelocityController(None)
    with pytest.raises(ValueError, match=r"^PositionVelocityController: config must be "
                                         r"PositionConfig, got <class 'dict'>$"):
        PositionVelocityController({})
    f = gain_file('table6', 'feso_smc')
    att = load_gains(f, 'attitude_controller')
    pos = load_gains(f, 'position_controller')
    a = AttitudeController(att, substep_safety=0.25)
    b = AttitudeController(att)
    assert [c.observer.max_substep_s for c in a.channels] == pytest.approx(
        [0.5 * c.observer.max_substep_s for c in b.channels])
    p = PositionVelocityController(pos, substep_safety=0.25)
    q = PositionVelocityController(pos)
    assert [c.observer.max_substep_s for c in p.position + p.velocity] == pytest.approx(
        [0.5 * c.observer.max_substep_s for c in q.position + q.velocity])
    cas = Cascade(att, pos, substep_safety=0.25)
    assert cas.attitude.channels[0].observer.max_substep_s == a.channels[0].observer.max_substep_s
    assert cas.outer.velocity[0].observer.max_substep_s == p.velocity[0].observer.max_substep_s
    assert cas.outer_decimation == 2


def test_cascade_step_wiring_and_decimation_bounds():
    from feso_smc_controller_pkg.core import Cascade, CascadeResult
    cfg_a = AttitudeConfig(LoopGains('attitude', 'smc', tuple(
        ChannelGains(name=f'attitude.{n}', **HAND) for n in ('roll', 'pitch', 'yaw'))),
        (0.1, 0.2, 0.3), (0.01, 0.02, 0.03))
    cas = Cascade(cfg_a, pos_cfg(), outer_decimation=1)
    solo_p = PositionVelocityController(pos_cfg())
    solo_a = AttitudeController(cfg_a)
    for k in range(3):
        r = cas.step(GOOD_STATE, GOOD_REF, 0.005)
        p = solo_p.step(GOOD_STATE, GOOD_REF, 0.005)          # every call, n·dt = dt
        a = solo_a.step(GOOD_STATE, p.setpoint, 0.005)
        assert isinstance(r, CascadeResult)
        assert r.position == p and r.setpoint == p.setpoint
        assert r.attitude == a and r.command == a.command
    assert cas._count == 3
    cas2 = Cascade(cfg_a, pos_cfg(), outer_decimation=2)
    assert cas2._outer_result is None
    first = cas2.step(GOOD_STATE, GOOD_REF, 0.005).position
    assert cas2.step(GOOD_STATE, GOOD_REF, 0.005).position is first
    assert cas2.step(GOOD_STATE, GOOD_REF, 0.005).position is not first
    assert cas2._count == 3
    for bad in (0, -1, 1.0, 2.0):
        with pytest.raises(ValueError, match=r'^Cascade: outer_decimation must be an int >= 1'):
            Cascade(cfg_a, pos_cfg(), outer_decimation=bad)
