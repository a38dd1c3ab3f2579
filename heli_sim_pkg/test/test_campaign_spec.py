"""The campaign spec (heli_sim_pkg/campaign/spec.py): validation, expansion and draws, fast (no
run flies). The mutation target `spec` (scripts/mutation.sh) runs this file alone: every refusal
is checked by its whole message (`<file>: <field>: <reason>`), every draw against numpy's
generators seeded as docs/campaigns.md says (written here again), every run's fields and hash
against their definition.
"""

import copy
import hashlib
import json
import math
import zlib
from pathlib import Path

import numpy as np
import pytest
import yaml

from heli_sim_pkg.campaign import spec as S
from heli_sim_pkg.campaign.spec import (Randomization, SpecError, apply_target, list_specs,
                                        load_spec, profile_label, resolve_target, spec_from_dict,
                                        truncate_scenario)

inf, nan = math.inf, math.nan
BASE = {'name': 'unit', 'description': 'unit test spec', 'controllers': ['smc'],
        'scenarios': ['short_gust_test']}


def _spec(change=None, source='bad.yaml', base_dir=None):
    d = dict(BASE)
    d.update(change or {})
    return spec_from_dict({k: v for k, v in d.items() if v is not None}, source, base_dir=base_dir)


def _stream(seed, *keys):
    """docs/campaigns.md: a draw is a pure function of (seed, label, replicate, name)."""
    ints = [seed] + [k if isinstance(k, int) else zlib.crc32(str(k).encode()) for k in keys]
    return np.random.default_rng(np.random.SeedSequence(ints))


def _scenario(name='short_gust_test'):
    from heli_sim_pkg.world.scenario import load_scenario
    d = load_scenario(name).to_dict()
    d.pop('source_path')
    return d


