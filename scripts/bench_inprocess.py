#!/usr/bin/env python3
"""Real-time factor of the in-process runner on the 60 s paper_figure8 (target >= 20x).

    python scripts/bench_inprocess.py [--controllers smc,feso_smc] [--duration 60] [--profile]
                                      [--gains tuned6]

With the paper's gains (the scenario's default) only the SMC runs the whole 60 s; ``--gains
tuned6`` runs every controller through it.
"""
import argparse
import cProfile
import pstats
import sys


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split('\n')[0])
    ap.add_argument('--controllers', default='smc,eso_smc,feso_smc')
    ap.add_argument('--duration', type=float, default=None)
    ap.add_argument('--scenario', default='paper_figure8')
    ap.add_argument('--profile', action='store_true')
    ap.add_argument('--gains', default=None, help="gain set (default: the scenario's)")
    a = ap.parse_args(argv)
    from heli_sim_pkg.inprocess import run_scenario
    for c in a.controllers.split(','):
        if a.profile:
            pr = cProfile.Profile()
            pr.enable()
        r = run_scenario(a.scenario, c, gains=a.gains, duration_s=a.duration)
        if a.profile:
            pr.disable()
            pstats.Stats(pr).sort_stats('tottime').print_stats(12)
        sim_s = float(r.t_s[-1])
        print(f'{a.scenario} {c} ({r.gains}): {sim_s:.2f} s simulated in {r.wall_time_s:.2f} s wall -> '
              f'real-time factor {r.real_time_factor:.1f}x'
              + (f' (diverged {r.diverged})' if r.diverged else ''))
    return 0


if __name__ == '__main__':
    sys.exit(main())
