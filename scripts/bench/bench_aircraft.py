#!/usr/bin/env python3
"""Benchmark of the aircraft layer's pure cores (heli_sim_pkg.aircraft): prints, does not assert.

Microseconds per call of Imu.sample, Gnss.step, Altimeter.step, FlightEstimator.update (mean over a
realistic stream: 10 Hz GNSS with 50 ms latency, 50 Hz altimeter, at 200 Hz; and the mean of the
steps where a GNSS fix arrives) and, if ``heli_sim_pkg.aircraft.servos`` exists, ServoBank.update
x 5 (one 200 Hz state step at 1 kHz physics). The plant's RK4 step is timed in the same run as a
yardstick of the machine's speed at that moment (docs/plant.md: 24.2 us on an idle core).
Times are CPU time of the process (``time.process_time``), best of 5.
Run from a checkout: ``. scripts/env.sh && python scripts/bench/bench_aircraft.py``. The figures
also go to a JSON file (scripts/bench/harness.py).
"""

import math
import os
import platform
import sys
import time

_ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
sys.path.insert(0, os.path.join(_ROOT, 'heli_sim_pkg'))

import harness  # noqa: E402  (beside this script)
from heli_sim_pkg.aircraft.estimator import EstimatorSpec, FlightEstimator  # noqa: E402
from heli_sim_pkg.aircraft.sensors import (Altimeter, Gnss, Imu, make_rng,  # noqa: E402
                                           specific_force_body)
from heli_sim_pkg.plant import HeliPlant, load_params, plant_outputs, trim_hover  # noqa: E402

RATE_HZ = 200.0
# CPU time of this process: on a shared machine wall time also counts the waits for a core
_clock = time.process_time


def _specs():
    """The shipped realistic profile's sensors, or the same figures if profiles are not there."""
    try:
        from heli_sim_pkg.aircraft.profile import load_profile
        p = load_profile('realistic')
        return p.imu, p.gnss, p.altimeter, p.estimator, 'profile_realistic.yaml'
    except Exception as exc:  # noqa: BLE001 - a benchmark falls back and says so
        from types import SimpleNamespace as NS
        imu = NS(rate_hz=RATE_HZ,
                 gyro=NS(noise_density=3.4e-4, bias_random_walk=3.9e-5,
                         bias_correlation_time_s=1000.0, turn_on_bias_sigma=8.7e-3),
                 accel=NS(noise_density=4e-3, bias_random_walk=6e-3,
                          bias_correlation_time_s=300.0, turn_on_bias_sigma=0.196))
        gnss = NS(rate_hz=10.0, latency_s=0.05, horizontal_sigma_m=0.01, vertical_sigma_m=0.02,
                  velocity_sigma_m_s=0.03, vertical_velocity_sigma_m_s=0.05,
                  heading_sigma_rad=0.00524)
        alt = NS(rate_hz=50.0, latency_s=0.02, sigma_m=0.05)
        return imu, gnss, alt, EstimatorSpec(), f'built-in figures ({type(exc).__name__}: {exc})'


def _per_call_us(fn, n, repeats=5):
    best = math.inf
    for _ in range(repeats):
        t0 = _clock()
        fn(n)
        best = min(best, _clock() - t0)
    return best / n * 1e6


