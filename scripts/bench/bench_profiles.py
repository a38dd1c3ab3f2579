#!/usr/bin/env python3
"""What the realistic aircraft costs: the ideal and the realistic profile measured in one run.

    python scripts/bench/bench_profiles.py [--scenario tuned_figure8] [--controller feso_smc]
                                     [--duration 20] [--repeats 3] [--graph] [--graph-duration 10]

Prints, for the same scenario and controller on both profiles:

1. the in-process runner's real-time factor (best of ``--repeats``, the runs interleaved so a
   noisy machine hits both alike) and the wall time per state step; the difference per step is
   what the aircraft layer (delay line, servos at every physics sub-step, IMU/GNSS/altimeter,
   the estimator, the extra derivative for the accelerometer) costs in process;
2. the layer's parts, timed alone (``scripts/bench/bench_aircraft.py`` has the detail);
3. with ``--graph``: the lockstep graph's real-time factor (recorded, as run_experiment.sh runs
   it) on both profiles.

Run after ``. scripts/env.sh``. Figures in docs/aircraft.md ("Cost"); they also go to a JSON file
(scripts/bench/harness.py).
"""
import argparse
import os
import pathlib
import sys
import tempfile
import time

import harness  # beside this script


def _scenario(name, profile):
    from heli_sim_pkg.world.scenario import load_scenario, scenario_from_dict
    sc = load_scenario(name)
    doc = sc.to_dict()
    doc['plant'] = dict(doc['plant'], profile=profile)
    return scenario_from_dict(doc, f'{name}@{profile}', base_dir=pathlib.Path(sc.source_path).parent)


def in_process(scenario, controller, duration, repeats, bench):
    from heli_sim_pkg.run.inprocess import run_scenario
    best = {}
    for _ in range(repeats):
        for profile in ('ideal', 'realistic'):
            r = run_scenario(_scenario(scenario, profile), controller, duration_s=duration)
            steps = len(r.t_s) - 1
            per_step = r.wall_time_s / steps
            if profile not in best or per_step < best[profile][0]:
                best[profile] = (per_step, r.real_time_factor, r.diverged)
    for profile, (per_step, rtf, div) in best.items():
        print(f'in-process {profile:9s}: {rtf:6.1f}x real time, {per_step * 1e6:7.1f} us per state step'
              + (f' (diverged: {div})' if div else ''))
        what = f'in process, {scenario} {duration:g} s, {controller}, {profile}, best of {repeats}'
        bench.figure(f'inprocess_rtf.{profile}', rtf, 'x', what)
        bench.figure(f'inprocess_us_per_step.{profile}', per_step * 1e6, 'us', what + ': wall per state step')
    extra = best['realistic'][0] - best['ideal'][0]
    print(f'in-process aircraft layer: {extra * 1e6:+.1f} us per state step '
          f'(realistic / ideal wall = {best["realistic"][0] / best["ideal"][0]:.2f})')
    bench.figure('inprocess_layer_us_per_step', extra * 1e6, 'us', 'the aircraft layer in process: realistic - ideal')


