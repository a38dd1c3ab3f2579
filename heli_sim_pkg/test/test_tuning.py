"""Fair tuning (heli_sim_pkg.campaign.tuning, scripts/tune.sh): repeatable, resumable studies, one
search-space rule for every controller type, gain files the nodes and scenarios load.

Kept short: 1 s of the CI gust scenario per trial, 3 trials (2 cores shared with other work).
"""

import math
import os
import subprocess
import sys

import optuna
import pytest

from feso_smc_controller_pkg.core.gains import flatten_params
from feso_smc_controller_pkg.loops import gain_file, load_loops, read_gain_doc
from heli_sim_pkg.campaign import SpecError
from heli_sim_pkg.campaign.tuning import (GROUPS, MULT_HIGH, MULT_LOW, apply_multipliers,
                                          convergence, evaluate_run, load_training_set,
                                          search_space, trial_cost, tune)
from heli_sim_pkg.world.scenario import scenario_from_dict

TRAIN = """name: tiny
description: "test: 1 s of the CI gust scenario"
base_gains: tuned5
seeds: [0]
scenarios:
  - {scenario: short_gust_test, duration_s: 1.0}
"""
TRIALS = 3
BATCH = 2


def study_header(path):
    """The ``# key: value`` lines of a gain file written by a study (its header), as a dict."""
    with open(path) as f:
        return dict(line[2:].rstrip('\n').split(': ', 1) for line in f
                    if line.startswith('# ') and ': ' in line)


def study_gains(header, base_doc, controller, tag):
    """The gain document a study's header describes: its multipliers applied to ``base_doc`` in
    the study's order (loop, then group as GROUPS lists them, then name), as tune_study's
    ship-cascade wrote it (two groups touch the same fuzzy scales and each rounds to 7 digits,
    so the order matters in the last digit)."""
    import json
    mult = json.loads(header['multipliers'])
    groups = [g for g, _ in GROUPS]
    loops = ['attitude', 'velocity', 'position']
    order = sorted(mult, key=lambda n: (loops.index(n.split('.')[0]),
                                        groups.index(n.split('.')[1]), n))
    return apply_multipliers(base_doc, {n: mult[n] for n in order}, controller, tag)


@pytest.fixture(scope='module')
def train_file(tmp_path_factory):
    p = tmp_path_factory.mktemp('train') / 'tiny.yaml'
    p.write_text(TRAIN)
    return p


@pytest.fixture(scope='module')
def first_study(train_file, tmp_path_factory):
    d = tmp_path_factory.mktemp('study1')
    res = tune('feso_smc', 'ideal', TRIALS, train_file, d / 'gains.yaml', workers=0, seed=3,
               batch=BATCH, progress=False)
    return res, d


def _trials(storage, name):
    st = optuna.load_study(study_name=name, storage=storage)
    return [(t.number, t.state.name, dict(t.params), t.value) for t in st.get_trials()]


def test_same_seed_twice_gives_the_same_best_parameters(first_study, train_file, tmp_path):
    res1, d1 = first_study
    res2 = tune('feso_smc', 'ideal', TRIALS, train_file, tmp_path / 'gains.yaml', workers=0,
                seed=3, batch=BATCH, progress=False)
    assert res1.best_params == res2.best_params
    assert res1.best_cost == res2.best_cost
    assert _trials(res1.storage, res1.study_name) == _trials(res2.storage, res2.study_name)
    # the base gain set is trial 0 (every multiplier 1): the result is never worse than the base
    t0 = _trials(res1.storage, res1.study_name)[0]
    assert all(v == 1.0 for v in t0[2].values())
    assert res1.best_cost <= t0[3]
    # another seed explores other points
    res3 = tune('feso_smc', 'ideal', TRIALS, train_file, tmp_path / 'g3.yaml', workers=0,
                seed=4, batch=BATCH, progress=False)
    assert _trials(res3.storage, res3.study_name)[1][2] != _trials(res1.storage, res1.study_name)[1][2]


def test_interrupted_study_resumes_to_the_same_trials(first_study, train_file, tmp_path):
    res1, _ = first_study
    out = tmp_path / 'gains.yaml'

    def stop(number):
        if number == 0:      # trial 1 of the first batch is still running: like a Ctrl-C
            raise KeyboardInterrupt

    with pytest.raises(KeyboardInterrupt):
        tune('feso_smc', 'ideal', TRIALS, train_file, out, workers=0, seed=3, batch=BATCH,
             progress=False, _after_tell=stop)
    storage = f'sqlite:///{tmp_path / "gains"}.optuna.db'
    name = res1.study_name
    states = [t[1] for t in _trials(storage, name)]
    assert states == ['COMPLETE', 'RUNNING']
    assert not out.exists()
    res = tune('feso_smc', 'ideal', TRIALS, train_file, out, storage=storage, workers=0, seed=3,
               batch=BATCH, progress=False)
    assert _trials(storage, name) == _trials(res1.storage, name)
    assert res.best_params == res1.best_params
    # a finished study asked again runs nothing and writes the same gains
    again = tune('feso_smc', 'ideal', TRIALS, train_file, tmp_path / 'again.yaml', storage=storage,
                 workers=0, seed=3, batch=BATCH, progress=False)
    assert again.trials_complete == TRIALS
    assert (tmp_path / 'again.yaml').read_text().split('attitude_controller:')[1] == \
        out.read_text().split('attitude_controller:')[1]


def test_export_best_ships_an_interrupted_study_as_far_as_it_got(first_study, train_file,
                                                                  tmp_path):
    """``export_only`` (``tune.sh --export-best``, issue 22 G) runs no trial and leaves the study
    as it is: an interrupted study (one trial finished, one asked and unfinished) exports its
    finished trial's gains, the header saying so; the unfinished one is neither re-evaluated nor
    told; a study that does not exist, or has no finished trial, is refused naming the flag."""
    import json
    res1, _ = first_study
    out = tmp_path / 'gains.yaml'

    def stop(number):
        if number == 0:
            raise KeyboardInterrupt

    with pytest.raises(KeyboardInterrupt):
        tune('feso_smc', 'ideal', TRIALS, train_file, out, workers=0, seed=3, batch=BATCH,
             progress=False, _after_tell=stop)
    storage = f'sqlite:///{tmp_path / "gains"}.optuna.db'
    before = _trials(storage, res1.study_name)
    assert [t[1] for t in before] == ['COMPLETE', 'RUNNING']
    res = tune('feso_smc', 'ideal', 800, train_file, tmp_path / 'x.yaml', storage=storage,
               workers=0, seed=3, batch=BATCH, progress=False, until_converged=0.01,
               export_only=True)
    assert _trials(storage, res1.study_name) == before          # nothing run, nothing told
    assert res.best_trial == 0 and res.trials_complete == 1
    head = study_header(res.out_path)
    assert head['exported'].startswith('best of the 1 finished trials') and \
        head['exported'].endswith('(1 asked but unfinished then: ignored)')
    # the curve alone is flat (one trial), but the rule needs 30: not met, and the line says why
    assert head['trial'] == '0' and head['converged'].startswith('False: best ')
    assert head['converged'].endswith("; fewer than the rule's 30 trials)")
    first = _trials(res1.storage, res1.study_name)[0]
    assert json.loads(head['multipliers']) == first[2]
    load_loops(res.out_path, 'feso_smc')
    with pytest.raises(ValueError, match='--export-best: no study'):
        tune('feso_smc', 'ideal', 800, train_file, tmp_path / 'y.yaml',
             storage=storage, study_name='nope', workers=0, export_only=True, progress=False)
    empty = f'sqlite:///{tmp_path / "empty.optuna.db"}'
    optuna.create_study(study_name=res1.study_name, storage=empty)
    with pytest.raises(ValueError, match='--export-best: .* has no finished trial'):
        tune('feso_smc', 'ideal', 800, train_file, tmp_path / 'z.yaml',
             storage=empty, workers=0, seed=3, batch=BATCH, export_only=True, progress=False)
    assert _trials(empty, res1.study_name) == []              # not even trial 0 enqueued
    assert not (tmp_path / 'y.yaml').exists() and not (tmp_path / 'z.yaml').exists()


