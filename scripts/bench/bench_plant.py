#!/usr/bin/env python3
"""Benchmark of the helicopter plant (heli_sim_pkg.plant): prints, does not assert.

Reports microseconds per derivative evaluation (the compiled kernel alone and through
make_derivative's Python wrapper), per RK4 step, the plant's real-time factor alone, and the
start-up cost of the numba kernel: a cold start (empty cache: compile) and a cached start (load
from the cache), each the time of importing heli_sim_pkg.plant plus the first derivative and
advance calls, in fresh processes (``--no-startup`` skips it), beside the same with
``NUMBA_DISABLE_JIT=1`` (pure Python). Runs from a checkout:
``. scripts/env.sh && python scripts/bench/bench_plant.py`` (or any Python with numpy, scipy, numba).
The figures also go to a JSON file (scripts/bench/harness.py).
"""

import os
import platform
import subprocess
import sys
import tempfile
import time

_ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
for _pkg in ('heli_sim_pkg', 'feso_smc_controller_pkg', 'trajectory_pkg'):
    sys.path.insert(0, os.path.join(_ROOT, _pkg))

import harness  # noqa: E402  (beside this script)
import numpy as np  # noqa: E402

from heli_sim_pkg.plant import HeliPlant, load_params, trim_hover  # noqa: E402
from heli_sim_pkg.plant import kernel as K  # noqa: E402

_STARTUP = r"""
import time
t0 = time.perf_counter()
from heli_sim_pkg.plant import HeliPlant, load_params
t1 = time.perf_counter()
plant = HeliPlant(load_params(), physics_rate_hz=1000.0)
plant.derivative([0.0] * 14, (0.1, 0.0, 0.0, 0.1))
plant.advance(0.005, (0.1, 0.0, 0.0, 0.1))
t2 = time.perf_counter()
print(t1 - t0, t2 - t1)
"""


def _startup(env_extra):
    env = dict(os.environ, PYTHONPATH=os.pathsep.join(sys.path[:3]), **env_extra)
    out = subprocess.run([sys.executable, '-c', _STARTUP], env=env, capture_output=True,
                         text=True, check=True, cwd=tempfile.gettempdir())
    imp, first = (float(x) for x in out.stdout.split())
    return imp, first


def startup_costs(repeats=3):
    """Median (import s, first calls s) of cold, cached and NUMBA_DISABLE_JIT=1 starts."""
    res = {'cold (empty cache: compile)': [], 'cached': [], 'NUMBA_DISABLE_JIT=1': []}
    for _ in range(repeats):
        with tempfile.TemporaryDirectory(prefix='numba_cache_') as cache:
            res['cold (empty cache: compile)'].append(_startup({'NUMBA_CACHE_DIR': cache}))
            res['cached'].append(_startup({'NUMBA_CACHE_DIR': cache}))
        res['NUMBA_DISABLE_JIT=1'].append(_startup({'NUMBA_DISABLE_JIT': '1'}))
    return {k: tuple(float(np.median([v[i] for v in vals])) for i in (0, 1))
            for k, vals in res.items()}


def _best_of(fn, repeats=5):
    best = float('inf')
    for _ in range(repeats):
        best = min(best, fn())
    return best


