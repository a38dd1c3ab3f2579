"""Cascade options (velocity.output, position.output, command limits) and the tuner error option."""
import math

import pytest

from feso_smc_controller_pkg.core.cascade import (G_M_S2, PositionVelocityController, Reference,
                                                  VehicleState)
from feso_smc_controller_pkg.core.gains import config_from_params, flatten_params
from feso_smc_controller_pkg.core.observer import FESO
from feso_smc_controller_pkg.loops import gain_file


def _params(table, ctype, node='position_controller'):
    import yaml
    with open(gain_file(table, ctype), encoding='utf-8') as fh:
        return flatten_params(yaml.safe_load(fh)[node]['ros__parameters'])


@pytest.mark.parametrize('key,bad', [('velocity.output', 'tilt_acc'), ('position.output', 'accel'),
                                     ('velocity.output', 1.0)])
def test_unknown_output_option_names_the_key(key, bad):
    p = _params('tuned6', 'feso_smc')
    p[key] = bad
    with pytest.raises(ValueError, match=key.replace('.', r'\.')) as ei:
        config_from_params(p, 'position_controller', where='tuned6')
    assert repr(bad) in str(ei.value)


def test_command_limit_validated():
    p = _params('tuned6', 'smc')
    p['velocity.command_limit'] = [0.35, -0.35, 0.2]
    with pytest.raises(ValueError, match=r'velocity\.command_limit\[1\]'):
        config_from_params(p, 'position_controller')
    p['velocity.command_limit'] = [0.35, 0.35]
    with pytest.raises(ValueError, match='velocity.command_limit'):
        config_from_params(p, 'position_controller')


def test_defaults_are_the_paper_reading():
    cfg = config_from_params(_params('table6', 'smc'), 'position_controller')
    assert cfg.position_output == 'velocity' and cfg.velocity_output == 'tilt'
    cfg = config_from_params(_params('tuned6', 'smc'), 'position_controller')
    assert cfg.position_output == 'velocity_rate' and cfg.velocity_output == 'tilt_rate'


def test_tilt_rate_integrates_and_clips():
    cfg = config_from_params(_params('tuned6', 'eso_smc'), 'position_controller')
    ctl = PositionVelocityController(cfg)
    dt = 0.01
    st = VehicleState((0.0, 0.0, -10.0), (0.0, 0.0, 0.0), (0.0, 0.0, 0.0), (0.0, 0.0, 0.0))
    # 5 m north of the vehicle: the commands ramp (integrate), they do not jump
    ref = Reference((5.0, 0.0, -10.0))
    r1 = ctl.step(st, ref, dt)
    u_vx = r1.velocity_telemetry[0].u
    b0 = cfg.velocity.channels[0].b0
    # first step: tilt = (b0/g)·u·dt (bounded by the tilt-rate limit in u)
    assert r1.tilt_command_ned[0] == pytest.approx(b0 / G_M_S2 * u_vx * dt, rel=1e-12)
    assert abs(r1.tilt_command_ned[0]) <= b0 / G_M_S2 * cfg.velocity.channels[0].u_max * dt + 1e-15
    # v_cmd integrates too: v̇_cmd = b0_pos·u
    u_x = r1.position_telemetry[0].u
    assert r1.velocity_command[0] == pytest.approx(cfg.position.channels[0].b0 * u_x * dt)
    for _ in range(400):
        r = ctl.step(st, ref, dt)
    # held state, growing error: the tilt saturates at the command limit, never beyond
    lim = cfg.velocity_command_limit[0]
    assert abs(r.tilt_command_ned[0]) == pytest.approx(lim)
    assert abs(r.velocity_command[0]) <= cfg.position_command_limit[0] + 1e-12
    # north accel needs nose down: pitch = -tilt_north
    assert r.setpoint.pitch == pytest.approx(-r.tilt_command_ned[0])
    # once clipped, the observer is told the applied (zero) rate, not the computed u
    assert ctl.velocity[0].u == pytest.approx(0.0, abs=1e-9)


def test_tuner_error_option():
    p = _params('tuned6', 'feso_smc', 'attitude_controller')
    p['attitude.fuzzy.error'] = 'sign_flip'
    with pytest.raises(ValueError, match=r'attitude\.fuzzy\.error'):
        config_from_params(p, 'attitude_controller')
    f = FESO(1.0, 60.0, 120.0, 253.0, 0.01, 0.01, 1.0, (0.6, 1.2, 2.53), error='tracking')
    with pytest.raises(ValueError, match='x_g'):
        f.update(0.0, 0.0, 0.005)
    a = FESO(1.0, 60.0, 120.0, 253.0, 0.01, 0.01, 1.0, (0.6, 1.2, 2.53), error='innovation')
    b = FESO(1.0, 60.0, 120.0, 253.0, 0.01, 0.01, 1.0, (0.6, 1.2, 2.53),
             error='negative_innovation')
    for k in range(50):
        y = 0.01 * math.sin(0.3 * k)
        a.update(y, 0.5, 0.005)
        b.update(y, 0.5, 0.005)
    assert a.beta != b.beta   # the tables are not odd-symmetric: the sign of e matters
