#!/usr/bin/env python3
"""Real-time factor of the in-process runner (issue 12 targets: ideal >= 100x, realistic >= 60x).

    python scripts/bench/bench_inprocess.py [--scenario tuned_figure8] [--controllers feso_smc]
                                      [--gains tuned6] [--duration 60] [--profiles ideal,realistic]
                                      [--baseline REV] [--repeats 2] [--profile]

Prints, per controller and aircraft profile, two real-time factors beside the issue's target:
simulated s / wall s of the closed loop (``RunResult.real_time_factor``), and simulated s / CPU s
of the process (``time.process_time``: what one dedicated core would give; on this shared 2-core
machine the wall figure drops with the other engineers' load, the CPU figure less), over the whole
``run_scenario`` call (the same for a baseline; it includes the metrics after the loop) and, in
brackets, over the loop alone (``RunResult.cpu_time_s``, when the code has it). Each measurement
runs in a fresh Python process (after a 2 s
warm-up run in it, so the numba kernel's load is not counted); the best of ``--repeats``.

``--baseline REV`` (e.g. ``--baseline 3e1f2a0``, the commit before a change) also runs the same
measurement on the code of that commit (``git archive`` of the three Python packages into a
temporary directory, imported through PYTHONPATH), interleaved with the working tree's
(baseline, current, baseline, current, ...), and prints the ratio current / baseline. The machine
is shared: trust the ratio of one invocation, not one absolute figure.

``--loops python,auto`` measures the working tree's two implementations of the lockstep
loop side by side (``run_scenario(loop=...)``; each line says which loop ran).

``--profile`` prints a cProfile of one working-tree run per case instead (in this process).

The figures also go to a JSON file (scripts/bench/harness.py; not with ``--profile``).
"""
import argparse
import cProfile
import json
import os
import pstats
import subprocess
import sys
import tempfile
import time

import harness  # beside this script

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
PACKAGES = ('heli_sim_pkg', 'feso_smc_controller_pkg', 'trajectory_pkg')
TARGETS = {'ideal': 100.0, 'realistic': 60.0}


def _worker(spec):
    """Run one measurement in this process; print one JSON line."""
    from heli_sim_pkg.run.inprocess import run_scenario
    kw = dict(gains=spec['gains'], profile=spec['profile'])
    if spec.get('loop'):
        kw['loop'] = spec['loop']
    run_scenario(spec['scenario'], spec['controller'], duration_s=2.0, **kw)      # warm-up
    cpu0 = time.process_time()
    r = run_scenario(spec['scenario'], spec['controller'], duration_s=spec['duration'], **kw)
    cpu = time.process_time() - cpu0          # the whole call (a baseline has no cpu_time_s)
    sim_s = float(r.t_s[-1])
    loop_cpu = getattr(r, 'cpu_time_s', 0.0)
    print(json.dumps({'rtf': r.real_time_factor, 'wall_s': r.wall_time_s, 'cpu_s': cpu,
                      'cpu_rtf': sim_s / cpu, 'loop_cpu_rtf': sim_s / loop_cpu if loop_cpu else 0.0,
                      'sim_s': sim_s, 'diverged': r.diverged,
                      'loop': getattr(r, 'loop', 'python')}))


def _measure(spec, src_root):
    env = dict(os.environ)
    env['PYTHONPATH'] = os.pathsep.join([os.path.join(src_root, p) for p in PACKAGES]
                                        + [env.get('PYTHONPATH', '')])
    out = subprocess.run([sys.executable, os.path.abspath(__file__), '--worker', json.dumps(spec)],
                         env=env, capture_output=True, text=True, cwd=tempfile.gettempdir())
    if out.returncode != 0:
        raise RuntimeError(f'measurement failed ({src_root}):\n{out.stderr[-2000:]}')
    return json.loads(out.stdout.strip().splitlines()[-1])


