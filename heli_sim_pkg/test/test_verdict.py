"""Issue 22's verdict tables (campaign/verdict.py, ``scripts/tune_study.py verdict``) on real
campaign tables: the attitude family's control-error row (eighth session) equals an independent
computation from re-flown runs, equals the truth row where the estimate is the truth, and is
absent from a table written without it.

Kept short: 5 draws x 2 laws of a 6 s gust run in process (about 0.2 s a run)."""
import json
import math
from pathlib import Path

import numpy as np
import pyarrow as pa
import pyarrow.parquet as pq
import pytest

from heli_sim_pkg.campaign import read_table, run_campaign, spec_from_dict
from heli_sim_pkg.campaign.report import control_error
from heli_sim_pkg.campaign.verdict import verdict
from heli_sim_pkg.run.inprocess import run_scenario
from heli_sim_pkg.world.scenario import scenario_from_dict

SPEC = {
    'name': 'test_verdict', 'description': 'test: 5 draws of the gust family, two laws',
    'seed': 11, 'replicates': 5, 'duration_s': 6.0, 'window': 'disturbance',
    'controllers': ['smc', 'feso_smc_ro'], 'gains': ['tracklag12r'], 'profiles': ['realistic'],
    'worst_runs': 1,
    'scenarios': [{'scenario': 'scenarios/attitude_wind_gust.yaml', 'family': 'wind_gust',
                   'randomize': [{'name': 'gust_scale', 'target': 'disturbances[0].amplitude_ned_m_s',
                                  'op': 'scale', 'distribution': 'uniform', 'low': 0.5,
                                  'high': 1.5}]}],
}


CAMPAIGNS = Path(__file__).resolve().parents[1] / 'campaigns'


def _campaign(tmp_path_factory, name, **change):
    d = tmp_path_factory.mktemp(name)
    run_campaign(spec_from_dict(dict(SPEC, **change), name, base_dir=CAMPAIGNS), d,
                 scheduler='serial', progress=False)
    return d


@pytest.fixture(scope='module')
def realistic_dir(tmp_path_factory):
    return _campaign(tmp_path_factory, 'realistic')


def _row(md, family, controller):
    got = [ln for ln in md if ln.startswith(f'| {family} | {controller} |')]
    assert len(got) == 1, (family, controller, md)
    cells = [c.strip() for c in got[0].strip('|').split('|')]
    return cells


def _ratio(cell):
    return float(cell.split(' [')[0])


def _control_max(res, window):
    t = np.asarray(res.t_s)
    m = (t >= window[0]) & (t < window[1])
    e = np.degrees(np.asarray(res.estimate['euler_rad']) - np.asarray(res.setpoint)[:, :3])
    e[:, 2] = (e[:, 2] + 180.0) % 360.0 - 180.0
    return float(np.max(np.abs(e[m])))


def test_the_control_error_row_equals_the_runs_flown_again(realistic_dir):
    md = verdict([str(realistic_dir)])
    truth = _row(md, 'wind_gust', 'feso_smc_ro')
    ctl = _row(md, 'wind_gust (control error)', 'feso_smc_ro')
    assert ctl[2] == 'tracklag12r' and ctl[-1] in ('met', 'not met')
    rows = read_table(realistic_dir).to_pylist()
    ratios = []
    for rep in range(SPEC['replicates']):
        err = {}
        for r in rows:
            if r['replicate'] != rep:
                continue
            sc = json.loads(r['scenario_json'])
            res = run_scenario(scenario_from_dict(sc, 'again'), r['controller'], gains=r['gains'],
                               duration_s=SPEC['duration_s'])
            err[r['controller']] = _control_max(res, sc['windows']['disturbance'])
            assert control_error(r) == pytest.approx(err[r['controller']], rel=1e-12)
        ratios.append(err['feso_smc_ro'] / err['smc'])
    assert _ratio(ctl[3]) == pytest.approx(float(np.median(ratios)), rel=2e-3)
    # on the realistic profile the estimator's error is in the truth error, not in this one
    assert _ratio(ctl[3]) != pytest.approx(_ratio(truth[3]), rel=1e-3)