BAD = [
    ({'name': None},
     'name: required field is missing'),
    ({'description': None},
     'description: required field is missing'),
    ({'controllers': None},
     'controllers: required field is missing'),
    ({'scenarios': None},
     'scenarios: required field is missing'),
    ({'name': 'Unit'},
     "name: expected a lower-case identifier, got 'Unit'"),
    ({'name': 5},
     'name: expected a lower-case identifier, got 5'),
    ({'description': '  '},
     "description: expected a non-empty one-line string, got '  '"),
    ({'description': 'two\nlines'},
     "description: expected a non-empty one-line string, got 'two\\nlines'"),
    ({'description': 3},
     'description: expected a non-empty one-line string, got 3'),
    ({'seed': -1},
     'seed: expected an integer >= 0, got -1'),
    ({'seed': True},
     'seed: expected an integer >= 0, got True'),
    ({'seed': 1.5},
     'seed: expected an integer >= 0, got 1.5'),
    ({'replicates': 0},
     'replicates: expected an integer >= 1, got 0'),
    ({'replicates': False},
     'replicates: expected an integer >= 1, got False'),
    ({'replicates': 2.0},
     'replicates: expected an integer >= 1, got 2.0'),
    ({'worst_runs': -1},
     'worst_runs: expected an integer >= 0, got -1'),
    ({'worst_runs': True},
     'worst_runs: expected an integer >= 0, got True'),
    ({'worst_runs': 'a'},
     "worst_runs: expected an integer >= 0, got 'a'"),
    ({'duration_s': 0},
     'duration_s: expected a duration > 0 (s), got 0'),
    ({'duration_s': -1.0},
     'duration_s: expected a duration > 0 (s), got -1.0'),
    ({'duration_s': 'x'},
     "duration_s: expected a duration > 0 (s), got 'x'"),
    ({'duration_s': inf},
     'duration_s: expected a duration > 0 (s), got inf'),
    ({'controllers': []},
     'controllers: expected a non-empty list of controller types, got []'),
    ({'controllers': 'smc'},
     "controllers: expected a non-empty list of controller types, got 'smc'"),
    ({'controllers': ['smc', 'smc']},
     "controllers[1]: controller 'smc' given twice"),
    ({'reference_controller': 'feso_smc'},
     "reference_controller: 'feso_smc' is not one of the campaign's controllers (smc)"),
    ({'gains': []},
     'gains: expected a non-empty list of gain sets, got []'),
    ({'gains': 'scenario'},
     "gains: expected a non-empty list of gain sets, got 'scenario'"),
    ({'gains': ['scenario', 'scenario']},
     "gains[1]: gain set 'scenario' given twice"),
    ({'gains': [5]},
     'gains[0]: expected a gain-set name, a file or a mapping, got 5'),
    ({'gains': [{'name': 'G', 'file': 'x.yaml'}]},
     "gains[0].name: expected a lower-case identifier, got 'G'"),
    ({'gains': [{'name': 'g'}]},
     'gains[0]: give exactly one of file (a template with {controller} and {profile}) and files '
     '(controller -> file)'),
    ({'gains': [{'name': 'g', 'file': 'a', 'files': {'smc': 'b'}}]},
     'gains[0]: give exactly one of file (a template with {controller} and {profile}) and files '
     '(controller -> file)'),
    ({'gains': [{'name': 'g', 'file': 5}]},
     'gains[0].file: expected a path template, got 5'),
    ({'gains': [{'name': 'g', 'files': {}}]},
     'gains[0].files: expected a mapping controller -> file, got {}'),
    ({'gains': [{'name': 'g', 'files': {'smc': ''}}]},
     "gains[0].files.smc: expected a path template, got ''"),
    ({'gains': [{'name': 'g', 'files': {'feso_smc': '/tmp/x.yaml'}}]},
     "gains[0].files: no gain file for controller 'smc'"),
    ({'gains': [{'name': 'g', 'fil': 'x'}]},
     "gains[0].fil: unknown field (allowed: name, file, files); did you mean 'file'?"),
    ({'profiles': []},
     'profiles: expected a non-empty list of profile names, got []'),
    ({'profiles': 'ideal'},
     "profiles: expected a non-empty list of profile names, got 'ideal'"),
    ({'profiles': ['']},
     "profiles[0]: expected a profile name or path, got ''"),
    ({'profiles': ['ideal', 'ideal']},
     "profiles[1]: profile 'ideal' given twice"),
    ({'randomize': {'a': 1}},
     "randomize: expected a list of randomised parameters, got {'a': 1}"),
    ({'scenarios': []},
     'scenarios: expected a non-empty list of scenarios, got []'),
    ({'scenarios': 'short_gust_test'},
     "scenarios: expected a non-empty list of scenarios, got 'short_gust_test'"),
    ({'scenarios': [{'family': 'x'}]},
     'scenarios[0].scenario: required field is missing'),
    ({'scenarios': [{'scenario': 'short_gust_test', 'famly': 'x'}]},
     'scenarios[0].famly: unknown field (allowed: scenario, family, duration_s, randomize, '
     "label, window); did you mean 'family'?"),
    ({'scenarios': [5]},
     'scenarios[0]: expected a mapping, got 5'),
    ({'scenarios': [{'scenario': 'short_gust_test', 'label': 'Bad'}]},
     "scenarios[0].label: expected a lower-case identifier, got 'Bad'"),
    ({'scenarios': ['short_gust_test', 'short_gust_test']},
     "scenarios[1].label: scenario label 'short_gust_test' used twice (give each entry its own "
     'label)'),
    ({'scenarios': [{'scenario': 'short_gust_test', 'family': 'Bad'}]},
     "scenarios[0].family: expected a lower-case identifier, got 'Bad'"),
    ({'scenarios': [{'scenario': 'short_gust_test', 'duration_s': 0}]},
     'scenarios[0].duration_s: expected a duration > 0 (s), got 0'),
    ({'window': 'payload'},
     "window: scenario short_gust_test has no window 'payload' (within the run: disturbance, "
     'evaluation)'),
    ({'scenarios': [{'scenario': 'short_gust_test', 'randomize': {'x': 1}}]},
     "scenarios[0].randomize: expected a list, got {'x': 1}"),
    ({'scenarios': [{'scenario': 'short_gust_test',
                     'randomize': [{'name': 'm',
                                    'target': 'disturbances[0].moment_nm',
                                    'distribution': 'uniform',
                                    'low': 1.0,
                                    'high': 2.0}]}],
      'randomize': [{'name': 'm',
                     'target': 'disturbances[0].moment_nm',
                     'distribution': 'uniform',
                     'low': 1.0,
                     'high': 2.0}]},
     "scenarios[0].randomize: parameter name 'm' used twice for this scenario"),
    ({'randomize': [{'target': 'disturbances[0].moment_nm',
                     'distribution': 'uniform',
                     'low': 1.0,
                     'high': 2.0}]},
     'randomize[0].name: required field is missing'),
    ({'randomize': [{'name': 'm', 'distribution': 'uniform', 'low': 1.0, 'high': 2.0}]},
     'randomize[0].target: required field is missing'),
    ({'randomize': [{'name': 'm', 'target': 'disturbances[0].moment_nm', 'low': 1.0, 'high': 2.0}]},
     'randomize[0].distribution: required field is missing'),
    ({'randomize': [{'name': 'M',
                     'target': 'disturbances[0].moment_nm',
                     'distribution': 'uniform',
                     'low': 1.0,
                     'high': 2.0}]},
     "randomize[0].name: expected a lower-case identifier, got 'M'"),
    ({'randomize': [{'name': 3,
                     'target': 'disturbances[0].moment_nm',
                     'distribution': 'uniform',
                     'low': 1.0,
                     'high': 2.0}]},
     'randomize[0].name: expected a lower-case identifier, got 3'),
    ({'randomize': [{'name': 'm', 'target': 5, 'distribution': 'uniform', 'low': 1.0, 'high': 2.0}]},
     'randomize[0].target: expected a field path such as disturbances[0].moment_nm (or a list of'
     ' them: one draw set into every field), got 5'),
    ({'randomize': [{'name': 'm',
                     'target': 'disturbances..x',
                     'distribution': 'uniform',
                     'low': 1.0,
                     'high': 2.0}]},
     "randomize[0].target: cannot parse field path 'disturbances..x' (e.g. "
     'disturbances[0].moment_nm, disturbances[type=dryden].intensity_m_s, '
     'plant.flapping_time_constant_s)'),
    ({'randomize': [{'name': 'm',
                     'target': 'disturbances[x]',
                     'distribution': 'uniform',
                     'low': 1.0,
                     'high': 2.0}]},
     "randomize[0].target: bad path element '[x]' in 'disturbances[x]' (use names, [i] or "
     '[type=<event type>])'),
    ({'randomize': [{'name': 'm',
                     'target': 'disturbances[9].moment_nm',
                     'distribution': 'uniform',
                     'low': 1.0,
                     'high': 2.0}]},
     'randomize[0].target: disturbances[9].moment_nm: [9]: index out of range (the list has 1 '
     'items) (scenario short_gust_test)'),
    ({'randomize': [{'name': 'm',
                     'target': 'duration_s.x',
                     'distribution': 'uniform',
                     'low': 1.0,
                     'high': 2.0}]},
     "randomize[0].target: duration_s.x: no field 'x' here (fields: float) (scenario "
     'short_gust_test)'),
    ({'randomize': [{'name': 'm',
                     'target': 'disturbances.x',
                     'distribution': 'uniform',
                     'low': 1.0,
                     'high': 2.0}]},
     "randomize[0].target: disturbances.x: no field 'x' here (fields: list) (scenario "
     'short_gust_test)'),
    ({'randomize': [{'name': 'm',
                     'target': 'disturbances[0][1]',
                     'distribution': 'uniform',
                     'low': 1.0,
                     'high': 2.0}]},
     'randomize[0].target: disturbances[0][1]: [1]: index out of range (the list has 0 items) '
     '(scenario short_gust_test)'),
    ({'randomize': [{'name': 'm',
                     'target': 'disturbances[0].moment_nm',
                     'distribution': 'unifrom',
                     'low': 1.0,
                     'high': 2.0}]},
     'randomize[0].distribution: expected one of uniform, loguniform, normal, integer, choice, '
     "got 'unifrom'; did you mean 'uniform'?"),
    ({'randomize': [{'name': 'm',
                     'target': 'disturbances[0].moment_nm',
                     'distribution': 'uniform',
                     'low': 1.0,
                     'high': 2.0,
                     'op': 'mul'}]},
     "randomize[0].op: expected one of set, scale, add, got 'mul'"),
    ({'randomize': [{'name': 'm',
                     'target': 'disturbances[0].moment_nm',
                     'distribution': 'uniform',
                     'high': 2.0}]},
     'randomize[0].low: required by distribution uniform'),
    ({'randomize': [{'name': 'm',
                     'target': 'disturbances[0].moment_nm',
                     'distribution': 'uniform',
                     'low': 1.0,
                     'high': 'a'}]},
     "randomize[0].high: expected a finite number or a list of finite numbers, got 'a'"),
    ({'randomize': [{'name': 'm',
                     'target': 'disturbances[0].moment_nm',
                     'distribution': 'uniform',
                     'low': [1.0, 2.0],
                     'high': [2.0]}]},
     'randomize[0].high: low and high must have the same shape, got [1.0, 2.0] and [2.0]'),
    ({'randomize': [{'name': 'm',
                     'target': 'disturbances[0].moment_nm',
                     'distribution': 'uniform',
                     'low': [1.0, 2.0],
                     'high': 3.0}]},
     'randomize[0].high: low and high must have the same shape, got [1.0, 2.0] and 3.0'),
    ({'randomize': [{'name': 'm',
                     'target': 'disturbances[0].moment_nm',
                     'distribution': 'uniform',
                     'low': [],
                     'high': []}]},
     'randomize[0].low: expected a finite number or a list of finite numbers, got []'),
    ({'randomize': [{'name': 'm',
                     'target': 'disturbances[0].moment_nm',
                     'distribution': 'uniform',
                     'low': [1.0, nan],
                     'high': [2.0, 3.0]}]},
     'randomize[0].low: expected a finite number or a list of finite numbers, got [1.0, nan]'),
    ({'randomize': [{'name': 'm',
                     'target': 'disturbances[0].moment_nm',
                     'distribution': 'uniform',
                     'low': True,
                     'high': 2.0}]},
     'randomize[0].low: expected a finite number or a list of finite numbers, got True'),
    ({'randomize': [{'name': 'm',
                     'target': 'disturbances[0].moment_nm',
                     'distribution': 'loguniform',
                     'low': 0.0,
                     'high': 2.0}]},
     'randomize[0].low: loguniform needs low > 0, got 0.0'),
    ({'randomize': [{'name': 'm',
                     'target': 'disturbances[0].moment_nm',
                     'distribution': 'loguniform',
                     'low': -1.0,
                     'high': 2.0}]},
     'randomize[0].low: loguniform needs low > 0, got -1.0'),
    ({'randomize': [{'name': 'm',
                     'target': 'disturbances[0].moment_nm',
                     'distribution': 'integer',
                     'low': 1.0,
                     'high': 2}]},
     'randomize[0].low: expected an integer, got 1.0'),
    ({'randomize': [{'name': 'm',
                     'target': 'disturbances[0].moment_nm',
                     'distribution': 'integer',
                     'low': 1,
                     'high': True}]},
     'randomize[0].high: expected an integer, got True'),
    ({'randomize': [{'name': 'm',
                     'target': 'disturbances[0].moment_nm',
                     'distribution': 'integer',
                     'low': 3,
                     'high': 2}]},
     'randomize[0].high: empty range: high 2 < low 3'),
    ({'randomize': [{'name': 'm',
                     'target': 'disturbances[0].moment_nm',
                     'distribution': 'normal',
                     'mean': 1.0,
                     'sigma': 0.0}]},
     'randomize[0].sigma: must be > 0, got 0.0'),
    ({'randomize': [{'name': 'm',
                     'target': 'disturbances[0].moment_nm',
                     'distribution': 'normal',
                     'mean': 1.0}]},
     'randomize[0].sigma: required by distribution normal'),
    ({'randomize': [{'name': 'm',
                     'target': 'disturbances[0].moment_nm',
                     'distribution': 'normal',
                     'low': 2.0,
                     'high': 1.0,
                     'mean': 1.0,
                     'sigma': 1.0}]},
     'randomize[0].high: empty range: high 1.0 must be > low 2.0'),
    ({'randomize': [{'name': 'm',
                     'target': 'disturbances[0].moment_nm',
                     'distribution': 'normal',
                     'mean': 'a',
                     'sigma': 1.0}]},
     "randomize[0].mean: expected a finite number or a list of finite numbers, got 'a'"),
    ({'randomize': [{'name': 'm',
                     'target': 'disturbances[0].moment_nm',
                     'distribution': 'normal',
                     'mean': 1.0,
                     'sigma': 1.0,
                     'values': [1]}]},
     'randomize[0].values: not a parameter of distribution normal (it takes high, low, mean, '
     'sigma)'),
    ({'randomize': [{'name': 'm',
                     'target': 'disturbances[0].moment_nm',
                     'distribution': 'choice',
                     'values': 'ab'}]},
     "randomize[0].values: expected a non-empty list of values, got 'ab'"),
    ({'randomize': [{'name': 'm',
                     'target': 'disturbances[0].moment_nm',
                     'distribution': 'choice',
                     'values': [1.0, 2.0],
                     'weights': [1.0]}]},
     'randomize[0].weights: expected 2 numbers >= 0 with a positive sum, got [1.0]'),
    ({'randomize': [{'name': 'm',
                     'target': 'disturbances[0].moment_nm',
                     'distribution': 'choice',
                     'values': [1.0, 2.0],
                     'weights': [0.0, 0.0]}]},
     'randomize[0].weights: expected 2 numbers >= 0 with a positive sum, got [0.0, 0.0]'),
    ({'randomize': [{'name': 'm',
                     'target': 'disturbances[0].moment_nm',
                     'distribution': 'choice',
                     'values': [1.0, 2.0],
                     'weights': [-1.0, 2.0]}]},
     'randomize[0].weights: expected 2 numbers >= 0 with a positive sum, got [-1.0, 2.0]'),
    ({'randomize': [{'name': 'm',
                     'target': 'disturbances[0].moment_nm',
                     'distribution': 'choice',
                     'values': [1.0, 2.0],
                     'weights': 'a'}]},
     "randomize[0].weights: expected 2 numbers >= 0 with a positive sum, got 'a'"),
    ({'randomize': [{'name': 'm',
                     'target': 'disturbances[0].moment_nm',
                     'distribution': 'choice',
                     'values': [1.0, 2.0],
                     'op': 'scale'}]},
     'randomize[0].op: a choice can only be set'),
    ({'randomize': [{'name': 'm',
                     'target': 'trajectory.type',
                     'distribution': 'uniform',
                     'low': 1.0,
                     'high': 2.0,
                     'op': 'scale'}]},
     "randomize[0]: trajectory.type: cannot scale a field holding 'attitude_step' (scenario "
     'short_gust_test)'),
    ({'randomize': [{'name': 'm',
                     'target': 'disturbances[0].axes',
                     'distribution': 'uniform',
                     'low': 1.0,
                     'high': 2.0,
                     'op': 'add'}]},
     "randomize[0]: disturbances[0].axes: cannot add a field holding ['x', 'y', 'z'] (scenario "
     'short_gust_test)'),
    ({'randomize': [{'name': 'm',
                     'target': 'disturbances[type=pulse].moment_nm',
                     'distribution': 'uniform',
                     'low': [1.0, 2.0],
                     'high': [2.0, 3.0],
                     'op': 'scale'}]},
     'randomize[0]: disturbances[type=pulse].moment_nm: a list draw cannot act on a scalar field'
     ' (scenario short_gust_test)'),
    ({'randomize': [{'name': 'm', 'target': 'disturbances[0]', 'distribution': 'choice', 'values': [1]}]},
     'scenarios (short_gust_test, replicate 0): the drawn scenario is invalid: '
     "disturbances[0].type: an event must be a mapping, got 1 (drawn {'param_m': '1'})"),
    ({'randomize': [{'name': 'm',
                     'target': 'disturbances[0].moment_nm',
                     'distribution': 'uniform',
                     'low': 1.0,
                     'high': 2.0,
                     'bogus': 1}]},
     'randomize[0].bogus: unknown field (allowed: name, target, distribution, low, high, mean, '
     'sigma, values, weights, op)'),
    ({'randomize': [{'name': 'm',
                     'target': 'disturbances[0].moment_nm',
                     'distribution': 'uniform',
                     'low': 1.0,
                     'high': 2.0},
                    {'name': 'm',
                     'target': 'disturbances[0].moment_nm',
                     'distribution': 'uniform',
                     'low': 1.0,
                     'high': 2.0}]},
     "scenarios[0].randomize: parameter name 'm' used twice for this scenario"),
]


