"""Gain loading pinned (issue 14): defaults, which types switch the tuner on, every option key
reaching the config, and the loaders' exact messages (flat ROS-style parameters, no files)."""

import math

import pytest

from feso_smc_controller_pkg.core.gains import (BUILTIN_TYPES, AttitudeConfig, PositionConfig,
                                                config_from_params, flatten_params,
                                                gains_from_doc, loop_from_params)

INF = math.inf


def flat(loop, **extra):
    p = {f'{loop}.c': [1.0, 2.0, 3.0], f'{loop}.epsilon': [0.1, 0.2, 0.3],
         f'{loop}.k': [4.0, 5.0, 6.0], f'{loop}.b0': [7.0, 8.0, 9.0],
         f'{loop}.d_lower': [-1.0, -2.0, -3.0], f'{loop}.d_upper': [1.0, 2.0, 3.0],
         f'{loop}.beta1': [10.0, 11.0, 12.0], f'{loop}.beta2': [20.0, 21.0, 22.0],
         f'{loop}.beta3': [30.0, 31.0, 32.0], f'{loop}.zeta': [0.5, 0.5, 0.5],
         f'{loop}.fuzzy.e_scale': [0.25, 0.3, 0.35], f'{loop}.fuzzy.de_scale': [5.0, 6.0, 7.0],
         f'{loop}.fuzzy.delta_beta1_scale': [0.1, 0.2, 0.3],
         f'{loop}.fuzzy.delta_beta2_scale': [0.4, 0.5, 0.6],
         f'{loop}.fuzzy.delta_beta3_scale': [0.7, 0.8, 0.9],
         f'{loop}.boundary_layer': [0.5, 0.6, 0.7]}
    p.update(extra)
    return p


def test_defaults_and_every_field_per_channel():
    lg = loop_from_params(flat('attitude'), 'attitude', 'feso_smc', 'w')
    assert (lg.name, lg.controller_type) == ('attitude', 'feso_smc')
    for i, (ch, n) in enumerate(zip(lg.channels, ('roll', 'pitch', 'yaw'))):
        assert ch.name == f'attitude.{n}'
        assert (ch.c, ch.k, ch.b0) == (1.0 + i, 4.0 + i, 7.0 + i)
        assert ch.epsilon == [0.1, 0.2, 0.3][i]
        assert (ch.d_lower, ch.d_upper) == (-1.0 - i, 1.0 + i)
        assert (ch.beta1, ch.beta2, ch.beta3, ch.zeta) == (10.0 + i, 20.0 + i, 30.0 + i, 0.5)
        assert (ch.lambda1, ch.lambda2) == (0.5, 0.25)                      # Han's defaults
        assert (ch.u_min, ch.u_max, ch.u_rate_max) == (-INF, INF, INF)
        assert ch.boundary_layer == [0.5, 0.6, 0.7][i]
        f = ch.fuzzy
        assert (f.e_scale, f.de_scale) == ([0.25, 0.3, 0.35][i], [5.0, 6.0, 7.0][i])
        assert f.delta_scale == ([0.1, 0.2, 0.3][i], [0.4, 0.5, 0.6][i], [0.7, 0.8, 0.9][i])
        assert (f.beta_lo_ratio, f.beta_hi_ratio, f.error, f.name) == (0.7, 1.5, 'innovation',
                                                                      f'attitude.{n}')
    lg = loop_from_params(flat('velocity', **{'velocity.lambda1': [0.6, 0.7, 0.8],
                                              'velocity.lambda2': [0.3, 0.3, 0.3],
                                              'velocity.u_min': [-1.0, -2.0, -3.0],
                                              'velocity.u_max': [1.0, 2.0, 3.0],
                                              'velocity.u_rate_max': [9.0, 9.0, 9.0],
                                              'velocity.fuzzy.beta_lo_ratio': [0.8, 0.8, 0.8],
                                              'velocity.fuzzy.beta_hi_ratio': [1.2, 1.2, 1.2],
                                              'velocity.fuzzy.error': 'tracking'}),
                          'velocity', 'feso_smc')
    ch = lg.channels[2]
    assert ch.name == 'velocity.z'
    assert (ch.lambda1, ch.lambda2, ch.u_min, ch.u_max, ch.u_rate_max) == (0.8, 0.3, -3.0, 3.0, 9.0)
    assert (ch.fuzzy.beta_lo_ratio, ch.fuzzy.beta_hi_ratio, ch.fuzzy.error) == (0.8, 1.2, 'tracking')
    assert [c.name for c in loop_from_params(flat('position'), 'position', 'smc').channels] == \
        ['position.x', 'position.y', 'position.z']