def test_with_the_estimate_equal_to_the_truth_the_two_rows_agree(tmp_path_factory):
    d = _campaign(tmp_path_factory, 'ideal', profiles=['ideal'])
    md = verdict([str(d)])
    truth, ctl = _row(md, 'wind_gust', 'feso_smc_ro'), _row(md, 'wind_gust (control error)',
                                                           'feso_smc_ro')
    assert ctl[3:5] == truth[3:5]


def test_a_table_without_the_control_error_has_no_such_row(realistic_dir, tmp_path):
    table = pq.read_table(realistic_dir / 'results.parquet')
    rows = table.to_pylist()
    for r in rows:
        m = json.loads(r['metrics_json'])
        for w in m['metrics'].values():
            w.pop('attitude_control_deg', None)
        r['metrics_json'] = json.dumps(m)
    pq.write_table(pa.Table.from_pylist(rows, schema=table.schema), tmp_path / 'results.parquet')
    assert math.isnan(control_error(rows[0]))
    md = verdict([str(tmp_path)])
    assert not any('(control error)' in ln for ln in md)
    assert _row(md, 'wind_gust', 'feso_smc_ro') == _row(verdict([str(realistic_dir)]),
                                                         'wind_gust', 'feso_smc_ro')


def test_a_directory_without_a_table_is_refused_naming_it(tmp_path):
    import subprocess
    import sys
    ws = Path(__file__).resolve().parents[2]
    with pytest.raises(ValueError, match='no results.parquet'):
        verdict([str(tmp_path)])
    p = subprocess.run([sys.executable, str(ws / 'scripts' / 'tune_study.py'), 'verdict',
                        str(tmp_path / 'nope')], capture_output=True, text=True, timeout=120)
    assert p.returncode == 2 and 'Traceback' not in p.stderr, p.stderr
    assert p.stderr.startswith(f'tune_study: {tmp_path / "nope"}: no results.parquet'), p.stderr


# --- issue 26: which verdicts hold on both airframes (airframe_verdicts) ---

AP = {'profiles': ['realistic_ap'], 'gains': ['trackap6r'],
      'randomize': [{'name': 'aircraft', 'target': 'plant.aircraft', 'distribution': 'choice',
                     'values': ['ardupilot_sitl_heli']}]}


@pytest.fixture(scope='module')
def ap_dir(tmp_path_factory):
    return _campaign(tmp_path_factory, 'ap', **AP)


def _ci(cell):
    """(median, low, high) of a 'm [lo, hi]' verdict cell."""
    med, rest = cell.split(' [')
    lo, hi = rest.rstrip(']').split(', ')
    return float(med), float(lo), float(hi)


def test_the_airframe_table_pairs_each_airframe_with_its_own_verdict(realistic_dir, ap_dir):
    from heli_sim_pkg.campaign.verdict import airframe_verdicts
    md = airframe_verdicts([str(realistic_dir), str(ap_dir)])
    assert 'align_e1_plus: `realistic' in md[0] and 'ardupilot_sitl_heli: `ap' in md[0]
    assert 'gains tracklag12r' in md[0] and 'gains trackap6r' in md[0]
    row = _row(md, 'wind_gust', 'feso_smc_ro')
    assert not any(ln.startswith('| wind_gust | smc |') for ln in md)   # the reference
    # each airframe's cell is that table's own verdict row (same pairing, same bootstrap)
    expect = []
    for d, cell in ((realistic_dir, row[2]), (ap_dir, row[3])):
        own = _row(verdict([str(d)]), 'wind_gust', 'feso_smc_ro')
        med, lo, hi = _ci(own[3])
        assert cell.startswith(f'{own[3]} ({own[4]}) ')
        expect.append('wins' if hi < 1 else 'loses' if lo > 1 else 'level')
        assert f' {expect[-1]}, effort {float(own[6]):.2f}' in cell
    assert row[4] == (f'holds: {expect[0]} on both' if expect[0] == expect[1] else
                      f'depends on the airframe: {expect[0]} on align_e1_plus, '
                      f'{expect[1]} on ardupilot_sitl_heli')
    # the two tables flew different aircraft: their reference errors differ
    ref = [_row(verdict([str(d)]), 'wind_gust', 'smc')[3] for d in (realistic_dir, ap_dir)]
    assert ref[0] != ref[1]


