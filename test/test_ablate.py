"""scripts/ablate.py (issue 22's outer-loop structure ablation) on a short case: it runs, writes
its JSON and markdown, flies the variants it names with the structure it names, and refuses a bad
argument with a message naming it."""
import json
import math
import pathlib
import subprocess
import sys

import yaml

WS = pathlib.Path(__file__).resolve().parents[1]
SCRIPT = WS / 'scripts' / 'ablate.py'


def test_ablate_runs_a_short_case_and_writes_its_table(ros_env, tmp_path):
    out = tmp_path / 'abl'
    proc = subprocess.run([sys.executable, str(SCRIPT), '--draws', '1', '--duration', '3',
                           '--variants', 'feso_smc/full', 'feso_smc_ro', 'feso_smc/full/fal-p95',
                           'feso_smc_ro/truth', '--out', str(out)],
                          env=ros_env, capture_output=True, text=True, timeout=300)
    assert proc.returncode == 0, proc.stderr
    doc = json.loads((out / 'ablation.json').read_text())
    md = (out / 'ablation.md').read_text()
    assert md.splitlines()[0] == doc['header'] and 'commit' in doc['header']
    assert '| feso_smc_ro |' in proc.stdout and 'host:' in proc.stdout
    # smc is always flown (the reference): the cases are realistic_figure8 and one draw per family
    assert [v['name'] for v in doc['variants']] == ['smc', 'feso_smc/full', 'feso_smc/full/fal-p95',
                                                    'feso_smc_ro', 'feso_smc_ro/truth']
    assert doc['cases'] == ['realistic_figure8', 'figure8_variants/r000',
                            'spraying_turbulence/r000']
    for fam, t in doc['table']['smc'].items():
        assert t['max_ratio'] == t['rms_ratio'] == t['effort_ratio'] == 1.0, fam
    for name, per_case in doc['results'].items():
        for cid, r in per_case.items():
            assert r['status'] == 'ok' and math.isfinite(r['max_m']) and r['effort'] > 0, (name, cid)
    # the structure each variant names is in the gain file it flew
    files = {k: yaml.safe_load(v) for k, v in doc['gain_files'].items()}
    vel = lambda n: files[n]['position_controller']['ros__parameters']['velocity']  # noqa: E731
    assert vel('feso_smc/full')['observer_order'] == 'full'
    assert files['feso_smc_ro']['position_controller']['ros__parameters']['controller_type'] == \
        'feso_smc_ro'
    # fal's zone rule: ζ = the measured p95 innovation, β3 rescaled (the linear-zone l3 kept)
    p95 = doc['innovations_p95']['velocity'][0]
    v0, v1 = vel('feso_smc/full'), vel('feso_smc/full/fal-p95')
    assert v1['zeta'][0] == max(v0['zeta'][0], p95) > v0['zeta'][0]
    l3 = lambda v: v['beta3'][0] * v['zeta'][0] ** (v['lambda2'][0] - 1.0)  # noqa: E731
    assert math.isclose(l3(v0), l3(v1), rel_tol=1e-12)
    # the truth variant differs from the estimate-fed one (the controllers read other inputs)
    assert doc['results']['feso_smc_ro/truth'] != doc['results']['feso_smc_ro']


def test_ablate_refuses_an_unknown_variant(ros_env, tmp_path):
    proc = subprocess.run([sys.executable, str(SCRIPT), '--variants', 'feso_smc/halved',
                           '--out', str(tmp_path)], env=ros_env, capture_output=True, text=True,
                          timeout=120)
    assert proc.returncode == 2
    assert "--variants: unknown ['feso_smc/halved']" in proc.stderr
    assert not (tmp_path / 'ablation.json').exists()


def test_ablate_rotor_lag_table_flies_the_slow_rotor_draws_with_its_edits(ros_env, tmp_path):
    """--rotor-lag (issue 22 C): the unseen slow-rotor figure-8 draws and the fair comparison's
    figure-8 draws; a lag variant flies the same draw at another rotor lag (other results, the
    same gain file), a gain variant edits only its group (β3 ×8: the reduced observer's L ×2)."""
    out = tmp_path / 'rl'
    proc = subprocess.run([sys.executable, str(SCRIPT), '--rotor-lag', '--gains', 'track6r',
                           '--draws', '1', '--duration', '3', '--variants', 'feso_smc_ro',
                           'feso_smc_ro/lag-0.05', 'feso_smc_ro/vel-L-x2', '--out', str(out)],
                          env=ros_env, capture_output=True, text=True, timeout=300)
    assert proc.returncode == 0, proc.stderr
    doc = json.loads((out / 'ablation.json').read_text())
    assert doc['header'].startswith('Rotor-lag ablation')
    assert doc['cases'] == ['figure8_slow_rotor_all_axes/r000', 'figure8_variants/r000']
    res, files = doc['results'], doc['gain_files']
    assert files['feso_smc_ro/lag-0.05'].replace('feso_smc_ro/lag-0.05', 'feso_smc_ro') == \
        files['feso_smc_ro']                    # the same gains: only the header names the variant
    assert res['feso_smc_ro/lag-0.05'] != res['feso_smc_ro']
    vel = lambda n: yaml.safe_load(files[n])['position_controller']['ros__parameters']['velocity']  # noqa: E731,E501
    assert [b / a for a, b in zip(vel('feso_smc_ro')['beta3'], vel('feso_smc_ro/vel-L-x2')['beta3'])] \
        == [8.0] * 3
    assert vel('feso_smc_ro/vel-L-x2')['c'] == vel('feso_smc_ro')['c']


