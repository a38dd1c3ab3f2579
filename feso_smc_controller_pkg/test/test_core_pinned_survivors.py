"""Core laws pinned against the mutants that survived the other pinned tests (issue 14).

Every expected number is derived by hand in the comments (dyadic inputs, so that the floats are
exact) or recomputed independently (the centroid by brute-force quadrature of the max-min
aggregate). Reaches directly what only the slow scikit-fuzzy cross-check reached
(``fuzzy._centroid``, ``FuzzyGainTuner.level_degrees``) and ``fal.fal_linear_gain``; pins the
validation messages and conversions of the gain objects, the gain-file reader's loader and
encoding, the FESO/ReducedESO tuner inputs (clipping, the repeated-input cache) and fal's array
path. Each test runs in milliseconds."""

import builtins
import codecs
import math
import re

import numpy as np
import pytest
import yaml

from feso_smc_controller_pkg.core import gains as gains_mod
from feso_smc_controller_pkg.core.cascade import (G_M_S2, PositionVelocityController, Reference,
                                                  VehicleState)
from feso_smc_controller_pkg.core.fal import fal, fal_linear_gain
from feso_smc_controller_pkg.core.fuzzy import FuzzyGainTuner, _centroid
from feso_smc_controller_pkg.core.gains import (ChannelGains, FuzzyConfig, LoopGains,
                                                PositionConfig, _list3, boundary_layer_width,
                                                config_from_params, load_gains, loop_from_params,
                                                read_gain_doc)
from feso_smc_controller_pkg.core.observer import (FESO, ReducedESO, euler_spectral_radius,
                                                   euler_step_limit)
from feso_smc_controller_pkg.core.smc import ChannelController


# --- fal -------------------------------------------------------------------------------------

def test_fal_linear_gain_is_delta_to_the_alpha_minus_one():
    assert fal_linear_gain(0.5, 0.25) == 2.0           # 0.25**-0.5
    assert fal_linear_gain(0.25, 0.0625) == 8.0        # 0.0625**-0.75 = 2**3
    assert fal_linear_gain(1.0, 7.0) == 1.0            # alpha = 1: the linear function
    assert fal_linear_gain(2.0, 3.0) == 3.0            # 3**1


@pytest.mark.parametrize('alpha, delta', [(0.0, 1.0), (-0.5, 1.0), (math.nan, 1.0),
                                          (0.5, 0.0), (0.5, math.inf), (None, 1.0)])
def test_fal_linear_gain_refuses_non_positive_or_non_finite_parameters(alpha, delta):
    with pytest.raises(ValueError, match=r'^fal: (alpha|delta) must be a finite number > 0'):
        fal_linear_gain(alpha, delta)


def test_fal_of_a_zero_dimensional_array_is_a_python_float():
    r = fal(np.array(0.64), 0.5, 0.25)                 # |e| > delta: 0.64**0.5
    assert type(r) is float and r == pytest.approx(0.8, rel=1e-15)
    r = fal(np.array(-0.125), 0.5, 0.25)               # linear zone: -0.125 * 0.25**-0.5
    assert type(r) is float and r == -0.25


def test_fal_computes_a_float32_array_in_double_precision():
    e32 = np.array([0.3, -0.1, 2.7], dtype=np.float32)
    e = [float(v) for v in e32]                        # the float32 values, exactly, as doubles
    out = fal(e32, 0.5, 0.25)
    assert out.dtype == np.float64
    # 0.3 and 2.7 beyond delta: sqrt(|e|)·sign(e); -0.1 inside: e·0.25**-0.5 = 2e
    np.testing.assert_allclose(out, [math.sqrt(e[0]), 2.0 * e[1], math.sqrt(e[2])],
                               rtol=1e-15, atol=0.0)


# --- fuzzy tuner: level degrees and the centroid ---------------------------------------------

