"""Closed-loop runs (plant + loops, in process): completion, measured ordering, determinism.

These assert what was measured with the paper's gains (docs/results.md), not the paper's claims.
"""
import dataclasses

import numpy as np
import pytest

from heli_sim_pkg.run.inprocess import TEL_FIELDS, run_scenario
from test_closed_loop_compiled import _assert_bits   # bytes, dtypes and types compared

# the only fields of a RunResult that depend on the machine, not on the run
WALL_CLOCK_FIELDS = ('wall_time_s', 'real_time_factor')


def test_in_process_repeat_is_bit_identical_in_every_field_of_the_result():
    a = run_scenario('short_gust_test', 'feso_smc', duration_s=1.5)
    b = run_scenario('short_gust_test', 'feso_smc', duration_s=1.5)
    names = [f.name for f in dataclasses.fields(a) if f.name not in WALL_CLOCK_FIELDS]
    assert {'t_s', 'command', 'telemetry', 'metrics', 'sim_counters'} <= set(names)
    for name in names:
        _assert_bits(getattr(a, name), getattr(b, name), name)


@pytest.mark.parametrize('scenario', ['paper_attitude_gust', 'paper_attitude_payload'])
@pytest.mark.parametrize('ctype', ['smc', 'eso_smc', 'feso_smc'])
def test_attitude_scenarios_complete_and_hold_the_5_deg_step(scenario, ctype):
    r = run_scenario(scenario, ctype)
    assert r.diverged is None
    assert r.t_s[-1] == pytest.approx(10.0)
    assert np.all(np.isfinite(r.command))
    assert r.fault_counts == {'position': 0, 'attitude': 0}
    assert r.sim_counters['rejected_commands'] == 0
    # the 5 deg step is reached and held: last second within 0.5 deg on every axis
    last = r.t_s >= 9.0
    err = np.degrees(np.abs(r.euler_rad[last] - r.setpoint[last, :3]))
    assert err.max() < 0.5


def test_short_gust_smc_beats_feso_smc_as_measured_and_the_observer_sees_the_pulse():
    """Measured (500 Hz attitude): max error in [1, 4) s, deg: SMC 0.094/0.059/0.019,
    FESO-SMC 0.536/3.34/0.665, so FESO/SMC = 5.7 / 57 / 35: the paper's <= 1/5 is NOT
    reproduced with its gains on this plant; the SMC is better on every axis.
    The FESO's x3_hat (total disturbance estimate) rises during the +10 N*m pulse (1-2 s) on every
    axis: measured mean over 1.5-2 s minus the mean over 0.5-1 s = 4.9 / 8.5 / 4.1."""
    runs = {c: run_scenario('short_gust_test', c) for c in ('smc', 'feso_smc')}
    m = {c: r.metrics['disturbance']['attitude_deg'] for c, r in runs.items()}
    for ax in ('roll', 'pitch', 'yaw'):
        ratio = m['feso_smc'][ax]['max_abs'] / m['smc'][ax]['max_abs']
        assert ratio > 2.0, (ax, ratio)
    r = runs['feso_smc']
    pre, late_pulse = (r.t_s > 0.5) & (r.t_s < 1.0), (r.t_s > 1.5) & (r.t_s < 2.0)
    for ax in ('roll', 'pitch', 'yaw'):
        x3 = r.telemetry[ax][:, TEL_FIELDS.index('x3_hat')]
        rise = x3[late_pulse].mean() - x3[pre].mean()
        assert rise > 2.0, (ax, rise)


def test_figure8_table6_first_20_s_smc_completes_eso_smc_leaves_the_envelope():
    """Table 6 gains on the core's cascade: the SMC completes 20 s (with metres of error and
    saturated tilt), the ESO-SMC leaves the envelope during the moment pulse (measured 5.3 s)."""
    smc = run_scenario('paper_figure8', 'smc', duration_s=20.0)
    assert smc.diverged is None
    assert smc.metrics['evaluation']['position_m']['y']['max_abs'] > 2.0
    eso = run_scenario('paper_figure8', 'eso_smc', duration_s=20.0)
    assert eso.diverged is not None and eso.t_s[-1] < 15.0


def test_recorder_callback_called_once_per_step():
    calls = []
    r = run_scenario('paper_figure8', 'smc', duration_s=0.1,
                     recorder=lambda *a: calls.append((a[0], a[4].collective_rad, len(a[5]), len(a[6]))))
    assert [c[0] for c in calls] == list(range(len(r.t_s)))
    assert all(c[2] == 3 and c[3] == 6 for c in calls)