@pytest.mark.parametrize('change, message', BAD)
def test_bad_spec_is_refused_with_its_whole_message(change, message, tmp_path):
    with pytest.raises(SpecError) as ei:
        _spec(change, base_dir=tmp_path)
    assert str(ei.value) == f'bad.yaml: {message}'
    assert f'{ei.value.field}: {ei.value.reason}' == message and ei.value.file == 'bad.yaml'


def test_refusals_that_name_a_path_or_the_known_types(tmp_path):
    from feso_smc_controller_pkg.core.gains import CONTROLLER_TYPES
    known = ', '.join(CONTROLLER_TYPES)
    cases = [
        ({'controllers': ['fesosmc']}, f"controllers[0]: unknown controller 'fesosmc' (known: {known});"
                                       f" did you mean 'feso_smc'?"),
        ({'controllers': ['zzz']}, f"controllers[0]: unknown controller 'zzz' (known: {known})"),
        ({'gains': ['missing.yaml']}, f'gains[0]: gain file not found: {tmp_path / "missing.yaml"}'),
        ({'gains': [{'name': 'g', 'files': {'lqr': 'x.yaml'}}]},
         f"gains[0].files.lqr: unknown controller 'lqr' (known: {known})"),
        ({'gains': [{'name': 'g', 'file': 'g_{controller}_{profile}.yaml'}]},
         f'gains[0]: gain file not found for smc/ideal: {tmp_path / "g_smc_ideal.yaml"}'),
        ({'profiles': ['nowhere/profile_x.yaml']},
         f'profiles[0]: {tmp_path / "nowhere/profile_x.yaml"}: cannot read profile file (No such '
         f'file or directory)'),
    ]
    for change, message in cases:
        with pytest.raises(SpecError) as ei:
            _spec(change, base_dir=tmp_path)
        assert str(ei.value) == f'bad.yaml: {message}', change
    with pytest.raises(SpecError) as ei:
        spec_from_dict(['a'], 'bad.yaml')
    assert str(ei.value) == 'bad.yaml: the file must hold a mapping of fields, got list'
    with pytest.raises(SpecError) as ei:
        _spec({'gains': ['table9']})
    assert str(ei.value).startswith("bad.yaml: gains[0]: gain set 'table9' has no file for "
                                    "controller 'smc' (")
    with pytest.raises(SpecError) as ei:
        _spec({'profiles': ['imaginary']})
    assert str(ei.value).startswith('bad.yaml: profiles[0]: ') and 'imaginary' in ei.value.reason


