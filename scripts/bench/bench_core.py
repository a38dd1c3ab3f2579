#!/usr/bin/env python3
"""Benchmark of the FESO-SMC core: µs per channel step, per 9-channel cascade step,
and the fuzzy tuner against scikit-fuzzy's ControlSystemSimulation. Prints, and writes the
figures to a JSON file (scripts/bench/harness.py); asserts nothing.

    python scripts/bench/bench_core.py [--quick]

``--quick``: a hundredth of the calls (a second or two; the harness's test uses it).
"""

import math
import os
import sys
import time
import warnings

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), '..', '..'))
for pkg in ('heli_sim_pkg', 'feso_smc_controller_pkg', 'trajectory_pkg'):
    sys.path.insert(0, os.path.join(ROOT, pkg))

import harness  # noqa: E402  (beside this script)
import numpy as np  # noqa: E402

from feso_smc_controller_pkg.core import (  # noqa: E402
    RULE_TABLES, Cascade, ChannelController, FuzzyGainTuner, Reference, VehicleState, load_gains)

CFG = os.path.join(ROOT, 'feso_smc_controller_pkg', 'config')
LEVELS = ('NB', 'NS', 'ZO', 'PS', 'PB')
G = (-1.0, -0.5, 0.0, 0.5, 1.0)


def per_call_us(fn, n):
    t0 = time.perf_counter()
    for i in range(n):
        fn(i)
    return (time.perf_counter() - t0) / n * 1e6


def brute(e, de):
    mu = lambda x: [max(0.0, 1.0 - abs(min(1.0, max(-1.0, x)) - p) / 0.5) for p in G]  # noqa
    me, md = mu(e), mu(de)
    out = []
    for tab in RULE_TABLES:
        S = [0.0] * 5
        for i in range(5):
            for j in range(5):
                k = LEVELS.index(tab[i][j])
                S[k] = max(S[k], min(me[i], md[j]))
        out.append(sum(g * s for g, s in zip(G, S)) / sum(S))
    return out


