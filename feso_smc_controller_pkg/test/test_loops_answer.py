"""Loop answerers: decimation, idempotence, held output, faults, attitude mode, telemetry."""
import math

import pytest

from feso_smc_controller_pkg.core.cascade import AttitudeSetpoint
from feso_smc_controller_pkg.loops import AttitudeLoop, PositionLoop, load_loops

STATE = {'position_ned_m': (0.1, -0.2, -10.0), 'velocity_ned_m_s': (0.0, 0.1, 0.0),
         'velocity_body_m_s': (0.0, 0.1, 0.0), 'euler_rad': (0.069, 0.0, 0.0),
         'body_rates_rad_s': (0.0, 0.0, 0.0)}
REF = {'position_ned': (0.0, 0.0, -10.0), 'velocity_ned': (0.0, 0.0, 0.0),
       'accel_ned': (0.0, 0.0, 0.0), 'yaw_rad': 0.0, 'yaw_rate_rad_s': 0.0, 'yaw_acc_rad_s2': 0.0,
       'attitude_mode': False, 'attitude_rad': (0.0, 0.0, 0.0),
       'attitude_rate_rad_s': (0.0, 0.0, 0.0), 'attitude_acc_rad_s2': (0.0, 0.0, 0.0)}


def test_rate_ratio_must_be_integer():
    with pytest.raises(ValueError, match='position_rate_hz'):
        load_loops('table6', 'smc', 200.0, 200.0, 150.0)
    with pytest.raises(ValueError, match='attitude_rate_hz'):
        load_loops('table6', 'smc', 200.0, 300.0, 100.0)
    # an unknown type is refused naming the registered ones ('pid' is one since issue 25)
    with pytest.raises(ValueError, match=r"controller_type: unknown controller type 'lqr' "
                                         r"\(registered: smc, eso_smc, .*pid"):
        load_loops('table6', 'lqr')


@pytest.mark.parametrize('ctype', ['smc', 'eso_smc', 'feso_smc', 'smc_bl', 'feso_smc_gyro',
                                   'feso_smc_ro'])
def test_decimation_hold_and_idempotence(ctype):
    pos, att = load_loops('table6', ctype, 200.0, 200.0, 100.0)
    sp0, tel0, f0 = pos.answer(0, STATE, REF)
    assert [t.name for t in tel0] == ['x', 'y', 'z', 'vx', 'vy', 'vz'] and f0 == 0
    obs_before = [t.x1_hat for t in tel0]
    # repeated step: same object, observers untouched
    assert pos.answer(0, STATE, REF) == (sp0, tel0, f0)
    # step 1 is not due at 100 Hz: held output even if the state changes
    moved = dict(STATE, position_ned_m=(5.0, 5.0, -12.0))
    sp1, tel1, _ = pos.answer(1, moved, REF)
    assert sp1 == sp0 and [t.x1_hat for t in tel1] == obs_before
    sp2, _, _ = pos.answer(2, moved, REF)
    assert sp2 != sp0
    cmd_a = att.answer(0, STATE, sp0)
    assert att.answer(0, STATE, sp0) is cmd_a
    cmd_b = att.answer(1, dict(STATE, euler_rad=(0.08, 0.01, 0.0)), sp0)
    assert cmd_b is not cmd_a and cmd_b[1][0].measurement == 0.08  # 200 Hz: every step
    for t in cmd_a[1]:
        assert math.isnan(t.x1_hat) == (ctype in ('smc', 'smc_bl'))
        assert math.isfinite(t.u) and math.isfinite(t.reference) and math.isfinite(t.measurement)


def test_non_finite_inputs_are_faults_with_held_output():
    pos, att = load_loops('table6', 'feso_smc')
    sp0, _, _ = pos.answer(0, STATE, REF)
    cmd0, _, _ = att.answer(0, STATE, sp0)
    bad = dict(STATE, euler_rad=(math.nan, 0.0, 0.0))
    sp2, tel2, f = pos.answer(2, bad, REF)
    assert f == 1 and sp2 == sp0 and all(t.fault for t in tel2)
    cmd1, tel1, fa = att.answer(1, bad, sp0)
    assert fa == 1 and cmd1 == cmd0 and all(t.fault for t in tel1)
    bad_sp = AttitudeSetpoint(roll=math.inf, collective_rad=0.1)
    cmd2, _, fa = att.answer(2, STATE, bad_sp)
    assert fa == 2 and cmd2 == cmd0
    assert all(math.isfinite(v) for v in (cmd2.collective_rad, cmd2.lon_cyclic_rad,
                                          cmd2.lat_cyclic_rad, cmd2.tail_collective_rad))


