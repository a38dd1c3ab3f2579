"""Tests of heli_sim_pkg.world.scenario and scenario_cli: shipped files, every validation error, CLI."""

import json
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import yaml

from heli_sim_pkg.world.scenario import ScenarioError, list_scenarios, load_scenario, scenario_dir

REPO = Path(__file__).resolve().parents[2]
PAPER = ('paper_attitude_gust', 'paper_attitude_payload', 'paper_figure8')

BASE = {
    'name': 'case', 'description': 'a test case', 'duration_s': 10.0, 'mode': 'attitude',
    'trajectory': {'type': 'attitude_step', 'target_deg': [5, 5, 5]},
    'disturbances': [{'type': 'pulse', 'start_s': 5.0, 'width_s': 1.0, 'moment_nm': 10.0},
                     {'type': 'payload_step', 'start_s': 6.0}],
    'gains': 'table5', 'seed': 0, 'windows': {'disturbance': [5.0, 8.0]},
}


def _write(tmp_path, data, name='case'):
    p = tmp_path / f'{name}.yaml'
    p.write_text(yaml.safe_dump(data) if isinstance(data, dict) else data)
    return p


def _mod(**changes):
    d = json.loads(json.dumps(BASE))
    for k, v in changes.items():
        d[k] = v
    return d


def test_all_shipped_scenarios_load_and_build():
    names = [n for n, _ in list_scenarios()]
    assert set(PAPER) | {'spray_dryden_hover', 'short_gust_test'} <= set(names)
    for name in names:
        sc = load_scenario(name)
        assert sc.name == name and sc.description and '\n' not in sc.description
        sched = sc.make_disturbance_schedule()
        sched.sample(0.5 * sc.duration_s)
        ref = sc.make_trajectory()
        assert hasattr(ref, 'sample_attitude' if sc.mode == 'attitude' else 'sample')
        assert sc.windows['evaluation'] == (0.0, sc.duration_s)


def test_paper_scenarios_apply_what_the_paper_says():
    g = load_scenario('paper_attitude_gust')
    s = g.make_disturbance_schedule()
    np.testing.assert_array_equal(s.sample(5.0).moment_body_nm, [10, 10, 10])
    assert np.all(s.sample(6.0).moment_body_nm == 0) and g.gains == 'table5'
    assert g.windows['disturbance'] == (5.0, 8.0) and g.duration_s == 10.0
    att = g.make_trajectory().sample_attitude(0.0)
    assert att.roll_rad == pytest.approx(np.radians(5)) and att.yaw_rad == pytest.approx(np.radians(5))
    p = load_scenario('paper_attitude_payload').make_disturbance_schedule().sample(5.0)
    assert p.mass_override_kg == 15.0
    np.testing.assert_allclose(p.inertia_override_kg_m2, [0.42, 0.57, 0.91])
    f8 = load_scenario('paper_figure8')
    s = f8.make_disturbance_schedule()
    assert f8.gains == 'table6' and f8.duration_s == 60.0 and f8.mode == 'trajectory'
    np.testing.assert_array_equal(s.sample(14.99).moment_body_nm, [10, 10, 10])
    assert np.all(s.sample(15.0).moment_body_nm == 0)
    assert s.sample(19.99).mass_override_kg is None and s.sample(20.0).mass_override_kg == 15.0
    assert f8.windows['disturbance'] == (5.0, 17.0) and f8.windows['payload'] == (20.0, 60.0)


def test_scenario_is_frozen_and_dumps_to_json():
    sc = load_scenario('paper_figure8')
    with pytest.raises(Exception):
        sc.duration_s = 5.0
    with pytest.raises(TypeError):
        sc.trajectory['period_s'] = 1.0
    d = json.loads(json.dumps(sc.to_dict()))
    assert d['trajectory']['type'] == 'figure8_climb' and d['windows']['payload'] == [20.0, 60.0]


def test_scenario_dir_is_the_source_checkout():
    assert scenario_dir() == REPO / 'heli_sim_pkg' / 'scenarios'


def test_valid_base_case_loads(tmp_path):
    sc = load_scenario(_write(tmp_path, BASE))
    assert sc.disturbances[0]['axes'] == ('x', 'y', 'z')