def main():
    bench = harness.Bench('bench_plant')
    params = load_params()
    trim = trim_hover(params)
    plant = HeliPlant(params, state=trim.state)   # default rate
    f = plant.derivative_function
    s = list(trim.state)
    c, lo, la, t = trim.inputs
    n_eval = 20000

    def time_deriv():
        t0 = time.perf_counter()
        for _ in range(n_eval):
            f(s, c, lo, la, t, 1.0, 0.5, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0)
        return (time.perf_counter() - t0) / n_eval

    n_steps = 10000
    wind = (1.0, 0.5, 0.0)

    def time_step():
        plant.set_state(trim.state, time_s=0.0)
        t0 = time.perf_counter()
        for _ in range(n_steps):
            plant.step(trim.inputs, wind)
        return (time.perf_counter() - t0) / n_steps

    def time_advance():
        plant.set_state(trim.state, time_s=0.0)
        n_pub = 2000                      # 200 Hz publication, 10 s
        t0 = time.perf_counter()
        for _ in range(n_pub):
            plant.advance(0.005, trim.inputs, wind)
        return (time.perf_counter() - t0) / (n_pub * 0.005)   # wall s per sim s

    sa = np.array(s, dtype=float)
    ua = np.array([c, lo, la, t, 1.0, 0.5, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0])
    ds, bd = np.empty(14), np.empty(K.N_BREAKDOWN)
    kern = K.derivative_kernel

    def time_kernel():
        t0 = time.perf_counter()
        for _ in range(n_eval):
            kern(sa, ua, plant._k, ds, bd)
        return (time.perf_counter() - t0) / n_eval

    us_kernel = _best_of(time_kernel) * 1e6
    us_deriv = _best_of(time_deriv) * 1e6
    us_step = _best_of(time_step) * 1e6
    wall_per_sim = _best_of(time_advance, 3)
    print(f"python {platform.python_version()} on {platform.machine()}")
    print(f"physics rate (default): {plant.physics_rate_hz:.0f} Hz, dt = {plant.dt_s * 1e3:.3f} ms")
    print(f"numba: {K.HAVE_NUMBA}, jit disabled: {os.environ.get('NUMBA_DISABLE_JIT', '0')}")
    print(f"derivative kernel call (arrays)       : {us_kernel:8.2f} us")
    print(f"derivative via make_derivative's f    : {us_deriv:8.2f} us")
    print(f"RK4 step (HeliPlant.step): {us_step:8.2f} us")
    bench.figure('physics_rate_hz', plant.physics_rate_hz, 'Hz', 'default physics rate')
    bench.figure('numba', bool(K.HAVE_NUMBA) and os.environ.get('NUMBA_DISABLE_JIT', '0') != '1', '',
                 'the compiled kernel in use')
    bench.figure('derivative_kernel_us', us_kernel, 'us', 'derivative kernel call (arrays), best of 5')
    bench.figure('derivative_wrapped_us', us_deriv, 'us', "derivative via make_derivative's f")
    bench.figure('rk4_step_us', us_step, 'us', 'RK4 step (HeliPlant.step), default rate')
    print(f"real-time factor, plant alone, {plant.physics_rate_hz:.0f} Hz via advance(0.005 s): "
          f"{1.0 / wall_per_sim:8.1f} x")
    bench.figure('rtf_plant_default_rate', 1.0 / wall_per_sim, 'x',
                 'real-time factor of the plant alone at the default rate, advance(0.005 s)')
    p1000 = HeliPlant(params, physics_rate_hz=1000.0, state=trim.state)

    def time_1000():
        p1000.set_state(trim.state, time_s=0.0)
        t0 = time.perf_counter()
        for _ in range(2000):
            p1000.advance(0.005, trim.inputs, wind)
        return (time.perf_counter() - t0) / 10.0

    rtf_1000 = 1.0 / _best_of(time_1000, 3)
    print(f"real-time factor, plant alone, 1000 Hz via advance(0.005 s): {rtf_1000:8.1f} x")
    bench.figure('rtf_plant_1000hz', rtf_1000, 'x', 'real-time factor of the plant alone at 1000 Hz')

    if '--no-startup' not in sys.argv:
        print("start-up (median of 3 fresh processes): import heli_sim_pkg.plant | first "
              "derivative + advance")
        for name, (imp, first) in startup_costs().items():
            print(f"  {name:30s} {imp:6.2f} s | {first:6.2f} s")
            key = name.split(' ')[0].replace('NUMBA_DISABLE_JIT=1', 'nojit')
            bench.figure(f'startup_{key}_import_s', imp, 's', f'{name}: import heli_sim_pkg.plant (median of 3)')
            bench.figure(f'startup_{key}_first_calls_s', first, 's', f'{name}: first derivative + advance')
    bench.finish()


if __name__ == '__main__':
    main()