def test_defaults_and_the_expansion_order():
    sp = _spec({'controllers': ['smc', 'feso_smc'], 'gains': ['scenario', 'table6'],
                'profiles': ['ideal', 'realistic'], 'replicates': 2}, source='unit.yaml')
    assert (sp.name, sp.description, sp.seed, sp.replicates, sp.worst_runs) == (
        'unit', 'unit test spec', 0, 2, 3)
    assert sp.controllers == ('smc', 'feso_smc') and sp.reference_controller == 'smc'
    assert sp.gains == ('scenario', 'table6') and sp.profiles == ('ideal', 'realistic')
    assert sp.families == ('short_gust_test',) and sp.param_columns == ()
    assert sp.source_path == 'unit.yaml' and sp.raw['name'] == 'unit'
    ids = [r.run_id for r in sp.runs]
    assert ids == [f'short_gust_test/short_gust_test/{c}/{g}/{p}/r{k:03d}' for k in range(2)
                   for c in ('smc', 'feso_smc') for g in ('scenario', 'table6')
                   for p in ('ideal', 'realistic')]
    assert [r.index for r in sp.runs] == list(range(16))
    from feso_smc_controller_pkg.loops import gain_file
    for r in sp.runs:
        assert (r.family, r.label, r.base_scenario) == ('short_gust_test',) * 3
        assert r.window == 'evaluation' and r.duration_s is None and r.params == {}
        want = 'table5' if r.gains == 'scenario' else 'table6'
        assert r.gains_file == gain_file(want, r.controller)
        assert r.scenario['gains'] == want and r.scenario['plant']['profile'] == r.profile
        assert r.gains_text == Path(r.gains_file).read_text(encoding='utf-8')
        seed = int(_stream(0, 'seed', 'short_gust_test', r.replicate).integers(0, 2 ** 31 - 1))
        assert r.seed == seed == r.scenario['seed']
        base = _scenario()
        base.update(seed=seed, gains=want)
        base['plant']['profile'] = r.profile
        assert r.scenario == base
        ident = {'scenario': r.scenario, 'controller': r.controller, 'gains': r.gains_text,
                 'window': 'evaluation', 'profile': r.profile, 'duration_s': None}
        assert r.run_hash == hashlib.sha1(json.dumps(ident, sort_keys=True).encode()).hexdigest()
        assert Path(r.base_dir) == Path.cwd()
    assert len({r.run_hash for r in sp.runs}) == 16
    assert sp.runs[0].seed != sp.runs[8].seed
    # another seed: other noise seeds, the same runs
    other = _spec({'seed': 7})
    assert other.runs[0].seed == int(_stream(7, 'seed', 'short_gust_test', 0).integers(0, 2 ** 31 - 1))