def test_level_degrees_at_an_interior_point_by_hand():
    # e = 0.375: p = 2.75 -> ZO 0.25, PS 0.75; de = -0.3125: p = 1.375 -> NS 0.625, ZO 0.375.
    # AND = min: (ZO,NS) 0.25, (ZO,ZO) 0.25, (PS,NS) 0.625, (PS,ZO) 0.375.
    # Table 1: ZO,NS->ZO  ZO,ZO->ZO  PS,NS->ZO  PS,ZO->PS  => ZO 0.625, PS 0.375
    # Table 2: ZO,NS->NS  ZO,ZO->ZO  PS,NS->ZO  PS,ZO->ZO  => NS 0.25, ZO 0.625
    # Table 3: ZO,NS->ZO  ZO,ZO->ZO  PS,NS->ZO  PS,ZO->PS  => ZO 0.625, PS 0.375
    s1, s2, s3 = FuzzyGainTuner().level_degrees(0.375, -0.3125)
    assert s1 == [0.0, 0.0, 0.625, 0.375, 0.0]
    assert s2 == [0.0, 0.25, 0.625, 0.0, 0.0]
    assert s3 == [0.0, 0.0, 0.625, 0.375, 0.0]
    # eq. 17 on those degrees is what evaluate() returns
    assert FuzzyGainTuner().evaluate(0.375, -0.3125) == pytest.approx(
        (0.5 * 0.375 / 1.0, -0.5 * 0.25 / 0.875, 0.5 * 0.375 / 1.0), rel=1e-15)


def test_level_degrees_clip_the_inputs_to_the_universe_corners():
    # e = 2 -> PB 1; de = -3 -> NB 1: the single rule (PB, NB): Table 1 ZO, Tables 2 and 3 PS
    s1, s2, s3 = FuzzyGainTuner().level_degrees(2, -3)
    assert (s1, s2, s3) == ([0.0, 0.0, 1.0, 0.0, 0.0], [0.0, 0.0, 0.0, 1.0, 0.0],
                            [0.0, 0.0, 0.0, 1.0, 0.0])
    # e = -1, de = 1 exactly: rule (NB, PB): Table 1 ZO, Table 2 PS, Table 3 ZO
    assert FuzzyGainTuner().level_degrees(-1.0, 1.0) == (
        [0.0, 0.0, 1.0, 0.0, 0.0], [0.0, 0.0, 0.0, 1.0, 0.0], [0.0, 0.0, 1.0, 0.0, 0.0])


def test_level_degrees_take_the_max_over_rules_of_one_level():
    # e = de = 0.25: p = 2.5 -> ZO 0.5, PS 0.5 for both inputs; all four rules fire at 0.5.
    # Table 1: ZO,ZO->ZO ZO,PS->ZO PS,ZO->PS PS,PS->PS => ZO 0.5, PS 0.5.
    s1, _, _ = FuzzyGainTuner().level_degrees(0.25, 0.25)
    assert s1 == [0.0, 0.0, 0.5, 0.5, 0.0]


def test_memberships_below_the_universe_are_nb():
    # x = -1.5 is clipped to -1: NB 1 (not a negative level index)
    assert FuzzyGainTuner.memberships(-1.5) == [1.0, 0.0, 0.0, 0.0, 0.0]
    s1, s2, s3 = FuzzyGainTuner().level_degrees(-1.5, 0.0)
    # rule (NB, ZO): Table 1 NS, Table 2 ZO, Table 3 NS
    assert (s1, s2, s3) == ([0.0, 1.0, 0.0, 0.0, 0.0], [0.0, 0.0, 1.0, 0.0, 0.0],
                            [0.0, 1.0, 0.0, 0.0, 0.0])


def test_memberships_just_below_one_are_pb():
    # x = 1 - 2**-53: x + 1 rounds to 2, so p = 4 and int(p) = 4, one past the last pair:
    # the guard keeps pair 3 with weight 1 (PB 1)
    x = math.nextafter(1.0, 0.0)
    assert x < 1.0 and (x + 1.0) * 2.0 == 4.0
    assert FuzzyGainTuner.memberships(x) == [0.0, 0.0, 0.0, 0.0, 1.0]
    assert FuzzyGainTuner().level_degrees(x, x)[0] == [0.0, 0.0, 0.0, 0.0, 1.0]  # (PB, PB): PB


