#!/usr/bin/env python3
"""Error beside effort for every controller x scenario (x profile): the table of docs/results.md.

    python scripts/results_table.py [--controllers smc,smc_bl,eso_smc,feso_smc,feso_smc_gyro]
        [--gains SET_OR_FILE_PATTERN] [--workers N] [--json OUT.json] SCENARIO...

Runs every pair in process (the nodes' code, no DDS) on all cores and prints one markdown row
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
import multiprocessing as mp
import sys


def one(job):
    scenario, controller, gains = job
    from heli_sim_pkg.run.inprocess import run_scenario
    try:
        r = run_scenario(scenario, controller, gains=gains.format(controller=controller) if gains else None)
    except Exception as exc:  # a row with the reason, never a lost table
        return {'scenario': scenario, 'controller': controller, 'error': f'{type(exc).__name__}: {exc}'}
    # attitude tests: the disturbance's own window (the whole run starts with the 5 deg step);
    # trajectory runs: the whole evaluation span
    named = [w for w in r.metrics if w != 'evaluation']
    window = named[0] if named and 'position_m' not in r.metrics['evaluation'] else 'evaluation'
    ev = r.metrics[window]
    att = ev['attitude_deg']
    pos = ev.get('position_m')
    act = r.command_activity['windows'].get(window) or r.command_activity['run']
    return {'scenario': scenario, 'controller': controller, 'profile': r.profile, 'gains': r.gains,
            'diverged': r.diverged or (f"t = {r.crashed['t_s']:.3f} s (crashed): ground contact"
                                       if r.crashed else None),
            'sim_s': float(r.t_s[-1]), 'window': window,
            'att_max_deg': [att[a]['max_abs'] for a in ('roll', 'pitch', 'yaw')],
            'pos_max_m': [pos[a]['max_abs'] for a in ('x', 'y', 'z')] if pos else None,
            'tv_per_s': {ch: act[ch]['tv_per_s'] for ch in act},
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
    ap.add_argument('--workers', type=int, default=None)
    ap.add_argument('--json', default=None)
    a = ap.parse_args(argv)
    jobs = [(s, c, a.gains) for s in a.scenarios for c in a.controllers.split(',')]
    with mp.get_context('spawn').Pool(a.workers or mp.cpu_count()) as pool:
        rows = pool.map(one, jobs, chunksize=1)
    print(table(rows))
    if a.json:
        with open(a.json, 'w', encoding='utf-8') as fh:
            json.dump(rows, fh, indent=1)
    return 0


if __name__ == '__main__':
    sys.exit(main())