def _extract(rev, dest):
    archive = subprocess.run(['git', '-C', ROOT, 'archive', rev, *PACKAGES], check=True,
                             capture_output=True).stdout
    subprocess.run(['tar', '-x', '-C', dest], input=archive, check=True)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split('\n')[0])
    ap.add_argument('--scenario', default='tuned_figure8')
    ap.add_argument('--controllers', default='feso_smc')
    ap.add_argument('--gains', default='tuned6', help="gain set ('' for the scenario's)")
    ap.add_argument('--duration', type=float, default=60.0)
    ap.add_argument('--profiles', default='ideal,realistic')
    ap.add_argument('--baseline', default=None, metavar='REV',
                    help='also measure the code of this git revision, interleaved')
    ap.add_argument('--loops', default='auto',
                    help="run_scenario loop(s) of the working tree, e.g. 'python,auto' "
                         "(one variant each; a baseline runs its own code's loop)")
    ap.add_argument('--repeats', type=int, default=2, help='measurements per variant (best kept)')
    ap.add_argument('--profile', action='store_true', help='cProfile one run per case instead')
    ap.add_argument('--worker', default=None, help=argparse.SUPPRESS)
    a = ap.parse_args(argv)
    if a.worker is not None:
        _worker(json.loads(a.worker))
        return 0
    gains = a.gains or None
    cases = [(c, p) for c in a.controllers.split(',') for p in a.profiles.split(',')]
    if a.profile:
        from heli_sim_pkg.run.inprocess import run_scenario
        for c, prof in cases:
            run_scenario(a.scenario, c, gains=gains, profile=prof, duration_s=2.0)
            pr = cProfile.Profile()
            pr.enable()
            r = run_scenario(a.scenario, c, gains=gains, profile=prof, duration_s=a.duration)
            pr.disable()
            pstats.Stats(pr).sort_stats('tottime').print_stats(25)
            print(f'{a.scenario} {c} {prof}: real-time factor {r.real_time_factor:.1f}x (profiled)')
        return 0
    bench = harness.Bench('bench_inprocess', argv)
    with tempfile.TemporaryDirectory(prefix='bench_inprocess_') as tmp:
        loops = a.loops.split(',')
        variants = [('current' if len(loops) == 1 else f'current {lp}', ROOT, lp) for lp in loops]
        if a.baseline:
            _extract(a.baseline, tmp)
            variants.insert(0, (f'baseline {a.baseline}', tmp, None))
        print(f'{a.scenario}, gains {gains or "(scenario)"}, {a.duration:g} s, best of {a.repeats} '
              f'per variant, each in a fresh process; load average {os.getloadavg()[0]:.2f}')
        for c, prof in cases:
            spec = {'scenario': a.scenario, 'controller': c, 'gains': gains, 'profile': prof,
                    'duration': a.duration}
            best, best_cpu, best_loop, ran = {}, {}, {}, {}
            for _ in range(a.repeats):
                for name, root, lp in variants:
                    m = _measure(dict(spec, loop=lp), root)
                    ran[name] = m.get('loop', 'python')
                    if m['diverged']:
                        print(f'  {name}: diverged {m["diverged"]}')
                    best[name] = max(best.get(name, 0.0), m['rtf'])
                    best_cpu[name] = max(best_cpu.get(name, 0.0), m['cpu_rtf'])
                    best_loop[name] = max(best_loop.get(name, 0.0), m['loop_cpu_rtf'])
            target = TARGETS.get(prof)
            for name, _, _ in variants:
                mark = '' if target is None else (
                    f'  (target >= {target:g}x on one core: '
                    f'{"met" if max(best_cpu[name], best_loop[name]) >= target else "NOT met"})')
                loop = f' [loop {best_loop[name]:.1f}x CPU]' if best_loop[name] else ''
                print(f'{c:10s} {prof:10s} {name:22s} real-time factor {best[name]:6.1f}x wall, '
                      f'{best_cpu[name]:6.1f}x CPU{loop}, {ran[name]} loop{mark}')
                key = f'{c}.{prof}.{name.replace(" ", "_")}'
                what = f'{a.scenario} {a.duration:g} s, {c}, {prof}, {name} ({ran[name]} loop), best of {a.repeats}'
                bench.figure(f'rtf_wall.{key}', best[name], 'x', what + ': sim s / wall s')
                bench.figure(f'rtf_cpu.{key}', best_cpu[name], 'x', what + ': sim s / CPU s, whole call')
                if best_loop[name]:
                    bench.figure(f'rtf_loop_cpu.{key}', best_loop[name], 'x', what + ': sim s / CPU s, loop')
            if a.baseline:
                b = variants[0][0]
                for name, _, _ in variants[1:]:
                    cpu_ratio = f'x{best_cpu[name] / best_cpu[b]:.2f} CPU'
                    print(f'{c:10s} {prof:10s} {"speed-up":22s} x{best[name] / best[b]:.2f} wall, '
                          f'{cpu_ratio} ({name} / baseline, same invocation)')
                    bench.figure(f'speedup_cpu.{c}.{prof}.{name.replace(" ", "_")}', best_cpu[name] / best_cpu[b], 'x',
                                 f'{name} / {b}, CPU real-time factors of one invocation')
        print(f'load average at the end {os.getloadavg()[0]:.2f}')
    bench.finish()
    return 0


if __name__ == '__main__':
    sys.exit(main())
