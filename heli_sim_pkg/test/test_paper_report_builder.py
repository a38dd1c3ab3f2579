"""The "paper vs this project" report builder on synthetic run results (no bags, no ROS)."""
import re
from pathlib import Path

import numpy as np
import pytest

from heli_sim_pkg.analysis import Run
from heli_sim_pkg.analysis.activity import CHANNELS
from heli_sim_pkg.analysis.paper_report import (NOT_REPRODUCED, NOT_RUN, PAPER_RESULTS, PARTLY,
                                                REPRODUCED, combine_verdicts, drift_deg,
                                                evaluate, failed_run_result, write_paper_report)

DOCS = Path(__file__).resolve().parents[2] / 'docs'
ATT, POS = ('roll', 'pitch', 'yaw'), ('x', 'y', 'z')


def _span(att_max, pos_max=None, start=0.0, end=10.0):
    return {'start_s': start, 'end_s': end,
            'attitude_max_abs_error_deg': dict(zip(ATT, att_max)),
            'attitude_rms_error_deg': dict(zip(ATT, att_max)),
            'position_max_abs_error_m': dict(zip(POS, pos_max)) if pos_max else None,
            'position_rms_error_m': dict(zip(POS, pos_max)) if pos_max else None,
            'attitude_samples': 100, 'position_samples': 100 if pos_max else 0}


def result(scenario, controller, windows, evaluation=(1.0, 1.0, 1.0), pos=None, drift=None,
           outcome='completed', at=None, analysis_dir=None):
    """A run result as run_result_from_bag makes it; windows = {name: (att_max, pos_max)}."""
    ev = _span(evaluation, pos)
    metrics = {'scenario': scenario, 'controller': controller, 'mode': 'lockstep', 'bag': 'b',
               'sim_time_s': at or 10.0, 'wall_time_s': 5.0, 'realtime_factor': 2.0,
               'steps': 2000, 'evaluation': [0.0, 10.0],
               'windows': {n: _span(a, p) for n, (a, p) in windows.items()},
               'missed_commands': 0, 'late_commands': 0, 'rejected_commands': 0,
               'finished': outcome == 'completed',
               'error': 'simulation diverged at step 1708: |roll| > 80 deg' if at else None}
    metrics.update({k: v for k, v in ev.items() if k not in ('start_s', 'end_s')})
    return {'scenario': scenario, 'controller': controller, 'outcome': outcome,
            'diverged_at_s': at, 'error': metrics['error'], 'metrics': metrics,
            'drift_deg': {'payload': dict(zip(ATT, drift))} if drift else {},
            'info': {'gains': 'table5', 'mode': 'attitude', 'rates': {'state_rate_hz': 200.0},
                     'flapping_time_constant_s': 0.005},
            'wall_time_s': 6.0, 'bag': 'b', 'analysis_dir': analysis_dir, 'run_dir': None}


def paper_like_results(prefix='paper'):
    """Numbers close to the paper's claims: every row should be 'reproduced'."""
    g, p, f = f'{prefix}_attitude_gust', f'{prefix}_attitude_payload', f'{prefix}_figure8'
    return [
        result(g, 'smc', {'disturbance': ((0.08, 0.09, 0.05), None)}),
        result(g, 'feso_smc', {'disturbance': ((0.01, 0.015, 0.008), None)}),
        result(p, 'smc', {'payload': ((0.3, 0.4, 0.2), None)}, drift=(0.2, 0.0, 0.0)),
        result(p, 'feso_smc', {'payload': ((0.01, 0.01, 0.01), None)}, drift=(0.0, 0.0, 0.0)),
        result(f, 'smc', {'disturbance': ((2.0, 2.0, 1.0), None),
                          'payload': ((1.0, 1.0, 1.0), (3.0, 4.0, 0.5))},
               pos=(6.5, 12.5, 1.0)),
        result(f, 'feso_smc', {'disturbance': ((0.2, 0.2, 0.1), None),
                               'payload': ((0.1, 0.1, 0.1), (1.0, 1.0, 0.2))},
               pos=(1.5, 1.8, 0.5)),
    ]


def _rows(results):
    return {r['key']: r for r in evaluate(results)}


def test_paper_report_every_paper_row_present_in_rows_and_report(tmp_path):
    rows = evaluate(paper_like_results())
    assert [r['key'] for r in rows] == [p.key for p in PAPER_RESULTS]
    assert len(rows) == 13
    text = write_paper_report(paper_like_results(), tmp_path, docs_dir=DOCS).read_text()
    for p in PAPER_RESULTS:
        assert p.claim in text and p.section in text and p.paper_value in text


