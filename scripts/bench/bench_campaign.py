#!/usr/bin/env python3
"""Benchmark of the campaign runner and the tuner (docs/campaigns.md, "Benchmark").

    python scripts/bench/bench_campaign.py [--spec quick] [--trials 4] [--no-tune]

Prints:
- campaign throughput (simulated s per wall s) of a plain loop over ``run_one`` (no table, no
  Dask), of ``run_campaign`` serial (the Parquet part files), and on a LocalCluster of 1 and 2
  workers (cluster start-up and the preflight timed apart); the Dask overhead = wall(Dask, 1 worker) / wall(plain
  loop) - 1, and per run;
- tuning time per trial (training set heli_sim_pkg/campaigns/train/smoke.yaml) in process and
  on 2 workers.
Dask workers are warmed with one run first (imports, first gain-file parse): the figures are the
steady state; the cluster start-up is printed apart.
The machine's other load changes every figure: run it on a quiet machine, and read the ratios.
The figures also go to a JSON file (scripts/bench/harness.py).
"""
import argparse
import os
import sys
import tempfile
import time

import harness  # beside this script


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split('\n')[0])
    ap.add_argument('--spec', default='quick')
    ap.add_argument('--trials', type=int, default=4)
    ap.add_argument('--no-tune', action='store_true')
    a = ap.parse_args(argv)
    bench = harness.Bench('bench_campaign', argv)

    from distributed import Client, LocalCluster

    from heli_sim_pkg.campaign import load_spec, read_table, run_campaign, run_one
    from heli_sim_pkg.campaign.runner import preflight

    spec = load_spec(a.spec)
    print(f'spec {spec.name}: {len(spec.runs)} runs, cpu_count {os.cpu_count()}, '
          f'load {os.getloadavg()[0]:.1f}')
    sim_s = None
    lines = []

    # plain loop (warm the imports first: every path below pays them once)
    run_one(spec.runs[0], spec.name)
    t0 = time.perf_counter()
    rows = [run_one(r, spec.name) for r in spec.runs]
    plain = time.perf_counter() - t0
    sim_s = sum(r['sim_time_s'] for r in rows)
    lines.append(('plain loop (run_one)', plain, None))

    inside = {}
    cpu_plain = sum(r['cpu_time_s'] for r in rows)
    with tempfile.TemporaryDirectory() as d:
        t0 = time.perf_counter()
        run_campaign(spec, os.path.join(d, 'serial'), scheduler='serial', progress=False,
                     check=False)
        lines.append(('run_campaign serial', time.perf_counter() - t0, None))
        t0 = time.perf_counter()
        preflight(spec)
        pre = time.perf_counter() - t0
        for n in (1, 2):
            t0 = time.perf_counter()
            cluster = LocalCluster(n_workers=n, threads_per_worker=1, processes=True,
                                   dashboard_address=':0')
            client = Client(cluster)
            client.wait_for_workers(n)
            start = time.perf_counter() - t0
            # warm every worker (imports, first gain-file parse) with one run: steady state
            client.run(run_one, spec.runs[0], spec.name)
            t0 = time.perf_counter()
            run_campaign(spec, os.path.join(d, f'dask{n}'), scheduler=client, progress=False,
                         check=False)
            lines.append((f'Dask LocalCluster, {n} worker(s)', time.perf_counter() - t0, start))
            t = read_table(os.path.join(d, f'dask{n}'))
            inside[n] = (sum(t.column('wall_time_s').to_pylist()),
                         sum(t.column('cpu_time_s').to_pylist()))
            client.close()
            cluster.close()
        assert read_table(os.path.join(d, 'dask2')).num_rows == len(spec.runs)

    print(f'\ncampaign: {sim_s:.1f} s simulated in {len(spec.runs)} runs')
    print('| runner | wall s | sim s / wall s | cluster start s |')
    print('| --- | --- | --- | --- |')
    bench.figure('spec', spec.name, '', f'{len(spec.runs)} runs, {sim_s:.1f} s simulated')
    keys = {'plain loop (run_one)': 'plain', 'run_campaign serial': 'serial',
            'Dask LocalCluster, 1 worker(s)': 'dask1', 'Dask LocalCluster, 2 worker(s)': 'dask2'}
    for name, wall, start in lines:
        print(f'| {name} | {wall:.1f} | {sim_s / wall:.2f} | '
              f'{"" if start is None else f"{start:.1f}"} |')
        bench.figure(f'sim_s_per_wall_s.{keys[name]}', sim_s / wall, 'sim s / wall s', name)
        if start is not None:
            bench.figure(f'cluster_start_s.{keys[name]}', start, 's', f'{name}: start-up')
    d1 = dict((n, w) for n, w, _ in lines)['Dask LocalCluster, 1 worker(s)']
    print(f'Dask overhead (1 worker vs plain loop): {100 * (d1 / plain - 1):+.1f} % '
          f'({(d1 - plain) / len(spec.runs) * 1e3:+.0f} ms per run)')
    w1, c1 = inside[1]
    print(f'  time outside the runs on 1 worker (scheduling, transfer, part files): '
          f'{(d1 - w1) / len(spec.runs) * 1e3:.0f} ms per run; CPU inside the runs: plain loop '
          f'{cpu_plain:.1f} s, Dask {c1:.1f} s ({100 * (c1 / cpu_plain - 1):+.1f} %)')
    print(f'single-core throughput (sim s per CPU s of the runs): {sim_s / cpu_plain:.2f}; '
          f'2 workers: {sim_s / inside[2][1]:.2f} per worker')
    print(f'preflight (every distinct set-up built once, before any run): {pre:.1f} s')
    bench.figure('dask_overhead_1_worker_pct', 100 * (d1 / plain - 1), '%',
                 'wall(Dask, 1 worker) / wall(plain loop) - 1')
    bench.figure('outside_runs_ms_per_run', (d1 - w1) / len(spec.runs) * 1e3, 'ms',
                 'time outside the runs on 1 worker (scheduling, transfer, part files), per run')
    bench.figure('sim_s_per_cpu_s.single_core', sim_s / cpu_plain, 'sim s / CPU s', 'plain loop, CPU of the runs')
    bench.figure('sim_s_per_cpu_s.per_worker_of_2', sim_s / inside[2][1], 'sim s / CPU s', '2 Dask workers, per worker')
    bench.figure('preflight_s', pre, 's', 'every distinct set-up built once, before any run')

    if not a.no_tune:
        from heli_sim_pkg.campaign.spec import spec_dir
        from heli_sim_pkg.campaign.tuning import tune
        train = os.path.join(spec_dir(), 'train', 'smoke.yaml')
        print(f'\ntuning: feso_smc, {a.trials} trials of {train} (batch 2)')
        print('| evaluation | s per trial |')
        print('| --- | --- |')
        for workers in (0, 2):
            with tempfile.TemporaryDirectory() as d:
                kw = {'workers': 0}
                if workers:
                    cluster = LocalCluster(n_workers=workers, threads_per_worker=1,
                                           processes=True, dashboard_address=':0')
                    client = Client(cluster)
                    client.wait_for_workers(workers)
                    client.run(run_one, spec.runs[0], spec.name)      # warm
                    kw = {'scheduler': client}
                r = tune('feso_smc', 'ideal', a.trials, train, os.path.join(d, 'g.yaml'),
                         batch=2, progress=False, **kw)
                if workers:
                    client.close()
                    cluster.close()
                print(f'| {"in process" if workers == 0 else f"{workers} Dask workers (warm)"} | '
                      f'{r.wall_time_s / a.trials:.2f} |')
                bench.figure(f'tuning_s_per_trial.{"in_process" if workers == 0 else f"dask{workers}"}',
                             r.wall_time_s / a.trials, 's', f'feso_smc, {a.trials} trials of smoke.yaml, batch 2')
    bench.finish()
    return 0


if __name__ == '__main__':
    sys.exit(main())
