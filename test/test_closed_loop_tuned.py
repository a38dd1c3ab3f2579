"""Closed loop with the tuned sets (docs/results.md, "Tuned cascade"): the rate-mode cascade
(position.output velocity_rate, velocity.output tilt_rate) flies the first 21 s of the 60-s
figure-8 for every controller (ramp-in, the moment pulse, the payload drop) and does not saturate
the tilt in the calm ramp-in; the full 60 s is measured in docs/results.md, not here."""
import numpy as np
import pytest

from heli_sim_pkg.run.inprocess import run_scenario

TILT_LIMIT_RAD = 0.35   # velocity.command_limit of the tuned6 files


@pytest.mark.parametrize('ctype', ['smc', 'eso_smc', 'feso_smc'])
def test_tuned6_figure8_first_21_s_tracks_without_calm_saturation(ctype):
    # 21 s covers the calm ramp-in (0-5 s), the whole 10 N*m pulse (5-15 s) and the payload
    # drop at 20 s. Measured over 60 s: max |position error| SMC 0.008/1.69/0.053 m,
    # ESO-SMC 0.033/0.042/0.082 m, FESO-SMC 0.033/0.042/0.074 m.
    r = run_scenario('paper_figure8', ctype, gains='tuned6', duration_s=21.0)
    assert r.diverged is None
    assert r.t_s[-1] == pytest.approx(21.0)
    assert r.sim_counters['rejected_commands'] == 0
    assert r.fault_counts == {'position': 0, 'attitude': 0}
    calm = r.t_s < 5.0
    tilt = np.abs(r.setpoint[calm, :2])
    assert tilt.max() < TILT_LIMIT_RAD - 0.05, np.degrees(tilt.max())
    err = np.abs(r.position_ned_m - r.reference_position_ned_m)
    assert err.max() < 3.0
    if ctype != 'smc':
        assert err.max() < 0.5   # observer types: centimetres (measured 0.04-0.08 m)


def test_table6_literal_cascade_eso_smc_leaves_the_envelope_within_8_s():
    """Table 6 files carry no output option: the paper's literal reading (tilt = u) is the
    default, and its failure stays reproducible (ESO-SMC leaves the envelope, measured 5.35 s)."""
    r = run_scenario('paper_figure8', 'eso_smc', gains='table6', duration_s=8.0)
    assert r.diverged is not None
