"""Batches (heli_sim_pkg.campaign.batch, scripts/run_batch.sh) on the campaign's Dask runner:
the tables are those of the runs flown directly (run_scenario per scenario x controller, the
tables' writer the same), results.parquet is a campaign table, a second call resumes, bad input
is refused naming the job and field.

Kept short: 2 scenarios x 2 controllers, 3-4 s runs (2 cores shared with other work).
"""

import math
import subprocess
import sys

import pytest

from heli_sim_pkg.campaign import SpecError, read_table
from heli_sim_pkg.campaign.batch import (BatchJob, batch_results, batch_spec, batch_tables,
                                         run_batch, write_tables)
from heli_sim_pkg.run.inprocess import run_scenario
from heli_sim_pkg.world.scenario import ScenarioError

FIG8 = """name: fig8_short
description: "test: the first 3 s of a figure-8, a moment pulse from 1 s, realistic profile"
duration_s: 3.0
mode: trajectory
trajectory: {type: figure8_climb, size_x_m: 40.0, size_y_m: 20.0, period_s: 40.0,
             climb_rate_m_s: 0.3, ramp_s: 5.0, yaw_mode: fixed, yaw_deg: 0.0}
disturbances:
  - {type: pulse, start_s: 1.0, width_s: 1.0, moment_nm: 10.0, axes: [x, y, z]}
initial_state: {position_ned: [0.0, 0.0, -10.0], yaw_deg: 0.0}
gains: tuned6r
plant: {profile: realistic}
seed: 3
windows:
  disturbance: [1.0, 3.0]
"""
CONTROLLERS = ('smc', 'feso_smc')


def _strip_rtf(lines):
    """The markdown lines without the RTF column (wall-clock: differs between any two runs)."""
    return [ln.rsplit('|', 2)[0] for ln in lines]


@pytest.fixture(scope='module')
def fig8(tmp_path_factory):
    p = tmp_path_factory.mktemp('scen') / 'fig8_short.yaml'
    p.write_text(FIG8)
    return str(p)


@pytest.fixture(scope='module')
def direct(fig8, tmp_path_factory):
    """The tables of the same runs flown directly in this process (no runner, no table)."""
    res = []
    for s in ('short_gust_test', fig8):
        for c in CONTROLLERS:
            r = run_scenario(s, c)
            res.append({'scenario': r.scenario, 'controller': c, 'gains': r.gains,
                        'diverged': r.diverged, 'rtf': r.real_time_factor, 'metrics': r.metrics})
    d = tmp_path_factory.mktemp('direct')
    md = write_tables(res, d)
    return d, md


@pytest.fixture(scope='module')
def batch_dir(fig8, tmp_path_factory):
    d = tmp_path_factory.mktemp('batch')
    jobs = [BatchJob(s, c) for s in ('short_gust_test', fig8) for c in CONTROLLERS]
    md = batch_tables(jobs, d, workers=2, progress=False)
    return d, md


def test_batch_on_dask_writes_the_tables_of_the_runs_flown_directly(batch_dir, direct):
    (bd, bmd), (dd, dmd) = batch_dir, direct
    assert (bd / 'metrics.csv').read_bytes() == (dd / 'metrics.csv').read_bytes()
    assert _strip_rtf(bmd) == _strip_rtf(dmd)
    assert _strip_rtf((bd / 'metrics.md').read_text().splitlines()) == _strip_rtf(dmd)
    # both scenarios, both controllers, every window and axis; NaN where a window has no drift
    csv = (bd / 'metrics.csv').read_text().splitlines()
    assert csv[0].startswith('scenario,controller,gains,diverged,window,error,axis')
    assert {ln.split(',')[0] for ln in csv[1:]} == {'short_gust_test', 'fig8_short'}
    assert any(',evaluation,position_m,x,' in ln for ln in csv)
    assert any(ln.endswith(',nan') for ln in csv)         # evaluation starts at 0: no drift
    assert 'roll' in bmd[2].split('|')[6] and 'pitch' in bmd[2].split('|')[7]


