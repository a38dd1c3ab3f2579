"""Where FESO-SMC does beat SMC on this plant: the payload drop (paper sec. 3.1.2).

The paper's other claim, FESO-SMC 1/5 of SMC under the attitude gust, does not hold on this
plant (docs/results.md sec. 1, 6); test_closed_loop_runs.py asserts the measured ordering there.
"""
from heli_sim_pkg.run.inprocess import run_scenario


def test_feso_smc_payload_drop_attitude_ptp_at_least_10x_smaller_than_smc():
    ptp = {}
    for ctype in ('smc', 'feso_smc'):
        res = run_scenario('tuned_attitude_payload', ctype)
        assert res.diverged is None
        ptp[ctype] = {a: v['ptp'] for a, v in res.metrics['payload']['attitude_deg'].items()}
    ratios = {a: ptp['feso_smc'][a] / ptp['smc'][a] for a in ('roll', 'pitch', 'yaw')}
    print('payload window, attitude-error peak-to-peak FESO/SMC:', ratios)
    # measured 0.006 / 0.005 / 0.025 (2026-12-13): at least 10x better on every axis
    assert all(r < 0.1 for r in ratios.values()), ratios