def test_a_study_with_another_definition_is_refused(first_study, train_file, tmp_path):
    res1, _ = first_study
    with pytest.raises(ValueError, match='another definition'):
        tune('feso_smc', 'ideal', TRIALS, train_file, tmp_path / 'x.yaml', storage=res1.storage,
             workers=0, seed=3, batch=BATCH + 1, study_name=res1.study_name, progress=False)


def test_trials_on_a_dask_cluster_equal_the_serial_study(first_study, train_file, tmp_path):
    from distributed import Client, LocalCluster
    res1, _ = first_study
    with LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                      dashboard_address=':0') as cluster, Client(cluster) as client:
        res = tune('feso_smc', 'ideal', TRIALS, train_file, tmp_path / 'g.yaml', seed=3,
                   batch=BATCH, scheduler=client, progress=False)
    assert _trials(res.storage, res.study_name) == _trials(res1.storage, res1.study_name)


def test_gain_file_loads_in_loops_and_scenarios_and_reproduces_its_cost(first_study, train_file):
    res, _ = first_study
    text = open(res.out_path).read()
    for key in ('# study: ', '# trial: ', '# cost: ', '# cost_terms: ', '# profile: ideal',
                '# training_set: ', '# git_commit: ', '# multipliers: '):
        assert key in text
    load_loops(res.out_path, 'feso_smc')
    doc = read_gain_doc(res.out_path)
    assert set(doc) == {'attitude_controller', 'position_controller'}
    sc = scenario_from_dict({'name': 'x', 'description': 'x', 'duration_s': 1.0, 'mode': 'attitude',
                             'trajectory': {'type': 'attitude_step'}, 'gains': res.out_path})
    assert sc.gains == res.out_path
    train = load_training_set(train_file)
    r = train.runs[0]
    terms = evaluate_run('feso_smc', text, r['scenario'], r['duration_s'])
    cost, wterms, _ = trial_cost([terms], train)
    assert cost == res.best_cost
    assert wterms == res.terms['weighted']
    assert math.isfinite(cost) and wterms['divergence'] == 0.0


def test_one_search_space_rule_for_every_controller_type():
    spaces = {}
    for ct in ('smc', 'eso_smc', 'feso_smc', 'smc_bl', 'feso_smc_gyro'):
        doc = read_gain_doc(gain_file('tuned6', ct))
        spaces[ct] = search_space(doc, ct, ('attitude', 'velocity', 'position'))
    for ct, names in spaces.items():
        for loop in ('attitude', 'velocity', 'position'):
            for g in ('c', 'k', 'epsilon'):
                assert f'{loop}.{g}' in names, (ct, loop, g)
    assert 'attitude.bound' in spaces['smc'] and 'attitude.observer' not in spaces['smc']
    assert 'attitude.observer' in spaces['eso_smc'] and 'attitude.fuzzy' not in spaces['eso_smc']
    assert 'attitude.fuzzy' in spaces['feso_smc']
    assert 'attitude.boundary_layer' in spaces['smc_bl']
    assert {g for g, _ in GROUPS} >= {n.split('.')[1] for s in spaces.values() for n in s}
    # attitude-only training: only the attitude loop is searched
    assert all(n.startswith('attitude.') for n in
               search_space(read_gain_doc(gain_file('tuned5', 'smc')), 'smc', ('attitude',)))
    assert (MULT_LOW, MULT_HIGH) == (0.25, 4.0)


def test_multipliers_scale_groups_with_their_powers():
    doc = read_gain_doc(gain_file('tuned5', 'feso_smc'))
    out = apply_multipliers(doc, {'attitude.observer': 2.0, 'attitude.c': 0.5}, 'feso_smc', 't')
    a0 = doc['attitude_controller']['ros__parameters']['attitude']
    a1 = out['attitude_controller']['ros__parameters']['attitude']
    assert a1['beta1'][0] == pytest.approx(2 * a0['beta1'][0], rel=1e-6)
    assert a1['beta2'][0] == pytest.approx(4 * a0['beta2'][0], rel=1e-6)
    assert a1['beta3'][0] == pytest.approx(8 * a0['beta3'][0], rel=1e-6)
    assert a1['fuzzy']['delta_beta3_scale'][0] == pytest.approx(8 * a0['fuzzy']['delta_beta3_scale'][0], rel=1e-6)
    assert a1['c'] == [pytest.approx(0.5 * x, rel=1e-6) for x in a0['c']]
    assert a1['k'] == a0['k'] and a1['b0'] == a0['b0'] and a1['u_max'] == a0['u_max']


def test_per_axis_space_splits_the_outer_loops_and_scales_only_its_channels():
    for ct in ('smc', 'eso_smc', 'feso_smc', 'smc_bl', 'feso_smc_gyro'):
        doc = read_gain_doc(gain_file('optuna6r', ct))
        flat = search_space(doc, ct, ('attitude', 'velocity', 'position'))
        axis = search_space(doc, ct, ('attitude', 'velocity', 'position'), per_axis=True)
        # the attitude loop as before; every outer-loop group twice, h and v
        assert [n for n in axis if n.startswith('attitude.')] == \
            [n for n in flat if n.startswith('attitude.')]
        outer = [n for n in flat if not n.startswith('attitude.')]
        assert [n for n in axis if not n.startswith('attitude.')] == \
            [f'{n}.{a}' for n in outer for a in ('h', 'v')]
    doc = read_gain_doc(gain_file('optuna6r', 'feso_smc'))
    out = apply_multipliers(doc, {'position.k.v': 2.0, 'velocity.observer.h': 3.0,
                                  'attitude.c': 0.5}, 'feso_smc', 't')
    p0 = doc['position_controller']['ros__parameters']
    p1 = out['position_controller']['ros__parameters']
    assert p1['position']['k'][:2] == p0['position']['k'][:2]
    assert p1['position']['k'][2] == pytest.approx(2 * p0['position']['k'][2], rel=1e-6)
    for j, power in ((1, 1), (2, 2), (3, 3)):
        b0, b1 = p0['velocity'][f'beta{j}'], p1['velocity'][f'beta{j}']
        assert b1[:2] == [pytest.approx(3 ** power * x, rel=1e-6) for x in b0[:2]]
        assert b1[2] == b0[2]
    assert p1['velocity']['c'] == p0['velocity']['c'] and p1['position']['c'] == p0['position']['c']
    a0 = doc['attitude_controller']['ros__parameters']['attitude']['c']
    assert out['attitude_controller']['ros__parameters']['attitude']['c'] == \
        [pytest.approx(0.5 * x, rel=1e-6) for x in a0]
    with pytest.raises(ValueError, match='bad parameter name'):
        apply_multipliers(doc, {'position.k.z': 2.0}, 'feso_smc', 't')


def test_convergence_rule_on_known_curves():
    # best 10 after trial 4 of 6 (m = 4): no gain over the last third -> converged
    cv = convergence([12.0, 11.0, 10.5, 10.0, 10.2, 11.0])
    assert (cv['n'], cv['m'], cv['best_before'], cv['best']) == (6, 4, 10.0, 10.0)
    assert cv['converged'] and cv['improvement'] == 0.0
    assert cv['curve'] == [12.0, 11.0, 10.5, 10.0, 10.0, 10.0]
    # 2 % better in the last third: not converged at 1 %, converged at 3 %
    vals = [10.0, 11.0, 12.0, 10.0, 13.0, 9.8]
    assert convergence(vals)['improvement'] == pytest.approx(0.02)
    assert not convergence(vals)['converged'] and convergence(vals, tol=0.03)['converged']
    # failed trials (None, NaN) have no cost; a first finite cost late is an improvement
    cv = convergence([None, math.nan, None, 5.0])
    assert cv['m'] == 3 and not cv['converged'] and cv['best'] == 5.0
    assert convergence([])['converged'] is False