def test_the_airframe_table_refuses_what_it_cannot_compare(realistic_dir, ap_dir, tmp_path):
    import subprocess
    import sys
    from heli_sim_pkg.campaign.verdict import airframe_verdicts, direction
    with pytest.raises(ValueError, match='at least two'):
        airframe_verdicts([str(realistic_dir)])
    with pytest.raises(ValueError, match='flew align_e1_plus, as .* did: give one table per airframe'):
        airframe_verdicts([str(realistic_dir), str(realistic_dir)])
    # a pooled table of both airframes is one table of two aircraft
    rows = [r for d in (realistic_dir, ap_dir) for r in pq.read_table(d / 'results.parquet').to_pylist()]
    for r in rows:     # distinct labels, so that only the aircraft check can refuse it
        if 'ardupilot' in r['scenario_json']:
            r['label'] = r['label'] + '_ap'
    schema = pq.read_table(realistic_dir / 'results.parquet').schema
    (tmp_path / 'mixed').mkdir()
    pq.write_table(pa.Table.from_pylist(rows, schema=schema), tmp_path / 'mixed' / 'results.parquet')
    with pytest.raises(ValueError, match=r'flew 2 aircraft \(align_e1_plus, ardupilot_sitl_heli\)'):
        airframe_verdicts([str(tmp_path / 'mixed'), str(ap_dir)])
    assert direction({'ci_low': 0.5, 'ci_high': 0.99}) == 'wins'
    assert direction({'ci_low': 1.01, 'ci_high': 2.0}) == 'loses'
    assert direction({'ci_low': 0.9, 'ci_high': 1.0}) == 'level'
    ws = Path(__file__).resolve().parents[2]
    p = subprocess.run([sys.executable, str(ws / 'scripts' / 'tune_study.py'), 'verdict',
                        '--airframes', str(realistic_dir), str(ap_dir)],
                       capture_output=True, text=True, timeout=120)
    assert p.returncode == 0, p.stderr
    assert p.stdout.splitlines() == airframe_verdicts([str(realistic_dir), str(ap_dir)])
    p = subprocess.run([sys.executable, str(ws / 'scripts' / 'tune_study.py'), 'verdict',
                        '--airframes', '--pool', str(realistic_dir), str(ap_dir)],
                       capture_output=True, text=True, timeout=120)
    assert p.returncode == 2 and '--pool and --ref-gains do not apply' in p.stderr, p.stderr


def test_the_demo_report_says_which_verdicts_hold_on_both_airframes(realistic_dir, ap_dir, tmp_path):
    from heli_sim_pkg.campaign import write_report
    from heli_sim_pkg.campaign.demo import campaign_section
    from heli_sim_pkg.campaign.verdict import airframe_verdicts
    done = [(name, write_report(d, figures=False), None)
            for name, d in (('align', realistic_dir), ('ap', ap_dir))]
    text = campaign_section(tmp_path, done, airframe_sets=(('align', 'ap'),))
    i = text.index('### Which verdicts hold on both airframes (`align`, `ap`)')
    table = airframe_verdicts([str(realistic_dir), str(ap_dir)])
    assert text[i + 4:i + 4 + len(table)] == table
    # one of the set missing (a failed campaign): no such section
    text = campaign_section(tmp_path, [done[0], ('ap', None, 'RuntimeError: boom')],
                            airframe_sets=(('align', 'ap'),))
    assert not any(ln.startswith('### Which verdicts') for ln in text)
    assert '- `ap`: failed: RuntimeError: boom' in text
