"""The benchmark harness (scripts/bench/harness.py): a real benchmark (bench_core --quick) prints
its host probe and writes one JSON result that says which commit, machine and load it measured;
the renderer turns results into docs/bench/README.md, and the committed one is what it renders."""
import datetime
import json
import os
import pathlib
import subprocess
import sys

import pytest

WS = pathlib.Path(__file__).resolve().parents[1]
BENCH = WS / 'scripts' / 'bench'
sys.path.insert(0, str(BENCH))
import harness  # noqa: E402
import render  # noqa: E402


def test_a_quick_benchmark_writes_its_figures_commit_host_and_load(tmp_path):
    env = dict(os.environ, **{harness.ENV_DIR: str(tmp_path)})
    r = subprocess.run([sys.executable, str(BENCH / 'bench_core.py'), '--quick'], env=env, cwd=tmp_path,
                       capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stdout + r.stderr
    assert r.stdout.startswith('host: ') and ' cores, load average ' in r.stdout.splitlines()[0], r.stdout
    files = list((tmp_path / 'bench_core').glob('*.json'))
    assert len(files) == 1, files
    assert f'figures written to {files[0]}' in r.stdout
    doc = harness.load_result(files[0])
    head = subprocess.run(['git', '-C', str(WS), 'rev-parse', 'HEAD'], capture_output=True, text=True).stdout.strip()
    assert doc['bench'] == 'bench_core' and doc['argv'] == ['--quick'] and doc['commit'] == head
    assert files[0].name.endswith(f'-{head[:10]}.json')
    assert isinstance(doc['dirty'], bool)
    taken = datetime.datetime.strptime(doc['date_utc'], '%Y-%m-%dT%H:%M:%SZ').replace(tzinfo=datetime.timezone.utc)
    assert abs((datetime.datetime.now(datetime.timezone.utc) - taken).total_seconds()) < 600
    h = doc['host']
    assert h['cores'] == os.cpu_count() and h['cpu_model'] and h['python']
    assert len(h['load_avg_start']) == 3 and len(h['load_avg_end']) == 3
    assert 0.0 < h['busy_loop_core_share'] <= 1.05 and h['sleep_1ms_overshoot_p99_ms'] >= 0.0
    figs = doc['figures']
    for ctype in ('smc', 'eso_smc', 'feso_smc'):
        f = figs[f'channel_step_us.{ctype}']
        assert f['unit'] == 'us' and f['value'] > 0.0 and f['what'], f
    # a figure that is a check, not a speed: the tuner equals an independent implementation
    assert figs['tuner_weighted_max_diff']['value'] < 1e-12, figs['tuner_weighted_max_diff']
    # the printed figure is the filed one
    assert f"{figs['tuner_centroid_us']['value']:6.2f} us/eval" in r.stdout


def test_the_renderer_tabulates_the_newest_result_of_each_benchmark(tmp_path):
    for i, (date, value) in enumerate((('2026-12-24T10:00:00Z', 1.0), ('2026-12-24T11:00:00Z', 2.5))):
        b = harness.Bench('bench_demo', argv=['--x'], out_dir=tmp_path, probe=False, echo=None)
        b.figure('step_us', value, 'us', 'one step')
        b.started = datetime.datetime.strptime(date, '%Y-%m-%dT%H:%M:%SZ').replace(
            tzinfo=datetime.timezone.utc).timestamp()
        b.finish()
    text = render.render(tmp_path)
    assert '## bench_demo' in text and '`scripts/bench/bench_demo.py --x`' in text
    assert '| `step_us` | 2.5 | us | one step |' in text and '| `step_us` | 1 |' not in text
    assert 'taken 2026-12-24T11:00:00Z' in text and 'Earlier results: [2026-12-24T10:00:00Z]' in text
    assert render.main(['--dir', str(tmp_path), '--check']) == 1        # no README yet
    assert render.main(['--dir', str(tmp_path)]) == 0
    assert render.main(['--dir', str(tmp_path), '--check']) == 0
    (tmp_path / 'README.md').write_text(text.replace('2.5', '2.4'))    # a figure edited by hand
    assert render.main(['--dir', str(tmp_path), '--check']) == 1


def test_the_committed_rendering_is_what_the_committed_results_give():
    r = subprocess.run([sys.executable, str(BENCH / 'render.py'), '--check'], capture_output=True, text=True,
                       timeout=60)
    assert r.returncode == 0, r.stdout + r.stderr
    assert list(harness.RECORD_DIR.glob('*/*.json')), 'docs/bench holds no recorded result'


def test_bad_results_and_figures_are_refused_naming_what(tmp_path):
    bad = tmp_path / 'x.json'
    bad.write_text(json.dumps({'schema': harness.SCHEMA, 'bench': 'b', 'date_utc': 'd', 'commit': None,
                               'host': {}}))
    with pytest.raises(ValueError, match=r'x\.json: figures: missing'):
        harness.load_result(bad)
    bad.write_text('{')
    with pytest.raises(ValueError, match=r'x\.json: not a readable benchmark result'):
        harness.load_result(bad)
    b = harness.Bench('bench_demo', out_dir=tmp_path, probe=False, echo=None)
    with pytest.raises(TypeError, match='a benchmark figure must be'):
        b.figure('k', object())
    with pytest.raises(ValueError, match='Bench name'):
        harness.Bench('../x', out_dir=tmp_path, probe=False, echo=None)
    b.figure('nan', float('nan'))
    assert b.result()['figures']['nan']['value'] is None        # JSON has no NaN: null