def test_the_stop_rule_stops_a_study_where_its_history_says(first_study, train_file, tmp_path):
    """The rule stops after the first batch (from min_trials on) where the best cost improved
    by less than the tolerance over the last third; the trials are those of the study without
    the rule, and continuing it with a larger maximum goes on where it stopped."""
    full = tune('feso_smc', 'ideal', 6, train_file, tmp_path / 'full.yaml', workers=0, seed=3,
                batch=BATCH, progress=False)
    hist = _trials(full.storage, full.study_name)
    vals = [t[3] for t in hist]
    imp4 = convergence(vals[:4])['improvement']
    tol = imp4 + 1e-9                       # holds at 4 trials (the first batch end >= 4)
    res = tune('feso_smc', 'ideal', 6, train_file, tmp_path / 'rule.yaml', workers=0, seed=3,
               batch=BATCH, progress=False, until_converged=tol, min_trials=4)
    assert res.trials_complete == 4 and res.convergence['converged']
    assert res.convergence['rule'] == {'tol': tol, 'min_trials': 4, 'max_trials': 6}
    assert _trials(res.storage, res.study_name) == hist[:4]
    head = open(res.out_path).read()
    assert '# stop_rule: best cost improved by < ' in head and '# trials_done: 4' in head
    # continued without the rule: the same trials as the uninterrupted study
    more = tune('feso_smc', 'ideal', 6, train_file, tmp_path / 'rule.yaml', storage=res.storage,
                workers=0, seed=3, batch=BATCH, progress=False)
    assert _trials(more.storage, more.study_name) == hist
    if imp4 > 0:                            # a tolerance the history does not meet: the maximum
        res2 = tune('feso_smc', 'ideal', 6, train_file, tmp_path / 'r2.yaml', workers=0, seed=3,
                    batch=BATCH, progress=False, until_converged=imp4 * 0.999, min_trials=4)
        assert res2.trials_complete == 6
        assert res2.convergence['converged'] == convergence(vals, imp4 * 0.999)['converged']
    with pytest.raises(ValueError, match='--until-converged'):
        tune('feso_smc', 'ideal', 6, train_file, tmp_path / 'x.yaml', workers=0,
             until_converged=-1.0, progress=False)


@pytest.mark.parametrize('body, field, reason', [
    ('name: t\ndescription: x\nscenarios: [short_gust_test]\nseed: [0]\n', 'seed', 'unknown field'),
    ('name: t\ndescription: x\nscenarios: [short_gust_test]\nseeds: []\n', 'seeds', 'non-empty'),
    ('name: t\ndescription: x\nscenarios: [short_gust_test]\nsearch_space: per_channel\n',
     'search_space', 'per_loop, per_axis'),
    ('name: t\ndescription: x\nscenarios: [{scenario: nope}]\n', 'scenarios[0].scenario',
     'no such scenario'),
    ('name: t\ndescription: x\nscenarios: [short_gust_test]\ncost: {activity_weigth: 1}\n',
     'cost.activity_weigth', 'did you mean'),
    # a training entry's plant override (issue 22 C): only the rotor lag, a number > 0
    ('name: t\ndescription: x\nscenarios: [{scenario: short_gust_test, plant: {mass_kg: 3}}]\n',
     'scenarios[0].plant.mass_kg', 'unknown field'),
    ('name: t\ndescription: x\nscenarios: [{scenario: short_gust_test, plant: '
     '{flapping_time_constant_s: -0.1}}]\n', 'scenarios[0].plant.flapping_time_constant_s',
     'expected a number > 0'),
    ('name: t\ndescription: x\nscenarios: [{scenario: short_gust_test, plant: '
     '{flapping_time_constant_s: slow}}]\n', 'scenarios[0].plant.flapping_time_constant_s',
     'expected a number > 0'),
    ('name: t\ndescription: x\nscenarios: [{scenario: short_gust_test, plant: 0.1}]\n',
     'scenarios[0].plant', 'expected a mapping'),
    # a training entry's own cost weights (issue 22 E): CostWeights' names, numbers >= 0
    ('name: t\ndescription: x\nscenarios: [short_gust_test, {scenario: short_gust_test, cost: '
     '{attitude_rms_weigth: 0}}]\n', 'scenarios[1].cost.attitude_rms_weigth', 'did you mean'),
    ('name: t\ndescription: x\nscenarios: [{scenario: short_gust_test, cost: '
     '{attitude_max_weight: -1}}]\n', 'scenarios[0].cost.attitude_max_weight',
     'expected a number >= 0'),
    ('name: t\ndescription: x\nscenarios: [{scenario: short_gust_test, cost: 0}]\n',
     'scenarios[0].cost', 'expected a mapping'),
    # a base per type (issue 22 G): keys are controller types or default, values bases
    ('name: t\ndescription: x\nscenarios: [short_gust_test]\nbase_gains: {fesosmc: track6r}\n',
     'base_gains.fesosmc', "unknown controller type 'fesosmc'"),
    ('name: t\ndescription: x\nscenarios: [short_gust_test]\nbase_gains: {smc: 3, '
     'default: tuned5}\n', 'base_gains.smc', 'expected a gain-set name'),
    ('name: t\ndescription: x\nscenarios: [short_gust_test]\nbase_gains: {default: \'\'}\n',
     'base_gains.default', 'expected a gain-set name'),
    ('name: t\ndescription: x\nscenarios: [short_gust_test]\nbase_gains: {}\n',
     'base_gains', 'non-empty mapping'),
    ('name: t\ndescription: x\nscenarios: [short_gust_test]\nbase_gains: [tuned5]\n',
     'base_gains', 'expected a gain-set name'),
    # the loops searched (a cascade re-tuned a stage at a time): known, unique, flown
    ('name: t\ndescription: x\nscenarios: [short_gust_test]\nloops: [rate]\n',
     'loops', 'expected a non-empty list of loops from attitude, velocity, position'),
    ('name: t\ndescription: x\nscenarios: [short_gust_test]\nloops: []\n',
     'loops', 'expected a non-empty list'),
    ('name: t\ndescription: x\nscenarios: [short_gust_test]\nloops: attitude\n',
     'loops', 'expected a non-empty list'),
    ('name: t\ndescription: x\nscenarios: [short_gust_test]\nloops: [attitude, attitude]\n',
     'loops', 'a loop is given twice'),
    ('name: t\ndescription: x\nscenarios: [short_gust_test]\nloops: [attitude, position]\n',
     'loops', 'position: no run of the set flies this loop'),
    # an entry's window: one of its scenario's, starting before the run ends
    ('name: t\ndescription: x\nscenarios: [{scenario: short_gust_test, window: gust}]\n',
     'scenarios[0].window', 'expected a window of scenario short_gust_test (disturbance, '
     'evaluation)'),
    ('name: t\ndescription: x\nscenarios: [{scenario: short_gust_test, duration_s: 0.5, '
     'window: disturbance}]\n', 'scenarios[0].window', 'after the run ends (0.5 s)'),
])
def test_bad_training_set_is_refused_naming_field_and_reason(tmp_path, body, field, reason):
    p = tmp_path / 'bad.yaml'
    p.write_text(body)
    with pytest.raises(SpecError) as ei:
        load_training_set(p)
    assert ei.value.field == field and reason in ei.value.reason


def test_a_per_type_base_gives_each_type_its_own_base_file(tmp_path):
    """``base_gains`` as a mapping (issue 22 G): a type's own entry, else ``default``; a path
    entry is the training file's (relative to it); the study of a type the mapping neither
    names nor defaults is refused before any trial, naming the training file and the type; a
    study started from the mapping flies its type's base (trial 0 is the base file's gains)."""
    from heli_sim_pkg.campaign.tuning import base_gain_path
    shipped = os.path.dirname(gain_file('tuned5', 'smc'))
    (tmp_path / 'mine').mkdir()
    own = tmp_path / 'mine' / 'gains_mine_smc_bl.yaml'
    own.write_text(open(gain_file('tuned5', 'smc_bl')).read())
    p = tmp_path / 'per_type.yaml'
    p.write_text(TRAIN.replace('base_gains: tuned5', 'base_gains: {feso_smc: track6r, smc_bl: '
                               '"mine/gains_mine_{controller}.yaml", default: tuned6}'))
    ts = load_training_set(p)
    assert ts.base_gains == {'feso_smc': 'track6r', 'default': 'tuned6',
                             'smc_bl': str(tmp_path / 'mine' / 'gains_mine_{controller}.yaml')}
    assert base_gain_path(ts.base_gains, 'feso_smc') == gain_file('track6r', 'feso_smc')
    assert base_gain_path(ts.base_gains, 'smc') == gain_file('tuned6', 'smc')
    assert base_gain_path(ts.base_gains, 'smc_bl') == str(own)
    assert os.path.dirname(base_gain_path(ts.base_gains, 'smc')) == shipped
    q = tmp_path / 'no_default.yaml'
    q.write_text(TRAIN.replace('base_gains: tuned5', 'base_gains: {feso_smc: track6r}'))
    with pytest.raises(ValueError, match=r'no_default\.yaml: base_gains: no base for controller '
                                         r'smc \(the mapping names feso_smc and no .default.\)'):
        tune('smc', 'ideal', 1, q, tmp_path / 'g.yaml', workers=0, progress=False)
    assert not (tmp_path / 'g.optuna.db').exists() and not (tmp_path / 'g.yaml').exists()
    res = tune('smc_bl', 'ideal', 1, p, tmp_path / 'h.yaml', workers=0, progress=False)
    assert study_header(res.out_path)['base_gains'] == str(own)
    assert read_gain_doc(res.out_path)['attitude_controller']['ros__parameters']['attitude'] == \
        read_gain_doc(str(own))['attitude_controller']['ros__parameters']['attitude']