def test_scenario_entries_families_labels_windows_and_durations(tmp_path):
    sp = _spec({'duration_s': 3.0, 'window': 'disturbance', 'worst_runs': 0, 'seed': 4,
                'reference_controller': 'feso_smc', 'controllers': ['smc', 'feso_smc'],
                'scenarios': ['short_gust_test',
                              {'scenario': 'short_gust_test', 'label': 'second', 'family': 'gust',
                               'duration_s': 2.0, 'window': 'evaluation'},
                              {'scenario': 'short_gust_test', 'label': 'third', 'family': 'gust',
                               'duration_s': 9.0}]}, base_dir=tmp_path)
    assert sp.worst_runs == 0 and sp.reference_controller == 'feso_smc' and sp.seed == 4
    assert sp.families == ('short_gust_test', 'gust')
    first, second, third = sp.runs[0], sp.runs[2], sp.runs[4]
    assert [r.label for r in sp.runs] == ['short_gust_test'] * 2 + ['second'] * 2 + ['third'] * 2
    assert (first.window, second.window, third.window) == ('disturbance', 'evaluation', 'disturbance')
    assert (first.family, second.family, third.family) == ('short_gust_test', 'gust', 'gust')
    # the cap cuts the scenario (the file reproduces the run as is): min(entry, spec), >= length: whole
    assert first.scenario == dict(truncate_scenario(_scenario(), 3.0), seed=first.seed, gains='table5')
    assert second.scenario['duration_s'] == 2.0 and third.scenario['duration_s'] == 3.0
    assert second.scenario['windows'] == {'disturbance': [1.0, 2.0], 'evaluation': [0.0, 2.0]}
    assert all(r.duration_s is None for r in sp.runs)
    assert Path(first.base_dir) == tmp_path
    assert first.run_id == 'short_gust_test/short_gust_test/smc/scenario/ideal/r000'
    assert second.run_id == 'gust/second/smc/scenario/ideal/r000'
    assert first.seed == int(_stream(4, 'seed', 'short_gust_test', 0).integers(0, 2 ** 31 - 1))
    assert second.seed == int(_stream(4, 'seed', 'second', 0).integers(0, 2 ** 31 - 1))
    # a window beyond a cut is not there
    with pytest.raises(SpecError) as ei:
        _spec({'scenarios': [{'scenario': 'short_gust_test', 'duration_s': 0.5,
                              'window': 'disturbance'}]})
    assert str(ei.value) == ("bad.yaml: scenarios[0].window: scenario short_gust_test has no "
                             "window 'disturbance' (within the run: evaluation)")
    # the whole scenario when the cap is its length or more
    whole = _spec({'duration_s': 4.0})
    assert whole.runs[0].scenario['duration_s'] == 4.0 and whole.runs[0].duration_s is None


def test_a_waypoint_path_is_flown_shorter_not_cut():
    path = str(S.spec_dir() / 'scenarios' / 'unseen_waypoints_climb.yaml')
    sp = _spec({'duration_s': 5.0, 'scenarios': [path]})
    r = sp.runs[0]
    full = _scenario(path)
    assert any(w['t_s'] > 5.0 for w in full['trajectory']['waypoints'])
    assert r.duration_s == 5.0 and r.scenario['duration_s'] == full['duration_s']
    ident = {'scenario': r.scenario, 'controller': 'smc', 'gains': r.gains_text,
             'window': 'evaluation', 'profile': r.profile, 'duration_s': 5.0}
    assert r.run_hash == hashlib.sha1(json.dumps(ident, sort_keys=True).encode()).hexdigest()


RZ = [
    {'name': 'u', 'target': 'disturbances[0].moment_nm', 'distribution': 'uniform', 'low': 5.0,
     'high': 15.0},
    {'name': 'lu', 'target': 'disturbances[0].width_s', 'distribution': 'loguniform', 'low': 0.1,
     'high': 1.0},
    {'name': 'n', 'target': 'disturbances[0].start_s', 'distribution': 'normal', 'mean': 1.0,
     'sigma': 0.5, 'low': 0.8, 'high': 1.2},
    {'name': 'i', 'target': 'seed', 'distribution': 'integer', 'low': 3, 'high': 5},
    {'name': 'c', 'target': 'disturbances[0].axes', 'distribution': 'choice',
     'values': [['x'], ['y', 'z']], 'weights': [1.0, 3.0]},
    {'name': 'v', 'target': 'initial_state.position_ned', 'distribution': 'uniform',
     'low': [-1.0, -2.0, -12.0], 'high': [1.0, 2.0, -8.0]},
    {'name': 'sc', 'target': 'trajectory.target_deg', 'distribution': 'uniform', 'low': 0.5,
     'high': 2.0, 'op': 'scale'},
    {'name': 'ad', 'target': 'rates.physics_rate_hz', 'distribution': 'normal', 'mean': 0.0,
     'sigma': 1.0, 'op': 'add'},
    {'name': 'lab', 'target': 'description', 'distribution': 'choice', 'values': ['a', 'b']},
    {'name': 'both', 'target': ['plant.flapping_time_constant_s', 'rates.attitude_rate_hz'],
     'distribution': 'choice', 'values': [400.0, 500.0]},
]


def test_every_distribution_draws_from_its_own_stream():
    sp = _spec({'seed': 3, 'replicates': 4, 'randomize': RZ})
    assert sp.param_columns == ('param_u', 'param_lu', 'param_n', 'param_i', 'param_c', 'param_v_0',
                                'param_v_1', 'param_v_2', 'param_sc', 'param_ad', 'param_lab',
                                'param_both')
    base = _scenario()
    for r in sp.runs:
        k = r.replicate

        def g(name):
            return _stream(3, 'short_gust_test', k, name)
        u = float(g('u').uniform(5.0, 15.0))
        lu = float(np.exp(g('lu').uniform(np.log(0.1), np.log(1.0))))
        n = float(np.clip(g('n').normal(1.0, 0.5), 0.8, 1.2))
        i = int(g('i').integers(3, 6))
        c = [['x'], ['y', 'z']][int(g('c').choice(2, p=np.array([0.25, 0.75])))]
        v = [float(x) for x in g('v').uniform([-1.0, -2.0, -12.0], [1.0, 2.0, -8.0])]
        sc = float(g('sc').uniform(0.5, 2.0))
        ad = float(g('ad').normal(0.0, 1.0))
        lab = ['a', 'b'][int(g('lab').choice(2))]
        both = [400.0, 500.0][int(g('both').choice(2))]
        assert r.params == {'param_u': u, 'param_lu': lu, 'param_n': n, 'param_i': float(i),
                            'param_c': json.dumps(c), 'param_v_0': v[0], 'param_v_1': v[1],
                            'param_v_2': v[2], 'param_sc': sc, 'param_ad': ad, 'param_lab': lab,
                            'param_both': json.dumps(both)}
        ev = r.scenario['disturbances'][0]
        assert (ev['moment_nm'], ev['width_s'], ev['start_s'], ev['axes']) == (u, lu, n, c)
        assert r.scenario['seed'] == r.seed == i      # a draw into the seed wins
        assert r.scenario['initial_state']['position_ned'] == v
        assert r.scenario['trajectory']['target_deg'] == [5.0 * sc] * 3
        assert r.scenario['rates']['physics_rate_hz'] == 1000.0 + ad
        assert r.scenario['description'] == lab
        assert r.scenario['plant']['flapping_time_constant_s'] == both
        assert r.scenario['rates']['attitude_rate_hz'] == both
        assert r.scenario['windows'] == base['windows']
    assert len({r.params['param_u'] for r in sp.runs}) == 4
    # adding a parameter changes no other draw
    more = _spec({'seed': 3, 'replicates': 4, 'randomize': RZ + [
        {'name': 'zz', 'target': 'disturbances[0].moment_nm', 'distribution': 'uniform', 'low': 1.0,
         'high': 2.0, 'op': 'add'}]})
    for a, b in zip(sp.runs, more.runs):
        assert {k: v for k, v in b.params.items() if k != 'param_zz'} == a.params


