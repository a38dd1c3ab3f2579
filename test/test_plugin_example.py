"""The worked example (issue 25): a controller type from a separate package
(examples/heli_example_controller, installed into a temporary site directory by the test, found
through its entry point) flies a short scenario through the graph over DDS and in process (the
same states, sample for sample), runs in a campaign, and gets its tuner space from its
declaration. Nothing of the testbed is edited for it."""

import os
import subprocess
import sys

import pytest
import yaml

from plugin_site import EXAMPLE, install
from test_graph_run import finish, read_bag, start_run, states


@pytest.fixture(scope='module')
def example_site(tmp_path_factory):
    return install(EXAMPLE, tmp_path_factory.mktemp('site') / 'site')


@pytest.fixture
def with_example(example_site, monkeypatch):
    """The example importable in this process too, and the registry re-read."""
    from feso_smc_controller_pkg.plugins import registry
    monkeypatch.syspath_prepend(str(example_site))
    registry.reload()
    yield example_site
    monkeypatch.undo()
    for m in [m for m in sys.modules if m.startswith('heli_example_controller')]:
        del sys.modules[m]
    registry.reload()


def site_env(env, site):
    env = dict(env)
    env['PYTHONPATH'] = f"{site}{os.pathsep}{env.get('PYTHONPATH', '')}"
    return env


def trajectory_scenario(tmp_path, duration_s=1.0):
    doc = {'name': 'plugin_test', 'description': 'plugin test: the figure-8 start with a pulse',
           'duration_s': duration_s, 'mode': 'trajectory',
           'trajectory': {'type': 'figure8_climb'},
           'disturbances': [{'type': 'pulse', 'start_s': 0.3, 'width_s': 0.3, 'moment_nm': 10.0,
                             'axes': ['x', 'y', 'z']}],
           'initial_state': {'position_ned': [0.0, 0.0, -10.0], 'yaw_deg': 0.0},
           'gains': 'table6', 'seed': 0, 'windows': {'evaluation': [0.0, 'end']}}
    path = tmp_path / 'plugin_test.yaml'
    path.write_text(yaml.safe_dump(doc))
    return path


def test_the_example_is_found_through_its_entry_point(with_example):
    from feso_smc_controller_pkg.core.gains import CONTROLLER_TYPES
    from feso_smc_controller_pkg.loops import gain_file
    from feso_smc_controller_pkg.plugins import registry
    assert 'example_pd' in registry.plugin_names() and 'example_pd' in CONTROLLER_TYPES
    assert not registry.refused()
    # a set without a file of this type takes the type's default, which its package ships
    assert gain_file('table6', 'example_pd') == os.path.join(
        str(with_example), 'heli_example_controller', 'gains_default_example_pd.yaml')


def test_the_example_flies_through_the_graph_and_in_process_the_same(ros_env, tmp_path,
                                                                      with_example):
    from rclpy.serialization import deserialize_message
    from interfaces_pkg.msg import ObserverState
    from heli_sim_pkg.run.inprocess import run_scenario
    scenario = trajectory_scenario(tmp_path)
    code, out = finish(start_run(site_env(ros_env, with_example), scenario, tmp_path / 'g',
                                 controller='example_pd'))
    assert code == 0, out
    bag = read_bag(tmp_path / 'g' / 'bag')
    graph_states = states(bag)
    obs = [deserialize_message(r, ObserverState) for r in bag['/heli/observer/attitude']]
    assert {o.controller_type for o in obs} == {'example_pd'}
    assert [c.name for c in obs[-1].channels] == ['roll', 'pitch', 'yaw']
    res = run_scenario(str(scenario), 'example_pd')
    assert res.loop == 'python' and res.diverged is None and res.crashed is None
    assert res.gains == 'table6'        # the scenario's set; its file: the type's default
    assert len(res.t_s) == len(graph_states) == 201
    for k, m in enumerate(graph_states):
        assert (m.roll, m.pitch, m.yaw) == tuple(res.euler_rad[k]), f'attitude differs at step {k}'
        assert (m.position.x, m.position.y, m.position.z) == tuple(res.position_ned_m[k]), k
    # it flies: within a few cm and a degree of the reference over the second
    pos = res.metrics['evaluation']['position_m']
    assert max(pos[a]['max_abs'] for a in 'xyz') < 0.2, pos
    with pytest.raises(ValueError, match='compiled loop not usable for this run: '
                                         "'example_pd' is a plugin type"):
        run_scenario(str(scenario), 'example_pd', loop='compiled')


