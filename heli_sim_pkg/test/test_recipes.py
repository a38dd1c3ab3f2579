"""Gain-set recipes (heli_sim_pkg/config/gain_recipes.yaml, heli_sim_pkg.campaign.recipes,
scripts/tune_study.py make-gains): the shipped generated gain files are regenerated from the data
byte for byte, a changed recipe changes them, a bad field is refused naming file and field.
"""

import copy
import re
import subprocess
import sys
from pathlib import Path

import pytest
import yaml

from feso_smc_controller_pkg.loops import gain_file
from heli_sim_pkg.campaign.recipes import (RecipeError, load_recipes, make_gains, make_tuned,
                                           recipes_from_dict, recipes_path)

ROOT = Path(__file__).resolve().parents[2]
CONFIG = ROOT / 'feso_smc_controller_pkg' / 'config'
# Two shipped smc_bl files carry a hand-written trailing comment on each boundary_layer line
# (commit 8af86ee: "# phi (unit of s), rule above"); make-gains writes no comment there. They
# are compared without it; every other generated file byte for byte.
ANNOTATED = {'gains_tuned5_smc_bl.yaml', 'gains_tuned6_smc_bl.yaml'}
_PHI_COMMENT = re.compile(r'  # phi \(unit of s\), rule above$', re.M)


@pytest.fixture(scope='module')
def recipes():
    return load_recipes()


@pytest.fixture(scope='module')
def raw():
    with open(recipes_path(), encoding='utf-8') as fh:
        return yaml.safe_load(fh)


def test_make_gains_regenerates_every_shipped_generated_file(recipes, tmp_path):
    paths = [Path(p) for p in make_gains(tmp_path, recipes)]
    names = sorted(p.name for p in paths)
    assert names == sorted(f'gains_{s}_{c}.yaml' for s in ('tuned6', 'tuned5', 'tuned6r', 'tuned5r')
                           for c in ('smc', 'feso_smc', 'smc_bl'))
    for p in paths:
        shipped = (CONFIG / p.name).read_text(encoding='utf-8')
        made = p.read_text(encoding='utf-8')
        if p.name in ANNOTATED:
            assert _PHI_COMMENT.search(shipped), p.name      # the reason of the exception holds
            shipped = _PHI_COMMENT.sub('', shipped)
        assert made == shipped, p.name
    # the files load as gain files of their type
    assert yaml.safe_load((tmp_path / 'gains_tuned6r_smc_bl.yaml').read_text())[
        'attitude_controller']['ros__parameters']['controller_type'] == 'smc_bl'


def test_the_recipe_data_is_what_the_files_are_made_of(raw, tmp_path):
    """A changed number changes the generated file the way the procedure says."""
    mod = copy.deepcopy(raw)
    mod['gain_sets'] = [{'name': 'tuned6r', 'attitude_only': False, 'params': {'omega_att': 20.0}}]
    mod['b0']['attitude'] = [2.3, 0.32, 0.65]
    rc = recipes_from_dict(mod, 'mod.yaml')
    (path,) = [p for p in make_gains(tmp_path, rc) if p.endswith('tuned6r_smc.yaml')]
    att = yaml.safe_load(Path(path).read_text())['attitude_controller']['ros__parameters']['attitude']
    ref = yaml.safe_load(Path(gain_file('tuned6r', 'smc')).read_text())[
        'attitude_controller']['ros__parameters']['attitude']
    assert ref['c'] == [10.0] * 3 and att['c'] == [20.0] * 3        # c = omega_att
    assert att['k'] == [40.0] * 3 and att['epsilon'] == [0.4] * 3  # k = 2 omega, eps = 0.01 k
    assert att['b0'][0] == 2.3 and att['output_to_blade_pitch'][0] == pytest.approx(
        2 * ref['output_to_blade_pitch'][0], rel=1e-6)             # K = b0 / b_real


def test_recipes_are_floats_and_the_shipped_lists(recipes):
    assert recipes.base['omega_att'] == 50.0 and isinstance(recipes.base['sigma'], float)
    assert [g.name for g in recipes.gain_sets] == ['tuned6', 'tuned5', 'tuned6r', 'tuned5r']
    assert recipes.loop_rate_hz == {'attitude': 200.0, 'position': 100.0, 'velocity': 100.0}
    assert recipes.position_targets == {'ratio': 1.0, 'ci_high': 1.2, 'effort_ratio': 0.6}
    assert recipes.attitude_target == 0.7
    assert recipes.batch_scenarios == ('paper_attitude_gust', 'paper_attitude_payload',
                                       'paper_figure8')
    assert len(recipes.tuner_variants) == 12 and recipes.tuner_variants[0].controllers == (
        'smc', 'eso_smc', 'feso_smc')
    # an integer in the file is read as a float (the generated files print 2.0, not 2)
    doc = make_tuned('smc', {'k_ratio': 2}, recipes=recipes)
    assert doc['attitude_controller']['ros__parameters']['attitude']['k'] == [100.0] * 3


