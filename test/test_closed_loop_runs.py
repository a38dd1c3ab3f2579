"""Closed-loop runs (plant + loops, in process): completion, measured ordering, determinism.

These assert what was measured with the paper's gains (docs/results.md), not the paper's claims.
"""
import numpy as np
import pytest

from heli_sim_pkg.inprocess import run_scenario


def test_two_runs_bit_identical():
    a = run_scenario('short_gust_test', 'feso_smc', duration_s=1.5)
    b = run_scenario('short_gust_test', 'feso_smc', duration_s=1.5)
    for name in ('t_s', 'position_ned_m', 'euler_rad', 'body_rates_rad_s', 'setpoint', 'command'):
        assert np.array_equal(getattr(a, name), getattr(b, name), equal_nan=True), name
    assert a.telemetry.keys() == b.telemetry.keys()
    for k in a.telemetry:
        assert np.array_equal(a.telemetry[k], b.telemetry[k], equal_nan=True), k


@pytest.mark.parametrize('scenario', ['paper_attitude_gust', 'paper_attitude_payload'])
@pytest.mark.parametrize('ctype', ['smc', 'eso_smc', 'feso_smc'])
def test_attitude_scenarios_complete(scenario, ctype):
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


def test_short_gust_ordering_as_measured():
    """Measured (500 Hz attitude): max error in [1, 4) s, deg: SMC 0.094/0.059/0.019,
    FESO-SMC 0.536/3.34/0.665, so FESO/SMC = 5.7 / 57 / 35: the paper's <= 1/5 is NOT
    reproduced with its gains on this plant; the SMC is better on every axis."""
    m = {c: run_scenario('short_gust_test', c).metrics['disturbance']['attitude_deg']
         for c in ('smc', 'feso_smc')}
    for ax in ('roll', 'pitch', 'yaw'):
        ratio = m['feso_smc'][ax]['max_abs'] / m['smc'][ax]['max_abs']
        assert ratio > 2.0, (ax, ratio)


def test_figure8_paper_gains_as_measured():
    """Table 6 gains on the core's cascade: the SMC completes 20 s (with metres of error and
    saturated tilt), the ESO-SMC leaves the envelope during the moment pulse (measured 5.3 s)."""
    smc = run_scenario('paper_figure8', 'smc', duration_s=20.0)
    assert smc.diverged is None
    assert smc.metrics['evaluation']['position_m']['y']['max_abs'] > 2.0
    eso = run_scenario('paper_figure8', 'eso_smc', duration_s=20.0)
    assert eso.diverged is not None and eso.t_s[-1] < 15.0


def test_recorder_called_every_step():
    calls = []
    r = run_scenario('paper_figure8', 'smc', duration_s=0.1,
                     recorder=lambda *a: calls.append((a[0], a[4].collective_rad, len(a[5]), len(a[6]))))
    assert [c[0] for c in calls] == list(range(len(r.t_s)))
    assert all(c[2] == 3 and c[3] == 6 for c in calls)