def test_a_stage_study_searches_only_its_loops_and_holds_the_others(tmp_path):
    """``loops: [attitude]`` on a set with a trajectory run (a cascade's second stage): the
    space is the attitude loop's groups only, every trial's file keeps the base's velocity and
    position sections value for value, and the attitude loop does move; without the field the
    same set searches all three loops."""
    from heli_sim_pkg.campaign.spec import spec_dir
    helix = spec_dir() / 'scenarios' / 'train_helix_climb_ramp.yaml'
    body = ('name: stage\ndescription: x\nbase_gains: tracklag11r\nsearch_space: per_axis\n'
            f'scenarios:\n  - {{scenario: {helix}, duration_s: 0.4}}\n')
    (tmp_path / 'all.yaml').write_text(body)
    (tmp_path / 'stage.yaml').write_text(body + 'loops: [attitude]\n')
    assert load_training_set(tmp_path / 'all.yaml').loops == ('attitude', 'velocity', 'position')
    ts = load_training_set(tmp_path / 'stage.yaml')
    assert ts.loops == ('attitude',)
    res = tune('smc', 'realistic', 3, ts, tmp_path / 'g.yaml', workers=0, progress=False,
               batch=3)
    assert res.best_params and all(n.startswith('attitude.') for n in res.best_params)
    base = read_gain_doc(gain_file('tracklag11r', 'smc'))
    st = optuna.load_study(study_name=res.study_name, storage=res.storage)
    moved = 0
    for t in st.get_trials():
        doc = apply_multipliers(base, t.params, 'smc', 'x')
        pos = doc['position_controller']['ros__parameters']
        bpos = base['position_controller']['ros__parameters']
        assert pos['position'] == bpos['position'] and pos['velocity'] == bpos['velocity']
        moved += doc['attitude_controller']['ros__parameters']['attitude'] != \
            base['attitude_controller']['ros__parameters']['attitude']
    assert moved == 2                       # trial 0 is the base; the sampled ones move it
    out = read_gain_doc(res.out_path)['position_controller']['ros__parameters']
    assert out['position'] == base['position_controller']['ros__parameters']['position']


def test_the_input_lag_group_is_searched_only_where_the_base_sets_a_lag():
    """``<loop>.input_lag`` (the reduced ESO's input-lag model): in the space of a base whose
    ``input_lag_s`` is nonzero (front9rl_a052u), absent where it is zero or missing (so no
    earlier study's space changed); its multiplier scales the three channels' lags."""
    lagged = read_gain_doc(gain_file('front9rl_a052u', 'feso_smc_ro'))
    plain = read_gain_doc(gain_file('front9rl_a052', 'feso_smc_ro'))
    sp = search_space(lagged, 'feso_smc_ro', ('attitude',))
    assert sp == search_space(plain, 'feso_smc_ro', ('attitude',)) + ['attitude.input_lag']
    doc = apply_multipliers(lagged, {'attitude.input_lag': 0.5}, 'feso_smc_ro', 'x')
    assert doc['attitude_controller']['ros__parameters']['attitude']['input_lag_s'] == \
        [0.034, 0.034, 0.0065]
    for ct in ('smc', 'feso_smc', 'feso_smc_ro'):
        doc = read_gain_doc(gain_file('tracklag9r', ct))
        assert not [n for n in search_space(doc, ct, ('attitude', 'velocity', 'position'), True,
                                            True) if 'input_lag' in n]


def test_an_entrys_window_is_the_only_window_its_cost_reads(tmp_path):
    """``window: disturbance``: the run's terms are that window's statistics (attitude max =
    the largest axis, the campaign headline), computed here from the flown run's own error
    trace; without it the mean over its windows, ``evaluation`` included (the earlier rule)."""
    import numpy as np
    from heli_sim_pkg.run.inprocess import run_scenario
    p = tmp_path / 'w.yaml'
    p.write_text(TRAIN.replace('duration_s: 1.0}', 'duration_s: 2.0, window: disturbance}\n'
                               '  - {scenario: short_gust_test, duration_s: 2.0}'))
    ts = load_training_set(p)
    assert [r['label'] for r in ts.runs] == ['short_gust_test@disturbance/s0',
                                             'short_gust_test/s0']
    text = open(gain_file('tuned5', 'smc')).read()
    win, every = (evaluate_run('smc', text, r['scenario'], r['duration_s'], r.get('window'))
                  for r in ts.runs)
    res = run_scenario(scenario_from_dict(ts.runs[0]['scenario'], 'x'), 'smc',
                       gains=gain_file('tuned5', 'smc'), duration_s=2.0)
    t = np.asarray(res.t_s)
    err = np.degrees(np.abs(np.asarray(res.euler_rad) - np.asarray(res.reference_attitude_rad)))
    sel = (t >= 1.0) & (t < 2.0 + 1e-9)
    assert win['att_max'] == pytest.approx(err[sel].max(), rel=1e-6, abs=1e-9)
    assert every['att_max'] == pytest.approx(
        np.mean([max(v['max_abs'] for v in m['attitude_deg'].values())
                 for m in res.metrics.values()]), rel=1e-12)
    assert every['att_max'] > win['att_max']      # the whole run holds the initial transient


def test_tune_cli_refuses_an_unknown_controller_before_any_trial(train_file, tmp_path):
    out = tmp_path / 'g.yaml'
    p = subprocess.run([sys.executable, '-m', 'heli_sim_pkg.campaign.cli', 'tune', '--controller',
                        'lqr', '--profile', 'ideal', '--trials', '2', '--train', str(train_file),
                        '--workers', '0', '--out', str(out)], capture_output=True, text=True,
                       timeout=120, env=dict(os.environ))
    assert p.returncode == 2
    assert "--controller: unknown controller 'lqr'" in p.stderr
    assert 'feso_smc_ro, pid' in p.stderr        # the registry's types ('pid' since issue 25)
    assert not out.exists() and not (tmp_path / 'g.optuna.db').exists()


def test_shipped_training_sets_load():
    from heli_sim_pkg.campaign.spec import spec_dir
    files = sorted((spec_dir() / 'train').glob('*.yaml'))
    assert {'attitude', 'cascade', 'smoke'} <= {f.stem for f in files}
    for f in files:
        ts = load_training_set(f)
        assert ts.runs and ts.name == f.stem
    assert load_training_set(spec_dir() / 'train' / 'cascade.yaml').loops == \
        ('attitude', 'velocity', 'position')
    assert load_training_set(spec_dir() / 'train' / 'cascade.yaml').search == 'per_loop'
    assert load_training_set(spec_dir() / 'train' / 'track_realistic.yaml').search == 'per_axis'


