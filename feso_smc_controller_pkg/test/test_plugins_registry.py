"""The controller registry (issue 25): built-ins and pid, entry points found, duplicate names
refused, types that break the contract refused naming the type and the reason, unknown names
refused listing the registered ones; a plugin's gain file validated by its own declaration.

Entry points are real ones: a distribution's ``*.dist-info`` (METADATA, entry_points.txt) in a
temporary directory put on sys.path, read by importlib.metadata as for any installed package."""

import math
import sys
import textwrap

import pytest

from feso_smc_controller_pkg.core.gains import CONTROLLER_TYPES, config_from_params
from feso_smc_controller_pkg.loops import gain_file, load_loops
from feso_smc_controller_pkg.plugins import (ENTRY_POINT_GROUP, ContractError, Gain, registry)
from feso_smc_controller_pkg.plugins.contract import DEFAULT_LIMITS

PLUGIN_SRC = '''
import math
from feso_smc_controller_pkg.plugins import AttitudeOutput, Gain
from feso_smc_controller_pkg.core.cascade import AttitudeSetpoint

class _Law:
    def __init__(self, gains, limits):
        self.gains = gains
        self.steps = 0
    def reset(self):
        self.steps = 0
    def step(self, a, est, dt, limits):
        self.steps += 1
        return AttitudeOutput(0.0, 0.0, 0.0), []

class Good:
    name = 'zz_good'
    description = 'a registry test type'
    gains = {'attitude': (Gain('k', 3, (1.0, 1.0, 1.0), (0.0, 10.0), (0.25, 4.0)),),
             'collective': (Gain('trim_rad', 1, (0.1,), (-1.0, 1.0)),)}
    default_gains = None
    gain_dirs = ()
    def attitude_law(self, gains, limits):
        return _Law(gains, limits)
    def position_law(self, gains, limits):
        return _Law(gains, limits)

GOOD = Good()

class _Dup(Good):
    pass
DUP = _Dup()            # the same name again, from another entry point

class _BadBounds(Good):
    name = 'zz_bad_bounds'
    gains = {'attitude': (Gain('k', 3, (5.0, 5.0, 5.0), (0.0, 1.0)),),
             'collective': (Gain('trim_rad', 1, (0.1,), (-1.0, 1.0)),)}
BAD_BOUNDS = _BadBounds()

class _NoLaw:
    name = 'zz_no_law'
    description = 'no position_law'
    gains = Good.gains
    def attitude_law(self, gains, limits):
        return _Law(gains, limits)
NO_LAW = _NoLaw()

class _NoStep(Good):
    name = 'zz_no_step'
    def position_law(self, gains, limits):
        return object()
NO_STEP = _NoStep()

def _raise():
    raise RuntimeError('import-time failure of a plugin')
BROKEN = None
'''


@pytest.fixture
def plugin_site(tmp_path, monkeypatch):
    """A site directory with a module and a distribution whose entry points name its objects."""
    (tmp_path / 'zz_registry_plugins.py').write_text(PLUGIN_SRC)
    dist = tmp_path / 'zz_registry_plugins-0.1.dist-info'
    dist.mkdir()
    (dist / 'METADATA').write_text('Metadata-Version: 2.1\nName: zz-registry-plugins\n'
                                   'Version: 0.1\n')
    (dist / 'entry_points.txt').write_text(textwrap.dedent(f'''\
        [{ENTRY_POINT_GROUP}]
        zz_good = zz_registry_plugins:GOOD
        zz_good_again = zz_registry_plugins:DUP
        zz_bad_bounds = zz_registry_plugins:BAD_BOUNDS
        zz_no_law = zz_registry_plugins:NO_LAW
        zz_no_step = zz_registry_plugins:NO_STEP
        zz_missing = zz_registry_plugins:NOT_THERE
        pid = zz_registry_plugins:GOOD
        '''))
    monkeypatch.syspath_prepend(str(tmp_path))
    registry.reload()
    yield tmp_path
    monkeypatch.undo()
    sys.modules.pop('zz_registry_plugins', None)
    registry.reload()