def test_the_example_runs_in_a_campaign_beside_a_builtin(tmp_path, example_site):
    spec = {'name': 'plugin_campaign', 'description': 'smc and the example plugin, 2 runs',
            'seed': 3, 'replicates': 1, 'duration_s': 1.0, 'controllers': ['smc', 'example_pd'],
            'gains': ['scenario'], 'profiles': ['ideal'], 'worst_runs': 1,
            'scenarios': [{'scenario': str(trajectory_scenario(tmp_path, 1.0)), 'family': 'f8'}],
            'randomize': [{'name': 'pulse_nm', 'target': 'disturbances[0].moment_nm',
                           'distribution': 'uniform', 'low': 5.0, 'high': 10.0}]}
    sp = tmp_path / 'spec.yaml'
    sp.write_text(yaml.safe_dump(spec))
    env = site_env(os.environ, example_site)
    r = subprocess.run([sys.executable, '-m', 'heli_sim_pkg.campaign.cli', 'campaign', '--spec', str(sp),
                        '--out', str(tmp_path / 'c'), '--workers', '0', '--no-progress'],
                       env=env, capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stdout + r.stderr
    import pyarrow.parquet as pq
    t = pq.read_table(tmp_path / 'c' / 'results.parquet').to_pylist()
    by = {row['controller']: row for row in t}
    assert sorted(by) == ['example_pd', 'smc'], sorted(by)
    assert by['example_pd']['diverged'] in (False, None, '') and \
        by['example_pd']['gains_file'].endswith('gains_default_example_pd.yaml'), by['example_pd']
    # an unknown type in a spec is refused listing the registered ones, the plugin among them
    spec['controllers'] = ['smc', 'lqr']
    sp.write_text(yaml.safe_dump(spec))
    r = subprocess.run([sys.executable, '-m', 'heli_sim_pkg.campaign.cli', 'campaign', '--spec', str(sp),
                        '--out', str(tmp_path / 'd'), '--workers', '0', '--no-progress'],
                       env=env, capture_output=True, text=True, timeout=120)
    assert r.returncode != 0 and 'lqr' in r.stderr and 'example_pd' in r.stderr, r.stderr


def test_a_plugin_only_gain_set_is_a_name_a_scenario_may_give(with_example, tmp_path):
    """Sets only a plugin type has a file of (pid's ``hand`` in this package's config/, the
    example's ``default`` in its own package) pass the scenario validator and fly that file; a
    built-in type on such a set is refused naming the files looked for; a misspelt set is
    refused listing the plugin sets among the known ones."""
    from feso_smc_controller_pkg.loops import gain_file, gain_path
    from heli_sim_pkg.run.inprocess import run_scenario
    from heli_sim_pkg.world.scenario import ScenarioError, known_gain_sets, load_scenario
    sets = known_gain_sets()
    assert {'hand', 'default', 'table6', 'tracklag6r'} <= set(sets), sets
    path = trajectory_scenario(tmp_path, 0.5)
    doc = yaml.safe_load(path.read_text())
    for name, ctype, fname in (('hand', 'pid', 'gains_hand_pid.yaml'),
                               ('default', 'example_pd', 'gains_default_example_pd.yaml')):
        doc['gains'] = name
        path.write_text(yaml.safe_dump(doc))
        sc = load_scenario(path)
        assert sc.gains == name
        assert os.path.basename(gain_path(sc.gains, ctype)) == fname
        r = run_scenario(sc, ctype)
        assert r.diverged is None and r.loop == 'python' and len(r.t_s) == 101, r.diverged
    with pytest.raises(ValueError, match=r"no gain file for 'hand' / 'smc' \(looked for"):
        gain_file('hand', 'smc')
    doc['gains'] = 'hnad'
    path.write_text(yaml.safe_dump(doc))
    with pytest.raises(ScenarioError, match=r"gains: expected a gain-set name from .*\bhand\b.*"
                                            r"got 'hnad'"):
        load_scenario(path)


def test_a_plugins_own_sets_are_known_only_while_it_is_installed():
    from feso_smc_controller_pkg.plugins import registry
    from heli_sim_pkg.world.scenario import known_gain_sets
    registry.reload()
    assert 'example_pd' not in registry.plugin_names()
    sets = known_gain_sets()
    assert 'default' not in sets and 'hand' in sets, sets


def test_the_tuner_takes_the_examples_space_and_ranges_from_its_declaration(with_example):
    from feso_smc_controller_pkg.loops import gain_file, read_gain_doc
    from heli_sim_pkg.campaign.tuning import apply_multipliers, search_ranges, search_space
    doc = read_gain_doc(gain_file('x', 'example_pd'))
    space = search_space(doc, 'example_pd', ('attitude', 'velocity', 'position'))
    assert space == ['attitude.kp', 'attitude.kd', 'position.kp', 'position.kd']  # trims: no tune
    assert search_ranges('example_pd', space) == {n: (0.25, 4.0) for n in space}
    per_axis = search_space(doc, 'example_pd', ('position',), per_axis=True)
    assert per_axis == ['position.kp.h', 'position.kp.v', 'position.kd.h', 'position.kd.v']
    new = apply_multipliers(doc, {'attitude.kp': 2.0, 'position.kd.v': 0.5}, 'example_pd', 't')
    a = new['attitude_controller']['ros__parameters']
    p = new['position_controller']['ros__parameters']
    assert a['attitude']['kp'] == [0.58, 0.78, 1.38] and a['controller_type'] == 'example_pd'
    assert p['position']['kd'] == [1.0, 1.0, 1.0]
    # the file the tuner writes is a valid gain file of the type (its declaration checks it)
    from feso_smc_controller_pkg.core.gains import gains_from_doc
    assert gains_from_doc(new, 'tuned', 'attitude_controller').gains['attitude']['kp'] == \
        (0.58, 0.78, 1.38)


WS = EXAMPLE.parents[1]
TINY_TRAIN = """name: tiny_plugin
description: "test: 1 s of the CI gust scenario for a plugin type"
base_gains: tuned5
seeds: [0]
scenarios:
  - {scenario: short_gust_test, duration_s: 1.0}
"""


def test_tune_sh_tunes_the_example_and_writes_a_file_of_its_type_that_flies(tmp_path,
                                                                             example_site):
    """scripts/tune.sh itself (not only its search space) on the example: 2 trials from the
    type's default file (the set tuned5 has no file of it), the space and ranges its declaration
    gives, a gain file of the type that its declaration validates and that flies in process."""
    train = tmp_path / 'tiny.yaml'
    train.write_text(TINY_TRAIN)
    out = tmp_path / 'g.yaml'
    env = site_env(os.environ, example_site)
    r = subprocess.run(['bash', str(WS / 'scripts' / 'tune.sh'), '--controller', 'example_pd',
                        '--profile', 'ideal', '--trials', '2', '--batch', '2', '--workers', '0',
                        '--train', str(train), '--out', str(out)], env=env, cwd=WS,
                       capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stdout + r.stderr
    assert 'space attitude.kp, attitude.kd' in r.stderr + r.stdout
    header = dict(line[2:].rstrip('\n').split(': ', 1) for line in open(out)
                  if line.startswith('# ') and ': ' in line)
    assert header['controller'] == 'example_pd' and header['trials'] == '2'
    assert header['base_gains'].endswith('gains_default_example_pd.yaml')
    assert header['search_space'] == '{"attitude.kd": [0.25, 4.0], "attitude.kp": [0.25, 4.0]}'
    doc = yaml.safe_load(out.read_text())
    assert doc['attitude_controller']['ros__parameters']['controller_type'] == 'example_pd'
    # the file flies the type in a fresh process (its declaration validates it on load)
    fly = ('import sys; from heli_sim_pkg.run.inprocess import run_scenario; '
           'r = run_scenario("short_gust_test", "example_pd", gains=sys.argv[1], duration_s=0.5); '
           'print(r.loop, r.diverged, r.gains)')
    r = subprocess.run([sys.executable, '-c', fly, str(out)], env=env, capture_output=True,
                       text=True, timeout=120)
    assert r.returncode == 0, r.stderr
    assert r.stdout.split() == ['python', 'None', str(out)], r.stdout


DEMO_SCENARIO = """name: plugin_demo
description: "test: 1 s attitude hold at 5 deg with a 10 N*m moment pulse at 0.4 s"
duration_s: 1.0
mode: attitude
trajectory: {type: attitude_step, target_deg: [5.0, 5.0, 5.0]}
disturbances:
  - {type: pulse, start_s: 0.4, width_s: 0.2, moment_nm: 10.0}
gains: table5
seed: 0
windows: {disturbance: [0.4, 1.0]}
"""


def test_the_demo_flies_the_example_through_the_graph_and_in_its_fair_comparison(
        ros_env, tmp_path, example_site):
    """The demo driver (run_demo.sh's) with the example: its graph run (controller nodes over
    DDS) and a fair-comparison spec that lists it beside smc; both reports name it."""
    import re
    scenario = tmp_path / 'plugin_demo.yaml'
    scenario.write_text(DEMO_SCENARIO)
    spec = tmp_path / 'plugin_fair.yaml'
    spec.write_text(yaml.safe_dump({
        'name': 'plugin_fair', 'description': 'smc and the example plugin, 2 short runs',
        'seed': 3, 'replicates': 1, 'duration_s': 1.0, 'controllers': ['smc', 'example_pd'],
        'reference_controller': 'smc', 'gains': ['scenario'], 'profiles': ['ideal'],
        'worst_runs': 1, 'window': 'disturbance',
        'scenarios': [{'scenario': str(scenario), 'family': 'gust'}],
        'randomize': [{'name': 'pulse_nm', 'target': 'disturbances[0].moment_nm',
                       'distribution': 'uniform', 'low': 5.0, 'high': 15.0}]}))
    out = tmp_path / 'demo'
    env = dict(site_env(ros_env, example_site), MPLBACKEND='Agg')
    r = subprocess.run([sys.executable, '-m', 'heli_sim_pkg.campaign.demo', '--out', str(out),
                        '--scenarios', str(scenario), '--controllers', 'example_pd',
                        '--campaigns', str(spec)], env=env, cwd=WS, capture_output=True,
                       text=True, timeout=600)
    assert r.returncode == 0, r.stdout + r.stderr
    assert (out / 'runs' / 'plugin_demo_example_pd' / 'bag' / 'metadata.yaml').is_file()
    text = (out / 'report.md').read_text()
    rows = [ln for ln in text.splitlines() if ln.startswith('| plugin_demo |')]
    assert [ln.split('|')[2].strip() for ln in rows] == ['example_pd'], rows
    assert '| completed |' in rows[0]
    assert '### `plugin_fair`' in text and '(campaign/plugin_fair/report.md)' in text
    import pyarrow.parquet as pq
    t = pq.read_table(out / 'campaign' / 'plugin_fair' / 'results.parquet').to_pylist()
    assert sorted((row['controller'], row['status']) for row in t) == \
        [('example_pd', 'ok'), ('smc', 'ok')], t
    assert 'example_pd' in (out / 'campaign' / 'plugin_fair' / 'report.md').read_text()
    for link in re.findall(r'\]\(([^)]+)\)', text):
        assert (out / link).exists(), link


def test_pid_flies_the_graph_as_in_process_and_repeats_bit_for_bit(ros_env, tmp_path):
    """The shipped plugin type through the same paths: the controller nodes over DDS, and in
    process twice (a lockstep run repeats bit for bit), on the realistic profile in process."""
    import numpy as np
    from heli_sim_pkg.run.inprocess import run_scenario
    scenario = trajectory_scenario(tmp_path)
    code, out = finish(start_run(ros_env, scenario, tmp_path / 'g', controller='pid'))
    assert code == 0, out
    graph_states = states(read_bag(tmp_path / 'g' / 'bag'))
    res = run_scenario(str(scenario), 'pid')
    assert [(m.roll, m.pitch, m.yaw, m.position.x, m.position.y, m.position.z)
            for m in graph_states] == [tuple(a) + tuple(p) for a, p in
                                       zip(res.euler_rad.tolist(), res.position_ned_m.tolist())]
    a = run_scenario(str(scenario), 'pid', profile='realistic')
    b = run_scenario(str(scenario), 'pid', profile='realistic')
    assert a.diverged is None and a.loop == 'python'
    for f in ('position_ned_m', 'euler_rad', 'command', 'setpoint'):
        assert np.array_equal(getattr(a, f), getattr(b, f)), f
    assert np.array_equal(a.telemetry['roll'], b.telemetry['roll'], equal_nan=True)


@pytest.mark.parametrize('gain_set, base_set, training', [
    ('track6r', 'hand', 'train/track_realistic.yaml'),
    ('tracklag6r', 'track6r', 'train/track_lag_realistic.yaml')])
def test_pids_shipped_studies_are_their_best_trials_on_their_base(gain_set, base_set, training):
    """gains_<set>_pid.yaml is what its header says: the header's multipliers applied to the
    base the training set names (pid's track6r file for tracklag6r: the recipe's own base,
    docs/results.md "pid") give its gains exactly; the header states the training set, the stop
    rule, that it was not converged, and why it was cut."""
    import json

    from feso_smc_controller_pkg.loops import gain_file, load_loops, read_gain_doc
    from heli_sim_pkg.campaign.tuning import apply_multipliers, search_space
    shipped = gain_file(gain_set, 'pid')
    assert os.path.basename(shipped) == f'gains_{gain_set}_pid.yaml'
    header = dict(line[2:].rstrip('\n').split(': ', 1) for line in open(shipped)
                  if line.startswith('# ') and ': ' in line)
    assert header['controller'] == 'pid' and header['search_space_rule'] == 'per_axis'
    assert training in header['training_set']
    assert header['stop_rule'].startswith('best cost improved by < 1 % over the last third')
    assert header['converged'].startswith('False')
    assert os.path.basename(header['base_gains']) == f'gains_{base_set}_pid.yaml'
    base = read_gain_doc(gain_file(base_set, 'pid'))
    mult = json.loads(header['multipliers'])
    space = search_space(base, 'pid', ('attitude', 'velocity', 'position'), per_axis=True)
    assert sorted(space) == sorted(mult) and all(0.25 <= m <= 4.0 for m in mult.values())
    want = apply_multipliers(base, {n: mult[n] for n in space}, 'pid', gain_set)
    got = read_gain_doc(shipped)
    for doc in (want, got):      # the label only (track6r's file kept the study's own)
        for node in doc.values():
            node['ros__parameters'].pop('gain_table')
    assert got == want
    load_loops(shipped, 'pid')
    if gain_set == 'tracklag6r':     # issue 25 C: the study run again, 256 trials (cut)
        assert header['cut'].startswith('stopped by hand') and 'x16 of the hand set' in header['cut']
        assert header['trials_done'] == '256' and header['trial'] == '180'