def test_custom_rule_tables_are_used_and_z0_zo_read_as_zo():
    tables = tuple(tuple((lv,) * 5 for _ in range(5)) for lv in ('PB', 'Z0', 'Zo'))
    tuner = FuzzyGainTuner(rule_tables=tables)
    assert tuner.rule_tables == (((4,) * 5,) * 5, ((2,) * 5,) * 5, ((2,) * 5,) * 5)
    assert tuner.evaluate(0.375, -0.3125) == (1.0, 0.0, 0.0)


def _table(cell='ZO'):
    return [[cell] * 5 for _ in range(5)]


@pytest.mark.parametrize('tables, msg', [
    ([_table(), _table()], 'FuzzyGainTuner: rule_tables must hold 3 tables, got 2'),
    ([_table(), _table()[:4], _table()], 'FuzzyGainTuner: rule_tables[1] must be 5x5'),
    ([_table(), _table()[:4] + [['ZO'] * 4], _table()],
     'FuzzyGainTuner: rule_tables[1] must be 5x5'),
    ([_table(), _table(), _table('PM')],
     "FuzzyGainTuner: rule_tables[2] has unknown level 'PM'; allowed "
     "('NB', 'NS', 'ZO', 'PS', 'PB')"),
])
def test_rule_table_refusals(tables, msg):
    with pytest.raises(ValueError, match='^' + re.escape(msg) + '$'):
        FuzzyGainTuner(rule_tables=tables)


@pytest.mark.parametrize('e, de', [(math.nan, 0.0), (math.inf, 0.0), (0.0, -math.inf)])
def test_evaluate_refuses_a_non_finite_input_with_its_values(e, de):
    with pytest.raises(ValueError, match='^' + re.escape(
            f'FuzzyGainTuner.evaluate: inputs must be finite, got e={e!r}, de={de!r}') + '$'):
        FuzzyGainTuner().evaluate(e, de)


def _centroid_by_quadrature(s, n=40_000):
    """Midpoint rule of y·mu(y) and mu(y), mu = max_i min(S_i, triangle_i(y)), on [-1, 1]."""
    y = -1.0 + (np.arange(n) + 0.5) * (2.0 / n)
    peaks = np.array([-1.0, -0.5, 0.0, 0.5, 1.0])
    tri = np.clip(1.0 - np.abs(y[:, None] - peaks) / 0.5, 0.0, None)
    mu = np.max(np.minimum(tri, np.asarray(s, dtype=float)), axis=1)
    return float(np.sum(y * mu) / np.sum(mu))


def test_centroid_of_single_and_adjacent_levels_by_geometry():
    # ZO alone: the triangle on [-0.5, 0.5], symmetric
    assert _centroid([0.0, 0.0, 1.0, 0.0, 0.0]) == pytest.approx(0.0, abs=1e-15)
    # PB alone: the half triangle (0.5, 0), (1, 0), (1, 1): centroid (0.5 + 1 + 1)/3 = 5/6
    assert _centroid([0.0, 0.0, 0.0, 0.0, 1.0]) == pytest.approx(5.0 / 6.0, rel=1e-14)
    # NB alone, mirrored
    assert _centroid([1.0, 0.0, 0.0, 0.0, 0.0]) == pytest.approx(-5.0 / 6.0, rel=1e-14)
    # PB clipped at 0.5: triangle on [0.5, 0.75] (area 1/16, centroid 2/3) + rectangle
    # [0.75, 1] x 0.5 (area 1/8, centroid 7/8): (1/24 + 7/64) / (3/16) = 29/36
    assert _centroid([0.0, 0.0, 0.0, 0.0, 0.5]) == pytest.approx(29.0 / 36.0, rel=1e-14)
    # PS and PB at 1: mu = 0 at 0, 1 at 0.5, 0.5 at 0.75 (the crossing), 1 at 1:
    # area 1/4 + 3/16 + 3/16 = 5/8, moment 1/12 + 11/96 + 1/6 = 35/96: 7/12
    assert _centroid([0.0, 0.0, 0.0, 1.0, 1.0]) == pytest.approx(7.0 / 12.0, rel=1e-14)
    # the degrees of test_level_degrees_at_an_interior_point_by_hand, S = (0, 0, 5/8, 3/8, 0):
    # rise of ZO on [-1/2, -3/16] (area 25/256, centroid -7/24), ZO's plateau to 3/16
    # (15/64, 0), ZO's fall to 5/16 over PS's plateau 3/8 (3/64 at 1/4 + 1/64 at 11/48),
    # PS's plateau to 13/16 (3/16 at 9/16), its fall to 1 (9/256 at 7/8): 63/316
    assert _centroid([0.0, 0.0, 0.625, 0.375, 0.0]) == pytest.approx(63.0 / 316.0, rel=1e-14)


