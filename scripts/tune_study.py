#!/usr/bin/env python3
"""Batch runs and the SMC vs FESO-SMC study (docs/results.md).

    python scripts/tune_study.py batch [--out DIR] [--gains SET] [--controllers a,b] [SCENARIO ...]
    python scripts/tune_study.py tau   # flapping-lag sweep on paper_attitude_gust

``batch`` runs every scenario x controller in a multiprocessing pool (all cores) and writes
``DIR/metrics.md`` and ``DIR/metrics.csv`` (one row per run and window/error/axis) plus a
headline table on stdout.
"""
import argparse
import csv
import math
import multiprocessing as mp
import os
import sys

PAPER = ('paper_attitude_gust', 'paper_attitude_payload', 'paper_figure8')
HEADLINE = {'paper_attitude_gust': ('disturbance', 'attitude_deg', 'max_abs'),
            'paper_attitude_payload': ('payload', 'attitude_deg', 'ptp'),
            'paper_figure8': ('evaluation', 'position_m', 'max_abs')}


def _one(job):
    scenario, ctype, gains, overrides = job
    from heli_sim_pkg.inprocess import run_scenario
    try:
        r = run_scenario(scenario, ctype, gains=gains, plant_overrides=overrides or None)
    except Exception as exc:  # noqa: BLE001 - reported in the table
        return {'scenario': scenario, 'controller': ctype, 'gains': gains, 'error': repr(exc)}
    return {'scenario': r.scenario, 'controller': ctype, 'gains': r.gains, 'diverged': r.diverged,
            'rtf': r.real_time_factor, 'end_s': float(r.t_s[-1]), 'metrics': r.metrics,
            'overrides': overrides}


def run_jobs(jobs, processes=None):
    """Run (scenario, controller, gains, plant_overrides) jobs on all cores; list of dicts."""
    with mp.get_context('fork').Pool(processes or os.cpu_count()) as pool:
        return pool.map(_one, jobs, chunksize=1)


def _fmt(x):
    return 'nan' if x is None or (isinstance(x, float) and not math.isfinite(x)) else f'{x:.4g}'


def write_tables(results, out_dir):
    """metrics.csv (long form) and metrics.md (headline per run); returns the md lines."""
    os.makedirs(out_dir, exist_ok=True)
    rows = []
    for r in results:
        for w, m in (r.get('metrics') or {}).items():
            for e, axes in m.items():
                for a, v in axes.items():
                    rows.append([r['scenario'], r['controller'], r['gains'], r.get('diverged') or '',
                                 w, e, a, v['max_abs'], v['rms'], v['ptp'], v['drift']])
    with open(os.path.join(out_dir, 'metrics.csv'), 'w', newline='', encoding='utf-8') as fh:
        wr = csv.writer(fh)
        wr.writerow(['scenario', 'controller', 'gains', 'diverged', 'window', 'error', 'axis',
                     'max_abs', 'rms', 'ptp', 'drift'])
        wr.writerows(rows)
    md = ['| scenario | controller | gains | diverged | headline (window, error, stat) | '
          'axis 1 | axis 2 | axis 3 | RTF |', '| --- | --- | --- | --- | --- | --- | --- | --- | --- |']
    for r in results:
        if 'error' in r:
            md.append(f"| {r['scenario']} | {r['controller']} | {r['gains']} | ERROR {r['error']} |"
                      ' | | | | |')
            continue
        w, e, st = HEADLINE.get(r['scenario'], ('evaluation', 'attitude_deg', 'max_abs'))
        ax = r['metrics'].get(w, {}).get(e, {})
        vals = [f"{a} {_fmt(v[st])}" for a, v in ax.items()]
        vals += [''] * (3 - len(vals))
        md.append(f"| {r['scenario']} | {r['controller']} | {os.path.basename(r['gains'])} | "
                  f"{r.get('diverged') or 'no'} | {w}, {e}, {st} | {' | '.join(vals)} | "
                  f"{r['rtf']:.1f} |")
    with open(os.path.join(out_dir, 'metrics.md'), 'w', encoding='utf-8') as fh:
        fh.write('\n'.join(md) + '\n')
    return md


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split('\n')[0])
    sub = ap.add_subparsers(dest='cmd', required=True)
    b = sub.add_parser('batch')
    b.add_argument('scenarios', nargs='*', default=list(PAPER))
    b.add_argument('--out', default='results/batch')
    b.add_argument('--gains', default=None, help='gain set for every run (default: the scenario\'s)')
    b.add_argument('--controllers', default='smc,eso_smc,feso_smc')
    t = sub.add_parser('tau')
    t.add_argument('--out', default='results/tau')
    t.add_argument('--taus', default='0.005,0.01,0.02,0.035,0.05')
    a = ap.parse_args(argv)
    if a.cmd == 'batch':
        ctypes = a.controllers.split(',')
        jobs = [(s, c, a.gains, None) for s in a.scenarios for c in ctypes]
    else:
        jobs = [('paper_attitude_gust', c, None, {'flapping_time_constant_s': float(x)})
                for x in a.taus.split(',') for c in ('smc', 'eso_smc', 'feso_smc')]
    res = run_jobs(jobs)
    for j, r in zip(jobs, res):
        if j[3]:
            r['scenario'] = f"{r['scenario']} tau={j[3]['flapping_time_constant_s']}"
    md = write_tables(res, a.out)
    print('\n'.join(md))
    return 0


if __name__ == '__main__':
    sys.exit(main())
