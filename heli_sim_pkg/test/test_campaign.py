"""Monte Carlo campaigns (heli_sim_pkg.campaign, scripts/run_campaign.sh): bad specs refused before
any run, serial == distributed tables, a killed worker loses no row, SIGINT then resume reruns
nothing finished, the report and its worst-run scenario files.

Kept short (1.5 s runs; 2 cores shared with other work).
"""

import json
import math
import os
import signal
import subprocess
import sys
import time

import pytest
import yaml

from heli_sim_pkg.campaign import (SpecError, list_specs, load_spec, read_table, run_campaign,
                                   spec_from_dict, write_report)
from heli_sim_pkg.campaign.runner import VOLATILE_COLUMNS
from heli_sim_pkg.run.inprocess import run_scenario
from heli_sim_pkg.world.scenario import load_scenario

SPEC = {
    'name': 'test_twenty', 'description': 'test: 20 runs of 1.5 s',
    'seed': 5, 'replicates': 10, 'duration_s': 1.5, 'window': 'disturbance',
    'controllers': ['smc', 'feso_smc'], 'gains': ['scenario'], 'profiles': ['ideal'],
    'worst_runs': 1,
    'scenarios': [{'scenario': 'short_gust_test', 'family': 'gust'}],
    'randomize': [
        {'name': 'moment_nm', 'target': 'disturbances[0].moment_nm', 'distribution': 'uniform',
         'low': 5.0, 'high': 15.0},
        {'name': 'start_s', 'target': 'disturbances[0].start_s', 'distribution': 'uniform',
         'low': 1.0, 'high': 1.2},
        {'name': 'axes', 'target': 'disturbances[0].axes', 'distribution': 'choice',
         'values': [['x'], ['y'], ['x', 'y', 'z']]},
        {'name': 'flap_s', 'target': 'plant.flapping_time_constant_s',
         'distribution': 'loguniform', 'low': 0.004, 'high': 0.01},
    ],
}


def _rows(table):
    """Rows without the volatile columns (NaN compared as equal)."""
    keep = [c for c in table.column_names if c not in VOLATILE_COLUMNS]
    out = []
    for r in table.select(keep).to_pylist():
        out.append({k: ('nan' if isinstance(v, float) and math.isnan(v) else v) for k, v in r.items()})
    return out


@pytest.fixture(scope='module')
def spec():
    return spec_from_dict(SPEC, 'test_twenty')


@pytest.fixture(scope='module')
def serial_dir(spec, tmp_path_factory):
    d = tmp_path_factory.mktemp('serial')
    run_campaign(spec, d, scheduler='serial', progress=False)
    return d


@pytest.fixture(scope='module')
def client():
    from distributed import Client, LocalCluster
    with LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                      dashboard_address=':0') as cluster, Client(cluster) as c:
        yield c


def test_spec_expands_to_paired_draws(spec):
    assert len(spec.runs) == 20
    by = {}
    for r in spec.runs:
        by.setdefault((r.label, r.replicate), []).append(r)
    for cell in by.values():       # every controller flies the same drawn scenario
        assert len(cell) == 2
        assert cell[0].params == cell[1].params and cell[0].seed == cell[1].seed
        assert cell[0].scenario['disturbances'] == cell[1].scenario['disturbances']
    draws = [r.params['param_moment_nm'] for r in spec.runs[::2]]
    assert len(set(draws)) == 10 and all(5.0 <= x < 15.0 for x in draws)
    assert all(0.004 <= r.params['param_flap_s'] <= 0.01 for r in spec.runs)
    # a pure function of the spec: the same draws again, and a new controller changes none
    again = spec_from_dict(dict(SPEC, controllers=['smc', 'eso_smc', 'feso_smc']), 'x')
    assert [r.params for r in again.runs if r.controller == 'smc'] == \
        [r.params for r in spec.runs if r.controller == 'smc']


