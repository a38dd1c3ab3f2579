"""The plant's validation against ArduPilot SITL's helicopter model (heli_sim_pkg.plant.validation).

The numbers of the validation table (scripts/validate_plant.py, docs/plant.md) are pinned: a
change of the plant's equations or of config/ardupilot_sitl_heli.yaml that moves them fails here.
Tolerance rel 1e-6: the linearisation is a central difference with a 1e-6 step, so another CPU's
last-ulp differences in the kernel move a derivative by ~1e-10 absolute; 1e-6 is far above that
and far below any change of the physics (the chord mutation below moves the collective by 5 %).
"""

import math
import os

import numpy as np
import pytest
from scipy.linalg import expm

from heli_sim_pkg.plant import HeliPlant, load_params
from heli_sim_pkg.plant.validation import (ARDUPILOT_SITL_CONVENTIONAL, LIN_STATES,
                                           ardupilot_sitl_reference, linearise_hover, validate)

AP_FILE = os.path.join(os.path.dirname(__file__), '..', 'config', 'ardupilot_sitl_heli.yaml')
REL = 1e-6

PINNED_TRIM = {'collective_deg': 5.52652312735104, 'roll_lean_deg': 4.8247236695910685}
PINNED_DERIVATIVES = {
    'tau_flap_s': 0.068232, 'Lb_1_s2': 3590.3221701955035, 'Ma_1_s2': 617.9556230973153,
    'Xu_1_s': -0.03243735812377436, 'Yv_1_s': -0.1395114066493619,
    'Zw_1_s': -1.0214570176358961, 'Mu_rad_m_s': 0.0, 'Lv_rad_m_s': -0.2464667572810164,
    'Nr_1_s': -1.1129226118455904, 'Zcol_m_s2_rad': -137.4925983634867,
    'Mu_quasi_steady_rad_m_s': 1.1045900454992066}
# (max dB full band, max deg full band, max dB crossover band, max deg crossover band)
PINNED_RESPONSES = {
    ('p', 'lat_tpp'): (25.569391151454223, 157.91490685336066, 0.6802514897743123, 5.963759670841284),
    ('q', 'lon_tpp'): (27.612556363393715, 170.91511256642758, 0.4645852703954203, 0.6098006108266816),
    ('r', 'tail'): (8.449945205284838, 31.53649906706545, 8.255194822511099, 25.19408695700605)}
PINNED_EIG = [(-7.33845638559207, 59.62852673873996), (-7.330946887441074, 23.82319326902103),
              (-1.1649936400461585, 0.0), (-1.021972017165253, 0.0),
              (-0.04280532667956845, 0.4912662229389277), (-0.013211761136587591, 0.5044299925329134)]


@pytest.fixture(scope='module')
def ap_params():
    return load_params(AP_FILE)


@pytest.fixture(scope='module')
def result(ap_params):
    return validate(ap_params)


def test_trim_pinned_and_within_stated_distance_of_the_reference(result):
    for name, val in PINNED_TRIM.items():
        assert result['trim'][name][0] == pytest.approx(val, rel=REL), name
    coll, ref = result['trim']['collective_deg']
    assert abs(coll - ref) / ref < 0.11          # docs/plant.md: +10.5 %, just outside 10 %


def test_derivatives_pinned(result):
    assert set(result['derivatives']) == set(PINNED_DERIVATIVES)
    for name, val in PINNED_DERIVATIVES.items():
        assert result['derivatives'][name][0] == pytest.approx(val, rel=REL, abs=1e-12), name


def test_fitted_derivatives_equal_the_reference(result):
    """tau, Lb, Ma were fitted (K_beta, Iyy, tau in the YAML): the linearisation recovers them."""
    d = result['derivatives']
    assert d['tau_flap_s'][0] == pytest.approx(ARDUPILOT_SITL_CONVENTIONAL['tau_f_s'], rel=1e-9)
    assert abs(d['Lb_1_s2'][2]) < 2e-3 and abs(d['Ma_1_s2'][2]) < 2e-3


def test_responses_pinned_and_crossover_targets(result):
    for key, vals in PINNED_RESPONSES.items():
        v = result['responses'][key]
        got = (v['max_db_full'], v['max_deg_full'], v['max_db_cross'], v['max_deg_cross'])
        assert got == pytest.approx(vals, rel=REL), key
    for key in (('p', 'lat_tpp'), ('q', 'lon_tpp')):     # the 3 dB / 20 deg target, crossover
        assert result['responses'][key]['max_db_cross'] < 3.0
        assert result['responses'][key]['max_deg_cross'] < 20.0