def test_a_scenario_randomize_acts_on_its_entry_only():
    loc = {'name': 'w', 'target': 'disturbances[0].width_s', 'distribution': 'uniform', 'low': 0.2,
           'high': 0.4}
    sp = _spec({'scenarios': ['short_gust_test', {'scenario': 'short_gust_test', 'label': 'b',
                                                  'randomize': [loc]}],
                'randomize': [RZ[0]]})
    a, b = sp.runs
    assert set(a.params) == {'param_u'} and set(b.params) == {'param_u', 'param_w'}
    assert a.scenario['disturbances'][0]['width_s'] == 1.0
    assert b.params['param_w'] == float(_stream(0, 'b', 0, 'w').uniform(0.2, 0.4))
    assert sp.param_columns == ('param_u', 'param_w')
    with pytest.raises(SpecError) as ei:
        _spec({'scenarios': [{'scenario': 'short_gust_test', 'randomize': [
            dict(loc, target='disturbances[0].nope')]}]})
    assert str(ei.value) == ("bad.yaml: scenarios[0].randomize[0].target: disturbances[0].nope: no "
                             "field 'nope' here (fields: type, start_s, width_s, moment_nm, force_n, "
                             "axes) (scenario short_gust_test)")
    with pytest.raises(SpecError) as ei:
        _spec({'randomize': [RZ[0]], 'scenarios': [{'scenario': 'short_gust_test', 'randomize': [
            dict(loc, target='trajectory.type', op='add')]}]})
    assert str(ei.value) == ("bad.yaml: scenarios[0].randomize[0]: trajectory.type: cannot add a field "
                             "holding 'attitude_step' (scenario short_gust_test)")


def test_randomization_draw_and_targets():
    rng = np.random.default_rng(5)
    r = Randomization('x', 'a.b', 'normal', mean=0.0, sigma=10.0, high=1.0)
    vals = [r.draw(np.random.default_rng(s)) for s in range(50)]
    assert max(vals) == 1.0 and min(vals) < -5.0
    r = Randomization('x', 'a.b', 'normal', mean=0.0, sigma=10.0, low=-1.0)
    vals = [r.draw(np.random.default_rng(s)) for s in range(50)]
    assert min(vals) == -1.0 and max(vals) > 5.0
    r = Randomization('x', 'a.b', 'normal', mean=2.0, sigma=0.1)
    assert r.draw(np.random.default_rng(1)) == float(np.random.default_rng(1).normal(2.0, 0.1))
    assert isinstance(Randomization('x', 'a', 'integer', low=1, high=1).draw(rng), int)
    assert Randomization('x', 'a', 'integer', low=2, high=2).draw(rng) == 2
    ch = Randomization('x', 'a', 'choice', values=[[1.0], [2.0]])
    got = ch.draw(np.random.default_rng(0))
    got.append(9.0)                             # a copy: the spec's values are not shared
    assert ch.values == [[1.0], [2.0]]
    assert Randomization('x', ('a', 'b'), 'uniform', low=0.0, high=1.0).targets == ('a', 'b')
    assert Randomization('x', 'a', 'uniform', low=0.0, high=1.0).targets == ('a',)
    assert Randomization('x', 'a', 'uniform', low=0.0, high=1.0).op == 'set'
    one = Randomization('x', 'a', 'uniform', low=[0.0], high=[1.0]).draw(np.random.default_rng(2))
    assert isinstance(one, list) and len(one) == 1
    assert isinstance(Randomization('x', 'a', 'uniform', low=0.0, high=1.0).draw(rng), float)
    w = Randomization('x', 'a', 'choice', values=['p', 'q'], weights=[0.0, 2.0])
    assert {w.draw(np.random.default_rng(s)) for s in range(20)} == {'q'}


def test_targets_resolve_apply_and_refuse():
    doc = {'a': {'b': 1.0, 'v': [1.0, 2.0], 's': 'text', 'n': None, 't': True},
           'ev': [{'type': 'pulse', 'm': 1.0}, {'type': 'gust', 'm': 2.0}, {'type': 'pulse', 'm': 3.0}]}
    assert resolve_target(doc, 'a.b') == [(doc['a'], 'b')]
    assert resolve_target(doc, 'ev[1].m') == [(doc['ev'][1], 'm')]
    assert resolve_target(doc, 'ev[type=pulse].m') == [(doc['ev'][0], 'm'), (doc['ev'][2], 'm')]
    assert resolve_target(doc, 'ev[type=gust]') == [(doc['ev'], 1)]
    d = copy.deepcopy(doc)
    apply_target(d, 'ev[type=pulse].m', 2.0, 'scale')
    assert [e['m'] for e in d['ev']] == [2.0, 2.0, 6.0]
    apply_target(d, 'a.v', 3.0, 'add')
    apply_target(d, 'a.b', 0.5, 'add')
    assert d['a']['v'] == [4.0, 5.0] and d['a']['b'] == 1.5
    apply_target(d, 'a.v', [2.0, 3.0], 'scale')
    assert d['a']['v'] == [8.0, 15.0]
    v = [7.0]
    apply_target(d, 'a.v', v)
    v.append(1.0)
    assert d['a']['v'] == [7.0]                # set copies the value
    apply_target(d, 'a.s', 'other')
    assert d['a']['s'] == 'other'
    for target, value, op, msg in [
            ('a.v', [1.0, 2.0, 3.0], 'add', '3 values for a field of 2'),
            ('a.b', [1.0], 'scale', 'a list draw cannot act on a scalar field'),
            ('a.s', 1.0, 'scale', "cannot scale a field holding 'text'"),
            ('a.n', 1.0, 'add', 'cannot add a field holding None'),
            ('a.t', 1.0, 'add', 'cannot add a field holding True'),
            ('a.x', 1.0, 'set', "no field 'x' here (fields: b, v, s, n, t)"),
            ('a.b.c', 1.0, 'set', "no field 'c' here (fields: float)"),
            ('ev[3].m', 1.0, 'set', '[3]: index out of range (the list has 3 items)'),
            ('a[0]', 1.0, 'set', '[0]: index out of range (the list has 0 items)'),
            ('ev[type=dryden].m', 1.0, 'set', 'no dryden event in this scenario'),
            ('a[type=pulse]', 1.0, 'set', '[type=pulse] needs a list (e.g. disturbances)'),
            ('ev[type=pulse]x', 1.0, 'set', "cannot parse field path 'ev[type=pulse]x' (e.g. "
                                            "disturbances[0].moment_nm, disturbances[type=dryden]"
                                            ".intensity_m_s, plant.flapping_time_constant_s)"),
            ('a.b-c', 1.0, 'set', "bad path element 'b-c' in 'a.b-c' (use names, [i] or "
                                  "[type=<event type>])"),
            ('', 1.0, 'set', "cannot parse field path '' (e.g. disturbances[0].moment_nm, "
                             "disturbances[type=dryden].intensity_m_s, plant.flapping_time_constant_s)"),
            ('.a', 1.0, 'set', "cannot parse field path '.a' (e.g. disturbances[0].moment_nm, "
                               "disturbances[type=dryden].intensity_m_s, plant.flapping_time_constant_s)")]:
        with pytest.raises(ValueError) as ei:
            apply_target(copy.deepcopy(doc), target, value, op)
        assert str(ei.value) == msg, target
    assert doc['a']['b'] == 1.0
    assert resolve_target({'x': [[1.0, 2.0]]}, 'x[0][1]') == [([1.0, 2.0], 1)]