@pytest.mark.parametrize('s', [
    [0.0, 0.5, 0.5, 0.0, 0.0],          # two adjacent levels both clipped at 1/2
    [0.75, 0.6, 0.0, 0.0, 0.0],         # NB and NS, different clips
    [0.3, 0.7, 0.0, 0.2, 0.9],          # non-adjacent levels
    [0.0, 0.25, 0.625, 0.0, 0.0],       # Table 2's degrees above
    [0.2, 0.0, 0.0, 0.0, 0.0],          # NB alone, clipped
    [0.0, 0.0, 0.4, 0.8, 0.1],
    [1.0, 1.0, 1.0, 1.0, 1.0],          # the whole universe
])
def test_centroid_matches_quadrature_of_the_max_min_aggregate(s):
    assert _centroid(s) == pytest.approx(_centroid_by_quadrature(s), abs=1e-8)


def test_centroid_method_is_the_centroid_of_the_level_degrees():
    tuner = FuzzyGainTuner(method='centroid')
    d = tuner.evaluate(0.375, -0.3125)
    assert d[0] == pytest.approx(63.0 / 316.0, rel=1e-14)
    assert d[2] == pytest.approx(63.0 / 316.0, rel=1e-14)
    assert d[1] == pytest.approx(_centroid_by_quadrature([0.0, 0.25, 0.625, 0.0, 0.0]), abs=1e-8)
    assert d[1] < 0.0


# --- gain objects: conversions and messages --------------------------------------------------

def test_fuzzy_config_stores_converted_floats_a_tuple_and_a_bool():
    f = FuzzyConfig(1, 2, [1, 0, 3], 1, 2, enabled=1, name='attitude.roll')
    assert (f.e_scale, f.de_scale, f.beta_lo_ratio, f.beta_hi_ratio) == (1.0, 2.0, 1.0, 2.0)
    assert all(type(v) is float for v in (f.e_scale, f.de_scale, f.beta_lo_ratio,
                                          f.beta_hi_ratio))
    assert f.delta_scale == (1.0, 0.0, 3.0) and all(type(v) is float for v in f.delta_scale)
    assert f.enabled is True
    assert FuzzyConfig(1.0, 1.0, (0.0, 0.0, 0.0), enabled=0).enabled is False


def test_fuzzy_config_ratio_one_is_allowed_on_both_sides():
    f = FuzzyConfig(1.0, 1.0, (0.0, 0.0, 0.0), 1.0, 1.0)
    assert (f.beta_lo_ratio, f.beta_hi_ratio) == (1.0, 1.0)


