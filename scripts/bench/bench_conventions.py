#!/usr/bin/env python3
"""What the ecosystem's topics (issue 27: /tf, /tf_static, /diagnostics, /heli/reference_pose,
NavSatFix) cost the recorded lockstep graph; prints its figures with a host probe.

    scripts/bench/bench_conventions.py [--scenario tuned_figure8] [--duration S] [--pairs N]

Pairs of runs in lockstep's default layout (composed, recorded), interleaved: one as a run
records today (the new topics published and recorded), one with them off (heli_sim
``ros_conventions:=false``, the controllers' ``diagnostics_period_s:=0``, the trajectory's
``reference_pose:=false``, the recorder on ``GRAPH_TOPICS`` only: the graph before issue 27).
Per run: the real-time factor, the bag's size on disk and its message count.
Runs in a ROS_DOMAIN_ID of its own with localhost discovery: a free one claimed (the lock the
tests and the demo take), or the one set, locked (refused when another run holds it).
The figures also go to a JSON file (scripts/bench/harness.py).
"""
import argparse
import dataclasses
import os
import pathlib
import shutil
import sys
import tempfile

import harness  # beside this script


def bag_bytes(bag):
    return sum(f.stat().st_size for f in pathlib.Path(bag).rglob('*') if f.is_file())


def main():
    ap = argparse.ArgumentParser(description=__doc__.split('\n')[0])
    ap.add_argument('--scenario', default='tuned_figure8')
    ap.add_argument('--controller', default='feso_smc')
    ap.add_argument('--duration', type=float, default=10.0, help='shorten the scenario to S seconds')
    ap.add_argument('--pairs', type=int, default=2)
    ap.add_argument('--keep', help='keep the run directories here')
    opts = ap.parse_args()
    bench = harness.Bench('bench_conventions')
    if not harness.own_domain('bench_conventions'):
        return 2
    import yaml
    from heli_sim_pkg.run import experiment
    from heli_sim_pkg.recording.bag import GRAPH_TOPICS
    from heli_sim_pkg.world.scenario import load_scenario

    scenario = load_scenario(opts.scenario)
    d = float(opts.duration)
    scenario = dataclasses.replace(scenario, duration_s=d, disturbances=tuple(
        e for e in scenario.disturbances if e['start_s'] < d))
    full_params = experiment.node_parameters

    def without(*args, **kw):     # the graph before issue 27
        p = full_params(*args, **kw)
        p['heli_sim']['ros_conventions'] = False
        p['position_controller']['diagnostics_period_s'] = 0.0
        p['attitude_controller']['diagnostics_period_s'] = 0.0
        p['trajectory']['reference_pose'] = False
        p['recorder']['topics'] = list(GRAPH_TOPICS)
        return p

    print(f'{scenario.name} shortened to {d:g} s, '
          f'{opts.controller}, lockstep, composed, recorded')
    root = pathlib.Path(opts.keep or tempfile.mkdtemp(prefix='bench_conventions_'))
    rows = {'with': [], 'without': []}
    try:
        for i in range(opts.pairs):
            for kind in ('with', 'without'):
                experiment.node_parameters = full_params if kind == 'with' else without
                out = root / f'{kind}_{i + 1}'
                lines = []
                code = experiment.run(scenario, opts.controller, 'lockstep', out, echo=lines.append)
                st = experiment.final_status(out)
                if code != 0 or st is None:
                    print(f'{out.name}: the run failed ({code}):\n' + '\n'.join(lines))
                    continue
                meta = yaml.safe_load((out / 'bag' / 'metadata.yaml').read_text())
                info = meta['rosbag2_bagfile_information']
                size = bag_bytes(out / 'bag')
                rows[kind].append((st['realtime_factor'], size, info['message_count']))
                print(f'{out.name:10s}: real-time factor {st["realtime_factor"]:.2f}, bag {size / 1e6:.2f} MB, '
                      f'{info["message_count"]} messages, {st["step"]} steps, '
                      f'load {os.getloadavg()[0]:.1f}', flush=True)
    finally:
        experiment.node_parameters = full_params
        if not opts.keep:
            shutil.rmtree(root, ignore_errors=True)
    if rows['with'] and rows['without']:
        w = [r for r in rows['with']]
        wo = [r for r in rows['without']]
        mean = lambda xs: sum(xs) / len(xs)  # noqa: E731
        print(f'\nmean real-time factor: with {mean([r[0] for r in w]):.2f}, without '
              f'{mean([r[0] for r in wo]):.2f} (ratio {mean([r[0] for r in w]) / mean([r[0] for r in wo]):.3f}); '
              f'per pair: ' + ', '.join(f'{a[0] / b[0]:.3f}' for a, b in zip(w, wo)))
        print(f'bag size: with {mean([r[1] for r in w]) / 1e6:.2f} MB, without '
              f'{mean([r[1] for r in wo]) / 1e6:.2f} MB (x{mean([r[1] for r in w]) / mean([r[1] for r in wo]):.3f}); '
              f'messages {w[0][2]} vs {wo[0][2]}')
        what = f'{scenario.name} {d:g} s, {opts.controller}, lockstep composed recorded'
        for kind, rs in (('with', w), ('without', wo)):
            bench.figure(f'rtf.{kind}', [r[0] for r in rs], 'x', f'{what}, ecosystem topics {kind} (each run)')
            bench.figure(f'bag_mb.{kind}', mean([r[1] for r in rs]) / 1e6, 'MB', f'{what}, {kind}: mean bag size')
            bench.figure(f'messages.{kind}', rs[0][2], '', f'{what}, {kind}: messages in the bag')
        bench.figure('rtf_ratio', mean([r[0] for r in w]) / mean([r[0] for r in wo]), '',
                     'mean real-time factor with / without')
        bench.figure('bag_size_ratio', mean([r[1] for r in w]) / mean([r[1] for r in wo]), '',
                     'mean bag size with / without')
    bench.finish()
    return 0


if __name__ == '__main__':
    sys.exit(main())