def test_eigenvalues_pinned(result):
    ev = result['eigenvalues'][0]
    upper = sorted((z for z in ev if z.imag >= 0), key=lambda z: z.real)
    want = sorted(PINNED_EIG, key=lambda t: t[0])
    assert len(upper) == len(want)
    for z, (re, im) in zip(upper, want):
        assert z.real == pytest.approx(re, rel=REL) and z.imag == pytest.approx(im, rel=REL, abs=1e-9)


def test_a_change_of_the_plant_moves_the_table(ap_params):
    """The pins are not vacuous: a 5 % longer chord moves the trim and Zw out of tolerance."""
    r = validate(ap_params.replace(main_rotor_chord_m=ap_params.main_rotor_chord_m * 1.05))
    assert r['trim']['collective_deg'][0] != pytest.approx(PINNED_TRIM['collective_deg'], rel=1e-3)
    assert r['derivatives']['Zw_1_s'][0] != pytest.approx(PINNED_DERIVATIVES['Zw_1_s'], rel=1e-3)


def test_reference_model_recovers_its_published_numbers():
    ref = ardupilot_sitl_reference()
    d = ref.derivatives()
    k = ARDUPILOT_SITL_CONVENTIONAL
    assert d['Lb_1_s2'] == k['Lb1s'] and d['Ma_1_s2'] == k['Ma1s']
    assert d['tau_flap_s'] == pytest.approx(k['tau_f_s'], rel=1e-12)
    assert (d['Xu_1_s'], d['Yv_1_s'], d['Zw_1_s'], d['Nr_1_s']) == (k['Xu'], k['Yv'], k['Zw'], k['Nr'])
    assert d['Zcol_m_s2_rad'] == pytest.approx(-9.80665 / math.radians(5.0), rel=1e-12)


def test_linear_model_predicts_the_nonlinear_plant(ap_params):
    """A small lateral-cyclic step through HeliPlant (the kernel) against expm of the linear model."""
    lin, trim = linearise_hover(ap_params)
    plant = HeliPlant(ap_params, physics_rate_hz=2000.0, state=list(trim.state))
    step = 1e-4                                   # rad of blade pitch
    u = list(trim.inputs)
    u[2] += step
    t_end = 0.1
    for _ in range(20):
        plant.advance(0.005, u)
    idx = (3, 4, 5, 6, 7, 9, 10, 11, 12, 13)
    dx_nl = np.array([plant.state[i] - trim.state[i] for i in idx])
    n = len(LIN_STATES)
    big = np.zeros((n + 1, n + 1))
    big[:n, :n] = lin.a
    big[:n, n] = lin.b[:, 2] * ap_params.lat_cyclic_to_flap_rad_rad * step
    dx_lin = expm(big * t_end)[:n, n]
    p = LIN_STATES.index('p')
    phi = LIN_STATES.index('phi')
    assert dx_lin[p] > 1e-4 and dx_lin[phi] > 1e-5
    assert dx_nl[p] == pytest.approx(dx_lin[p], rel=2e-3)
    assert dx_nl[phi] == pytest.approx(dx_lin[phi], rel=2e-3)


def test_where_the_hover_collective_comes_from(ap_params, result):
    """docs/plant.md, "Why the hover collective is 10.5 % above ArduPilot's": this plant's
    collective is its thrust equation's blade term plus its induced-inflow term (their sum is the
    trim's collective, solved by the kernel); for T = m g alone it is 5.47 deg (the download and
    the lean add 0.06 deg); without the inflow term 2.58 deg; and the chord found for 5.0 deg does
    trim the plant at 5.0 deg (everything else unchanged)."""
    from heli_sim_pkg.plant import trim_hover
    cb = result['collective_breakdown']
    assert cb['blade_term_deg'] + cb['inflow_term_deg'] == pytest.approx(cb['collective_deg'], rel=1e-9)
    assert cb['collective_deg'] == pytest.approx(PINNED_TRIM['collective_deg'], rel=REL)
    pinned = {'blade_term_deg': 2.61775, 'inflow_term_deg': 2.90877, 'weight_only_deg': 5.4688,
              'no_inflow_deg': 2.5807, 'chord_for_reference_m': 0.072603, 'lambda_i': 0.033845,
              'download_n': 0.79665}
    for name, val in pinned.items():
        assert cb[name] == pytest.approx(val, rel=2e-4), name
    assert cb['no_inflow_deg'] < cb['weight_only_deg'] < cb['collective_deg']
    wide = ap_params.replace(main_rotor_chord_m=cb['chord_for_reference_m'])
    # within 0.01 deg: the wider blade's profile torque, hence the tail thrust and lean, grow a little
    assert math.degrees(trim_hover(wide).inputs[0]) == pytest.approx(5.0, abs=1e-2)