@pytest.mark.parametrize('kw, msg', [
    (dict(de_scale=0.0), 'velocity.z.fuzzy.de_scale: must be > 0, got 0.0'),
    (dict(de_scale=-1.0), 'velocity.z.fuzzy.de_scale: must be > 0, got -1.0'),
    (dict(e_scale=0.0), 'velocity.z.fuzzy.e_scale: must be > 0, got 0.0'),
    (dict(beta_lo_ratio=0.0), 'velocity.z.fuzzy.beta_lo_ratio: must be > 0, got 0.0'),
    (dict(beta_lo_ratio=-0.5), 'velocity.z.fuzzy.beta_lo_ratio: must be > 0, got -0.5'),
    (dict(beta_lo_ratio=1.25), 'velocity.z.fuzzy.beta_lo_ratio: must be <= 1, got 1.25'),
    (dict(beta_hi_ratio=0.0), 'velocity.z.fuzzy.beta_hi_ratio: must be > 0, got 0.0'),
    (dict(beta_hi_ratio=-2.0), 'velocity.z.fuzzy.beta_hi_ratio: must be > 0, got -2.0'),
    (dict(beta_hi_ratio=0.75), 'velocity.z.fuzzy.beta_hi_ratio: must be >= 1, got 0.75'),
])
def test_fuzzy_config_refusals_name_the_key(kw, msg):
    args = dict(e_scale=1.0, de_scale=1.0, delta_scale=(0.0, 0.0, 0.0), name='velocity.z')
    args.update(kw)
    with pytest.raises(ValueError, match='^' + re.escape(msg) + '$'):
        FuzzyConfig(**args)


def _smc_loop(name, **g):
    base = dict(c=1.0, epsilon=0.5, k=2.0, b0=1.0, d_lower=-1.0, d_upper=1.0)
    base.update(g)
    return LoopGains(name, 'smc', tuple(ChannelGains(name=f'{name}.{n}', **base)
                                        for n in ('x', 'y', 'z')))


def test_position_config_stores_the_collective_map_as_floats():
    cfg = PositionConfig(_smc_loop('position'), _smc_loop('velocity'), collective_trim_rad=1,
                         collective_per_u=2)
    assert (cfg.collective_trim_rad, cfg.collective_per_u) == (1.0, 2.0)
    assert type(cfg.collective_trim_rad) is float and type(cfg.collective_per_u) is float


def test_config_from_params_default_source_name_is_params():
    with pytest.raises(ValueError, match=r"^params: missing parameter 'attitude\.c'$"):
        config_from_params({'controller_type': 'smc'}, 'attitude_controller')
    with pytest.raises(ValueError, match=r'^params: missing parameter controller_type$'):
        config_from_params({}, 'attitude_controller')


def _attitude_params():
    return {'controller_type': 'smc', 'attitude.c': [1.0] * 3, 'attitude.epsilon': [0.5] * 3,
            'attitude.k': [2.0] * 3, 'attitude.b0': [1.0] * 3, 'attitude.d_lower': [-1.0] * 3,
            'attitude.d_upper': [1.0] * 3, 'attitude.trim_rad': [0.0] * 3}


def test_missing_output_map_names_the_source():
    with pytest.raises(ValueError,
                       match=r"^w: missing parameter 'attitude\.output_to_blade_pitch'$"):
        config_from_params(_attitude_params(), 'attitude_controller', where='w')


def test_badly_sized_optional_list_names_the_source():
    p = dict(_attitude_params(), **{'attitude.d_lower': [-1.0, -1.0]})
    with pytest.raises(ValueError, match=re.escape(
            "w: parameter 'attitude.d_lower' must be a list of 3 numbers, got [-1.0, -1.0]")):
        loop_from_params(p, 'attitude', 'smc', 'w')


def test_list3_default_is_three_copies():
    assert _list3({}, 'attitude.lambda1', 'w', 0.5) == [0.5, 0.5, 0.5]
    assert _list3({'a': (1, 2, 3)}, 'a', 'w', 0.5) == [1, 2, 3]


def test_smc_bl_without_a_layer_points_to_the_gain_files():
    ch = ChannelGains(name='attitude.roll', c=1.0, epsilon=0.5, k=2.0, b0=1.0, d_lower=-1.0,
                      d_upper=1.0)
    msg = ('attitude.roll.boundary_layer: controller_type smc_bl needs a boundary layer > 0, '
           'got 0.0 (use a gains_*_smc_bl.yaml file; rule in docs/control.md)')
    with pytest.raises(ValueError, match='^' + re.escape(msg) + '$'):
        ch.require('smc_bl')


@pytest.mark.parametrize('fraction', [0.0, -0.2, math.nan])
def test_boundary_layer_width_names_a_bad_fraction(fraction):
    with pytest.raises(ValueError,
                       match=r'^boundary_layer_width: fraction must be finite and > 0, got '):
        boundary_layer_width(1.0, -1.0, 1.0, 200.0, fraction)