def test_one_draw_into_several_fields():
    """A list target sets the same draw into every field it names (and only one column)."""
    sp = spec_from_dict(dict(SPEC, randomize=[
        {'name': 'both', 'target': ['disturbances[0].moment_nm', 'disturbances[0].width_s'],
         'distribution': 'uniform', 'low': 1.0, 'high': 2.0}]), 'x')
    vals = set()
    for r in sp.runs:
        ev = r.scenario['disturbances'][0]
        assert ev['moment_nm'] == ev['width_s'] == r.params['param_both']
        vals.add(ev['moment_nm'])
    assert len(vals) == 10


def test_unseen_figure8_starts_its_path_where_the_aircraft_starts():
    """fair_comparison_realistic_unseen draws the start height of the aircraft and of the
    figure-8 together (drawn apart, each run's headline error was the climb to the path)."""
    sp = load_spec('fair_comparison_realistic_unseen', controllers=['smc'])
    runs = [r for r in sp.runs if r.family == 'figure8_slow_rotor_all_axes']
    assert len(runs) == 20
    heights = set()
    for r in runs:
        start = r.scenario['initial_state']['position_ned']
        assert r.scenario['trajectory']['start_ned'] == start
        heights.add(start[2])
        assert -40.0 <= start[2] <= -5.0
    assert len(heights) == 20


def test_dask_tasks_are_draws_and_keep_every_run_once_in_order(spec):
    """One Dask task per draw (its controllers share the drawn scenario's tables), capped so
    that every worker gets two tasks or more."""
    from heli_sim_pkg.campaign.runner import draw_chunks
    runs = list(spec.runs)                       # 10 draws x (smc, feso_smc)
    for workers, size in ((1, 2), (2, 2), (8, 2), (20, 1)):
        chunks = draw_chunks(runs, workers)
        assert [r.run_id for c in chunks for r in c] == [r.run_id for r in runs]
        assert {len(c) for c in chunks} == {size}
        for c in chunks:
            assert len({(r.replicate, r.label) for r in c}) == 1
    assert [len(c) for c in draw_chunks(runs[1:], 1)] == [1] + [2] * 9     # a resumed todo
    assert draw_chunks([], 2) == []