@pytest.mark.parametrize('data, field, reason', [
    (_mod(colour='red'), 'colour', 'unknown field'),
    (_mod(initial_state={'yaw_rad': 0.1}), 'initial_state.yaw_rad', 'degrees'),
    (_mod(trajectory={'type': 'attitude_step', 'target': [5, 5, 5]}), 'trajectory.target',
     'unknown field'),
    (_mod(disturbances=[{'type': 'pulse', 'start_s': 5, 'width_s': 1, 'moment_nm': 1, 'gain': 2}]),
     'disturbances[0].gain', 'unknown field'),
    (_mod(duration_s='10 s'), 'duration_s', 'expected a finite number'),
    (_mod(duration_s=True), 'duration_s', 'expected a finite number'),
    (_mod(seed=1.5), 'seed', 'integer'),
    (_mod(duration_s=-10.0), 'duration_s', 'must be >'),
    (_mod(disturbances=[{'type': 'pulse', 'start_s': 5, 'width_s': -1, 'moment_nm': 10}]),
     'disturbances[0].width_s', 'must be > 0'),
    (_mod(disturbances=[{}, {'type': 'pulse', 'start_s': 5, 'width_s': 0, 'moment_nm': 10}]),
     'disturbances[0].type', 'unknown event type'),
    (_mod(disturbances=[{'type': 'pulse', 'start_s': 5, 'width_s': 1, 'moment_nm': 10},
                        {'type': 'pulse', 'start_s': 5, 'width_s': -2, 'moment_nm': 10}]),
     'disturbances[1].width_s', 'must be > 0'),
    (_mod(windows={'late': [8.0, 12.0]}), 'windows.late', 'outside the run'),
    (_mod(windows={'back': [6.0, 5.0]}), 'windows.back', 'must be < end'),
    (_mod(windows={'neg': [-1.0, 5.0]}), 'windows.neg', 'outside the run'),
    (_mod(disturbances=[{'type': 'payload_ramp', 'start_s': 2, 'flow_rate_kg_s': 1.0},
                        {'type': 'payload_step', 'start_s': 6}]),
     'disturbances[1].start_s', 'overlap'),
    (_mod(disturbances=[{'type': 'pulse', 'start_s': 12, 'width_s': 1, 'moment_nm': 10}]),
     'disturbances[0].start_s', 'after the end of the run'),
    (_mod(disturbances=[{'type': 'steady_wind', 'wind_ned_m_s': [1, 0, 0], 'end_s': 11}]),
     'disturbances[0].end_s', 'after the end of the run'),
    (_mod(trajectory={'type': 'spiral'}), 'trajectory.type', 'unknown trajectory type'),
    (_mod(disturbances=[{'type': 'tornado'}]), 'disturbances[0].type', 'unknown event type'),
    (_mod(mode='trajectory'), 'trajectory.type', "only valid with mode 'attitude'"),
    (_mod(mode='position'), 'mode', 'expected one of'),
    (_mod(gains='table7'), 'gains', 'gain-set name'),
    (_mod(name='other'), 'name', 'must equal the file name'),
    (_mod(rates={'attitude_rate_hz': 2000, 'physics_rate_hz': 1000}), 'rates.attitude_rate_hz',
     'faster than'),
    (_mod(rates={'physics_rate_hz': -5}), 'rates.physics_rate_hz', 'must be >'),
    (_mod(plant={'aircraft': 'nowhere.yaml'}), 'plant.aircraft', 'file not found'),
    (_mod(plant={'flapping_time_constant_s': -0.01}), 'plant.flapping_time_constant_s', 'must be >='),
    ({k: v for k, v in BASE.items() if k != 'gains'}, 'gains', 'required field is missing'),
])
def test_validation_errors_name_file_field_and_reason(tmp_path, data, field, reason):
    path = _write(tmp_path, data)
    with pytest.raises(ScenarioError) as info:
        load_scenario(path)
    err = info.value
    assert err.file == str(path) and err.field == field, str(err)
    assert reason in err.reason, str(err)
    assert str(err).startswith(f'{path}: {field}: ')


def test_yaml_syntax_and_duplicate_keys_are_refused(tmp_path):
    with pytest.raises(ScenarioError, match='duplicate key'):
        load_scenario(_write(tmp_path, 'name: case\nname: case\n'))
    with pytest.raises(ScenarioError, match='YAML error'):
        load_scenario(_write(tmp_path, 'name: [unclosed\n'))
    with pytest.raises(ScenarioError, match='no such scenario file'):
        load_scenario('does_not_exist')


def _cli(*args):
    env = dict(os.environ)
    env['PYTHONPATH'] = os.pathsep.join(str(REPO / p) for p in
                                        ('heli_sim_pkg', 'trajectory_pkg', 'feso_smc_controller_pkg'))
    return subprocess.run([sys.executable, '-m', 'heli_sim_pkg.world.scenario_cli', *args],
                          capture_output=True, text=True, env=env, timeout=60)


def test_cli_list_validate_dump_exit_codes(tmp_path):
    r = _cli('--list')
    assert r.returncode == 0
    lines = r.stdout.splitlines()
    for name in PAPER:
        assert any(line.startswith(name + ' ') for line in lines)
    assert _cli('--validate', 'paper_figure8').returncode == 0
    bad = _write(tmp_path, _mod(duration_s=-1.0))
    r = _cli('--validate', str(bad))
    assert r.returncode != 0 and 'duration_s' in r.stderr and str(bad) in r.stderr
    r = _cli('--dump', 'paper_attitude_gust')
    assert r.returncode == 0 and json.loads(r.stdout)['gains'] == 'table5'
    assert _cli().returncode != 0  # usage error


