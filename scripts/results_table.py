#!/usr/bin/env python3
"""Error beside effort for every controller x scenario (x profile): the table of docs/results.md.

    python scripts/results_table.py [--controllers smc,smc_bl,eso_smc,feso_smc,feso_smc_gyro]
        [--gains SET_OR_FILE_PATTERN] [--workers N] [--json OUT.json] SCENARIO...

Runs every pair in process (the nodes' code, no DDS) as a batch on the campaign's Dask runner
(heli_sim_pkg.campaign.batch: ``--out DIR/results.parquet``, all cores) and prints one markdown row
per run: divergence, the max |error| of attitude (deg, roll/pitch/yaw) and position (m,
x/y/z) over the scenario's disturbance window (attitude tests: their first named window; trajectory
runs: the whole evaluation span), and the effort of the commands (``command_activity``: total
variation per second of lon/lat/tail and the largest at-travel-limit fraction). ``--gains`` may
hold ``{controller}``, e.g. ``results/tuned/gains_{controller}.yaml``. Run after
``. scripts/env.sh``.
"""
import argparse
import json
import math
import sys


def one(row, run):
    """The table's fields of one batch row (heli_sim_pkg.campaign.batch)."""
    from heli_sim_pkg.campaign.batch import batch_results
    from heli_sim_pkg.campaign.runner import CHANNELS
    scenario, controller = row['scenario'], row['controller']
    if row['status'] in ('error', 'lost'):     # a row with the reason, never a lost table
        return {'scenario': scenario, 'controller': controller, 'error': row['error']}
    metrics = batch_results([row], [run])[0]['metrics']
    activity = json.loads(row['metrics_json'])['command_activity']
    # attitude tests: the disturbance's own window (the whole run starts with the 5 deg step);
    # trajectory runs: the whole evaluation span
    named = [w for w in metrics if w != 'evaluation']
    window = named[0] if named and 'position_m' not in metrics['evaluation'] else 'evaluation'
    ev = metrics[window]
    att = ev['attitude_deg']
    pos = ev.get('position_m')
    act = activity['windows'].get(window) or activity['run']
    return {'scenario': scenario, 'controller': controller, 'profile': row['profile'],
            'gains': row['gains'],
            'diverged': row['diverged_reason'] or (f"t = {row['crash_time_s']:.3f} s (crashed): "
                                                   f"ground contact" if row['crashed'] else None),
            'sim_s': row['sim_time_s'], 'window': window,
            'att_max_deg': [att[a]['max_abs'] for a in ('roll', 'pitch', 'yaw')],
            'pos_max_m': [pos[a]['max_abs'] for a in ('x', 'y', 'z')] if pos else None,
            'tv_per_s': {ch: act[ch]['tv_per_s'] for ch in CHANNELS if ch in act},
            'at_limit': max(act[ch]['at_limit_fraction'] or 0.0 for ch in ('lon', 'lat', 'tail')),
            'at_rate_limit': max(act[ch]['at_rate_limit_fraction'] or 0.0 for ch in ('lon', 'lat', 'tail'))}


def _f(x, nd=2):
    return '—' if x is None or (isinstance(x, float) and math.isnan(x)) else f'{x:.{nd}f}'


def table(rows):
    lines = ['| scenario | profile | window | controller | diverged | att. max deg (r/p/y) | '
             'pos. max m (x/y/z) | TV rad/s (lon/lat/tail) | at limit | at rate limit |',
             '| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |']
    for r in rows:
        if 'error' in r:
            lines.append(f"| {r['scenario']} | | | {r['controller']} | failed: {r['error']} | | | | | |")
            continue
        div = f"at {r['diverged'].split(':')[0]}" if r['diverged'] else 'no'
        att = '/'.join(_f(x, 2) for x in r['att_max_deg'])
        pos = '/'.join(_f(x, 3) for x in r['pos_max_m']) if r['pos_max_m'] else '—'
        tv = '/'.join(_f(r['tv_per_s'][c], 2) for c in ('lon', 'lat', 'tail'))
        lines.append(f"| {r['scenario']} | {r['profile']} | {r['window']} | {r['controller']} | {div} | {att} | {pos} "
                     f"| {tv} | {_f(r['at_limit'], 3)} | {_f(r['at_rate_limit'], 3)} |")
    return '\n'.join(lines)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split('\n')[0])
    ap.add_argument('scenarios', nargs='+')
    ap.add_argument('--controllers', default='smc,smc_bl,eso_smc,feso_smc,feso_smc_gyro')
    ap.add_argument('--gains', default=None)
    ap.add_argument('--workers', type=int, default=None, help='local cluster size (0 = serial)')
    ap.add_argument('--out', default='results/results_table',
                    help='directory of the runs\' campaign table (results.parquet; resumable)')
    ap.add_argument('--json', default=None)
    a = ap.parse_args(argv)
    from heli_sim_pkg.campaign.batch import BatchJob, batch_spec, run_batch
    jobs = [BatchJob(s, c, a.gains.format(controller=c) if a.gains else None, name=s)
            for s in a.scenarios for c in a.controllers.split(',')]
    spec = batch_spec(jobs, name='results_table')
    rows = [one(r, run) for r, run in zip(run_batch(spec, a.out, workers=a.workers, progress=False),
                                          spec.runs)]
    print(table(rows))
    if a.json:
        with open(a.json, 'w', encoding='utf-8') as fh:
            json.dump(rows, fh, indent=1)
    return 0


if __name__ == '__main__':
    sys.exit(main())