def test_a_training_entrys_rotor_lag_reaches_its_run_and_its_run_only(tmp_path):
    """The plant override of a training entry (issue 22 C: track_lag_realistic flies one
    scenario at several rotor lags) is in that run's scenario, labelled, and in no other; the
    simulation flies it (a slower rotor gives another cost)."""
    from heli_sim_pkg.campaign.spec import spec_dir
    from heli_sim_pkg.campaign.tuning import evaluate_run, read_text
    from feso_smc_controller_pkg.loops import gain_file
    p = tmp_path / 'lag.yaml'
    p.write_text('name: lag\ndescription: x\nscenarios:\n  - {scenario: short_gust_test, '
                 'duration_s: 0.5}\n  - {scenario: short_gust_test, duration_s: 0.5, '
                 'plant: {flapping_time_constant_s: 0.12}}\n')
    ts = load_training_set(p)
    assert [r['label'] for r in ts.runs] == [
        'short_gust_test/s0', 'short_gust_test+flapping_time_constant_s=0.12/s0']
    assert ts.runs[0]['scenario']['plant'].get('flapping_time_constant_s') is None
    assert ts.runs[1]['scenario']['plant']['flapping_time_constant_s'] == 0.12
    text = read_text(gain_file('tuned5', 'smc'))
    a, b = (evaluate_run('smc', text, r['scenario'], r['duration_s']) for r in ts.runs)
    assert a['error'] is None and b['error'] is None
    assert a['att_max'] != b['att_max'] and a['flown'] == b['flown'] == 1.0
    lagged = load_training_set(spec_dir() / 'train' / 'track_lag_realistic.yaml')
    lags = sorted({r['scenario']['plant'].get('flapping_time_constant_s') or 0.05
                   for r in lagged.runs})       # None: the realistic profile's 0.05 s
    assert lags == [0.025, 0.05, 0.1] and lagged.search == 'per_axis'


# Across machines a study repeats only to rounding (docs/testing.md, "Exact on one machine, close
# across machines"): the TPE sampler draws through numpy's transcendental functions, whose SIMD code
# paths differ in the last ulp between CPUs (numpy's AVX-512 loops against its AVX2 ones gave two of
# optuna6r's 15 multipliers 1 ulp apart, the cost and every gain equal). 1e-9 is ~4.5e6 ulps: room
# for that noise to accumulate over 30 trials and a 16-s closed-loop flight, and far below what any
# real change moves (another trial, seed, base or search space: the multipliers' leading digits; one
# unit in the 7th digit of velocity.k: the cost by 1.2e-7).
STUDY_REL = 1e-9


def _gains_close(got, want, rel):
    """Two gain documents: the same nodes and keys; every list of floats (what the multipliers
    scale) within ``rel``, every other value (scalars, names, flags: copied from the base) equal.
    The gains are written with 7 significant digits, so for them any ``rel`` < 1e-7 is equality."""
    assert set(got) == set(want)
    for node in want:
        g = flatten_params(got[node]['ros__parameters'])
        w = flatten_params(want[node]['ros__parameters'])
        assert set(g) == set(w), node
        for key, v in w.items():
            floats = isinstance(v, list) and all(type(x) is float for x in v)
            assert (g[key] == pytest.approx(v, rel=rel, abs=0.0)) if floats else g[key] == v, \
                (node, key, g[key], v)


def test_the_shipped_realistic_cascade_recipe_reproduces_optuna6r(tmp_path):
    """docs/campaigns.md's recipe on the realistic cascade (train/cascade_realistic.yaml from
    optuna6r_base, 30 trials, seed 7, batch 4) gives the shipped optuna6r: the same study and best
    trial (exact), and within STUDY_REL the cost, its terms and multipliers of that file's header and
    its gains, on the profile it was made on (the estimator's cold start). (Until the base was
    shipped as its own set, the training set started from optuna6r itself, the study's own
    result.)"""
    import json
    from heli_sim_pkg.campaign.spec import spec_dir
    from heli_sim_pkg.aircraft.profile import load_profile
    shipped = gain_file('optuna6r', 'feso_smc')
    header = study_header(shipped)
    # optuna6r was made on the realistic profile as it was before the estimator's converged start
    # (eighth session, docs/sensors.md "The estimator's start"): that profile, the same name
    cold = tmp_path / 'cold' / 'profile_realistic.yaml'
    cold.parent.mkdir()
    text = open(load_profile('realistic').source_path).read()
    assert text.count('initial_gyro_bias: converged') == 1
    cold.write_text(text.replace('initial_gyro_bias: converged', 'initial_gyro_bias: zero'))
    res = tune('feso_smc', str(cold), 30, spec_dir() / 'train' / 'cascade_realistic.yaml',
               tmp_path / 'gains.yaml', workers=0, seed=7, batch=4, progress=False)
    assert res.study_name == header['study']
    assert res.best_trial == int(header['trial'])
    assert res.best_cost == pytest.approx(float(header['cost']), rel=STUDY_REL, abs=0.0)
    want_terms = json.loads(header['cost_terms'])
    assert set(res.terms['weighted']) == set(want_terms)
    for name, v in want_terms.items():   # the zero terms (divergence, limit) must stay 0 exactly
        assert res.terms['weighted'][name] == pytest.approx(v, rel=STUDY_REL, abs=0.0), name
    want = json.loads(header['multipliers'])
    assert set(res.best_params) == set(want)
    assert res.best_params == pytest.approx(want, rel=STUDY_REL, abs=0.0)

    def gains(path):   # the shipped copy was renamed: gain_table 'optuna6r', not tune.sh's name
        doc = read_gain_doc(path)
        for section in doc.values():
            section['ros__parameters'].pop('gain_table')
        return doc
    _gains_close(gains(res.out_path), gains(shipped), STUDY_REL)


def test_a_half_asked_trial_is_told_failed_on_resume(first_study, train_file, tmp_path):
    """A run stopped while a trial's parameters were being suggested (possible before the asks
    were made uninterruptible) left a RUNNING trial with only some parameters: the resumed study
    tells it failed, says so, and goes on (it crashed with a KeyError)."""
    import shutil
    res1, d1 = first_study
    db = tmp_path / 's.db'
    shutil.copy(res1.storage.replace('sqlite:///', ''), db)
    storage = f'sqlite:///{db}'
    st = optuna.load_study(study_name=res1.study_name, storage=storage)
    tr = st.ask()
    first = next(iter(res1.best_params))
    tr.suggest_float(first, MULT_LOW, MULT_HIGH, log=True)      # one of the parameters only
    res = tune('feso_smc', 'ideal', TRIALS + 2, train_file, tmp_path / 'g.yaml', storage=storage,
               workers=0, seed=3, batch=BATCH, progress=False)
    states = [t.state.name for t in optuna.load_study(study_name=res1.study_name,
                                                      storage=storage).get_trials()]
    assert states[TRIALS] == 'FAIL' and states.count('COMPLETE') == TRIALS + 1
    assert res.trials_complete == TRIALS + 1 and os.path.isfile(res.out_path)


@pytest.mark.parametrize('ctype', ['smc', 'smc_bl', 'eso_smc', 'feso_smc', 'feso_smc_gyro',
                                   'feso_smc_ro'])
def test_shipped_track6r_is_its_study_best_trial_on_optuna6r(ctype):
    """gains_track6r_<type>.yaml is what its header says: the header's multipliers (per-axis
    names) applied to the type's optuna6r file, in the study's order (loop, then GROUPS: the
    observer and fuzzy groups both scale the fuzzy delta-beta scales and each rounds to 7
    digits, so the header's sorted order differs in the 7th digit), give its gains exactly
    (Python floats and libm pow: another CPU could only differ at a 7-digit rounding tie); the
    header states the track_realistic training set, the stop rule and whether it was met."""
    import json
    shipped = gain_file('track6r', ctype)
    header = study_header(shipped)
    assert header['controller'] == ctype and header['search_space_rule'] == 'per_axis'
    assert 'train/track_realistic.yaml' in header['training_set']
    assert header['stop_rule'].startswith('best cost improved by < 1 % over the last third')
    assert header['converged'].split(':')[0] in ('True', 'False')
    mult = json.loads(header['multipliers'])
    assert any(n.endswith('.h') for n in mult) and any(n.endswith('.v') for n in mult)
    want = study_gains(header, read_gain_doc(gain_file('optuna6r', ctype)), ctype, 'track6r')
    assert read_gain_doc(shipped) == want
    load_loops(shipped, ctype)


TRACKLAG6R_TYPES = ['smc', 'smc_bl', 'feso_smc_gyro', 'feso_smc_ro']