def test_paper_report_paper_like_numbers_are_reproduced():
    rows = _rows(paper_like_results('paper') + paper_like_results('tuned'))
    for key, row in rows.items():
        assert row['cells']['paper']['verdict'] == REPRODUCED, (key, row['cells'])
        assert row['verdict'] == REPRODUCED, key


def test_paper_report_verdicts_on_known_numbers():
    res = paper_like_results()
    # SMC 0.15 deg in the gust: within 2x of the paper's 0.1 -> partly; FESO 0.5: not.
    res[0] = result('paper_attitude_gust', 'smc', {'disturbance': ((0.15, 0.09, 0.05), None)})
    res[1] = result('paper_attitude_gust', 'feso_smc', {'disturbance': ((0.5, 2.8, 0.7), None)})
    rows = _rows(res)
    assert rows['gust_smc']['cells']['paper']['verdict'] == PARTLY
    assert rows['gust_feso']['cells']['paper']['verdict'] == NOT_REPRODUCED
    ratio = rows['gust_ratio']['cells']['paper']
    assert ratio['verdict'] == NOT_REPRODUCED
    assert 'FESO-SMC worse on 3 of 3 axes' in ratio['text']     # said, with the numbers
    assert '3.33' in ratio['text'] and '31.1' in ratio['text']  # 0.5/0.15, 2.8/0.09
    # no tuned runs: the tuned column is 'not run' and the overall verdict is the paper one
    assert rows['gust_feso']['cells']['tuned']['verdict'] == NOT_RUN
    assert rows['gust_feso']['verdict'] == NOT_REPRODUCED
    # SMC roll drift 0.002 deg: no drift -> not reproduced; pitch 0.37: within [0.2, 0.8]
    res[2] = result('paper_attitude_payload', 'smc', {'payload': ((0.5, 0.37, 0.17), None)},
                    drift=(0.002, 0.006, -0.034))
    rows = _rows(res)
    assert rows['payload_smc_roll_drift']['cells']['paper']['verdict'] == NOT_REPRODUCED
    assert rows['payload_smc_pitch']['cells']['paper']['verdict'] == REPRODUCED
    assert rows['payload_smc_yaw']['cells']['paper']['verdict'] == REPRODUCED
    # FESO below SMC but visible (0.1 deg yaw): partly
    res[3] = result('paper_attitude_payload', 'feso_smc', {'payload': ((0.012, 0.024, 0.1), None)},
                    drift=(0.0, 0.0, 0.0))
    assert _rows(res)['payload_feso']['cells']['paper']['verdict'] == PARTLY
    # figure-8 SMC only 0.008 m in x: not reproduced; position ratio 1.97/0.045 > 2: reproduced
    res[4] = result('paper_figure8', 'smc', {'disturbance': ((3.0, 2.7, 0.1), None),
                                             'payload': ((1.0, 1.0, 0.1), (0.004, 1.97, 0.07))},
                    pos=(0.008, 1.971, 0.075))
    res[5] = result('paper_figure8', 'feso_smc', {'disturbance': ((2.2, 2.6, 0.13), None),
                                                  'payload': ((1.0, 1.0, 0.1), (0.03, 0.04, 0.07))},
                    pos=(0.033, 0.045, 0.072))
    rows = _rows(res)
    assert rows['fig8_smc_x']['cells']['paper']['verdict'] == NOT_REPRODUCED
    assert rows['fig8_smc_y']['cells']['paper']['verdict'] == NOT_REPRODUCED
    assert rows['fig8_smc_payload']['cells']['paper']['verdict'] == PARTLY   # 1.97 m in [1, 16]
    assert rows['fig8_feso']['cells']['paper']['verdict'] == REPRODUCED
    assert rows['headline_position']['cells']['paper']['verdict'] == REPRODUCED
    # attitude headline: gust 2.8/0.15 >1, payload 0.1/0.5 = 0.2, figure-8 2.6/3.0 -> partly
    assert rows['headline_attitude']['cells']['paper']['verdict'] == PARTLY


def test_paper_report_combine_verdicts():
    assert combine_verdicts([REPRODUCED, REPRODUCED]) == REPRODUCED
    assert combine_verdicts([REPRODUCED, NOT_RUN]) == REPRODUCED
    assert combine_verdicts([NOT_REPRODUCED, NOT_REPRODUCED]) == NOT_REPRODUCED
    assert combine_verdicts([REPRODUCED, NOT_REPRODUCED]) == PARTLY
    assert combine_verdicts([PARTLY, REPRODUCED]) == PARTLY
    assert combine_verdicts([NOT_RUN, NOT_RUN]) == NOT_RUN