def main():
    bench = harness.Bench('bench_aircraft')
    params = load_params()
    trim = trim_hover(params)
    g = params.gravity_m_s2
    imu_s, gnss_s, alt_s, est_s, source = _specs()
    plant = HeliPlant(params, 1000.0, trim.state)
    out = plant_outputs(plant.state, plant.mass_kg, plant.inertia_diag_kg_m2)
    f = specific_force_body(plant.state, plant.derivative(plant.state, trim.inputs), g)
    rates, pos, vel, yaw = (out['body_rates_rad_s'], out['position_ned_m'],
                            out['velocity_ned_m_s'], out['euler_rad'][2])
    print(f'python {platform.python_version()} on {platform.machine()}; sensors: {source}')
    bench.figure('sensors_from', source, '', 'where the sensor figures came from')

    def plant_steps(n):
        for _ in range(n):
            plant.step(trim.inputs)
    rk4 = _per_call_us(plant_steps, 500)
    plant.set_state(trim.state)
    print(f'yardstick: plant RK4 step           {rk4:8.2f} us  (docs/plant.md: 24.2 us idle)')
    bench.figure('yardstick_rk4_step_us', rk4, 'us', 'plant RK4 step in the same run (CPU time): the machine now')

    imu = Imu(imu_s, 1.0 / RATE_HZ, make_rng(0, 'imu'))
    imu_us = _per_call_us(lambda n: [imu.sample(rates, f) for _ in range(n)], 20000)
    print(f'Imu.sample                          {imu_us:8.2f} us')
    bench.figure('imu_sample_us', imu_us, 'us', 'Imu.sample (CPU time, best of 5)')
    state = {'k': 0}

    def gnss_steps(n, gnss=Gnss(gnss_s, RATE_HZ, make_rng(0, 'gnss'))):
        k0 = state['k']
        for k in range(k0, k0 + n):
            gnss.step(k, pos, vel, yaw)
        state['k'] = k0 + n
    gnss_us = bench.figure('gnss_step_us', _per_call_us(gnss_steps, 20000), 'us', 'Gnss.step, every state step')
    print(f'Gnss.step (every state step)        {gnss_us:8.2f} us')
    if alt_s is not None:
        state['ka'] = 0

        def alt_steps(n, alt=Altimeter(alt_s, RATE_HZ, make_rng(0, 'altimeter'))):
            k0 = state['ka']
            for k in range(k0, k0 + n):
                alt.step(k, pos[2])
            state['ka'] = k0 + n
        alt_us = bench.figure('altimeter_step_us', _per_call_us(alt_steps, 20000), 'us',
                              'Altimeter.step, every state step')
        print(f'Altimeter.step (every state step)   {alt_us:8.2f} us')

    # a recorded sensor stream of 20 s at hover, replayed through fresh estimators
    n = int(20 * RATE_HZ)
    imu = Imu(imu_s, 1.0 / RATE_HZ, make_rng(1, 'imu'))
    gnss = Gnss(gnss_s, RATE_HZ, make_rng(1, 'gnss'))
    alt = Altimeter(alt_s, RATE_HZ, make_rng(1, 'altimeter')) if alt_s is not None else None
    stream = []
    for k in range(n):
        gy, ac = imu.sample(rates, f)
        stream.append((k, gy, ac, gnss.step(k, pos, vel, yaw),
                       alt.step(k, pos[2]) if alt is not None else None))
    best, best_fix = math.inf, math.inf
    for _ in range(5):
        est = FlightEstimator(est_s, imu_s, gnss_s, alt_s, 1.0 / RATE_HZ, out, g)
        upd = est.update
        t_fix = 0.0
        n_fix = 0
        t0 = _clock()
        for k, gy, ac, fix, rd in stream:
            if fix is None:
                upd(k, gy, ac, None, rd)
            else:
                t1 = _clock()
                upd(k, gy, ac, fix, rd)
                t_fix += _clock() - t1
                n_fix += 1
        best = min(best, (_clock() - t0) / n * 1e6)
        best_fix = min(best_fix, t_fix / max(n_fix, 1) * 1e6)
    print(f'FlightEstimator.update (mean)       {best:8.2f} us')
    print(f'FlightEstimator.update (fix steps)  {best_fix:8.2f} us  ({n_fix} fixes in {n} steps)')
    bench.figure('estimator_update_us', best, 'us', 'FlightEstimator.update, mean over 20 s at 200 Hz')
    bench.figure('estimator_update_fix_us', best_fix, 'us', f'FlightEstimator.update on the {n_fix} GNSS-fix steps')

    try:
        from heli_sim_pkg.aircraft.servos import ServoBank
    except ImportError:
        print('ServoBank: heli_sim_pkg.aircraft.servos not there; skipped')
        bench.finish()
        return
    try:
        from heli_sim_pkg.aircraft.profile import load_profile
        prof = load_profile('realistic')
        specs = tuple(prof.servo_for_channel(i) for i in range(4))
        lo = (params.collective_min_rad, -params.lon_cyclic_max_rad, -params.lat_cyclic_max_rad,
              params.tail_collective_min_rad)
        hi = (params.collective_max_rad, params.lon_cyclic_max_rad, params.lat_cyclic_max_rad,
              params.tail_collective_max_rad)
        bank = ServoBank(specs, lo, hi, trim.inputs, 1.0e-3)
    except Exception as exc:  # noqa: BLE001
        print(f'ServoBank: could not build from the realistic profile ({exc}); skipped')
        bench.finish()
        return
    demand = tuple(u + 0.01 for u in trim.inputs)
    demand2 = tuple(u - 0.01 for u in trim.inputs)

    def servo_steps(n):
        for i in range(n):
            d = demand if (i // 20) % 2 else demand2
            for _ in range(5):
                bank.update(d)
    servo_us = bench.figure('servo_bank_x5_us', _per_call_us(servo_steps, 4000), 'us',
                            'ServoBank.update x 5 (one 200 Hz state step at 1 kHz physics)')
    print(f'ServoBank.update x5 (1 state step)  {servo_us:8.2f} us')
    bench.finish()


if __name__ == '__main__':
    main()
