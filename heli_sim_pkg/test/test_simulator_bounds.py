"""Simulator intake bounds: disturbances beyond the documented physical bounds and absurd mass or
inertia overrides are rejected and counted, and the last valid disturbance (and the aircraft's
own mass properties) hold; values within the bounds are applied."""
import math

import pytest

from heli_sim_pkg.plant import load_params
from heli_sim_pkg.sim.simulator import (MASS_OVERRIDE_FACTOR, MAX_DISTURBANCE_FORCE_N,
                                        MAX_DISTURBANCE_MOMENT_NM, MAX_WIND_M_S, Simulator)

Z = (0.0, 0.0, 0.0)


@pytest.fixture(scope='module')
def params():
    return load_params()


@pytest.fixture
def sim(params):
    return Simulator(params, 200.0, 1000.0, (0.0, 0.0, -10.0), 0.0)


def test_values_within_the_bounds_are_applied(sim):
    f = (MAX_DISTURBANCE_FORCE_N, -10.0, 0.0)
    m = (0.0, -MAX_DISTURBANCE_MOMENT_NM, 10.0)
    w = (MAX_WIND_M_S, 0.0, -1.0)
    assert sim.apply_disturbance(f, m, w) is None
    assert (sim.force_body_n, sim.moment_body_nm, sim.wind_ned_m_s) == (f, m, w)
    assert sim.counters['disturbances'] == 1 and sim.counters['rejected_disturbances'] == 0


@pytest.mark.parametrize('field,bad', [
    ('force', (1e6, 0.0, 0.0)), ('force', (0.0, 0.0, -MAX_DISTURBANCE_FORCE_N * 1.001)),
    ('moment', (0.0, 1e6, 0.0)), ('moment', (MAX_DISTURBANCE_MOMENT_NM + 1.0, 0.0, 0.0)),
    ('wind', (0.0, 0.0, 61.0)), ('wind', (-200.0, 0.0, 0.0)),
    ('force', (math.nan, 0.0, 0.0)), ('wind', (math.inf, 0.0, 0.0)),
])
def test_disturbance_beyond_its_physical_bound_is_rejected_counted_and_the_last_valid_holds(
        sim, field, bad):
    good = ((1.0, 2.0, 3.0), (0.5, 0.0, -0.5), (2.0, 0.0, 0.0))
    assert sim.apply_disturbance(*good) is None
    args = {'force': (bad, Z, Z), 'moment': (Z, bad, Z), 'wind': (Z, Z, bad)}[field]
    reason = sim.apply_disturbance(*args)
    assert reason is not None and (field in reason or 'non-finite' in reason), reason
    assert sim.counters['rejected_disturbances'] == 1
    assert (sim.force_body_n, sim.moment_body_nm, sim.wind_ned_m_s) == good
    sim.advance()   # the held valid disturbance flies on
    assert all(math.isfinite(x) for x in sim.outputs()['position_ned_m'])


def test_mass_override_within_the_factor_is_applied(sim):
    m0, i0 = sim.nominal_mass_kg, sim.nominal_inertia_kg_m2
    assert sim.apply_disturbance(Z, Z, Z, mass_kg=m0 * 0.9, inertia_diag=tuple(x * 0.9 for x in i0)) is None
    assert sim.plant.mass_kg == pytest.approx(m0 * 0.9)


@pytest.mark.parametrize('mass_factor,inertia_factor', [
    (1e6 / 30.0, 1.0), (1.0 / (MASS_OVERRIDE_FACTOR * 1.01), 1.0), (1.0, MASS_OVERRIDE_FACTOR * 1.01),
    (1.0, 0.0), (-1.0, 1.0), (math.nan, 1.0),
])
def test_absurd_mass_or_inertia_override_is_rejected_and_the_aircraft_keeps_its_own(
        sim, mass_factor, inertia_factor):
    m0, i0 = sim.nominal_mass_kg, sim.nominal_inertia_kg_m2
    reason = sim.apply_disturbance(Z, Z, Z, mass_kg=m0 * mass_factor,
                                   inertia_diag=tuple(x * inertia_factor for x in i0))
    assert reason is not None and 'mass override' in reason, reason
    assert sim.counters['rejected_disturbances'] == 1 and sim.counters['disturbances'] == 0
    assert sim.plant.mass_kg == m0 and tuple(sim.plant.inertia_diag_kg_m2) == i0
    # it does not persist: the next valid message (no override) keeps the aircraft's own
    assert sim.apply_disturbance(Z, Z, Z) is None and sim.plant.mass_kg == m0


def test_a_bound_is_relative_to_the_aircraft_not_to_the_last_override(sim):
    m0, i0 = sim.nominal_mass_kg, sim.nominal_inertia_kg_m2
    assert sim.apply_disturbance(Z, Z, Z, mass_kg=m0 * 5, inertia_diag=tuple(x * 5 for x in i0)) is None
    # 5 x 5 = 25 x the aircraft's: refused although only 5 x the current override
    assert sim.apply_disturbance(Z, Z, Z, mass_kg=m0 * 25, inertia_diag=tuple(x * 5 for x in i0))
    assert sim.plant.mass_kg == pytest.approx(m0 * 5)


@pytest.mark.parametrize('inputs', [(math.nan, 0.0, 0.0, 0.0), (1.0e6, 0.0, 0.0, 0.0),
                                    (0.1, 0.0, -0.7, 0.0), (0.1, 0.0, 0.0, math.inf)])
def test_check_command_gives_apply_commands_reason_and_changes_nothing(sim, inputs):
    """The node checks every command on intake (before any staleness rule) with check_command:
    the same reason apply_command gives, no counter moved, nothing held; reject() counts it."""
    held, counters = sim.inputs, dict(sim.counters)
    reason = sim.check_command(inputs)
    assert reason and sim.inputs == held and sim.counters == counters
    assert sim.reject('rejected_commands', reason) == reason
    assert sim.counters['rejected_commands'] == counters['rejected_commands'] + 1
    assert sim.apply_command(inputs) == reason
    assert sim.check_command((0.1, 0.01, -0.01, 0.05)) is None


@pytest.mark.parametrize('kw', [{'force_body_n': (math.nan, 0.0, 0.0)}, {'wind_ned_m_s': (0.0, 0.0, 61.0)},
                                {'mass_kg': 1000.0, 'inertia_diag': (1.0, 1.0, 1.0)}])
def test_check_disturbance_gives_apply_disturbances_reason_and_changes_nothing(sim, kw):
    args = dict({'force_body_n': Z, 'moment_body_nm': Z, 'wind_ned_m_s': Z}, **kw)
    mass, counters = sim.plant.mass_kg, dict(sim.counters)
    reason = sim.check_disturbance(**args)
    assert reason and sim.plant.mass_kg == mass and sim.counters == counters
    assert sim.apply_disturbance(**args) == reason
    assert sim.check_disturbance(Z, Z, Z) is None