@pytest.mark.parametrize("ctype", BUILTIN_TYPES)     # the compiled family (plugins: test_plugins)
def test_the_tuner_is_on_exactly_for_the_fuzzy_types(ctype):
    lg = loop_from_params(flat('attitude'), 'attitude', ctype)
    assert all(c.fuzzy.enabled == (ctype in ('feso_smc', 'feso_smc_gyro', 'feso_smc_ro'))
               for c in lg.channels)
    assert lg.controller_type == ctype


def test_without_fuzzy_keys_there_is_no_fuzzy_config():
    p = {k: v for k, v in flat('attitude').items() if '.fuzzy.' not in k}
    lg = loop_from_params(p, 'attitude', 'eso_smc')
    assert all(c.fuzzy is None for c in lg.channels)
    with pytest.raises(ValueError, match=r'^attitude\.roll: controller_type feso_smc needs fuzzy '
                                         r'scaling$'):
        loop_from_params(p, 'attitude', 'feso_smc')
    p2 = {k: v for k, v in p.items() if 'boundary_layer' not in k}
    assert all(c.boundary_layer == 0.0 for c in loop_from_params(p2, 'attitude', 'smc').channels)
    with pytest.raises(ValueError, match=r'^attitude\.roll\.boundary_layer: controller_type smc_bl'):
        loop_from_params(p2, 'attitude', 'smc_bl')


@pytest.mark.parametrize('change,msg', [
    ({'attitude.c': None}, r"^w: missing parameter 'attitude\.c'$"),
    ({'attitude.k': [1.0, 2.0]}, r"^w: parameter 'attitude\.k' must be a list of 3 numbers, "
                                 r"got \[1\.0, 2\.0\]$"),
    ({'attitude.b0': 5.0}, r"^w: parameter 'attitude\.b0' must be a list of 3 numbers, got 5\.0$"),
    ({'attitude.fuzzy.de_scale': None}, r"^w: missing parameter 'attitude\.fuzzy\.de_scale'$"),
    ({'attitude.fuzzy.delta_beta2_scale': None},
     r"^w: missing parameter 'attitude\.fuzzy\.delta_beta2_scale'$"),
])
def test_loop_from_params_messages(change, msg):
    p = flat('attitude')
    for k, v in change.items():
        if v is None:
            del p[k]
        else:
            p[k] = v
    with pytest.raises(ValueError, match=msg):
        loop_from_params(p, 'attitude', 'feso_smc', 'w')


def test_loop_from_params_refuses_an_unknown_type():
    with pytest.raises(ValueError, match=r"^w: controller_type must be one of \('smc', 'eso_smc', "
                                         r"'feso_smc', 'smc_bl', 'feso_smc_gyro', 'feso_smc_ro'\), got 'pid'$"):
        loop_from_params(flat('attitude'), 'attitude', 'pid', 'w')
    with pytest.raises(ValueError, match=r"^params: controller_type must be one of"):
        loop_from_params(flat('attitude'), 'attitude', 'x')


def att_params(**extra):
    p = flat('attitude', **{'attitude.output_to_blade_pitch': [0.1, 0.2, 0.3],
                            'attitude.trim_rad': [0.01, 0.02, 0.03]})
    p['controller_type'] = 'smc'
    p.update(extra)
    return p


def test_config_from_params_attitude_and_type_override():
    cfg = config_from_params(att_params(), 'attitude_controller')
    assert isinstance(cfg, AttitudeConfig) and cfg.attitude.controller_type == 'smc'
    assert (cfg.output_to_blade_pitch, cfg.trim_rad) == ((0.1, 0.2, 0.3), (0.01, 0.02, 0.03))
    cfg = config_from_params(att_params(), 'attitude_controller', 'feso_smc_gyro')
    assert cfg.attitude.controller_type == 'feso_smc_gyro'
    with pytest.raises(ValueError, match=r'^w: missing parameter controller_type$'):
        config_from_params({k: v for k, v in att_params().items() if k != 'controller_type'},
                           'attitude_controller', None, 'w')
    with pytest.raises(ValueError, match=r"^w: missing parameter 'attitude\.trim_rad'$"):
        config_from_params({k: v for k, v in att_params().items() if k != 'attitude.trim_rad'},
                           'attitude_controller', None, 'w')
    with pytest.raises(ValueError, match=r"^w: node_name must be attitude_controller or "
                                         r"position_controller, got 'x'$"):
        config_from_params(att_params(), 'x', None, 'w')


def pos_params(**extra):
    p = {**flat('position'), **flat('velocity'), 'controller_type': 'smc',
         'collective.trim_rad': 0.11, 'collective.output_to_blade_pitch': 0.5}
    p.update(extra)
    return p