def _set(d, path, value):
    keys = path.split('.')
    for k in keys[:-1]:
        d = d[int(k)] if isinstance(d, list) else d[k]
    if value is KeyError:
        del d[keys[-1]]
    elif isinstance(d, list):
        d[int(keys[-1])] = value
    else:
        d[keys[-1]] = value


@pytest.mark.parametrize('path, value, field, reason', [
    ('b0.attitude', [1.15, 0.32], 'b0.attitude', 'expected a list of 3 numbers'),
    ('b0.velocity', [7.21, -1.0, 1.27], 'b0.velocity[1]', 'must be > 0'),
    ('zeta.position', KeyError, 'zeta.position', 'required field is missing'),
    ('base.sigma', 'five', 'base.sigma', 'expected a finite number'),
    ('base.omega_at', 1.0, 'base.omega_at', 'unknown field'),
    ('base.d_attitude', [35.0, float('nan'), 30.0], 'base.d_attitude[1]', 'expected a finite number'),
    ('gain_sets.1.attitude_only', 'yes', 'gain_sets[1].attitude_only', 'expected true or false'),
    ('gain_sets.2.name', 'tuned6', 'gain_sets[2].name', "gain set 'tuned6' given twice"),
    ('gain_sets.2.params', {'omega': 10.0}, 'gain_sets[2].params.omega', 'unknown field'),
    ('gain_sets.0.name', 'Tuned 6', 'gain_sets[0].name', 'expected a lower-case identifier'),
    ('loop_rate_hz.attitude', 0.0, 'loop_rate_hz.attitude', 'must be > 0'),
    ('verdict_targets.position.ratio', True, 'verdict_targets.position.ratio',
     'expected a finite number'),
    ('tau.taus', [], 'tau.taus', 'expected a non-empty list'),
    ('tau.controllers', ['smc', 'lqr'], 'tau.controllers[1]', "unknown controller 'lqr'"),
    ('tuner.variants.1.fuzzy', {'error': 'backwards'}, 'tuner.variants[1].fuzzy.error',
     'expected one of innovation, negative_innovation, tracking'),
    ('tuner.variants.3.fuzzy', {'delta': 0.05}, 'tuner.variants[3].fuzzy.delta', 'unknown field'),
    ('tuner.variants.0.controllers', ['smc', 'smc'], 'tuner.variants[0].controllers[1]',
     'given twice'),
    ('batch.scenarios', 'paper_figure8', 'batch.scenarios', 'expected a non-empty list of names'),
    ('extra', 1, 'extra', 'unknown field'),
])
def test_bad_recipe_field_is_refused_naming_file_and_field(raw, path, value, field, reason):
    bad = copy.deepcopy(raw)
    _set(bad, path, value)
    with pytest.raises(RecipeError) as ei:
        recipes_from_dict(bad, 'bad_recipes.yaml')
    assert ei.value.file == 'bad_recipes.yaml' and ei.value.field == field
    assert reason in ei.value.reason
    assert str(ei.value).startswith(f'bad_recipes.yaml: {field}: ')


def test_tune_study_refuses_a_bad_recipe_file_and_writes_nothing(raw, tmp_path):
    bad = copy.deepcopy(raw)
    bad['base']['rho_obs'] = -1.0
    path = tmp_path / 'bad.yaml'
    path.write_text(yaml.safe_dump(bad))
    out = tmp_path / 'cfg'
    out.mkdir()
    p = subprocess.run([sys.executable, str(ROOT / 'scripts' / 'tune_study.py'), '--recipes',
                        str(path), 'make-gains', '--config-dir', str(out)],
                       capture_output=True, text=True, timeout=120)
    assert p.returncode == 2, p.stderr
    assert f'tune_study: {path}: base.rho_obs: must be > 0' in p.stderr
    assert not list(out.iterdir())
    p = subprocess.run([sys.executable, str(ROOT / 'scripts' / 'tune_study.py'), '--recipes',
                        str(tmp_path / 'none.yaml'), 'make-gains', '--config-dir', str(out)],
                       capture_output=True, text=True, timeout=120)
    assert p.returncode == 2 and f'{tmp_path / "none.yaml"}: cannot read: ' in p.stderr