@pytest.mark.parametrize('ctype', TRACKLAG6R_TYPES)
def test_shipped_tracklag6r_is_its_study_best_trial_on_track6r(ctype):
    """gains_tracklag6r_<type>.yaml (issue 22 C) is what its header says: the header's
    multipliers applied to the type's track6r file in the study's order give its gains exactly
    (as for track6r above); the header names the rotor-lag training set and the stop rule."""
    shipped = gain_file('tracklag6r', ctype)
    assert os.path.basename(shipped) == f'gains_tracklag6r_{ctype}.yaml'
    header = study_header(shipped)
    assert header['controller'] == ctype and header['search_space_rule'] == 'per_axis'
    assert 'train/track_lag_realistic.yaml' in header['training_set']
    assert 'flapping_time_constant_s=0.1' in header['training_runs']
    assert header['stop_rule'].startswith('best cost improved by < 1 % over the last third')
    want = study_gains(header, read_gain_doc(gain_file('track6r', ctype)), ctype, 'tracklag6r')
    assert read_gain_doc(shipped) == want
    load_loops(shipped, ctype)


def test_tracklag6r_is_a_known_set_and_a_type_without_its_file_is_refused():
    """A set of four types is a gain-set name a scenario may ask for; a type it has no file for
    (eso_smc, feso_smc) is refused naming the files looked for, not flown with another set."""
    from heli_sim_pkg.world.scenario import known_gain_sets
    assert 'tracklag6r' in known_gain_sets() and 'track6r' in known_gain_sets()
    for ctype in ('eso_smc', 'feso_smc'):
        with pytest.raises(ValueError, match=f'no gain file for .tracklag6r. / .{ctype}.'):
            gain_file('tracklag6r', ctype)


@pytest.mark.parametrize('ctype', ['smc', 'feso_smc_ro'])
def test_shipped_tracklag7r_is_its_study_best_trial_on_tracklag6rj(ctype):
    """gains_tracklag7r_<type>.yaml (issue 22 D) is what its header says: the header's
    multipliers applied to the type's tracklag6rj file (the tracklag6r file, feso_smc_ro's with
    velocity.jerk_feed_forward on) give its gains exactly; the header names the training set and
    a stop rule met at its 400-trial minimum."""
    base = read_gain_doc(gain_file('tracklag6rj', ctype))
    old = read_gain_doc(gain_file('tracklag6r', ctype))
    vel = lambda d: d['position_controller']['ros__parameters']['velocity']  # noqa: E731
    assert vel(base).pop('jerk_feed_forward', False) is (ctype == 'feso_smc_ro')
    for node in ('attitude_controller', 'position_controller'):
        base[node]['ros__parameters']['gain_table'] = 'tracklag6r'
    assert base == old
    shipped = gain_file('tracklag7r', ctype)
    assert os.path.basename(shipped) == f'gains_tracklag7r_{ctype}.yaml'
    header = study_header(shipped)
    assert header['controller'] == ctype and header['search_space_rule'] == 'per_axis'
    assert 'train/track_lag_jerk_realistic.yaml' in header['training_set']
    assert header['trials_done'] == '400' and header['converged'].startswith('True')
    want = study_gains(header, read_gain_doc(gain_file('tracklag6rj', ctype)), ctype, 'tracklag7r')
    assert read_gain_doc(shipped) == want
    assert (vel(read_gain_doc(shipped)).get('jerk_feed_forward') is True) == (ctype == 'feso_smc_ro')
    load_loops(shipped, ctype)


def test_a_training_entrys_cost_weights_price_its_run_only(tmp_path):
    """An entry's ``cost:`` (issue 22 E: track_lag_judged_realistic prices the trajectory runs
    by position only and the attitude run by attitude) overrides the set's weights for that run
    and no other; the trial cost is the weighted mean of each run's own J, computed here by
    hand from the raw terms."""
    from heli_sim_pkg.campaign.tuning import CostWeights
    p = tmp_path / 'w.yaml'
    p.write_text('name: w\ndescription: x\nscenarios:\n  - {scenario: short_gust_test, weight: 3.0, '
                 'cost: {attitude_rms_weight: 0, attitude_max_weight: 0}}\n'
                 '  - {scenario: short_gust_test}\ncost: {activity_weight: 0.5}\n')
    ts = load_training_set(p)
    a, b = ts.runs
    assert a['cost'] == CostWeights(attitude_rms_weight=0.0, attitude_max_weight=0.0,
                                    activity_weight=0.5)
    assert b['cost'] == ts.cost == CostWeights(activity_weight=0.5)
    assert a['label'] == 'short_gust_test+attitude_rms_weight=0+attitude_max_weight=0/s0'
    assert b['label'] == 'short_gust_test/s0'
    t1 = {'att_rms': 2.0, 'att_max': 6.0, 'pos_rms': 0.0, 'pos_max': 0.0, 'activity': 4.0,
          'limit': 0.0, 'diverged': False, 'flown': 1.0, 'error': None}
    t2 = dict(t1, att_rms=1.0, att_max=3.0, activity=2.0)
    cost, wterms, _raw = trial_cost([t1, t2], ts)
    j1 = 0.5 * 4.0                                # attitude unpriced in run 1
    j2 = 1.0 * 1.0 + 0.5 * 3.0 + 0.5 * 2.0
    assert cost == pytest.approx((3.0 * j1 + 1.0 * j2) / 4.0, rel=1e-12)
    assert wterms['att_max'] == pytest.approx(0.25 * 0.5 * 3.0, rel=1e-12)


def test_the_filter_rule_searches_the_acceleration_filter_where_it_is_nonzero(tmp_path):
    """``search_space: per_axis_filter`` (issue 22 E) is ``per_axis`` plus one multiplier on the
    velocity loop's acceleration_filter_s, only where the base file's τ is nonzero (feso_smc_ro;
    the SMC's raw difference, τ 0, has none); ``per_axis`` is unchanged by it (the tracklag7r
    header's space); the multiplier scales the scalar; a 2-trial study writes it to its file."""
    import json
    loops = ('attitude', 'velocity', 'position')
    ro = read_gain_doc(gain_file('tracklag7r', 'feso_smc_ro'))
    old = search_space(ro, 'feso_smc_ro', loops, per_axis=True)
    assert sorted(old) == sorted(json.loads(study_header(gain_file('tracklag7r', 'feso_smc_ro'))
                                            ['search_space']))
    new = search_space(ro, 'feso_smc_ro', loops, per_axis=True, filters=True)
    assert [n for n in new if n != 'velocity.acceleration_filter'] == old
    assert new.count('velocity.acceleration_filter') == 1
    smc = read_gain_doc(gain_file('tracklag7r', 'smc'))
    assert search_space(smc, 'smc', loops, per_axis=True, filters=True) == \
        search_space(smc, 'smc', loops, per_axis=True)
    vel = lambda d: d['position_controller']['ros__parameters']['velocity']  # noqa: E731
    out = apply_multipliers(ro, {'velocity.acceleration_filter': 0.5}, 'feso_smc_ro', 't')
    assert vel(ro)['acceleration_filter_s'] == 0.02 and vel(out)['acceleration_filter_s'] == 0.01
    assert vel(out)['c'] == vel(ro)['c']
    p = tmp_path / 'f.yaml'
    p.write_text('name: f\ndescription: x\nbase_gains: tracklag7r\nsearch_space: per_axis_filter\n'
                 'scenarios: [{scenario: ../../campaigns/scenarios/train_hover_payload_gust.yaml, '
                 'duration_s: 1.0}]\n'.replace('../../campaigns', str(
                     __import__('heli_sim_pkg.campaign.spec', fromlist=['spec_dir']).spec_dir())))
    res = tune('feso_smc_ro', 'ideal', 2, p, tmp_path / 'g.yaml', workers=0, seed=0, batch=2,
               progress=False)
    head = study_header(res.out_path)
    assert 'velocity.acceleration_filter' in json.loads(head['search_space'])
    m = json.loads(head['multipliers'])['velocity.acceleration_filter']
    assert vel(read_gain_doc(res.out_path))['acceleration_filter_s'] == \
        pytest.approx(0.02 * m, rel=1e-6)
    assert head['search_space_rule'] == 'per_axis_filter'