# --- gain files: loader, encoding, source name -----------------------------------------------

GAIN_DOC = 'attitude_controller:\n  ros__parameters:\n    note: "φ roll – é"\n    x: [1, 2, 3]\n'


def _spy_yaml_load(monkeypatch):
    seen = []
    real = yaml.load

    def spy(stream, Loader):
        seen.append(Loader)
        return real(stream, Loader=Loader)
    monkeypatch.setattr(yaml, 'load', spy)
    return seen


def test_read_gain_doc_uses_libyaml_when_available(tmp_path, monkeypatch):
    if not hasattr(yaml, 'CSafeLoader'):
        pytest.skip('PyYAML built without libyaml')
    path = tmp_path / 'g.yaml'
    path.write_text(GAIN_DOC, encoding='utf-8')
    seen = _spy_yaml_load(monkeypatch)
    doc = read_gain_doc(path)
    assert seen == [yaml.CSafeLoader]
    assert doc['attitude_controller']['ros__parameters'] == {'note': 'φ roll – é', 'x': [1, 2, 3]}


def test_read_gain_doc_falls_back_to_the_python_safe_loader(tmp_path, monkeypatch):
    path = tmp_path / 'g.yaml'
    path.write_text(GAIN_DOC, encoding='utf-8')
    monkeypatch.delattr(yaml, 'CSafeLoader', raising=False)
    seen = _spy_yaml_load(monkeypatch)
    doc = read_gain_doc(path)
    assert seen == [yaml.SafeLoader]
    assert doc['attitude_controller']['ros__parameters']['note'] == 'φ roll – é'


def test_read_gain_doc_reads_utf8_whatever_the_locale(tmp_path, monkeypatch):
    # the encoding is named, not left to the locale (open's default)
    path = tmp_path / 'g.yaml'
    path.write_text(GAIN_DOC, encoding='utf-8')
    calls = []

    def spy_open(*args, **kwargs):
        calls.append(kwargs)
        return builtins.open(*args, **kwargs)
    monkeypatch.setattr(gains_mod, 'open', spy_open, raising=False)
    read_gain_doc(path)
    assert len(calls) == 1 and codecs.lookup(calls[0]['encoding']).name == 'utf-8'


def test_load_gains_names_the_file_in_errors(tmp_path):
    path = tmp_path / 'other.yaml'
    path.write_text('position_controller:\n  ros__parameters: {}\n', encoding='utf-8')
    with pytest.raises(ValueError, match='^' + re.escape(
            f"{path}: no top-level node 'attitude_controller'") + '$'):
        load_gains(path, 'attitude_controller')


# --- FESO / ReducedESO: the tuner's inputs ---------------------------------------------------

def _feso(tuner=None):
    # zeta = 1 (fal slopes 1): Hurwitz iff beta1·beta2 > beta3; box corners 2·2 > 3
    return FESO(1.0, 4.0, 4.0, 2.0, 1.0, e_scale=1.0, de_scale=1.0, delta_scale=(1.0, 1.0, 1.0),
                beta_lo_ratio=0.5, beta_hi_ratio=1.5, tuner=tuner, error='tracking')


def _reduced(tuner=None):
    return ReducedESO(1.0, 8.0, 1.0, e_scale=1.0, de_scale=1.0, delta_scale3=1.0,
                      beta_lo_ratio=0.5, beta_hi_ratio=1.5, tuner=tuner, error='tracking')


# tracking error e = x_g - y with dt = 0.25: e = 0, -0.5, -1 gives de = 0, -2, -2, so
# (en, den) = (0, 0), (-0.5, -1), (-1, -1) after clipping: rules (ZO, ZO) -> all ZO (0);
# (NS, NB) -> Table 1 NS, Table 2 NB, Table 3 NS = (-0.5, -1, -0.5); (NB, NB) -> all NB (-1).
TRACK = ((0.0, 0.0), (0.5, 0.0), (1.0, 0.0))          # (y, x_g) per step
CLIPPED = ((0.0, 0.0), (2.0, 0.0), (-1.5, 0.0), (0.0, 0.5))
# the tuner's (e, de) of these steps, clipped to the universe [-1, 1]
CLIPPED_IN = ((0.0, 0.0), (-1.0, -1.0), (1.0, 1.0), (0.5, -1.0))