def test_truncate_scenario():
    doc = _scenario()
    doc['disturbances'] = [
        {'type': 'pulse', 'start_s': 1.0, 'width_s': 1.0, 'moment_nm': 1.0, 'axes': ['x']},
        {'type': 'wind', 'start_s': 0.5, 'end_s': 3.5, 'speed': 1.0},
        {'type': 'wind', 'end_s': 1.5, 'speed': 2.0},
        {'type': 'pulse', 'start_s': 2.5, 'width_s': 1.0, 'moment_nm': 1.0, 'axes': ['x']},
        {'type': 'pulse', 'start_s': 2.0, 'width_s': 1.0, 'moment_nm': 1.0, 'axes': ['x']}]
    doc['windows'] = {'early': [0.5, 1.0], 'late': [2.0, 3.0], 'span': [1.0, 4.0]}
    doc['trajectory'] = {'type': 'position_steps', 'steps': [{'t_s': 0.0}, {'t_s': 2.0}, {'t_s': 2.5},
                                                             {}]}
    before = copy.deepcopy(doc)
    cut = truncate_scenario(doc, 2.0)
    assert doc == before
    assert cut['duration_s'] == 2.0 and isinstance(cut['duration_s'], float)
    assert cut['disturbances'] == [before['disturbances'][0], dict(before['disturbances'][1], end_s=2.0),
                                   before['disturbances'][2]]
    assert cut['windows'] == {'early': [0.5, 1.0], 'span': [1.0, 2.0]}
    assert cut['trajectory']['steps'] == [{'t_s': 0.0}, {'t_s': 2.0}, {}]
    same = truncate_scenario(doc, 4.0)
    assert same == before and same is not doc
    assert truncate_scenario(doc, 9.0) == before
    plain = _scenario()
    plain['windows'] = None
    plain['disturbances'] = None
    c = truncate_scenario(plain, 1.0)
    assert c['windows'] == {} and c['disturbances'] == []


def test_gain_files_templates_and_profiles(tmp_path):
    from feso_smc_controller_pkg.loops import gain_file
    smc = Path(gain_file('table5', 'smc')).read_text()
    feso = Path(gain_file('table5', 'feso_smc')).read_text()
    t = tmp_path.resolve()
    (t / 'g').mkdir()
    for c, text in (('smc', smc), ('feso_smc', feso)):
        for p in ('ideal', 'custom'):
            (t / 'g' / f'mine_{c}_{p}.yaml').write_text(text)
    (t / 'one.yml').write_text(smc)
    (t / 'two').mkdir()
    (t / 'two' / 'x').write_text(feso)
    src = Path(S.__file__).resolve().parent.parent.parent / 'config' / 'profile_realistic.yaml'
    (t / 'profile_custom.yaml').write_text(src.read_text().replace('name: realistic', 'name: custom', 1))
    sp = _spec({'controllers': ['smc', 'feso_smc'],
                'gains': [{'name': 'mine', 'file': 'g/mine_{controller}_{profile}.yaml'},
                          {'name': 'map', 'files': {'smc': str(t / 'one.yml'),
                                                    'feso_smc': 'g/mine_feso_smc_ideal.yaml'}},
                          'one.yml', 'two/x', 'scenario'],
                'profiles': ['scenario', 'profile_custom.yaml']}, base_dir=tmp_path)
    assert sp.gains == ('mine', 'map', 'one', 'x', 'scenario') and sp.profiles == ('scenario', 'custom')
    P = str(t / 'profile_custom.yaml')
    want = []
    for c in ('smc', 'feso_smc'):
        files = {'mine': lambda p: str(t / 'g' / f'mine_{c}_{p}.yaml'),
                 'map': lambda p: str(t / 'one.yml') if c == 'smc' else str(t / 'g' / 'mine_feso_smc_ideal.yaml'),
                 'one': lambda p: str(t / 'one.yml'), 'x': lambda p: str(t / 'two' / 'x')}
        for g in ('mine', 'map', 'one', 'x', 'scenario'):
            for plabel, prof in (('ideal', 'ideal'), ('custom', P)):
                f = files[g](plabel) if g != 'scenario' else gain_file('table5', c)
                want.append((c, g, plabel, f, prof, f if g != 'scenario' else 'table5'))
    got = [(r.controller, r.gains, r.profile, r.gains_file, r.scenario['plant']['profile'],
            r.scenario['gains']) for r in sp.runs]
    assert got == want
    for r in sp.runs:
        assert r.gains_text == Path(r.gains_file).read_text()
    # the same content under two labels hashes the same but for the label-free fields
    h = {(r.controller, r.gains, r.profile): r.run_hash for r in sp.runs}
    assert h[('smc', 'one', 'ideal')] == h[('smc', 'map', 'ideal')]
    assert h[('smc', 'one', 'ideal')] != h[('smc', 'one', 'custom')]
    with pytest.raises(SpecError) as ei:
        _spec({'gains': ['one.yml', str(t / 'one.yml')]}, base_dir=tmp_path)
    assert str(ei.value) == "bad.yaml: gains[1]: gain set 'one' given twice"
    with pytest.raises(SpecError) as ei:
        _spec({'profiles': ['profile_custom.yaml', str(t / 'profile_custom.yaml')]}, base_dir=tmp_path)
    assert str(ei.value) == f"bad.yaml: profiles[1]: profile '{P}' given twice"
    with pytest.raises(SpecError) as ei:
        _spec({'gains': [{'name': 'm', 'files': {'smc': 'g/none_{profile}.yaml'}}]}, base_dir=tmp_path)
    assert str(ei.value) == f'bad.yaml: gains[0]: gain file not found for smc/ideal: {t / "g" / "none_ideal.yaml"}'