def test_builtins_and_pid_are_registered_and_controller_types_is_the_registry_view():
    assert registry.names()[:6] == registry.BUILTIN_TYPES
    assert 'pid' in registry.names() and 'pid' in CONTROLLER_TYPES
    assert tuple(CONTROLLER_TYPES) == registry.names()
    assert registry.get('smc') is None and registry.get('pid').name == 'pid'


def test_entry_points_are_found_and_bad_ones_refused_with_the_type_and_the_reason(plugin_site):
    names = registry.names()
    assert 'zz_good' in names and 'zz_good' in CONTROLLER_TYPES
    refused = registry.refused()
    # a second type of a taken name (by another entry point, or pid's)
    assert "'zz_good'" in refused['zz_good_again'] and 'differs from the entry point' in \
        refused['zz_good_again']
    assert refused['pid (zz_registry_plugins:GOOD)'] == (
        "controller type 'zz_good' from entry point pid = zz_registry_plugins:GOOD (group "
        "heli_testbed.controllers): its name differs from the entry point's 'pid'")
    assert registry.get('pid').name == 'pid' and registry.get('pid').description.startswith(
        'autopilot-style')
    assert refused['zz_bad_bounds'] == (
        "controller type 'zz_bad_bounds': gains.attitude.k: default (5.0, 5.0, 5.0) is not 3 "
        'finite value(s) within bounds (0.0, 1.0)')
    assert refused['zz_no_law'] == ("controller type 'zz_no_law': has no callable "
                                    'position_law(gains, limits)')
    assert refused['zz_no_step'] == ("controller type 'zz_no_step': the object position_law() "
                                     'returns has no callable step()')
    assert 'zz_missing' in refused['zz_missing'] and 'NOT_THERE' in refused['zz_missing']
    for bad in ('zz_bad_bounds', 'zz_no_law', 'zz_no_step', 'zz_good_again'):
        assert bad not in names
    with pytest.raises(ValueError, match=r"^controller_type: 'zz_no_law' was refused: "
                                         r"controller type 'zz_no_law': has no callable"):
        registry.require('zz_no_law')


def test_register_refuses_taken_names_and_builtin_names(plugin_site):
    good = registry.get('zz_good')
    with pytest.raises(ContractError, match=r"^controller type 'zz_good' from test: the name is "
                                            r'taken \(registered from entry point zz_good'):
        registry.register(good, 'test')

    class Smc(type(good)):
        name = 'smc'
    with pytest.raises(ContractError, match=r"'smc' from test: the name is a built-in type's"):
        registry.register(Smc(), 'test')


def test_unknown_names_are_refused_listing_the_registered_ones():
    with pytest.raises(ValueError) as exc:
        registry.require('lqr')
    msg = str(exc.value)
    assert msg.startswith("controller_type: unknown controller type 'lqr' (registered: smc, "
                          'eso_smc, feso_smc, smc_bl, feso_smc_gyro, feso_smc_ro, pid')
    assert ENTRY_POINT_GROUP in msg
    with pytest.raises(ValueError, match="unknown controller type 'lqr'"):
        gain_file('table6', 'lqr')


@pytest.mark.parametrize('gain, reason', [
    (Gain('K', 3), "gain name 'K' is not a lower-case identifier"),
    (Gain('k', 2), 'gains.attitude.k: size must be 1 or 3, got 2'),
    (Gain('k', 3, None, (1.0, 0.0)), 'bounds must be (low, high) with low <= high'),
    (Gain('k', 3, None, (0.0, 1.0), (2.0, 4.0)), 'tune must be multipliers with 0 < low <= 1 <= high'),
    (Gain('k', 3, (math.nan,) * 3), 'is not 3 finite value(s)'),
])
def test_a_bad_declaration_is_refused_naming_the_gain(gain, reason):
    class T:
        name = 'zz_decl'
        description = ''
        gains = {'attitude': (gain,), 'collective': (Gain('trim_rad', 1, (0.1,)),)}

        def attitude_law(self, g, lim):
            return None

        def position_law(self, g, lim):
            return None
    with pytest.raises(ContractError) as exc:
        registry.register(T(), 'test')
    assert str(exc.value).startswith("controller type 'zz_decl'") and reason in str(exc.value)
    assert 'zz_decl' not in registry.names()