def test_ablate_lag_model_table_flies_its_edits(ros_env, tmp_path):
    """--lag-model (issue 22 D): the fair comparison's figure-8 and spraying draws and the unseen
    slow-rotor draws; the input-lag and jerk-feed-forward variants fly files that carry exactly
    their field (and differ in flight from the shipped file), the rest of the file unchanged."""
    out = tmp_path / 'lm'
    proc = subprocess.run([sys.executable, str(SCRIPT), '--lag-model', '--gains', 'tracklag6r',
                           '--draws', '1', '--duration', '3', '--variants', 'feso_smc_ro',
                           'feso_smc_ro/ulag-0.05', 'feso_smc_ro/jerk-ff', '--out', str(out)],
                          env=ros_env, capture_output=True, text=True, timeout=300)
    assert proc.returncode == 0, proc.stderr
    doc = json.loads((out / 'ablation.json').read_text())
    assert doc['header'].startswith('Input-lag model ablation')
    assert doc['cases'] == ['figure8_variants/r000', 'spraying_turbulence/r000',
                            'figure8_slow_rotor_all_axes/r000']
    files = {k: yaml.safe_load(v) for k, v in doc['gain_files'].items()}
    vel = lambda n: files[n]['position_controller']['ros__parameters']['velocity']  # noqa: E731
    assert 'input_lag_s' not in vel('feso_smc_ro') and 'jerk_feed_forward' not in vel('feso_smc_ro')
    assert vel('feso_smc_ro/ulag-0.05').pop('input_lag_s') == [0.05, 0.05, 0.0]
    assert vel('feso_smc_ro/jerk-ff').pop('jerk_feed_forward') is True
    assert vel('feso_smc_ro/ulag-0.05') == vel('feso_smc_ro/jerk-ff') == vel('feso_smc_ro')
    res = doc['results']
    assert res['feso_smc_ro/jerk-ff']['figure8_variants/r000'] != res['feso_smc_ro']['figure8_variants/r000']
    assert res['feso_smc_ro/ulag-0.05'] != res['feso_smc_ro']


def test_ablate_refuses_two_tables(ros_env, tmp_path):
    proc = subprocess.run([sys.executable, str(SCRIPT), '--lag-model', '--rotor-lag', '--out',
                           str(tmp_path)], env=ros_env, capture_output=True, text=True, timeout=120)
    assert proc.returncode == 2 and '--rotor-lag, --lag-model and --sensors: choose one table' \
        in proc.stderr


def test_ablate_sensors_table_flies_truth_rows_on_the_truth(ros_env, tmp_path):
    """--sensors (issue 22 E): the --lag-model draws; a truth row flies the same file without
    the sensors (other results than the estimate's row), an edit row carries exactly its edit."""
    out = tmp_path / 'se'
    proc = subprocess.run([sys.executable, str(SCRIPT), '--sensors', '--gains', 'tracklag7r',
                           '--draws', '1', '--duration', '3', '--variants', 'feso_smc_ro',
                           'feso_smc_ro/truth', 'feso_smc_ro/acc-0.01',
                           'feso_smc_ro/acc-measured', '--out', str(out)],
                          env=ros_env, capture_output=True, text=True, timeout=300)
    assert proc.returncode == 0, proc.stderr
    doc = json.loads((out / 'ablation.json').read_text())
    assert doc['header'].startswith('Sensor ablation')
    assert doc['cases'] == ['figure8_variants/r000', 'spraying_turbulence/r000',
                            'figure8_slow_rotor_all_axes/r000']
    files = {k: yaml.safe_load(v) for k, v in doc['gain_files'].items()}
    vel = lambda n: files[n]['position_controller']['ros__parameters']['velocity']  # noqa: E731
    assert files['feso_smc_ro/truth'] == files['feso_smc_ro']
    assert vel('feso_smc_ro/acc-0.01').pop('acceleration_filter_s') == 0.01
    assert vel('feso_smc_ro').pop('acceleration_filter_s') == 0.02
    # issue 22 F: the measured-acceleration row carries exactly that field and flies otherwise
    assert vel('feso_smc_ro/acc-measured').pop('acceleration_source') == 'measured'
    assert vel('feso_smc_ro/acc-measured').pop('acceleration_filter_s') == 0.02
    assert vel('feso_smc_ro/acc-measured') == vel('feso_smc_ro')
    res = doc['results']
    assert res['feso_smc_ro/truth'] != res['feso_smc_ro']
    assert res['feso_smc_ro/acc-measured'] != res['feso_smc_ro']
