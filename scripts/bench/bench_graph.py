#!/usr/bin/env python3
"""Benchmark of the whole ROS graph (real processes, real DDS) on this machine; prints its figures.

    scripts/bench/bench_graph.py [--scenario tuned_figure8] [--controller feso_smc] [--duration S]

1. Lockstep, recorded (the way run_experiment.sh runs): the graph's real-time factor at the
   default rates, where a step's wall time goes (the simulator's own work vs waiting for the
   chain sim -> trajectory/disturbance -> position -> attitude -> sim), the CPU each node used per
   step, and the bag's completeness.
2. Lockstep without the recorder: what recording costs.
   Both in lockstep's default layout, composed (trajectory+disturbance and the two controllers
   as two processes), interleaved with runs of a process per node (``--separate``): the ratio of
   each pair is the figure to trust on a shared machine.
3. Realtime mode at the scenario's rate, in its default layout (composed, as run_experiment.sh
   flies it; before issue 29's composition in realtime this was a process per node): the
   late-command rate (commands that answered a state after the next state was already out).
Runs in a ROS_DOMAIN_ID of its own with localhost discovery: a free one claimed (the lock the
tests and the demo take), or the one set, locked (refused when another run holds it).
The figures also go to a JSON file (scripts/bench/harness.py).
"""
import argparse
import pathlib
import shutil
import sys
import tempfile

import harness  # beside this script

TARGET_X = 4.0   # issue 12: the recorded lockstep graph at the default settings


def one(label, scenario, controller, mode, record, root, compose):
    from heli_sim_pkg.run.experiment import final_status, run
    out = pathlib.Path(root) / label
    captured = []
    code = run(scenario, controller, mode, out, record=record, echo=captured.append, compose=compose)
    st = final_status(out)
    cpu = next((c for c in captured if c.startswith('run_experiment: CPU time per process')), '')
    if code != 0 or st is None:
        print(f'{label}: the run failed (status {code}):\n' + '\n'.join(captured))
        return None
    steps = st['step']
    print(f'\n== {label}: {scenario.name}, {controller}, {mode}, {"with" if record else "without"} recorder'
          + (', composed (the default)' if compose in (True, None) else ', separate processes (--separate)'))
    print(f'   {st["sim_time_s"]:.1f} s of sim time ({steps} steps) in {st["wall_time_s"]:.2f} s wall: '
          f'real-time factor {st["realtime_factor"]:.2f}')
    if mode == 'lockstep':
        per = 1e6 / steps
        print(f'   per step: {st["wall_time_s"] * per:.0f} us wall = simulator\'s own work '
              f'{st["own_work_s"] * per:.0f} us + waiting for the chain\'s answers '
              f'{st["wait_for_answers_s"] * per:.0f} us')
        print(f'   simulator CPU {st["cpu_time_s"] * per:.0f} us/step (incl. start-up)')
        if cpu:
            parts = cpu.split(':', 2)[2].split(',')
            print('   CPU per step of the other processes: ' + ', '.join(
                f'{p.split()[0]} {float(p.split()[1]) * per:.0f} us' for p in parts if p.strip()))
    else:
        late = st['late_commands']
        print(f'   late commands {late} of {st["commands"]} ({100.0 * late / max(1, st["commands"]):.2f} %), '
              f'missed {st["missed_commands"]}')
    if record:
        meta = (out / 'bag' / 'metadata.yaml').read_text()
        import yaml
        info = yaml.safe_load(meta)['rosbag2_bagfile_information']
        counts = {t['topic_metadata']['name']: t['message_count'] for t in info['topics_with_message_count']}
        per_step = {t: c for t, c in counts.items() if t not in ('/heli/sim_status', '/heli/run_info')}
        empty = sorted(t for t, c in per_step.items() if c == 0)   # the sensors, on the ideal profile
        full = [c for c in per_step.values() if c]
        print(f'   bag: {info["message_count"]} messages; per-step topics hold '
              f'{min(full)}..{max(full)} (states published: {steps + 1})'
              + (f'; empty: {", ".join(empty)}' if empty else ''))
    return st


