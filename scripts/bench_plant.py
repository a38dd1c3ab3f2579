#!/usr/bin/env python3
"""Benchmark of the helicopter plant (heli_sim_pkg.plant): prints, does not assert.

Reports microseconds per derivative evaluation, per RK4 step, and the plant's
real-time factor alone at the default physics rate. Runs from a checkout:
``. scripts/env.sh && python scripts/bench_plant.py`` (or any Python with numpy and scipy).
"""

import os
import platform
import sys
import time

_ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
for _pkg in ('heli_sim_pkg', 'feso_smc_controller_pkg', 'trajectory_pkg'):
    sys.path.insert(0, os.path.join(_ROOT, _pkg))

from heli_sim_pkg.plant import HeliPlant, load_params, trim_hover  # noqa: E402


def _best_of(fn, repeats=5):
    best = float('inf')
    for _ in range(repeats):
        best = min(best, fn())
    return best


def main():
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

    us_deriv = _best_of(time_deriv) * 1e6
    us_step = _best_of(time_step) * 1e6
    wall_per_sim = _best_of(time_advance, 3)
    print(f"python {platform.python_version()} on {platform.machine()}")
    print(f"physics rate (default): {plant.physics_rate_hz:.0f} Hz, dt = {plant.dt_s * 1e3:.3f} ms")
    print(f"derivative evaluation : {us_deriv:8.2f} us")
    print(f"RK4 step (HeliPlant.step): {us_step:8.2f} us")
    print(f"real-time factor, plant alone, {plant.physics_rate_hz:.0f} Hz via advance(0.005 s): "
          f"{1.0 / wall_per_sim:8.1f} x")
    p1000 = HeliPlant(params, physics_rate_hz=1000.0, state=trim.state)

    def time_1000():
        p1000.set_state(trim.state, time_s=0.0)
        t0 = time.perf_counter()
        for _ in range(2000):
            p1000.advance(0.005, trim.inputs, wind)
        return (time.perf_counter() - t0) / 10.0

    print(f"real-time factor, plant alone, 1000 Hz via advance(0.005 s): "
          f"{1.0 / _best_of(time_1000, 3):8.1f} x")


if __name__ == '__main__':
    main()