def test_load_spec_paths_overrides_and_file_errors(tmp_path, monkeypatch):
    sp = load_spec('smoke')
    assert sp.source_path == str(S.spec_dir() / 'smoke.yaml') and sp.name == 'smoke'
    assert Path(sp.runs[0].base_dir) == S.spec_dir()
    two = load_spec('smoke', replicates=1, controllers=['smc'])
    assert two.replicates == 1 and two.controllers == ('smc',)
    f = tmp_path / 'mine.yaml'
    f.write_text(yaml.safe_dump(BASE))
    for ref in (str(f), f, str(f).replace('.yaml', '.yaml')):
        assert load_spec(ref).name == 'unit'
    assert load_spec(str(f)).runs[0].base_dir == str(tmp_path.resolve())
    g = tmp_path / 'noext'
    g.write_text(yaml.safe_dump(BASE))
    assert load_spec(str(g)).name == 'unit'         # an existing file, whatever its name
    h = tmp_path / 'b.yml'
    h.write_text(yaml.safe_dump(BASE))
    assert load_spec(str(h)).name == 'unit'
    shipped = ', '.join(p.stem for p in sorted(S.spec_dir().glob('*.yaml')))
    with pytest.raises(SpecError) as ei:
        load_spec('no_such_spec')
    assert str(ei.value) == f'{S.spec_dir() / "no_such_spec.yaml"}: no such spec file (shipped specs: {shipped})'
    bad = tmp_path / 'dup.yaml'
    bad.write_text('name: a\nname: b\n')
    with pytest.raises(SpecError) as ei:
        load_spec(bad)
    assert str(ei.value).startswith(f'{bad}: YAML error: ') and 'name' in str(ei.value)
    (tmp_path / 'broken.yaml').write_text('name: [\n')
    with pytest.raises(SpecError) as ei:
        load_spec(tmp_path / 'broken.yaml')
    assert str(ei.value).startswith(f'{tmp_path / "broken.yaml"}: YAML error: ')
    (tmp_path / 'list.yaml').write_text('- a\n')
    with pytest.raises(SpecError) as ei:
        load_spec(tmp_path / 'list.yaml', seed=1)
    assert str(ei.value) == f'{tmp_path / "list.yaml"}: the file must hold a mapping of fields, got list'
    # list_specs: every shipped spec with its run count, an invalid one says so
    d = tmp_path / 'specs'
    d.mkdir()
    (d / 'a_ok.yaml').write_text(yaml.safe_dump(dict(BASE, name='a_ok', replicates=2)))
    (d / 'b_bad.yaml').write_text(yaml.safe_dump(dict(BASE, name='b_bad', replicates=0)))
    monkeypatch.setattr(S, 'spec_dir', lambda: d)
    assert list_specs() == [('a_ok', 'unit test spec', 2),
                            ('b_bad', f'INVALID: {d / "b_bad.yaml"}: replicates: expected an integer '
                                      f'>= 1, got 0', 0)]


def test_spec_dir_is_the_source_checkout():
    assert S.spec_dir() == Path(S.__file__).resolve().parent.parent.parent / 'campaigns'
    assert (S.spec_dir() / 'smoke.yaml').is_file()


def test_profile_labels():
    assert profile_label('realistic') == 'realistic'
    assert profile_label('/a/b/profile_realistic_ap.yaml') == 'realistic_ap'
    assert profile_label('/a/b/mine.yml') == 'mine'
    assert profile_label('dir/profile_x') == 'x'
    assert profile_label('my_profile_x.yaml') == 'my_profile_x'


def test_hash_helpers():
    assert S._json_default(np.float64(1.5)) == 1.5 and type(S._json_default(np.int64(2))) is int
    assert S._json_default((1, 2)) == [1, 2]
    with pytest.raises(TypeError):
        S._json_default(object())
    assert S._param_columns(Randomization('q', 'a', 'choice', values=[None]), None) == {'param_q': 'null'}
    assert S._param_columns(Randomization('q', 'a', 'choice', values=[True]), True) == {'param_q': 'true'}
    assert S._param_columns(Randomization('q', 'a', 'choice', values=['s']), 's') == {'param_q': 's'}
    assert S._param_columns(Randomization('q', 'a', 'choice', values=[{'k': 1}]), {'k': 1}) == {
        'param_q': '{"k": 1}'}
    assert S._param_columns(Randomization('q', 'a', 'integer', low=1, high=2), 2) == {'param_q': 2.0}
    assert S._param_columns(Randomization('q', 'a', 'uniform', low=[0.0], high=[1.0]), [0.5]) == {
        'param_q_0': 0.5}
    assert S._hint('colr', ('color', 'size')) == "unknown field (allowed: color, size); did you mean 'color'?"
    assert S._hint('zzz', ('color', 'size')) == 'unknown field (allowed: color, size)'


def test_edges_the_mutation_run_found(tmp_path, monkeypatch):
    """Each case a surviving mutant of the first `scripts/mutation.sh spec` run showed untested."""
    from heli_sim_pkg.world.scenario import ScenarioError, load_scenario
    # a fraction of a second is a valid cap; weights below 1 are valid
    sp = _spec({'duration_s': 0.5, 'randomize': [
        {'name': 'c', 'target': 'disturbances[0].axes', 'distribution': 'choice',
         'values': [['x'], ['y']], 'weights': [0.25, 0.75]}]})
    assert sp.runs[0].scenario['duration_s'] == 0.5
    # an unknown distribution with no close name: no "did you mean"
    with pytest.raises(SpecError) as ei:
        _spec({'randomize': [dict(RZ[0], distribution='zzz')]})
    assert str(ei.value) == ("bad.yaml: randomize[0].distribution: expected one of uniform, "
                             "loguniform, normal, integer, choice, got 'zzz'")
    # a scenario the loader refuses: its message whole, under the entry's field
    with pytest.raises(ScenarioError) as se:
        load_scenario('no_such_scenario')
    with pytest.raises(SpecError) as ei:
        _spec({'scenarios': ['no_such_scenario']})
    assert str(ei.value) == f'bad.yaml: scenarios[0].scenario: {se.value}'
    # a relative scenario file without a directory is the spec directory's, not the cwd's
    (tmp_path / 'mine.yaml').write_text(Path(load_scenario('short_gust_test').source_path).read_text()
                                        .replace('name: short_gust_test', 'name: mine', 1))
    monkeypatch.chdir('/')
    assert _spec({'scenarios': ['mine.yaml']}, base_dir=tmp_path).runs[0].label == 'mine'
    # a relative spec file name without a directory is a path, not a shipped name
    with pytest.raises(SpecError) as ei:
        load_spec('no_such_spec.yaml')
    assert str(ei.value).startswith('no_such_spec.yaml: no such spec file (shipped specs: ')
    # truncating at the scenario's length keeps an event starting at its end
    doc = _scenario()
    doc['disturbances'].append({'type': 'pulse', 'start_s': 4.0, 'width_s': 1.0, 'moment_nm': 1.0,
                                'axes': ['x']})
    assert truncate_scenario(doc, 4.0) == doc