def test_attitude_mode_passes_reference_and_holds_trim_collective():
    pos, att = load_loops('table5', 'feso_smc')
    ref = dict(REF, attitude_mode=True, attitude_rad=(0.087, 0.05, 0.1),
               attitude_rate_rad_s=(0.0, 0.1, 0.0), attitude_acc_rad_s2=(0.0, 0.0, 0.2))
    sp, tel, f = pos.answer(0, STATE, ref)
    assert (sp.roll, sp.pitch, sp.yaw, sp.pitch_rate, sp.yaw_acc) == (0.087, 0.05, 0.1, 0.1, 0.2)
    assert sp.collective_rad == pytest.approx(0.1186795) and tel == [] and f == 0
    cmd, atel, _ = att.answer(0, STATE, sp)
    assert cmd.collective_rad == sp.collective_rad
    assert [t.name for t in atel] == ['roll', 'pitch', 'yaw']
    # table5 has no position gains: a trajectory reference is an error
    with pytest.raises(ValueError, match='attitude_mode'):
        pos.answer(2, STATE, REF)


def test_config_type_mismatch_and_missing_trim():
    pos, att = load_loops('table6', 'smc')
    with pytest.raises(ValueError, match='controller_type'):
        AttitudeLoop(att.core.config, 'feso_smc')
    with pytest.raises(ValueError, match='collective_trim_rad'):
        PositionLoop(None, 'smc')


@pytest.mark.parametrize('ctype', ['smc', 'feso_smc'])
def test_skipped_states_integrate_every_skipped_period(ctype):
    """A loop that skips states (realtime, newest only) integrates over the periods it skipped:
    the position loop at 100 Hz going from state 0 to state 6 is three periods (3 x 0.01 s), the
    same as one core step of 0.03 s from the same start; a repeated period is not integrated."""
    pos_skip, _ = load_loops('table6', ctype, 200.0, 200.0, 100.0)
    moved = dict(STATE, position_ned_m=(0.5, 0.2, -10.3), velocity_ned_m_s=(0.3, 0.0, 0.1))
    pos_skip.answer(0, STATE, REF)
    sp_skip, tel_skip, _ = pos_skip.answer(6, moved, REF)
    pos_ref, _ = load_loops('table6', ctype, 200.0, 200.0, 100.0)
    pos_ref.answer(0, STATE, REF)
    assert pos_ref._period(6) == pytest.approx(0.03) and pos_ref._period(7) is None
    pos_ref2, _ = load_loops('table6', ctype, 200.0, 200.0, 100.0)
    pos_ref2.answer(0, STATE, REF)
    pos_ref2._step = 6
    pos_ref2._tick = 3
    pos_ref2._compute(moved, REF, 0.03)
    assert (sp_skip, [t.x1_hat for t in tel_skip]) == (pos_ref2._held[0], [t.x1_hat for t in pos_ref2._held[1]])
    # one period of a lockstep run is exactly dt_s (bit for bit: in-process runs unchanged)
    pos_lock, att_lock = load_loops('table6', ctype, 200.0, 200.0, 100.0)
    assert pos_lock._period(0) == pos_lock.dt_s and pos_lock._period(1) is None
    assert pos_lock._period(2) == pos_lock.dt_s
    assert [att_lock._period(k) for k in range(3)] == [att_lock.dt_s] * 3
    # the skipped integration differs from a single period (the observers keep the plant's time)
    pos_one, _ = load_loops('table6', ctype, 200.0, 200.0, 100.0)
    pos_one.answer(0, STATE, REF)
    sp_one, _, _ = pos_one.answer(2, moved, REF)
    assert sp_one != sp_skip
