#!/usr/bin/env python3
"""Run one scenario closed loop in process (no ROS graph) and print its metrics.

    python scripts/run_inprocess.py --scenario paper_attitude_gust --controller feso_smc
    python scripts/run_inprocess.py --scenario my.yaml --controller smc --json out.json
    python scripts/run_inprocess.py --scenario paper_figure8 --controller smc --bag /tmp/run1/bag

Metrics (heli_sim_pkg.analysis.tracking.window_stats, the one metrics engine): per window and axis, max |error|, RMS,
peak-to-peak and drift; attitude error = state Euler - setpoint of the same step (yaw wrapped,
deg), position error = state position - reference (m).
"""
import argparse
import json
import math
import sys

from feso_smc_controller_pkg.core.gains import CONTROLLER_TYPES


def metrics_table(res):
    """Markdown lines of a RunResult's metrics."""
    lines = [f'scenario {res.scenario}  controller {res.controller_type}  gains {res.gains}',
             f'diverged: {res.diverged}  wall {res.wall_time_s:.2f} s  real-time factor '
             f'{res.real_time_factor:.1f}x  faults {res.fault_counts}',
             '| window | error | axis | max abs | RMS | peak-to-peak | drift |',
             '| --- | --- | --- | --- | --- | --- | --- |']
    for w, m in res.metrics.items():
        for e, axes in m.items():
            for a, v in axes.items():
                lines.append(f"| {w} | {e} | {a} | {v['max_abs']:.4g} | {v['rms']:.4g} | "
                             f"{v['ptp']:.4g} | {v['drift']:.4g} |")
    act = res.command_activity.get('run') or {}
    lines += ['', f'effort (profile {res.profile}; whole run)', '| channel | TV rad/s | at limit | '
              'at rate limit | power > 10 Hz |', '| --- | --- | --- | --- | --- |']
    for ch, v in act.items():
        lines.append(f"| {ch} | {v['tv_per_s']:.4g} | {v['at_limit_fraction']:.3f} | "
                     f"{v['at_rate_limit_fraction']:.3f} | {v['hf_power_fraction']:.3f} |")
    return lines


def result_dict(res):
    """JSON-serialisable summary (NaN -> None)."""
    def clean(x):
        if isinstance(x, dict):
            return {k: clean(v) for k, v in x.items()}
        if isinstance(x, float) and not math.isfinite(x):
            return None
        return x
    return clean({'scenario': res.scenario, 'controller_type': res.controller_type,
                  'gains': res.gains, 'diverged': res.diverged, 'wall_time_s': res.wall_time_s,
                  'real_time_factor': res.real_time_factor, 'duration_s': float(res.t_s[-1]),
                  'fault_counts': res.fault_counts, 'sim_counters': res.sim_counters,
                  'profile': res.profile, 'metrics': res.metrics,
                  'command_activity': res.command_activity})


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split('\n')[0])
    ap.add_argument('--scenario', required=True, help='scenario name or YAML path')
    ap.add_argument('--controller', required=True, choices=CONTROLLER_TYPES)
    ap.add_argument('--gains', default=None, help='gain file or set name (default: the scenario\'s)')
    ap.add_argument('--duration', type=float, default=None, help='run only the first N seconds')
    ap.add_argument('--json', default=None, help='write the metrics to this JSON file')
    ap.add_argument('--bag', default=None, help='also record the run to this (new) bag directory, '
                    'with the graph\'s topics (scripts/analyze_bag.py reads it)')
    a = ap.parse_args(argv)
    from heli_sim_pkg.run.inprocess import run_scenario
    try:
        if a.bag:
            from heli_sim_pkg.run.inprocess_bag import run_to_bag
            res = run_to_bag(a.scenario, a.controller, a.bag, gains=a.gains, duration_s=a.duration)
        else:
            res = run_scenario(a.scenario, a.controller, gains=a.gains, duration_s=a.duration)
    except ValueError as exc:
        print(f'run_inprocess: {exc}', file=sys.stderr)
        return 2
    print('\n'.join(metrics_table(res)))
    if a.json:
        with open(a.json, 'w', encoding='utf-8') as fh:
            json.dump(result_dict(res), fh, indent=1)
    return 0


if __name__ == '__main__':
    sys.exit(main())