def test_dask_tasks_are_draws_with_two_profiles():
    """Issue 24: with two profiles the spec's order alternates the profiles innermost; a task
    is still one draw (both profiles' runs of it: 1224 runs -> 102 tasks on 2 workers, as the
    one-profile spec's 612 -> 102), never one run per task."""
    from heli_sim_pkg.campaign.runner import draw_chunks
    one = load_spec('fair_comparison_realistic')
    two = load_spec('fair_comparison_realistic', profiles=['realistic', 'ideal'])
    assert len(two.runs) == 2 * len(one.runs)
    chunks = draw_chunks(list(two.runs), 2)
    assert len(chunks) == len(draw_chunks(list(one.runs), 2)) == 102
    assert sorted(r.index for c in chunks for r in c) == [r.index for r in two.runs]
    for c in chunks:
        assert len({(r.family, r.label, r.replicate) for r in c}) == 1
        assert {r.profile for r in c} == {'realistic', 'ideal'}
        assert [r.index for r in c] == sorted(r.index for r in c)
    # a cap below a draw's size splits it, in order (a draw's size follows the spec's
    # controller list: 2 profiles x its types and gain sets)
    per_draw = len(two.runs) // 102
    first_two = list(two.runs)[:2 * per_draw]
    assert len({(r.family, r.label, r.replicate) for r in first_two}) == 2
    cap = -(-len(first_two) // 6)              # ceil(n / (2 workers' chunks x 3 workers))
    assert cap < per_draw
    small = draw_chunks(first_two, 3)
    one_draw = [cap] * (per_draw // cap) + ([per_draw % cap] if per_draw % cap else [])
    assert [len(c) for c in small] == one_draw * 2
    assert [r.index for c in small for r in c] == list(range(2 * per_draw))


def test_distributed_table_equals_the_serial_table(spec, serial_dir, client, tmp_path):
    t_serial = read_table(serial_dir)
    assert t_serial.num_rows == 20
    assert set(t_serial.column('status').to_pylist()) == {'ok'}
    for col in ('scenario', 'controller', 'profile', 'gains', 'seed', 'diverged',
                'attitude_max_abs_error_deg_roll', 'attitude_max_abs_error_deg_pitch',
                'attitude_max_abs_error_deg_yaw', 'position_max_abs_error_m_x',
                'position_max_abs_error_m_y', 'position_max_abs_error_m_z',
                'tv_per_s_collective', 'tv_per_s_lon', 'tv_per_s_lat', 'tv_per_s_tail',
                'wall_time_s', 'param_moment_nm', 'param_axes'):
        assert col in t_serial.column_names, col
    assert all(math.isnan(x) for x in t_serial.column('position_max_abs_error_m_x').to_pylist())
    assert all(x > 0 for x in t_serial.column('tv_per_s_lat').to_pylist())
    # by address, as --scheduler tcp://HOST:PORT does
    run_campaign(spec, tmp_path, scheduler=client.scheduler.address, progress=False)
    assert _rows(read_table(tmp_path)) == _rows(t_serial)


def test_a_killed_worker_loses_no_row(spec, serial_dir, client, tmp_path):
    pids = client.run(os.getpid)
    killed = []

    def kill_one(row):
        if not killed:
            addr, pid = sorted(pids.items())[0]
            os.kill(pid, signal.SIGKILL)
            killed.append(addr)

    run_campaign(spec, tmp_path, scheduler=client, progress=False, on_row=kill_one)
    assert killed
    t = read_table(tmp_path)
    assert t.num_rows == 20 and set(t.column('status').to_pylist()) == {'ok'}
    assert _rows(t) == _rows(read_table(serial_dir))
    client.wait_for_workers(2, timeout=60)


def test_resume_after_sigint_reruns_no_finished_row(spec, serial_dir, tmp_path):
    spec_file = tmp_path / 'spec.yaml'
    spec_file.write_text(yaml.safe_dump(SPEC))
    out = tmp_path / 'out'
    cmd = [sys.executable, '-m', 'heli_sim_pkg.campaign.cli', 'campaign', '--spec', str(spec_file),
           '--out', str(out), '--workers', '1', '--no-progress', '--no-report']
    p = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    try:
        deadline = time.monotonic() + 240
        while time.monotonic() < deadline:
            parts = list((out / 'parts').glob('*.parquet')) if (out / 'parts').is_dir() else []
            if len(parts) >= 3 or p.poll() is not None:
                break
            time.sleep(0.05)
        p.send_signal(signal.SIGINT)
        _, err = p.communicate(timeout=120)
    finally:
        if p.poll() is None:
            p.kill()
            p.wait()
    assert p.returncode == 130, err
    assert 'run the same command again to resume' in err
    first = read_table(out)
    n = first.num_rows
    assert 3 <= n < 20
    assert not list((out / 'parts').glob('*.parquet'))     # merged into results.parquet
    walls = dict(zip(first.column('run_id').to_pylist(), first.column('wall_time_s').to_pylist()))
    seen = []
    run_campaign(load_spec(spec_file), out, scheduler='serial', progress=False,
                 on_row=lambda r: seen.append(r['run_id']))
    assert len(seen) == 20 - n and not set(seen) & set(walls)
    t = read_table(out)
    assert t.num_rows == 20
    after = dict(zip(t.column('run_id').to_pylist(), t.column('wall_time_s').to_pylist()))
    assert all(after[k] == v for k, v in walls.items())     # the finished rows were kept as is
    assert _rows(t) == _rows(read_table(serial_dir))
    # once complete, a resume runs nothing
    seen.clear()
    run_campaign(load_spec(spec_file), out, scheduler='serial', progress=False,
                 on_row=lambda r: seen.append(r))
    assert seen == []


def test_a_directory_of_another_spec_is_refused(serial_dir):
    other = spec_from_dict(dict(SPEC, seed=6), 'other')
    with pytest.raises(ValueError, match='another definition'):
        run_campaign(other, serial_dir, scheduler='serial', progress=False)


def test_a_run_that_cannot_start_refuses_the_campaign_before_any_run(tmp_path):
    bad_gains = tmp_path / 'bad_gains.yaml'
    bad_gains.write_text('attitude_controller:\n  ros__parameters:\n    controller_type: smc\n')
    sp = spec_from_dict(dict(SPEC, replicates=1, controllers=['smc'],
                             gains=[str(bad_gains)]), 'failing', base_dir=tmp_path)
    with pytest.raises(SpecError) as ei:
        run_campaign(sp, tmp_path / 'out', scheduler='serial', progress=False)
    assert ei.value.field == 'gains' and 'cannot start' in ei.value.reason
    assert 'missing parameter' in ei.value.reason
    assert not (tmp_path / 'out').exists()
    # the short_gust_test runs at 500 Hz: the realistic profile (200 Hz IMU, 5 ms delay) refuses it
    sp = spec_from_dict(dict(SPEC, replicates=1, profiles=['realistic']), 'x')
    with pytest.raises(SpecError) as ei:
        run_campaign(sp, tmp_path / 'out2', scheduler='serial', progress=False)
    assert ei.value.field == 'profiles' and 'not a whole number of state steps' in ei.value.reason


def test_a_failed_run_is_a_row_with_its_reason(tmp_path):
    bad_gains = tmp_path / 'bad_gains.yaml'
    bad_gains.write_text('attitude_controller:\n  ros__parameters:\n    controller_type: smc\n')
    sp = spec_from_dict(dict(SPEC, replicates=1, controllers=['smc'],
                             gains=[str(bad_gains)]), 'failing', base_dir=tmp_path)
    run_campaign(sp, tmp_path / 'out', scheduler='serial', progress=False, check=False)
    row = read_table(tmp_path / 'out').to_pylist()[0]
    assert row['status'] == 'error' and 'missing parameter' in row['error']
    write_report(tmp_path / 'out')
    assert 'Failed runs' in (tmp_path / 'out' / 'report.md').read_text()


def test_report_and_worst_run_scenario_reproduces_the_run(serial_dir):
    path = write_report(serial_dir)
    md = path.read_text()
    assert '## Family `gust`' in md and 'Paired against `smc`' in md
    assert (serial_dir / 'figures' / 'gust_error_effort.png').stat().st_size > 1000
    worst = sorted((serial_dir / 'worst').glob('*.yaml'))
    assert [w.name for w in worst] == ['worst_gust_feso_smc_1.yaml', 'worst_gust_smc_1.yaml']
    sc = load_scenario(worst[1])
    rows = {r['run_id']: r for r in read_table(serial_dir).to_pylist()}
    rid = worst[1].read_text().split('Reproduces run ')[1].split(' of campaign')[0]
    row = rows[rid]
    res = run_scenario(sc, 'smc')
    m = res.metrics['disturbance']['attitude_deg']
    for a in ('roll', 'pitch', 'yaw'):
        assert m[a]['max_abs'] == row[f'attitude_max_abs_error_deg_{a}']
    assert res.command_activity['windows']['disturbance']['lat']['tv_per_s'] == row['tv_per_s_lat']
    full = json.loads(row['metrics_json'])
    assert set(full['metrics']) == {'disturbance', 'evaluation'}


BAD = [
    ({'controllers': ['smc', 'lqr']}, 'controllers[1]', "unknown controller 'lqr'"),
    ({'colour': 'red'}, 'colour', 'unknown field'),
    ({'replicate': 3}, 'replicate', "did you mean 'replicates'"),
    ({'randomize': [{'name': 'm', 'target': 'disturbances[0].moment_nm',
                     'distribution': 'uniform', 'low': 5.0, 'high': 5.0}]},
     'randomize[0].high', 'empty range'),
    ({'randomize': [{'name': 'm', 'target': 'disturbances[0].moment_nm',
                     'distribution': 'choice', 'values': []}]},
     'randomize[0].values', 'non-empty'),
    ({'randomize': [{'name': 'm', 'target': 'disturbances[0].moment_nm',
                     'distribution': 'gauss', 'mean': 1, 'sigma': 1}]},
     'randomize[0].distribution', 'expected one of'),
    ({'randomize': [{'name': 'm', 'target': 'disturbances[0].moment_nm',
                     'distribution': 'uniform', 'low': 1.0, 'high': 2.0, 'sigma': 1.0}]},
     'randomize[0].sigma', 'not a parameter of distribution uniform'),
    ({'randomize': [{'name': 'm', 'target': 'disturbances[type=dryden].intensity_m_s',
                     'distribution': 'uniform', 'low': 1.0, 'high': 2.0}]},
     'randomize[0].target', 'no dryden event'),
    ({'randomize': [{'name': 'w', 'target': 'disturbances[0].width_s',
                     'distribution': 'uniform', 'low': -2.0, 'high': -1.0}]},
     'scenarios (short_gust_test, replicate 0)', 'width_s: must be > 0'),
    ({'randomize': [{'name': 'm', 'target': [], 'distribution': 'uniform', 'low': 1.0,
                     'high': 2.0}]}, 'randomize[0].target', 'list of them'),
    ({'randomize': [{'name': 'm', 'target': ['disturbances[0].moment_nm', 'disturbances[0].nope'],
                     'distribution': 'uniform', 'low': 1.0, 'high': 2.0}]},
     'randomize[0].target', "no field 'nope'"),
    ({'scenarios': [{'scenario': 'no_such_scenario'}]}, 'scenarios[0].scenario',
     'no such scenario file'),
    ({'scenarios': [{'scenario': 'short_gust_test', 'window': 'payload'}]},
     'scenarios[0].window', "no window 'payload'"),
    ({'profiles': ['imaginary']}, 'profiles[0]', 'imaginary'),
    ({'gains': ['table9']}, 'gains[0]', "gain set 'table9' has no file"),
    ({'reference_controller': 'eso_smc'}, 'reference_controller', 'not one of'),
    ({'gains': [{'name': 'g', 'files': {'lqr': 'x_{controller}.yaml'}}]}, 'gains[0].files.lqr',
     'unknown controller'),
    ({'gains': [{'name': 'g', 'file': 'nowhere_{controller}.yaml'}]}, 'gains[0]',
     'gain file not found'),
]


@pytest.mark.parametrize('change, field, reason', BAD)
def test_bad_spec_is_refused_naming_field_and_reason(change, field, reason):
    with pytest.raises(SpecError) as ei:
        spec_from_dict(dict(SPEC, **change), 'bad.yaml')
    assert ei.value.field == field, str(ei.value)
    assert reason in ei.value.reason, str(ei.value)
    assert str(ei.value).startswith(f'bad.yaml: {field}: ')


def test_cli_refuses_a_bad_spec_before_any_run_and_lists_the_shipped_specs(tmp_path):
    bad = tmp_path / 'bad.yaml'
    bad.write_text(yaml.safe_dump(dict(SPEC, controllers=['smc', 'lqr'])))
    out = tmp_path / 'out'
    base = [sys.executable, '-m', 'heli_sim_pkg.campaign.cli', 'campaign']
    p = subprocess.run(base + ['--spec', str(bad), '--out', str(out)], capture_output=True,
                       text=True, timeout=120)
    assert p.returncode == 2
    assert f"{bad}: controllers[1]: unknown controller 'lqr'" in p.stderr
    assert not out.exists()
    p = subprocess.run(base + ['--list'], capture_output=True, text=True, timeout=120)
    assert p.returncode == 0
    names = [line.split()[0] for line in p.stdout.splitlines()]
    assert {'quick', 'smoke', 'fair_comparison'} <= set(names)


def test_shipped_specs_are_valid_and_fair_comparison_is_large_enough():
    specs = {n: (d, k) for n, d, k in list_specs()}
    assert not [n for n, (d, _) in specs.items() if d.startswith('INVALID')]
    assert 15 <= specs['quick'][1] <= 25
    fc = load_spec('fair_comparison')
    for ct in fc.controllers:
        assert sum(r.controller == ct for r in fc.runs) >= 100
    train = {'tuned_attitude_gust', 'tuned_attitude_payload', 'train_position_steps',
             'train_short_pulse', 'short_gust_test'}
    # every shipped training set's scenarios, read from the sets themselves
    from heli_sim_pkg.campaign.spec import spec_dir
    from heli_sim_pkg.campaign.tuning import load_training_set
    train_docs = [r['scenario'] for f in sorted((spec_dir() / 'train').glob('*.yaml'))
                  for r in load_training_set(f).runs]
    assert {'train_helix_climb_ramp', 'train_hover_payload_gust'} <= {d['name'] for d in train_docs}
    train |= {d['name'] for d in train_docs}
    for name in ('fair_comparison', 'fair_comparison_realistic'):
        judged = load_spec(name)
        assert not {r.base_scenario for r in judged.runs} & train, name
    # nor their signatures: no figure-8, no Dryden turbulence, no hover under a payload ramp
    for d in train_docs:
        kinds = {e['type'] for e in d.get('disturbances') or []}
        assert d['trajectory']['type'] != 'figure8_climb', d['name']
        assert 'dryden' not in kinds, d['name']
        assert not (d['trajectory']['type'] == 'hover_hold' and 'payload_ramp' in kinds), d['name']
        # nor the wind-gust family's: an attitude hold through a 1-cos gust (the wind runs of
        # the training are sharp-edged steps, issue 22's second stage)
        assert not (d['mode'] == 'attitude' and 'gust_1cos' in kinds), d['name']
    # the realistic one can start every set-up (rates fit the profile's sensors and delays)
    from heli_sim_pkg.campaign.runner import preflight
    preflight(load_spec('fair_comparison_realistic'))


def test_campaign_cli_seed_gains_and_controllers_override_the_spec(tmp_path):
    """--seed, --gains, --controllers replace the spec's fields (a second seed of a campaign
    without copying its spec); the table holds exactly the runs of the overridden spec."""
    import pyarrow.parquet as pq
    out = tmp_path / 'smoke5'
    cmd = [sys.executable, '-m', 'heli_sim_pkg.campaign.cli', 'campaign', '--spec', 'smoke',
           '--seed', '5', '--controllers', 'smc', '--gains', 'tuned5', '--workers', '0',
           '--no-report', '--no-progress', '--out', str(out)]
    p = subprocess.run(cmd, capture_output=True, text=True, timeout=300)
    assert p.returncode == 0, p.stderr
    want = load_spec('smoke', seed=5, controllers=['smc'], gains=['tuned5'])
    base = load_spec('smoke')
    t = pq.read_table(out / 'results.parquet').to_pylist()
    assert sorted(r['run_hash'] for r in t) == sorted(r.run_hash for r in want.runs)
    assert {r['controller'] for r in t} == {'smc'} and {r['gains'] for r in t} == {'tuned5'}
    assert [r.params for r in want.runs] != [r.params for r in base.runs
                                              if r.controller == 'smc'][:len(want.runs)]
    p = subprocess.run(cmd[:6] + ['--controllers', 'smc,lqr', '--out', str(tmp_path / 'x')],
                       capture_output=True, text=True, timeout=120)
    assert p.returncode == 2 and "controllers[1]: unknown controller 'lqr'" in p.stderr