# The activity-priced sets (issue 22 E-G) and their studies: set -> (types, training set, the
# base set of each type (the training set's base_gains), the activity weight, the velocity loop's
# acceleration_source). One check for every shipped file of them, below.
_ALL_TYPES = ('smc', 'feso_smc_ro', 'eso_smc', 'feso_smc', 'feso_smc_gyro', 'smc_bl', 'pid')
# track_lag_judged_active_realistic's base per type (its base_gains mapping, spelled out here)
_ACTIVE_BASES = {'smc': 'tracklag8r', 'feso_smc_ro': 'tracklag8r', 'eso_smc': 'track6r',
                 'feso_smc': 'track6r', 'feso_smc_gyro': 'tracklag6r', 'smc_bl': 'tracklag6r',
                 'pid': 'tracklag6r'}
TRACKLAG_STUDIES = {
    'tracklag8r': (('smc', 'feso_smc_ro'), 'track_lag_judged_realistic',
                   {'smc': 'tracklag7r', 'feso_smc_ro': 'tracklag7r'}, 0.05, None),
    'tracklag9r': (_ALL_TYPES, 'track_lag_judged_active_realistic', _ACTIVE_BASES, 0.2, None),
    'tracklag10r': (('smc', 'feso_smc_ro'), 'track_lag_judged_active_measured_realistic',
                    {'smc': 'tracklag8rm', 'feso_smc_ro': 'tracklag8rm'}, 0.2, 'measured'),
    # tracklag9r's smc and feso_smc_ro studies resumed to the stop rule (both converged)
    'tracklag11r': (('smc', 'feso_smc_ro'), 'track_lag_judged_active_realistic',
                    {'smc': 'tracklag8r', 'feso_smc_ro': 'tracklag8r'}, 0.2, None),
    # every type's tracklag9r study resumed to the rule (seventh session; smc and feso_smc_ro
    # are tracklag11r's); pid's stopped by hand at 448 trials, not converged
    'tracklag12r': (_ALL_TYPES, 'track_lag_judged_active_realistic', _ACTIVE_BASES, 0.2, None),
    # the same training flown on the profile with the estimator's converged start (ninth
    # session), both types from tracklag12r, both converged
    'conv13r': (('smc', 'feso_smc_ro'), 'track_lag_judged_active_conv_realistic',
                {'smc': 'tracklag12r', 'feso_smc_ro': 'tracklag12r'}, 0.2, None),
    # ... plus a hold through a train of 1-cos gusts at two rotor lags (nine runs)
    'conv14r': (('smc', 'feso_smc_ro'), 'track_lag_judged_active_gusts_realistic',
                {'smc': 'tracklag12r', 'feso_smc_ro': 'tracklag12r'}, 0.2, None),
}
CONVERGED_SETS = {'tracklag11r': ('smc', 'feso_smc_ro'),
                  'tracklag12r': tuple(t for t in _ALL_TYPES if t != 'pid'),
                  'conv13r': ('smc', 'feso_smc_ro'), 'conv14r': ('smc', 'feso_smc_ro')}


@pytest.mark.parametrize('gset,ctype', [(g, c) for g, spec in TRACKLAG_STUDIES.items()
                                        for c in spec[0]])
def test_shipped_tracklag_set_is_its_study_best_trial_on_its_types_base(gset, ctype):
    """gains_<set>_<type>.yaml of tracklag8r (issue 22 E), tracklag9r (22 G: every type, each
    from its own newest set), tracklag10r (22 F: tracklag8rm, the measured acceleration), and
    conv13r / conv14r (ninth session: the converged estimator start) is what its header says:
    the header's multipliers applied, in the study's order (the search space of the base file),
    to the base file its training set names for the type give its gains exactly; the header
    names that training set and base, its activity weight, the filter rule (feso_smc_ro's
    acceleration filter searched, the others' τ 0 not), the judged runs (the training set's
    trajectory runs priced by position only, six or eight, the attitude pulse test last), the
    stop rule and whether the study met it."""
    import json

    from heli_sim_pkg.campaign.spec import spec_dir
    from heli_sim_pkg.campaign.tuning import base_gain_path
    _types, train, bases, activity, acc_source = TRACKLAG_STUDIES[gset]
    ts = load_training_set(spec_dir() / 'train' / f'{train}.yaml')
    base_path = base_gain_path(ts.base_gains, ctype)
    assert base_path == gain_file(bases[ctype], ctype)
    shipped = gain_file(gset, ctype)
    assert os.path.basename(shipped) == f'gains_{gset}_{ctype}.yaml'
    header = study_header(shipped)
    assert header['controller'] == ctype and header['search_space_rule'] == 'per_axis_filter'
    assert f'train/{train}.yaml' in header['training_set']
    assert os.path.basename(header['base_gains']) == os.path.basename(base_path)
    assert json.loads(header['cost_weights'])['activity_weight'] == activity
    runs = json.loads(header['training_runs'])
    assert len(runs) == len(ts.runs) >= 7 and runs[-1] == 'tuned_attitude_gust/s0'
    assert all('+attitude_rms_weight=0+attitude_max_weight=0' in r for r in runs[:-1])
    assert header['stop_rule'].startswith('best cost improved by < 1 % over the last third')
    assert header['converged'].split(':')[0] in (('True',) if ctype in CONVERGED_SETS.get(gset, ())
                                                 else ('True', 'False'))
    base_doc = read_gain_doc(base_path)
    mult = json.loads(header['multipliers'])
    space = search_space(base_doc, ctype, ts.loops, per_axis=True, filters=True)
    assert sorted(space) == sorted(mult)
    assert ('velocity.acceleration_filter' in space) == (ctype == 'feso_smc_ro')
    want = apply_multipliers(base_doc, {n: mult[n] for n in space}, ctype, gset)
    assert read_gain_doc(shipped) == want
    vel = want['position_controller']['ros__parameters'].get('velocity', {})
    assert vel.get('acceleration_source') == acc_source
    load_loops(shipped, ctype)


# The cascade's second stage (seventh session): the attitude loop alone re-tuned through wind.
# set -> (training set, the base set of each type)
STAGE2_STUDIES = {
    'wind12r': ('track_lag_wind_attitude_realistic',
                {'smc': 'tracklag11r', 'feso_smc_ro': 'front9rl_a052'}),
    'wind12ru': ('track_lag_wind_attitude_ulag_realistic',
                 {'smc': 'tracklag11r', 'feso_smc_ro': 'front9rl_a052u'}),
    # repeated from its result while feso_smc_ro's best ended at a range edge
    'wind12rv': ('track_lag_wind_attitude_ulag2_realistic',
                 {'smc': 'wind12ru', 'feso_smc_ro': 'wind12ru'}),
    'wind12rx': ('track_lag_wind_attitude_ulag3_realistic',
                 {'smc': 'wind12rv', 'feso_smc_ro': 'wind12rv'}),
}


@pytest.mark.parametrize('gset,ctype', [(g, c) for g in STAGE2_STUDIES
                                        for c in ('smc', 'feso_smc_ro')])
def test_shipped_stage2_set_is_its_study_best_on_its_base_with_the_outer_loops_held(gset, ctype):
    """gains_<set>_<type>.yaml of a stage-2 study: the header's multipliers (attitude groups
    only) applied to the base its training set names give the file exactly; its velocity and
    position sections are the base's; the header names the set, its ten runs (the last four
    reading their disturbance window) and a study that met the stop rule."""
    import json

    from heli_sim_pkg.campaign.spec import spec_dir
    from heli_sim_pkg.campaign.tuning import base_gain_path
    train, bases = STAGE2_STUDIES[gset]
    ts = load_training_set(spec_dir() / 'train' / f'{train}.yaml')
    assert ts.loops == ('attitude',)
    base_path = base_gain_path(ts.base_gains, ctype)
    assert base_path == gain_file(bases[ctype], ctype)
    shipped = gain_file(gset, ctype)
    header = study_header(shipped)
    assert f'train/{train}.yaml' in header['training_set'] and header['controller'] == ctype
    assert os.path.basename(header['base_gains']) == os.path.basename(base_path)
    assert header['converged'].startswith('True')
    runs = json.loads(header['training_runs'])
    assert len(runs) == 10 and all('@disturbance' in r for r in runs[6:])
    assert not any('@' in r for r in runs[:6])
    base_doc = read_gain_doc(base_path)
    mult = json.loads(header['multipliers'])
    space = search_space(base_doc, ctype, ('attitude',))
    assert sorted(space) == sorted(mult) and all(n.startswith('attitude.') for n in mult)
    lag = base_doc['attitude_controller']['ros__parameters']['attitude'].get('input_lag_s')
    assert ('attitude.input_lag' in space) == (ctype == 'feso_smc_ro' and gset != 'wind12r')
    assert ('attitude.input_lag' in space) == bool(lag and any(lag))
    want = apply_multipliers(base_doc, {n: mult[n] for n in space}, ctype, gset)
    got = read_gain_doc(shipped)
    assert got == want
    pos = lambda d: d['position_controller']['ros__parameters']  # noqa: E731
    assert {k: v for k, v in pos(got).items() if k != 'gain_table'} == \
        {k: v for k, v in pos(base_doc).items() if k != 'gain_table'}
    load_loops(shipped, ctype)