def test_feso_tuner_steps_with_a_repeated_clipped_rate_by_hand():
    f = _feso()
    betas = []
    for y, xg in TRACK:
        f.update(y, 0.0, 0.25, x_g=xg)
        betas.append(tuple(f.beta))
    # beta += delta_scale·d (eq. 16), box [2, 6] x [2, 6] x [1, 3]
    assert betas == [(4.0, 4.0, 2.0), (3.5, 3.0, 1.5), (2.5, 2.0, 1.0)]


def _clip_box(b, lo, hi):
    return min(max(b, lo), hi)


def test_feso_tuner_sees_inputs_clipped_to_the_universe():
    f = _feso()
    tuner = FuzzyGainTuner()
    want = [4.0, 4.0, 2.0]
    for (y, xg), clipped in zip(CLIPPED, CLIPPED_IN):
        f.update(y, 0.0, 0.25, x_g=xg)
        d = tuner.evaluate(*clipped)
        want = [_clip_box(b + dj, lo, hi) for b, dj, (lo, hi) in zip(want, d, f.beta_box)]
        assert f.beta == want, (y, xg, clipped)
    # e = 0, -2, 1.5, 0.5; de = 0, -8, 14, -4 -> clipped to [-1, 1]; unclipped would differ
    assert tuner.evaluate(0.5, -1.0) != tuner.evaluate(0.5, -4.0 / 14.0)


def test_reduced_eso_tuner_steps_with_a_repeated_clipped_rate_by_hand():
    r = _reduced()
    b3 = []
    for y, xg in TRACK:
        r.update(y, 0.0, 0.0, 0.25, x_g=xg)
        b3.append(r.beta3)
    # Table 3 outputs 0, -0.5, -1 on beta3 = 8 in the box [4, 12]
    assert b3 == [8.0, 7.5, 6.5]
    assert r.x3_hat == 0.0                     # ydot = 0 and u = 0 throughout: no innovation


def test_reduced_eso_tuner_sees_inputs_clipped_to_the_universe():
    r = _reduced()
    tuner = FuzzyGainTuner()
    want = 8.0
    for (y, xg), clipped in zip(CLIPPED, CLIPPED_IN):
        r.update(y, 0.0, 0.0, 0.25, x_g=xg)
        want = _clip_box(want + tuner.evaluate(*clipped)[2], *r.beta_box)
        assert r.beta3 == want, (y, xg, clipped)


def test_feso_reset_defaults_to_the_origin():
    f = _feso()
    f.update(0.5, 0.0, 0.25, x_g=0.5)
    f.reset()
    assert f.x_hat == [0.0, 0.0, 0.0] and f.initialised
    assert f.beta == [4.0, 4.0, 2.0]


def test_channel_reset_at_y_starts_the_observer_at_rest():
    g = ChannelGains(name='attitude.roll', c=1.0, epsilon=0.5, k=2.0, b0=1.0, beta1=4.0,
                     beta2=4.0, beta3=2.0, zeta=1.0)
    ch = ChannelController(g, 'eso_smc')
    ch.reset(0.25)
    assert ch.observer.x_hat == [0.25, 0.0, 0.0] and ch.observer.initialised


# --- observer stability helpers: double precision ---------------------------------------------

def _float32_companion():
    a32 = np.array([[-0.1, 1.0], [-0.3, 0.0]], dtype=np.float32)
    return a32, float(a32[0, 0]), float(a32[1, 0])


def test_euler_step_limit_of_a_float32_matrix_in_double_precision():
    # [[a, 1], [b, 0]]: lambda^2 - a·lambda - b = 0, complex pair (a^2 + 4b < 0) with
    # Re = a/2, |lambda|^2 = -b, so h < -2·Re/|lambda|^2 = a/b
    a32, a, b = _float32_companion()
    assert euler_step_limit(a32) == pytest.approx(a / b, rel=1e-13)