def main(argv=None):
    argv = sys.argv[1:] if argv is None else argv
    quick = '--quick' in argv
    scale = 100 if quick else 1   # --quick: a hundredth of the calls
    bench = harness.Bench('bench_core', argv)
    rng = np.random.default_rng(0)
    pts = [tuple(map(float, p)) for p in rng.uniform(-1, 1, (2000, 2))]
    print('== channel step (Table 6 attitude roll, 200 Hz) ==')
    for ctype, f in (('smc', 'gains_table6_smc.yaml'), ('eso_smc', 'gains_table6_feso_smc.yaml'),
                     ('feso_smc', 'gains_table6_feso_smc.yaml')):
        g = load_gains(os.path.join(CFG, f), 'attitude_controller', ctype).attitude.channels[0]
        ch = ChannelController(g, ctype)
        us = per_call_us(lambda i: ch.step(0.05, 0.0, 0.0, 0.01 * math.sin(i * 0.01), 0.0, 0.005),
                         20000 // scale)
        n = ch.observer.substeps_for(0.005) if ch.observer else 0
        print(f'  {ctype:9s}: {us:6.2f} us/step  (observer sub-steps: {n})')
        bench.figure(f'channel_step_us.{ctype}', us, 'us',
                     f'channel step, Table 6 roll, 200 Hz ({n} observer sub-steps)')
    print('== 9-channel cascade step (Table 6, attitude 200 Hz, outer every 2nd call) ==')
    for ctype, f in (('smc', 'gains_table6_smc.yaml'), ('feso_smc', 'gains_table6_feso_smc.yaml')):
        path = os.path.join(CFG, f)
        cas = Cascade(load_gains(path, 'attitude_controller'),
                      load_gains(path, 'position_controller'), outer_decimation=2)
        st = VehicleState((0.0, 0.0, -10.0), (0.1, 0.0, 0.0), (0.01, 0.02, 0.1), (0.0, 0.0, 0.0))
        ref = Reference((1.0, 0.5, -10.5), (0.5, 0.0, 0.0), (0.0, 0.0, 0.0), 0.1, 0.0)
        us = per_call_us(lambda i: cas.step(st, ref, 0.005), 5000 // scale)
        print(f'  {ctype:9s}: {us:6.2f} us/step (mean of attitude-only and attitude+outer calls)')
        bench.figure(f'cascade_step_us.{ctype}', us, 'us', '9-channel cascade step, Table 6, outer loop every 2nd call')
    print('== fuzzy tuner ==')
    tw = FuzzyGainTuner()
    tc = FuzzyGainTuner(method='centroid')
    us_w = per_call_us(lambda i: tw.evaluate(*pts[i % 2000]), 50000 // scale)
    us_c = per_call_us(lambda i: tc.evaluate(*pts[i % 2000]), 20000 // scale)
    err_w = max(max(abs(a - b) for a, b in zip(tw.evaluate(*p), brute(*p))) for p in pts)
    print(f'  weighted average (eq. 17): {us_w:6.2f} us/eval; max |diff| vs independent '
          f'25-rule implementation: {err_w:.2e}')
    print(f'  centroid                 : {us_c:6.2f} us/eval')
    bench.figure('tuner_weighted_us', us_w, 'us', 'fuzzy tuner, weighted average (eq. 17), per evaluation')
    bench.figure('tuner_weighted_max_diff', err_w, '', 'max |diff| against an independent 25-rule implementation')
    bench.figure('tuner_centroid_us', us_c, 'us', 'fuzzy tuner, centroid, per evaluation')
    try:
        import skfuzzy
        from skfuzzy import control as ctrl
    except ImportError:
        print('  scikit-fuzzy not installed: no comparison')
        bench.finish()
        return
    warnings.simplefilter('ignore')
    u_in = np.linspace(-1, 1, 9)
    uni = np.linspace(-1, 1, 4001)
    e = ctrl.Antecedent(u_in, 'e')
    de = ctrl.Antecedent(u_in, 'de')
    outs = [ctrl.Consequent(uni, f'd{j}') for j in (1, 2, 3)]
    for v in (e, de):
        for n, p in zip(LEVELS, G):
            v[n] = skfuzzy.trimf(u_in, [p - 0.5, p, p + 0.5])
    for o in outs:
        for n, p in zip(LEVELS, G):
            o[n] = skfuzzy.trimf(uni, [p - 0.5, p, p + 0.5])
    rules = [ctrl.Rule(e[LEVELS[i]] & de[LEVELS[j]], outs[t][RULE_TABLES[t][i][j]])
             for t in range(3) for i in range(5) for j in range(5)]
    sim = ctrl.ControlSystemSimulation(ctrl.ControlSystem(rules))
    n = 200 // scale
    err = 0.0
    t0 = time.perf_counter()
    res = []
    for p in pts[:n]:
        sim.input['e'], sim.input['de'] = p
        sim.compute()
        res.append([sim.output[o.label] for o in outs])
    us_sk = (time.perf_counter() - t0) / n * 1e6
    for p, r in zip(pts[:n], res):
        err = max(err, max(abs(a - b) for a, b in zip(tc.evaluate(*p), r)))
    print(f'  skfuzzy ControlSystemSimulation (centroid, 4001-pt universe): {us_sk:8.1f} us/eval')
    print(f'  ratio skfuzzy / ours: centroid {us_sk / us_c:7.0f}x, weighted average '
          f'{us_sk / us_w:7.0f}x')
    print(f'  centroid max |diff| vs skfuzzy: {err:.2e} (skfuzzy samples the aggregate; '
          'skfuzzy has no eq. 17 defuzzifier, see docs/control.md)')
    bench.figure('skfuzzy_centroid_us', us_sk, 'us', 'skfuzzy ControlSystemSimulation, centroid, 4001-point universe')
    bench.figure('skfuzzy_over_centroid', us_sk / us_c, 'x', 'skfuzzy time / our centroid time')
    bench.figure('skfuzzy_over_weighted', us_sk / us_w, 'x', 'skfuzzy time / our weighted-average time')
    bench.figure('centroid_max_diff_vs_skfuzzy', err, '', 'max |diff| of our centroid against skfuzzy')
    bench.finish()


if __name__ == '__main__':
    main()