def parts(bench):
    """The layer's parts alone, per state step (servos: 5 physics sub-steps)."""
    import numpy as np

    from heli_sim_pkg.aircraft.layer import AircraftLayer, resolve_params
    from heli_sim_pkg.aircraft.profile import load_profile
    from heli_sim_pkg.plant import load_params, plant_outputs, trim_hover
    prof = load_profile('realistic')
    params = resolve_params(load_params(), prof)
    trim = trim_hover(params, position_ned=(0.0, 0.0, -10.0))
    layer = AircraftLayer(prof, params, 200.0, 1000.0, trim.inputs, seed=0)
    state = list(trim.state)
    from heli_sim_pkg.plant import HeliPlant
    plant = HeliPlant(params, 1000.0, state=state)
    deriv = plant.derivative(state, trim.inputs)
    out = plant_outputs(state, params.mass_kg, params.inertia_diag_kg_m2)
    n = 2000
    t0 = time.perf_counter()
    for k in range(n):
        layer.begin_period(trim.inputs)
        for _ in range(5):
            layer.actuate(trim.inputs)
    t1 = time.perf_counter()
    for k in range(n):
        layer.sense(k, state, deriv, out)
    t2 = time.perf_counter()
    for k in range(n):
        plant.derivative(state, trim.inputs)
    t3 = time.perf_counter()
    print(f'layer parts per state step: delay + servos x5 {(t1 - t0) / n * 1e6:.1f} us, '
          f'sensors + estimator {(t2 - t1) / n * 1e6:.1f} us, accelerometer derivative '
          f'{(t3 - t2) / n * 1e6:.1f} us')
    bench.figure('part_delay_servos_x5_us', (t1 - t0) / n * 1e6, 'us', 'delay line + servos x 5, per state step')
    bench.figure('part_sensors_estimator_us', (t2 - t1) / n * 1e6, 'us', 'sensors + estimator, per state step')
    bench.figure('part_accel_derivative_us', (t3 - t2) / n * 1e6, 'us', 'the extra derivative for the accelerometer')
    del np


def graph(scenario, controller, duration, bench):
    from heli_sim_pkg.run.experiment import choose_domain, final_status, run
    from heli_sim_pkg.world.scenario import load_scenario
    # a free domain claimed (claim_domain_id returns (id, lock): the lock is kept for the runs),
    # or the one set, locked like run_experiment.sh's
    choose_domain(prog='bench_profiles')
    os.environ.setdefault('ROS_AUTOMATIC_DISCOVERY_RANGE', 'LOCALHOST')
    with tempfile.TemporaryDirectory() as root:
        for profile in ('ideal', 'realistic'):
            sc = _scenario(scenario, profile)
            path = pathlib.Path(root) / f'{scenario}_{profile}.yaml'
            import yaml
            doc = sc.to_dict()
            doc.pop('source_path', None)
            doc['name'] = path.stem
            doc['duration_s'] = min(doc['duration_s'], duration)
            doc['windows'] = {k: [a, min(b, duration)] for k, (a, b) in doc['windows'].items()
                              if a < duration}
            doc['disturbances'] = [d for d in doc['disturbances'] if d.get('start_s', 0.0) < duration
                                   and (d.get('end_s') is None or d['end_s'] <= duration)]
            path.write_text(yaml.safe_dump(doc))
            out = pathlib.Path(root) / profile
            code = run(load_scenario(str(path)), controller, 'lockstep', out, echo=lambda *_: None)
            st = final_status(out)
            if code != 0 or st is None:
                print(f'graph {profile}: run failed (exit {code})')
                continue
            print(f'graph lockstep recorded {profile:9s}: {st["realtime_factor"]:.2f}x real time '
                  f'({st["sim_time_s"]:.1f} s simulated)')
            bench.figure(f'graph_rtf.{profile}', st['realtime_factor'], 'x',
                         f'lockstep graph, recorded, {scenario} {st["sim_time_s"]:.1f} s, {controller}, {profile}')


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split('\n')[0])
    ap.add_argument('--scenario', default='tuned_figure8')
    ap.add_argument('--controller', default='feso_smc')
    ap.add_argument('--duration', type=float, default=20.0)
    ap.add_argument('--repeats', type=int, default=3)
    ap.add_argument('--graph', action='store_true')
    ap.add_argument('--graph-duration', type=float, default=10.0)
    a = ap.parse_args(argv)
    bench = harness.Bench('bench_profiles', argv)
    print(f'python {sys.version.split()[0]}; scenario {a.scenario}, controller {a.controller}')
    in_process(a.scenario, a.controller, a.duration, a.repeats, bench)
    parts(bench)
    if a.graph:
        graph(a.scenario, a.controller, a.graph_duration, bench)
    bench.finish()
    return 0


if __name__ == '__main__':
    sys.exit(main())