def test_paper_report_diverged_run_shown_as_such(tmp_path):
    res = paper_like_results()
    res[5] = result('paper_figure8', 'feso_smc', {'disturbance': ((5.0, 40.0, 1.0), None),
                                                  'payload': ((1.0, 1.0, 1.0), (1.0, 1.0, 1.0))},
                    pos=(4.7, 3.7, 0.9), outcome='diverged', at=8.54)
    rows = _rows(res)
    cell = rows['fig8_feso']['cells']['paper']
    assert cell['text'] == 'FESO-SMC diverged at t = 8.54 s'
    assert cell['verdict'] == NOT_REPRODUCED
    assert rows['headline_position']['cells']['paper']['verdict'] == NOT_REPRODUCED
    # SMC claims do not use the diverged FESO run
    assert rows['fig8_smc_x']['cells']['paper']['verdict'] == REPRODUCED
    # a diverged SMC is "partly" for "SMC error > 6 m" (unbounded, not the paper's bounded error)
    res[4] = result('paper_figure8', 'smc', {}, pos=(1, 1, 1), outcome='diverged', at=5.35)
    assert _rows(res)['fig8_smc_x']['cells']['paper'] == {
        'text': 'SMC diverged at t = 5.35 s', 'verdict': PARTLY}
    text = write_paper_report(res, tmp_path, docs_dir=DOCS).read_text()
    assert text.count('diverged at t = 8.54 s') >= 3   # run table, result rows, the list
    assert '**diverged at t = 5.35 s**' in text
    assert 'Runs that did not complete' in text


def test_paper_report_failed_run_without_bag(tmp_path):
    res = paper_like_results()[:1] + [failed_run_result('paper_attitude_gust', 'feso_smc',
                                                        'no bag recorded (status 1)')]
    rows = _rows(res)
    assert rows['gust_feso']['cells']['paper'] == {
        'text': 'FESO-SMC run failed: no bag recorded (status 1)', 'verdict': NOT_RUN}
    text = write_paper_report(res, tmp_path, docs_dir=DOCS).read_text()
    assert '**failed**: no bag recorded (status 1)' in text


def test_paper_report_links_valid(tmp_path):
    analysis = tmp_path / 'out' / 'paper_attitude_gust'
    analysis.mkdir(parents=True)
    (analysis / 'report.md').write_text('# x\n')
    (analysis / 'attitude.png').write_bytes(b'png')
    res = paper_like_results()
    res[0]['analysis_dir'] = str(analysis)
    report = write_paper_report(res, tmp_path / 'out', docs_dir=DOCS)
    text = report.read_text()
    links = re.findall(r'\]\(([^)]+)\)', text)
    assert any(link.endswith('attitude.png') for link in links)
    for doc in ('report.md', 'results.md', 'plant.md', 'scenarios.md', 'control.md',
                'conventions.md', 'analysis.md'):
        assert any(link.endswith(f'docs/{doc}') for link in links), doc
    for link in links:
        assert (report.parent / link).exists(), link
    with pytest.raises(ValueError, match='docs_dir'):
        write_paper_report(res, tmp_path / 'out2', docs_dir=tmp_path / 'nope')


def test_paper_report_pipes_escaped_in_cells(tmp_path):
    res = [failed_run_result('paper_attitude_gust', 'smc', 'a|b')]
    text = write_paper_report(res, tmp_path, docs_dir=DOCS).read_text()
    assert 'a\\|b' in text
    for line in text.splitlines():
        if line.startswith('| paper_attitude_gust'):
            assert line.replace('\\|', '').count('|') == 14   # 13 columns


def _with_effort(res, tv_eval, tv_windows):
    """Add a command_activity (tv_per_s only) to a run result: evaluation span and windows."""
    def span(tv):
        return {c: {'tv_per_s': v, 'at_limit_fraction': 0.0, 'at_rate_limit_fraction': 0.0,
                    'hf_power_fraction': 0.0} for c, v in zip(CHANNELS, tv)}
    res['metrics']['command_activity'] = {
        'run': span(tv_eval), 'windows': {'evaluation': span(tv_eval),
                                          **{w: span(tv) for w, tv in tv_windows.items()}}}
    return res