def main():
    ap = argparse.ArgumentParser(description=__doc__.split('\n')[0])
    ap.add_argument('--scenario', default='tuned_figure8')
    ap.add_argument('--controller', default='feso_smc')
    ap.add_argument('--duration', type=float, default=None, help='shorten the scenario to S seconds')
    ap.add_argument('--keep', help='keep the run directories here')
    ap.add_argument('--pairs', type=int, default=1,
                    help='lockstep runs per layout (separate / composed), interleaved')
    opts = ap.parse_args()
    bench = harness.Bench('bench_graph')
    if not harness.own_domain('bench_graph'):
        return 2
    from heli_sim_pkg.world.scenario import load_scenario
    import dataclasses
    scenario = load_scenario(opts.scenario)
    if opts.duration:
        d = float(opts.duration)  # events after the shortened end are dropped
        scenario = dataclasses.replace(scenario, duration_s=d, disturbances=tuple(
            e for e in scenario.disturbances if e['start_s'] < d))
    root = opts.keep or tempfile.mkdtemp(prefix='bench_graph_')
    try:
        factors = {}
        for record in (True, False):
            kind = 'recorded' if record else 'unrecorded'
            for i in range(opts.pairs):
                for compose in (False, True):
                    label = f'lockstep_{kind}{"_composed" if compose else ""}_{i + 1}'
                    st = one(label, scenario, opts.controller, 'lockstep', record, root, compose)
                    if st is not None:
                        factors.setdefault((kind, compose), []).append(st['realtime_factor'])
        print('\n== lockstep real-time factors (separate processes -> composed, the default; '
              'each pair interleaved)')
        for kind in ('recorded', 'unrecorded'):
            a, b = factors.get((kind, False), []), factors.get((kind, True), [])
            ratios = [y / x for x, y in zip(a, b) if x > 0]
            print(f'   {kind:10s}: separate {", ".join(f"{x:.2f}" for x in a)}; composed '
                  f'{", ".join(f"{x:.2f}" for x in b)}'
                  + (f'; composed / separate per pair {", ".join(f"{r:.2f}" for r in ratios)}'
                     if ratios else ''))
            what = f'{scenario.name} {scenario.duration_s:g} s, {opts.controller}, lockstep {kind}'
            bench.figure(f'rtf.{kind}.separate', a, 'x', what + ', a process per node (each run)')
            bench.figure(f'rtf.{kind}.composed', b, 'x', what + ', composed: the default layout (each run)')
            bench.figure(f'composed_over_separate.{kind}', ratios, '', what + ', per interleaved pair')
        default = factors.get(('recorded', True), [])
        if default:
            print(f'   target (issue 12): recorded, default layout, >= {TARGET_X:g}x real time: met in '
                  f'{sum(f >= TARGET_X for f in default)} of {len(default)} runs')
            bench.figure('target_met_runs', [int(sum(f >= TARGET_X for f in default)), len(default)], 'of',
                         f'recorded composed runs at >= {TARGET_X:g}x real time (issue 12)')
        # realtime in its default layout (composed since issue 29, as run_experiment.sh flies it)
        st = one('realtime', scenario, opts.controller, 'realtime', False, root, compose=None)
        if st is not None:
            bench.figure('realtime_late_commands_pct', 100.0 * st['late_commands'] / max(1, st['commands']), '%',
                         f'realtime, unrecorded, the default (composed) layout: late of {st["commands"]} commands')
            bench.figure('realtime_missed_commands', st['missed_commands'], '', 'realtime: missed commands')
        bench.finish()
    finally:
        if not opts.keep:
            shutil.rmtree(root, ignore_errors=True)
    return 0


if __name__ == '__main__':
    sys.exit(main())