def test_euler_spectral_radius_of_a_float32_matrix_in_double_precision():
    # eigenvalues of I + hA are 1 + h·lambda: |.|^2 = 1 + 2h·Re + h^2·|lambda|^2 = 1 + h·a - h^2·b
    a32, a, b = _float32_companion()
    h = 0.1 / 3.0
    assert euler_spectral_radius(a32, 0.1, 3) == pytest.approx(
        math.sqrt(1.0 + h * a - h * h * b), rel=1e-13)


# --- cascade: collective of the tilt_rate mode --------------------------------------------------

def test_tilt_rate_collective_integrates_the_vertical_output_over_dt():
    # smc everywhere, state at the reference and at rest: every surface s = 0, sgn = 0, so each
    # output is -d_mean/b0. Position: d = [-1, 1] -> 0 (v_cmd = 0). Velocity z: d = [-1, 3] ->
    # d_mean 1, b0 2 -> u_z = -0.5; collective offset = K_col·u_z·dt = 0.4·(-0.5)·0.1 = -0.02
    vel = LoopGains('velocity', 'smc', tuple(
        ChannelGains(name=f'velocity.{n}', c=1.0, epsilon=0.5, k=2.0, b0=b0, d_lower=-1.0, d_upper=du)
        for n, b0, du in (('x', G_M_S2, 1.0), ('y', G_M_S2, 1.0), ('z', 2.0, 3.0))))
    cfg = PositionConfig(_smc_loop('position'), vel, collective_trim_rad=0.125,
                         collective_per_u=0.4, velocity_output='tilt_rate')
    ctl = PositionVelocityController(cfg)
    st = VehicleState((1.0, 2.0, -3.0), (0.0, 0.0, 0.0), (0.0, 0.0, 0.0), (0.0, 0.0, 0.0))
    r = ctl.step(st, Reference((1.0, 2.0, -3.0)), 0.1)
    assert r.fault == ''
    assert ctl.collective_offset_rad == pytest.approx(-0.02, rel=1e-15)
    assert r.setpoint.collective_rad == pytest.approx(0.125 - 0.02, rel=1e-15)


# --- channel gains: conversions and messages ---------------------------------------------------

CH = dict(name='attitude.roll', c=1.0, epsilon=0.5, k=2.0, b0=1.0)


def test_channel_gains_store_the_output_limits_and_layer_as_floats():
    g = ChannelGains(**CH, u_min=-2, u_max=3, u_rate_max=5, boundary_layer=1)
    assert (g.u_min, g.u_max, g.u_rate_max, g.boundary_layer) == (-2.0, 3.0, 5.0, 1.0)
    assert all(type(v) is float for v in (g.u_min, g.u_max, g.u_rate_max, g.boundary_layer))


def test_channel_gains_accept_equal_disturbance_bounds():
    g = ChannelGains(**CH, d_lower=0.5, d_upper=0.5)
    assert (g.d_lower, g.d_upper) == (0.5, 0.5)


@pytest.mark.parametrize('kw, msg', [
    (dict(beta1=1.0, beta2=1.0, beta3=1.0, zeta=0.0), 'attitude.roll.zeta: must be > 0, got 0.0'),
    (dict(beta1=1.0, beta2=1.0, beta3=1.0, zeta=-0.5),
     'attitude.roll.zeta: must be > 0, got -0.5'),
    (dict(u_min=math.nan), 'attitude.roll.u_min: must be finite, got nan'),
    (dict(c=math.inf), 'attitude.roll.c: must be finite, got inf'),
    (dict(d_lower=-math.inf, d_upper=1.0), 'attitude.roll.d_lower: must be finite, got -inf'),
    (dict(u_max='1'), "attitude.roll.u_max: expected a number, got '1'"),
])
def test_channel_gains_refusals_name_the_key(kw, msg):
    with pytest.raises(ValueError, match='^' + re.escape(msg) + '$'):
        ChannelGains(**dict(CH, **kw))