def test_config_from_params_position_options():
    cfg = config_from_params(pos_params(), 'position_controller')
    assert isinstance(cfg, PositionConfig)
    assert (cfg.collective_trim_rad, cfg.collective_per_u) == (0.11, 0.5)
    assert (cfg.position_output, cfg.velocity_output) == ('velocity', 'tilt')
    assert (cfg.position_command_limit, cfg.velocity_command_limit) == ((8.0, 8.0, 3.0),
                                                                        (0.35, 0.35, 0.2))
    cfg = config_from_params(pos_params(**{'position.output': 'velocity_rate',
                                           'velocity.output': 'tilt_rate',
                                           'position.command_limit': [1.0, 2.0, 3.0],
                                           'velocity.command_limit': [0.1, 0.2, 0.3]}),
                             'position_controller')
    assert (cfg.position_output, cfg.velocity_output) == ('velocity_rate', 'tilt_rate')
    assert (cfg.position_command_limit, cfg.velocity_command_limit) == ((1.0, 2.0, 3.0),
                                                                        (0.1, 0.2, 0.3))
    d = {k: v for k, v in pos_params().items() if not k.startswith('collective')}
    cfg = config_from_params(d, 'position_controller')
    assert (cfg.collective_trim_rad, cfg.collective_per_u) == (0.0, 1.0)
    with pytest.raises(ValueError, match=r"^w: velocity\.output: must be one of \('tilt', "
                                         r"'tilt_rate'\), got 'x'$"):
        config_from_params(pos_params(**{'velocity.output': 'x'}), 'position_controller', None, 'w')
    with pytest.raises(ValueError, match=r"^w: parameter 'position\.command_limit' must be a list"):
        config_from_params(pos_params(**{'position.command_limit': [1.0]}), 'position_controller',
                           None, 'w')
    with pytest.raises(ValueError, match=r"^w: missing parameter 'velocity\.c'$"):
        config_from_params({k: v for k, v in pos_params().items() if k != 'velocity.c'},
                           'position_controller', None, 'w')
    # a message that already names the source is not prefixed twice
    with pytest.raises(ValueError, match=r"^w: missing parameter 'position\.k'$"):
        config_from_params({k: v for k, v in pos_params().items() if k != 'position.k'},
                           'position_controller', None, 'w')


@pytest.mark.parametrize('kw,msg', [
    (dict(collective_trim_rad=math.nan), r'^collective\.trim_rad: must be finite, got nan$'),
    (dict(collective_per_u=0.0), r'^collective\.output_to_blade_pitch: must be > 0, got 0\.0$'),
    (dict(position_output='v'), r"^position\.output: must be one of \('velocity', "
                                r"'velocity_rate'\), got 'v'$"),
    (dict(position_command_limit=(1.0, 2.0)), r'^position\.command_limit: expected 3 values, got '
                                              r'\(1\.0, 2\.0\)$'),
    (dict(velocity_command_limit=(1.0, 0.0, 1.0)), r'^velocity\.command_limit\[1\]: must be > 0, '
                                                   r'got 0\.0$'),
])
def test_position_config_messages(kw, msg):
    pl = loop_from_params(flat('position'), 'position', 'smc')
    vl = loop_from_params(flat('velocity'), 'velocity', 'smc')
    with pytest.raises(ValueError, match=msg):
        PositionConfig(pl, vl, **kw)


def test_gains_from_doc_messages_and_flatten():
    assert flatten_params({'a': {'b': 1, 'c': {'d': 2}}, 'e': 3}) == {'a.b': 1, 'a.c.d': 2, 'e': 3}
    assert flatten_params({'a': 1}, 'p.') == {'p.a': 1}
    with pytest.raises(ValueError, match=r"^f\.yaml: no top-level node 'attitude_controller'$"):
        gains_from_doc({}, 'f.yaml', 'attitude_controller')
    with pytest.raises(ValueError, match=r"^f\.yaml: no top-level node 'attitude_controller'$"):
        gains_from_doc(None, 'f.yaml', 'attitude_controller')
    with pytest.raises(ValueError, match=r'^f\.yaml: attitude_controller has no ros__parameters$'):
        gains_from_doc({'attitude_controller': {}}, 'f.yaml', 'attitude_controller')
    doc = {'attitude_controller': {'ros__parameters': {
        'controller_type': 'smc', 'attitude': {k.split('.', 1)[1]: v for k, v in att_params().items()
                                               if k.startswith('attitude.') and '.fuzzy.' not in k}}}}
    cfg = gains_from_doc(doc, 'f.yaml', 'attitude_controller')
    assert cfg.attitude.channels[1].c == 2.0
    with pytest.raises(ValueError, match=r"^f\.yaml \(attitude_controller\): missing parameter "
                                         r"'attitude\.k'$"):
        del doc['attitude_controller']['ros__parameters']['attitude']['k']
        gains_from_doc(doc, 'f.yaml', 'attitude_controller')