def test_batch_table_is_a_campaign_table_and_a_second_call_resumes(batch_dir, fig8, capfd):
    bd, _ = batch_dir
    t = read_table(bd)
    rows = t.to_pylist()
    assert [(r['scenario'], r['controller'], r['gains']) for r in rows] == [
        ('short_gust_test', 'smc', 'table5'), ('short_gust_test', 'feso_smc', 'table5'),
        ('fig8_short', 'smc', 'tuned6r'), ('fig8_short', 'feso_smc', 'tuned6r')]
    assert {r['status'] for r in rows} == {'ok'} and {r['campaign'] for r in rows} == {'batch'}
    assert [r['profile'] for r in rows] == ['ideal', 'ideal', 'realistic', 'realistic']
    assert not list((bd / 'parts').glob('*.parquet'))
    jobs = [BatchJob(s, c) for s in ('short_gust_test', fig8) for c in CONTROLLERS]
    capfd.readouterr()
    again = run_batch(jobs, bd, workers=0, progress=False)
    assert '4 already in the table, 0 to run' in capfd.readouterr().err
    assert [r['run_id'] for r in again] == [r['run_id'] for r in rows]
    # another batch in the same directory is refused (its runs are not this batch's)
    with pytest.raises(ValueError, match='use another --out'):
        run_batch([BatchJob('short_gust_test', 'smc', gains='table6')], bd, workers=0,
                  progress=False)


def test_batch_plant_field_flies_as_a_plant_override(tmp_path):
    """The tau sweep's job (the scenario's flapping lag set) = run_scenario's plant_overrides."""
    job = BatchJob('short_gust_test', 'smc', plant={'flapping_time_constant_s': 0.02},
                   name='short_gust_test tau=0.02')
    spec = batch_spec([job])
    rows = run_batch(spec, tmp_path, workers=0, progress=False)
    got = batch_results(rows, spec.runs)[0]
    ref = run_scenario('short_gust_test', 'smc',
                       plant_overrides={'flapping_time_constant_s': 0.02})
    assert got['scenario'] == 'short_gust_test tau=0.02'
    assert rows[0]['plant_flapping_time_constant_s'] == 0.02
    for w, m in ref.metrics.items():
        for e, axes in m.items():
            for a, v in axes.items():
                for k, x in v.items():
                    y = got['metrics'][w][e][a][k]
                    assert (math.isnan(x) and math.isnan(y)) or x == y, (w, e, a, k)


def test_batch_generated_gains_fly_as_written(tmp_path):
    """A job's generated gain document (the tuner study's) flies as the shipped file would."""
    from feso_smc_controller_pkg.loops import gain_file
    text = open(gain_file('table5', 'smc'), encoding='utf-8').read()
    rows = run_batch([BatchJob('short_gust_test', 'smc', gains='mine', gains_text=text),
                      BatchJob('short_gust_test', 'smc')], tmp_path, workers=0, progress=False)
    assert rows[0]['gains'] == 'mine' and rows[0]['gains_file'].startswith(str(tmp_path))
    assert rows[0]['metrics_json'] == rows[1]['metrics_json']


@pytest.mark.parametrize('job, exc, text', [
    (BatchJob('no_such_scenario', 'smc'), ScenarioError, 'no_such_scenario'),
    (BatchJob('short_gust_test', 'smc', gains='no_such_set'), SpecError,
     "<batch>: jobs[0].gains: gain set 'no_such_set' for controller 'smc'"),
    (BatchJob('short_gust_test', 'lqr'), SpecError, "<batch>: jobs[0].gains: "),
    (BatchJob('short_gust_test', 'smc', plant={'rotor_radius_mm': 1.0}), SpecError,
     "<batch>: jobs[0].plant.rotor_radius_mm: no field 'rotor_radius_mm'"),
    (BatchJob('short_gust_test', 'smc', plant={'flapping_time_constant_s': -1.0}), ScenarioError,
     'flapping_time_constant_s'),
])
def test_bad_batch_job_is_refused_naming_the_job_and_field(job, exc, text, tmp_path):
    with pytest.raises(exc, match=None) as ei:
        run_batch([job], tmp_path / 'out', workers=0, progress=False)
    assert text in str(ei.value)
    assert not (tmp_path / 'out').exists()


def test_batch_cli_refuses_bad_input_before_any_run(tmp_path):
    out = tmp_path / 'out'
    p = subprocess.run([sys.executable, '-m', 'heli_sim_pkg.campaign.cli', 'batch', '--workers',
                        '0', '--out', str(out), '--controllers', 'smc', 'short_gust_test',
                        'no_such_scenario'], capture_output=True, text=True, timeout=120)
    assert p.returncode == 2, p.stderr
    assert p.stderr.startswith('run_batch: ') and 'no_such_scenario' in p.stderr
    assert not out.exists()
