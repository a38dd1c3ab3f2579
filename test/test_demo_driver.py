"""The demo driver on one 1-s scenario with SMC and FESO-SMC through the real node graph."""
import json
import re
import subprocess
import sys
import time
from pathlib import Path


WS = Path(__file__).resolve().parents[1]

SCENARIO = """\
name: demo_short
description: "test: 1 s attitude hold at 5 deg with a 10 N*m moment pulse at 0.4 s for 0.2 s"
duration_s: 1.0
mode: attitude
trajectory:
  type: attitude_step
  target_deg: [5.0, 5.0, 5.0]
disturbances:
  - {type: pulse, start_s: 0.4, width_s: 0.2, moment_nm: 10.0}
gains: table5
seed: 0
windows:
  disturbance: [0.4, 1.0]
"""


def test_demo_driver_one_short_scenario_two_controllers(tmp_path, ros_env):
    scenario = tmp_path / 'demo_short.yaml'
    scenario.write_text(SCENARIO)
    out = tmp_path / 'demo'
    env = dict(ros_env, MPLBACKEND='Agg')
    t0 = time.monotonic()
    proc = subprocess.run([sys.executable, '-m', 'heli_sim_pkg.campaign.demo', '--out', str(out),
                           '--scenarios', str(scenario), '--controllers', 'smc', 'feso_smc'],
                          env=env, cwd=WS, capture_output=True, text=True, timeout=600)
    wall = time.monotonic() - t0
    assert proc.returncode == 0, proc.stdout + proc.stderr
    # progress of both runs was printed, and where the report is
    assert '[1/2] demo_short with smc' in proc.stdout
    assert '[2/2] demo_short with feso_smc' in proc.stdout
    assert 'progress: sim 1.00 s' in proc.stdout
    assert f'report: {out / "report.md"}' in proc.stdout
    # one bag per run, the per-scenario analysis of both
    for ctrl in ('smc', 'feso_smc'):
        assert (out / 'runs' / f'demo_short_{ctrl}' / 'bag' / 'metadata.yaml').is_file()
    runs = json.loads((out / 'demo_short' / 'metrics.json').read_text())['runs']
    assert [m['controller'] for m in runs] == ['smc', 'feso_smc']
    assert all(m['finished'] and m['error'] is None and m['steps'] == 200 for m in runs)
    assert all(m['windows']['disturbance']['attitude_samples'] == 120 for m in runs)
    # the top-level report names both runs as completed and its links resolve
    text = (out / 'report.md').read_text()
    rows = [ln for ln in text.splitlines() if ln.startswith('| demo_short |')]
    assert [r.split('|')[2].strip() for r in rows] == ['smc', 'feso_smc']
    assert all('| completed |' in r and '| table5 |' in r for r in rows)
    assert 'Paper vs this project' in text
    for link in re.findall(r'\]\(([^)]+)\)', text):
        assert (out / link).exists(), link
    assert '(demo_short/report.md)' in text
    # the report can be rebuilt from the runs' result.json without running anything
    (out / 'report.md').unlink()
    again = subprocess.run([sys.executable, '-m', 'heli_sim_pkg.campaign.demo', '--out', str(out),
                            '--scenarios', str(scenario), '--report-only'], env=env, cwd=WS,
                           capture_output=True, text=True, timeout=60)
    assert again.returncode == 0, again.stderr
    rebuilt = (out / 'report.md').read_text()
    assert rebuilt.count('| demo_short |') == 2 and '--report-only' in rebuilt
    # a rerun into the same directory replaces the runs; a foreign directory is refused
    foreign = tmp_path / 'foreign'
    foreign.mkdir()
    (foreign / 'keep.txt').write_text('x')
    bad = subprocess.run([sys.executable, '-m', 'heli_sim_pkg.campaign.demo', '--out', str(foreign),
                          '--scenarios', str(scenario)], env=env, cwd=WS, capture_output=True,
                         text=True, timeout=60)
    assert bad.returncode == 2 and 'refusing to write into it' in bad.stderr
    assert (foreign / 'keep.txt').exists() and not (foreign / 'runs').exists()
    del wall, t0  # no wall-clock bound: the machine is shared (docs/testing.md)


CAMPAIGN = """
name: demo_tiny
description: "2 short randomised runs for the demo test"
seed: 3
replicates: 1
duration_s: 1.0
controllers: [smc, feso_smc]
reference_controller: smc
gains: [scenario]
profiles: [ideal]
worst_runs: 1
window: disturbance
scenarios:
  - scenario: {scenario}
    family: gust
randomize:
  - {{name: pulse_moment_nm, target: "disturbances[0].moment_nm", distribution: uniform, low: 5.0, high: 15.0}}
"""


def test_demo_runs_a_campaign_and_puts_its_summary_in_the_report(tmp_path, ros_env):
    scenario = tmp_path / 'demo_short.yaml'
    scenario.write_text(SCENARIO)
    spec = tmp_path / 'demo_tiny.yaml'
    spec.write_text(CAMPAIGN.format(scenario=scenario))
    out = tmp_path / 'demo'
    proc = subprocess.run([sys.executable, '-m', 'heli_sim_pkg.campaign.demo', '--out', str(out),
                           '--scenarios', str(scenario), '--controllers', 'feso_smc',
                           '--campaigns', str(spec)], env=dict(ros_env, MPLBACKEND='Agg'), cwd=WS,
                          capture_output=True, text=True, timeout=600)
    assert proc.returncode == 0, proc.stdout + proc.stderr
    cdir = out / 'campaign' / 'demo_tiny'
    assert (cdir / 'results.parquet').is_file() and (cdir / 'report.md').is_file()
    text = (out / 'report.md').read_text()
    assert '## The fair comparison' in text and '### `demo_tiny`' in text
    assert '(campaign/demo_tiny/report.md)' in text
    for link in re.findall(r'\]\(([^)]+)\)', text):
        assert (out / link).exists(), link


def test_demo_refuses_a_bad_campaign_spec_before_any_run(tmp_path, ros_env):
    scenario = tmp_path / 'demo_short.yaml'
    scenario.write_text(SCENARIO)
    spec = tmp_path / 'demo_bad.yaml'
    spec.write_text(CAMPAIGN.format(scenario=scenario).replace('name: demo_tiny', 'name: demo_bad')
                    .replace('controllers: [smc, feso_smc]', 'controllers: [smc, lqr]'))
    proc = subprocess.run([sys.executable, '-m', 'heli_sim_pkg.campaign.demo', '--out', str(tmp_path / 'o'),
                           '--scenarios', str(scenario), '--campaigns', str(spec)], env=ros_env,
                          cwd=WS, capture_output=True, text=True, timeout=600)
    assert proc.returncode == 2, proc.stdout + proc.stderr
    assert 'controllers' in proc.stderr and 'lqr' in proc.stderr
    assert not (tmp_path / 'o').exists()


def test_demo_driver_rejects_bad_scenario_before_any_run(tmp_path, ros_env):
    bad = tmp_path / 'bad_case.yaml'
    bad.write_text(SCENARIO.replace('name: demo_short', 'name: bad_case')
                   .replace('duration_s: 1.0', 'duration_s: -1.0'))
    proc = subprocess.run([sys.executable, '-m', 'heli_sim_pkg.campaign.demo', '--out',
                           str(tmp_path / 'o'), '--scenarios', str(bad)], env=ros_env, cwd=WS,
                          capture_output=True, text=True, timeout=60)
    assert proc.returncode == 2
    assert 'bad_case.yaml' in proc.stderr and 'duration_s' in proc.stderr
    assert not (tmp_path / 'o').exists()