def test_paper_report_effort_beside_the_errors(tmp_path):
    res = paper_like_results()
    _with_effort(res[0], (0.1, 140.0, 141.0, 90.0), {'disturbance': (0.2, 150.0, 151.0, 95.0)})
    _with_effort(res[1], (0.1, 29.0, 28.0, 12.0), {'disturbance': (0.3, 30.5, 31.5, 13.5)})
    text = write_paper_report(res, tmp_path, docs_dir=DOCS).read_text()
    assert 'effort TV (rad/s)' in text
    run_row = next(line for line in text.splitlines()
                   if line.startswith('| paper_attitude_gust | smc |'))
    assert '| 0.1 / 140 / 141 / 90 |' in run_row
    gust = next(line for line in text.splitlines() if line.startswith('| SMC attitude fluct'))
    assert '<br>TV coll/lon/lat/tail (rad/s): SMC 0.2 / 150 / 151 / 95' in gust
    ratio = next(line for line in text.splitlines()
                 if line.startswith('| FESO-SMC fluctuation 1/5'))
    assert 'SMC 0.2 / 150 / 151 / 95; FESO-SMC 0.3 / 30.5 / 31.5 / 13.5' in ratio
    # runs without command activity: '-' in the run table, nothing under the numbers
    fig8 = next(line for line in text.splitlines() if line.startswith('| paper_figure8 | smc |'))
    assert '| - |' in fig8
    assert '<br>' not in next(line for line in text.splitlines()
                              if line.startswith('| FESO-SMC position error'))


def _synthetic_run(error_fn, t_end=10.0, dt=0.01):
    t = np.arange(0.0, t_end, dt)
    steps = np.arange(len(t))
    err = np.radians(error_fn(t))
    state = {'step': steps, 't_s': t, 'roll': err, 'pitch': 2 * err, 'yaw': np.zeros_like(t)}
    setpoint = {'step': steps, 'roll': np.zeros_like(t), 'pitch': np.zeros_like(t),
                'yaw': np.zeros_like(t), 'collective': np.zeros_like(t)}
    return Run(path='synthetic', controller='smc', mode='lockstep',
               scenario={'name': 's', 'windows': {'payload': [5.0, 10.0]}}, run_info=None,
               sim_status=None, state=state, setpoint=setpoint)


def test_paper_report_drift_definition():
    # error ramps 0.04 deg/s from t = 5 s: first second mean 0.02, last second mean 0.18
    run = _synthetic_run(lambda t: np.where(t >= 5.0, 0.04 * (t - 5.0), 0.0))
    d = drift_deg(run, (5.0, 10.0))
    assert d['roll'] == pytest.approx(0.16, abs=1e-9)
    assert d['pitch'] == pytest.approx(0.32, abs=1e-9)
    assert d['yaw'] == 0.0
    # a constant offset is a fluctuation of 0 drift
    assert drift_deg(_synthetic_run(lambda t: 0.3 + 0 * t), (5.0, 10.0))['roll'] == \
        pytest.approx(0.0, abs=1e-12)
    assert drift_deg(run, (20.0, 30.0)) is None
    with pytest.raises(ValueError, match='average_s'):
        drift_deg(run, (5.0, 10.0), average_s=0.0)


def test_the_report_names_every_shipped_type_as_the_readme_does():
    """Each shipped type (the built-ins and pid) has its own display name, the one the README's
    controller_type list gives it; a type from another package keeps its registered name; a
    claim cell that needs a diverged run says whose run, by that name."""
    from feso_smc_controller_pkg.plugins.registry import BUILTIN_TYPES
    from heli_sim_pkg.analysis.paper_report import _need, _Skip, controller_name
    readme = (DOCS.parent / 'README.md').read_text(encoding='utf-8')
    listing = readme[readme.index('`controller_type` (with the name the report gives'):]
    listing = ' '.join(listing[:listing.index('name is refused listing')].split())
    shipped = BUILTIN_TYPES + ('pid',)
    names = {t: controller_name(t) for t in shipped}
    assert names['feso_smc_ro'] == 'FESO-SMC-ro' and names['pid'] == 'PID', names
    assert len(set(names.values())) == len(shipped) and all(n != t for t, n in names.items())
    for t in ('smc_bl', 'feso_smc_gyro', 'feso_smc_ro', 'pid'):
        assert f'`{t}` ({names[t]}:' in listing, t
    assert "the paper's SMC, ESO-SMC and FESO-SMC" in listing and \
        (names['smc'], names['eso_smc'], names['feso_smc']) == ('SMC', 'ESO-SMC', 'FESO-SMC')
    assert controller_name('example_pd') == 'example_pd'
    group = {'gust': {'pid': {'outcome': 'diverged', 'diverged_at_s': 1.5}}}
    with pytest.raises(_Skip, match=r'^PID diverged at t = 1\.50 s$'):
        _need(group, 'gust', 'pid')