def test_tracklag9r_is_a_known_set():
    """With a file of every type, tracklag9r and tracklag12r (the realistic specs' set) are sets
    a scenario and a campaign spec may name."""
    from heli_sim_pkg.campaign.spec import load_spec
    from heli_sim_pkg.world.scenario import known_gain_sets
    assert {'tracklag9r', 'tracklag12r'} <= set(known_gain_sets())
    for name in ('fair_comparison_realistic', 'fair_comparison_realistic_quick',
                 'fair_comparison_realistic_unseen'):
        assert {r.gains for r in load_spec(name).runs} == {'tracklag12r'}, name


@pytest.mark.parametrize('ctype', ['smc', 'feso_smc_ro'])
def test_tracklag8rm_is_tracklag8r_with_the_measured_acceleration(ctype):
    """gains_tracklag8rm_<type>.yaml (issue 22 F, the base of the tracklag10r studies) is the
    type's tracklag8r file with velocity.acceleration_source: measured and nothing else."""
    old = read_gain_doc(gain_file('tracklag8r', ctype))
    new = read_gain_doc(gain_file('tracklag8rm', ctype))
    vel = new['position_controller']['ros__parameters']['velocity']
    assert vel.pop('acceleration_source') == 'measured'
    assert new == old
    assert load_loops(gain_file('tracklag8rm', ctype), ctype)[0].core.config.acceleration_source \
        == 'measured'


# (set prefix, levels, base set, training file, its sha1, reference smc trial, its activity)
FRONT_SETS = (('front9r', ('a052', 'a055', 'a060', 'a065', 'a070', 'a080', 'a090', 'a100'),
               'tracklag8r', 'track_lag_judged_active_realistic', 'df23b5f84405', 477, '2.194'),
              ('front9rl', ('a052', 'a055'), 'tracklag8r', 'track_lag_judged_active_realistic',
               'df23b5f84405', 477, '2.194'),
              ('front10r', ('a070', 'a080', 'a090', 'a100'), 'tracklag8rm',
               'track_lag_judged_active_measured_realistic', '2b8b3c63aa10', 241, '1.601'),
              # conv13r's studies (the converged estimator start), levels of their smc's best
              ('front13r', ('a040', 'a052'), 'tracklag12r',
               'track_lag_judged_active_conv_realistic', '052fa22d3a26', 493, '2.489'))


@pytest.mark.parametrize('prefix,level,base,train,sha,ref_trial,ref_act',
                         [(p, lv, b, t, h, r, a) for p, lvs, b, t, h, r, a in FRONT_SETS
                          for lv in lvs])
@pytest.mark.parametrize('ctype', ['smc', 'feso_smc_ro'])
def test_shipped_front_sets_are_their_front_trials_on_their_base(ctype, prefix, level, base,
                                                                 train, sha, ref_trial, ref_act):
    """gains_<prefix>_<level>_<type>.yaml (issue 22 H) is what its header says: a trial of the
    type's study exported as a front point, not necessarily the study's best (front9r: the 22 G
    studies, the activity-priced training set from tracklag8r, read at 03:31 UTC; front9rl: the
    same studies read at 04:31 UTC, further on; front10r: 22 F's, the same with
    the measured acceleration from tracklag8rm; front13r: conv13r's studies on the converged
    estimator start, from tracklag12r): the header's multipliers applied in the
    study's order to the type's base file give its gains exactly; its training activity is at
    or below the level's bound (level x the reference SMC trial's: 477 = tracklag9r, 241 =
    tracklag10r, 493 = conv13r)."""
    import json
    import re

    from heli_sim_pkg.world.scenario import known_gain_sets
    name = f'{prefix}_{level}'
    assert name in known_gain_sets()
    shipped = gain_file(name, ctype)
    assert os.path.basename(shipped) == f'gains_{name}_{ctype}.yaml'
    header = study_header(shipped)
    assert header['controller'] == ctype and header['search_space_rule'] == 'per_axis_filter'
    assert header['study'] == f'{ctype}-realistic-{train}-s0'
    assert f'train/{train}.yaml (sha1 {sha})' in header['training_set']
    assert json.loads(header['cost_weights'])['activity_weight'] == 0.2
    assert os.path.basename(header['base_gains']) == f'gains_{base}_{ctype}.yaml'
    trial = int(header['trial'])
    assert header['exported'].startswith(f'trial {trial} (')
    assert header['front_point'].startswith(f"a front point, not the study's best (issue 22 H): "
                                            f'trial {trial},')
    m = re.match(rf'activity <= ([0-9.]+) x the training activity of smc\'s (?:best )?trial '
                 rf'{ref_trial} '
                 rf'\({re.escape(ref_act)} rad/s, .*\) = ([0-9.]+) rad/s;', header['front_level'])
    assert m and float(m.group(1)) == int(level[1:]) / 100
    act = json.loads(header['raw_terms'])['activity']
    assert act <= float(m.group(2)) == pytest.approx(float(m.group(1)) * float(ref_act), rel=1e-3)
    base_doc = read_gain_doc(gain_file(base, ctype))
    space = search_space(base_doc, ctype, ('attitude', 'velocity', 'position'), per_axis=True,
                         filters=True)
    mult = json.loads(header['multipliers'])
    assert sorted(space) == sorted(mult)
    assert read_gain_doc(shipped) == apply_multipliers(base_doc, {n: mult[n] for n in space},
                                                       ctype, name)
    assert read_gain_doc(shipped) == study_gains(header, base_doc, ctype, name)
    load_loops(shipped, ctype)


def test_pick_scores_a_file_as_its_study_scored_it_and_keeps_the_lowest(first_study, train_file,
                                                                        tmp_path):
    """tune_study.py pick (issue 26, tenth session): each candidate's training cost is what a
    study's trial of those gains scored (the study's best file = its best value; the base file =
    trial 0, the enqueued base), the lowest is copied with a line naming every cost, and a
    missing candidate is refused naming it."""
    from heli_sim_pkg.campaign.recipes import pick_best
    res, d = first_study
    study = optuna.load_study(study_name=res.study_name, storage=res.storage)
    base = gain_file('tuned5', 'feso_smc')
    trial0 = next(t for t in study.get_trials() if t.number == 0)
    assert trial0.params == {n: 1.0 for n in trial0.params}          # the base, enqueued
    out = tmp_path / 'pick'
    (ctype, best, costs), = pick_best([str(base), res.out_path], ['feso_smc'], train_file,
                                      'ideal', out, echo=lambda *_: None)
    assert costs[res.out_path] == pytest.approx(res.best_cost, rel=1e-12)
    assert costs[str(base)] == pytest.approx(trial0.value, rel=1e-12)
    want = min(costs, key=costs.get)
    assert best == want
    text = (out / 'gains_feso_smc.yaml').read_text()
    with open(want) as fh:
        src = fh.read()
    assert read_gain_doc(out / 'gains_feso_smc.yaml') == read_gain_doc(want)
    line = next(ln for ln in text.splitlines() if ln.startswith('# picked by'))
    assert f'{res.out_path}: {costs[res.out_path]:.6g}' in line and line.endswith(f'): {want}')
    assert all(ln in text for ln in src.splitlines() if ln.startswith('#'))   # its header kept
    with pytest.raises(ValueError, match=r"--candidates: .*nope_feso_smc.yaml: no such gain file"):
        pick_best([str(tmp_path / 'nope_{controller}.yaml')], ['feso_smc'], train_file, 'ideal',
                  out, echo=lambda *_: None)