def test_cli_list_into_a_reader_that_closes_early_ends_quietly():
    """`scenario_cli --list | head -1`: the reader closes the pipe after one line; the CLI ends with
    exit 0 and no traceback (it printed a BrokenPipeError before)."""
    env = dict(os.environ)
    env['PYTHONPATH'] = os.pathsep.join(str(REPO / p) for p in
                                        ('heli_sim_pkg', 'trajectory_pkg', 'feso_smc_controller_pkg'))
    env['PYTHONUNBUFFERED'] = '1'   # every line written at once, so the later ones meet the closed pipe
    proc = subprocess.Popen([sys.executable, '-m', 'heli_sim_pkg.world.scenario_cli', '--list'],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, env=env)
    first = proc.stdout.readline()
    proc.stdout.close()          # as `head -1` does once it has its line
    err = proc.stderr.read().decode()
    assert proc.wait(timeout=60) == 0, err
    assert first.strip() and 'Traceback' not in err and 'BrokenPipe' not in err, err


def test_run_ids_and_parameter_files_never_hand_rcl_a_number_for_a_string(tmp_path):
    """rcl's parameter parser types a plain scalar as a bool, integer or double before a string:
    a run id such as 510876e5 (8 random hex digits, about 1 draw in 27) was read as 5.10876e10
    and every node refused it. New ids never read as a number, and params.yaml quotes any string
    that would (the graph test starts a whole graph with that id)."""
    import yaml
    from heli_sim_pkg.run.experiment import _reads_as_non_string, new_run_id, write_params_file
    for text in ('510876e5', '12345678', '1e3', 'true', 'Off', '.inf', '00012'):
        assert _reads_as_non_string(text), text
    for text in ('abc', 'deadbeef', '51087e5f', 'ned', ''):
        assert not _reads_as_non_string(text), text
    ids = {new_run_id() for _ in range(3000)}
    assert all(len(i) == 8 and int(i, 16) >= 0 and not _reads_as_non_string(i) for i in ids)
    path = tmp_path / 'params.yaml'
    write_params_file({'trajectory': {'run_id': '510876e5', 'frame_id': 'ned', 'rate': 1.5}}, path)
    text = path.read_text()
    assert "run_id: '510876e5'" in text and 'frame_id: ned' in text, text
    assert yaml.safe_load(text)['trajectory']['ros__parameters']['run_id'] == '510876e5'


def test_graph_layout_composed_by_default_in_both_modes_separate_on_request(tmp_path):
    """Both modes run composed unless --separate (realtime too since issue 29: each composed
    process at the highest realtime level of its nodes, the attitude loop served first)."""
    from heli_sim_pkg.run.experiment import (COMPOSED, NODES, REALTIME_FIFO, REALTIME_NICE,
                                             group_priority, prepare_graph)
    sc = load_scenario('paper_attitude_gust')
    assert prepare_graph(sc, 'smc', 'lockstep', tmp_path / 'a').compose is True
    assert prepare_graph(sc, 'smc', 'lockstep', tmp_path / 'b', compose=False).compose is False
    assert prepare_graph(sc, 'smc', 'realtime', tmp_path / 'c').compose is True
    assert prepare_graph(sc, 'smc', 'realtime', tmp_path / 'd', compose=False).compose is False
    assert prepare_graph(sc, 'smc', 'realtime', tmp_path / 'e', compose=True).compose is True
    # a composed process's level is its highest node's; a node's own is unchanged
    assert [group_priority(g, REALTIME_FIFO) for g in ('heli_sim', 'flight_computer', 'environment')] \
        == [70, 60, 40]
    assert group_priority('flight_computer', REALTIME_NICE) == -15
    assert group_priority('environment', REALTIME_NICE) == -5
    assert group_priority('position_controller', REALTIME_FIFO) == 50
    assert COMPOSED['flight_computer'][0] == 'attitude_controller'
    # the composed processes hold every answering node once
    assert sorted(n for group in COMPOSED.values() for n in group) == sorted(
        n for n in NODES if n not in ('heli_sim', 'recorder'))
    r = subprocess.run([sys.executable, '-m', 'heli_sim_pkg.run.experiment', '--scenario',
                        'paper_attitude_gust', '--compose', '--separate', '--out', str(tmp_path / 'f')],
                       capture_output=True, text=True)
    assert r.returncode == 2 and 'not allowed with argument' in r.stderr, r.stderr
    assert not (tmp_path / 'f').exists()