def test_a_type_without_the_hover_collective_is_refused():
    class T:
        name = 'zz_nocol'
        description = ''
        gains = {'attitude': (Gain('k', 3, (1.0,) * 3),)}

        def attitude_law(self, g, lim):
            return None

        def position_law(self, g, lim):
            return None
    with pytest.raises(ContractError, match=r"'zz_nocol': gains must declare an attitude loop and "
                                            r'collective.trim_rad'):
        registry.register(T(), 'test')


def _pid_params(**over):
    import yaml
    from feso_smc_controller_pkg.core.gains import flatten_params
    doc = yaml.safe_load(open(gain_file('hand', 'pid')))
    p = flatten_params(doc['attitude_controller']['ros__parameters'])
    p.update(over)
    return p


def test_a_plugin_gain_file_is_validated_by_the_types_declaration():
    cfg = config_from_params(_pid_params(), 'attitude_controller', 'pid', 'f.yaml')
    assert cfg.controller_type == 'pid' and cfg.gains['attitude']['angle_p'] == (5.0, 5.0, 5.0)
    assert cfg.limits == DEFAULT_LIMITS
    # a default fills what the file leaves out
    p = _pid_params()
    del p['attitude.rate_max']
    assert config_from_params(p, 'attitude_controller', 'pid', 'f').gains['attitude'][
        'rate_max'] == (2.0, 2.0, 2.0)
    cases = [
        ({'attitude.rate_p': [0.1, -0.1, 0.1]}, "f.yaml: attitude.rate_p: -0.1 is outside the "
                                                "bounds [0.0, inf] controller type 'pid' declares"),
        ({'attitude.rate_pp': [1.0] * 3}, "f.yaml: attitude.rate_pp: controller type 'pid' declares "
                                          "no gain 'rate_pp' in attitude (declared: angle_p, "),
        ({'attitude.c': [1.0] * 3}, "declares no gain 'c' in attitude"),
        ({'position.pos_p': [1.0] * 3}, "f.yaml: position.pos_p: not a gain of controller type "
                                        "'pid' (its loops in attitude_controller: attitude;"),
        ({'attitude.rate_p': [0.1, 0.1]}, 'f.yaml: attitude.rate_p: expected 3 value(s)'),
        ({'attitude.rate_p': [0.1, math.inf, 0.1]}, 'expected finite numbers'),
        ({'limits.tilt': 0.3}, 'f.yaml: limits.tilt: unknown limit'),
        ({'limits.tail_rad': [0.3, -0.3]}, 'expected [low, high] with low < high'),
    ]
    for over, msg in cases:
        with pytest.raises(ValueError) as exc:
            config_from_params(_pid_params(**over), 'attitude_controller', 'pid', 'f.yaml')
        assert str(exc.value).startswith(msg) or msg in str(exc.value), (over, str(exc.value))
    p = _pid_params()
    del p['attitude.angle_p']
    with pytest.raises(ValueError, match=r"^f: missing gain attitude.angle_p \(controller type "
                                         r"'pid' declares it without a default\)$"):
        config_from_params(p, 'attitude_controller', 'pid', 'f')
    lim = config_from_params(_pid_params(**{'limits.tilt_rad': 0.2}), 'attitude_controller',
                             'pid', 'f').limits
    assert lim.tilt_rad == 0.2 and lim.collective_rad == DEFAULT_LIMITS.collective_rad


def test_a_plugin_type_builds_plugin_loops_and_a_set_without_its_file_takes_its_default():
    pos, att = load_loops('table6', 'pid')
    assert type(pos).__name__ == 'PluginPositionLoop' and type(att).__name__ == 'PluginAttitudeLoop'
    assert gain_file('table6', 'pid') == gain_file('hand', 'pid') == registry.get('pid').default_gains
