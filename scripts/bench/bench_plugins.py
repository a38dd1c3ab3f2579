#!/usr/bin/env python3
"""Speed of the in-process runner's two paths (issue 25): a built-in type on the compiled loop
and on the Python loop, and plugin types (``pid``; the worked example ``example_pd`` from
examples/, laid into a temporary site directory) on the Python loop, which is the only loop a
plugin type has.

    python scripts/bench/bench_plugins.py [--scenario tuned_figure8] [--duration 20]
                                          [--profiles ideal,realistic] [--repeats 2]

Prints a host probe (scripts/bench/harness.py, which also writes the figures to a JSON file),
then per case the real-time factor (simulated s / wall s of the closed loop) and simulated s /
CPU s of the loop (``RunResult.cpu_time_s``: what one dedicated core would give); the best of
``--repeats``, after a 2-s warm-up run of the same case. The machine is shared: compare the
lines of one invocation, not one figure with another day's.
"""
import argparse
import os
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
sys.path.insert(0, HERE)
import harness  # noqa: E402  (beside this script)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument('--scenario', default='tuned_figure8')
    ap.add_argument('--duration', type=float, default=20.0)
    ap.add_argument('--profiles', default='ideal,realistic')
    ap.add_argument('--repeats', type=int, default=2)
    argv = sys.argv[1:] if argv is None else argv
    a = ap.parse_args(argv)
    bench = harness.Bench('bench_plugins', argv)
    sys.path.insert(0, os.path.join(ROOT, 'test'))
    from plugin_site import EXAMPLE, install
    site = install(EXAMPLE, os.path.join(tempfile.mkdtemp(prefix='heli_bench_site_'), 'site'))
    sys.path.insert(0, str(site))
    from feso_smc_controller_pkg.plugins import registry
    registry.reload()
    from heli_sim_pkg.run.inprocess import run_scenario

    print(f'scenario {a.scenario}, {a.duration:g} s, best of {a.repeats}')
    cases = [('feso_smc', 'tuned6', 'compiled'), ('feso_smc', 'tuned6', 'python'),
             ('smc', 'tuned6', 'compiled'), ('smc', 'tuned6', 'python'),
             ('pid', None, 'python'), ('example_pd', None, 'python')]
    for prof in a.profiles.split(','):
        for ctype, gains, loop in cases:
            kw = dict(gains=gains, profile=prof, loop=loop)
            run_scenario(a.scenario, ctype, duration_s=2.0, **kw)        # warm-up
            best = None
            for _ in range(a.repeats):
                r = run_scenario(a.scenario, ctype, duration_s=a.duration, **kw)
                sim = float(r.t_s[-1])
                fig = (r.real_time_factor, sim / r.cpu_time_s if r.cpu_time_s else 0.0)
                if best is None or fig[1] > best[1]:
                    best = fig
                assert r.loop == loop and r.diverged is None, (ctype, r.loop, r.diverged)
            kind = 'built-in' if registry.is_builtin(ctype) else 'plugin'
            print(f'{prof:9s} {ctype:11s} {kind:8s} {loop:8s} loop: {best[0]:7.1f}x real time '
                  f'(wall), {best[1]:7.1f}x per CPU s')
            key = f'{prof}.{ctype}.{loop}'
            bench.figure(f'rtf_wall.{key}', best[0], 'x', f'{a.scenario}: sim s per wall s ({kind} type)')
            bench.figure(f'sim_s_per_cpu_s.{key}', best[1], 'x', f'{a.scenario}: sim s per CPU s of the loop')
    bench.finish()
    return 0


if __name__ == '__main__':
    sys.exit(main())
