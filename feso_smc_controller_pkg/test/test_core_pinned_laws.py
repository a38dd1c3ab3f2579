"""Every control law pinned by an independent computation (issue 14).

Two kinds of checks, for every controller type (smc, smc_bl, eso_smc, feso_smc, feso_smc_gyro):

- hand-derived numbers: inputs chosen so that each term of the law is a short binary fraction and
  the expected output is written out below (both signs of s, s = 0, inside and outside the
  boundary layer, saturation, rate limit, the SMC bound term d̂, the observers' first steps);
- a test-local re-implementation of each law (written from docs/control.md, not from the core)
  driven over a random sequence that crosses the saturation and rate limits, compared step by step.

Plus the observers' responses to a known constant disturbance (x̂3 converges to it on the time
scale of the observer bandwidth), the tuner's β steps and bounds, and the cascade's glue
(Euler rates, yaw unwrap, tilt rotation, output maps). Deleting, zeroing or sign-flipping a term
of any law makes at least one of these fail (the names say which term each test pins).
"""

import itertools
import math
import os

import numpy as np
import pytest

from feso_smc_controller_pkg.core import (
    ESO, FESO, RULE_TABLES, AttitudeController, AttitudeSetpoint, Cascade, ChannelController,
    ChannelGains, FuzzyConfig, FuzzyGainTuner, LoopGains, OutputLimiter, PositionConfig,
    PositionVelocityController, Reference, ReducedESO, VehicleState, boundary_layer_width,
    euler_rates, fal, load_gains, reduced_eso_bandwidth, switching, wrap_pi)
from feso_smc_controller_pkg.core.gains import AttitudeConfig, flatten_params, read_gain_doc
from feso_smc_controller_pkg.loops import gain_file, load_loops

CFG = os.path.join(os.path.dirname(__file__), '..', 'config')
G_LEVELS = (-1.0, -0.5, 0.0, 0.5, 1.0)
NAMES = ('NB', 'NS', 'ZO', 'PS', 'PB')


# ======================================================================= independent references
def ref_sgn(s):
    return 1.0 if s > 0 else (-1.0 if s < 0 else 0.0)


def ref_sat(v):
    return max(-1.0, min(1.0, v))


def ref_switch(s, phi):
    return ref_sat(s / phi) if phi > 0 else ref_sgn(s)


def ref_tuner(e, de):
    """25-rule max-min with eq. 17's weighted average (independent of core.fuzzy)."""
    def mu(x):
        x = min(1.0, max(-1.0, x))
        return [max(0.0, 1.0 - abs(x - p) / 0.5) for p in G_LEVELS]
    me, md = mu(e), mu(de)
    out = []
    for tab in RULE_TABLES:
        S = [0.0] * 5
        for i in range(5):
            for j in range(5):
                lv = NAMES.index(tab[i][j])
                S[lv] = max(S[lv], min(me[i], md[j]))
        out.append(sum(g * s for g, s in zip(G_LEVELS, S)) / sum(S))
    return out


def ref_fal(e, a, z):
    return e / z ** (1.0 - a) if abs(e) <= z else abs(e) ** a * (1.0 if e > 0 else -1.0)


def ref_substeps(betas_box, zeta, l1, l2, dt, safety=0.5):
    """N = ceil(dt / (safety·h_lim)), h_lim the smallest Euler limit over the β box corners."""
    lim = math.inf
    for b1, b2, b3 in itertools.product(*betas_box):
        A = np.array([[-b1, 1, 0], [-b2 * zeta ** (l1 - 1), 0, 1], [-b3 * zeta ** (l2 - 1), 0, 0]])
        lam = np.linalg.eigvals(A)
        lim = min(lim, float(np.min(-2 * lam.real / np.abs(lam) ** 2)))
    return max(1, math.ceil(dt / (safety * lim) - 1e-9))


class RefLaw:
    """The channel laws of docs/control.md, written again (no import from the core's logic)."""

    def __init__(self, ctype, g, u_min, u_max, rate, dt):
        self.t, self.g, self.dt = ctype, g, dt
        self.u_min, self.u_max, self.rate = u_min, u_max, rate
        self.u = 0.0
        self.x = None
        self.beta = [g['beta1'], g['beta2'], g['beta3']] if 'beta1' in g else None
        self.e_prev = None
        self.x2_prev = None
        self.x3 = 0.0
        if ctype in ('eso_smc', 'feso_smc'):
            box = ([(0.7 * b, 1.5 * b) for b in self.beta] if ctype == 'feso_smc'
                   else [(b, b) for b in self.beta])
            self.box = box
            self.n = ref_substeps(box, g['zeta'], 0.5, 0.25, dt)

    def step(self, xg, xdg, xddg, y, yd):
        g, dt = self.g, self.dt
        c, eps, k, b0 = g['c'], g['epsilon'], g['k'], g['b0']
        phi = g.get('phi', 0.0)
        if self.t in ('smc', 'smc_bl'):
            s = c * (xg - y) + (xdg - yd)
            sw = ref_switch(s, phi)
            dhat = (g['dU'] + g['dL']) / 2 - (g['dU'] - g['dL']) / 2 * sw
            x2, x3 = yd, dhat
        elif self.t == 'feso_smc_gyro':
            L3 = g['zeta'] ** (0.25 - 1.0)
            if self.x2_prev is None:
                nu = 0.0
            else:
                nu = self.x2_prev + dt * (self.x3 + b0 * self.u) - yd
            e = nu
            de = 0.0 if self.e_prev is None else (e - self.e_prev) / dt
            self.e_prev = e
            es, ds = g['de_scale'], g['de_scale'] ** 2 / g['e_scale']
            d3 = ref_tuner(max(-1, min(1, e / es)), max(-1, min(1, de / ds)))[2]
            nom = g['beta3']
            self.beta[2] = min(max(self.beta[2] + g['delta3'] * d3, 0.7 * nom), 1.5 * nom)
            L = (self.beta[2] * L3) ** (1 / 3)
            self.x3 = self.x3 + (1 - math.exp(-L * dt)) * (-nu / dt)
            self.x2_prev = yd
            s = c * (xg - y) + (xdg - yd)
            sw = ref_switch(s, phi)
            x2, x3 = yd, self.x3
        else:
            if self.x is None:
                self.x = [y, 0.0, 0.0]
            if self.t == 'feso_smc':
                e = self.x[0] - y
                de = 0.0 if self.e_prev is None else (e - self.e_prev) / dt
                self.e_prev = e
                d = ref_tuner(max(-1, min(1, e / g['e_scale'])), max(-1, min(1, de / g['de_scale'])))
                for j in range(3):
                    lo, hi = self.box[j]
                    self.beta[j] = min(max(self.beta[j] + g['delta'][j] * d[j], lo), hi)
            b1, b2, b3 = self.beta
            h = dt / self.n
            for _ in range(self.n):
                e = self.x[0] - y
                dx = (self.x[1] - b1 * e,
                      self.x[2] - b2 * ref_fal(e, 0.5, g['zeta']) + b0 * self.u,
                      -b3 * ref_fal(e, 0.25, g['zeta']))
                self.x = [self.x[i] + h * dx[i] for i in range(3)]
            s = c * (xg - self.x[0]) + (xdg - self.x[1])
            sw = ref_switch(s, phi)
            x2, x3 = self.x[1], self.x[2]
        u = (eps * sw + k * s + xddg + c * (xdg - x2) - x3) / b0
        u = min(max(u, self.u - self.rate * dt), self.u + self.rate * dt)
        u = min(max(u, self.u_min), self.u_max)
        self.u = u
        return u, s, x3


# gains for the sequence test: the tuned-set roll channel, narrower u limits and a rate limit
SEQ = dict(c=50.0, epsilon=1.0, k=100.0, b0=1.15, dL=-30.0, dU=40.0, beta1=300.0,
           beta2=2121.32, beta3=18803.02, zeta=0.005, e_scale=0.005, de_scale=0.5,
           delta=(3.0, 21.2132, 188.0302), phi=0.0)


def _core_gains(ctype, g, u_min, u_max, rate):
    kw = dict(name='seq', c=g['c'], epsilon=g['epsilon'], k=g['k'], b0=g['b0'],
              u_min=u_min, u_max=u_max, u_rate_max=rate, boundary_layer=g.get('phi', 0.0))
    if ctype in ('smc', 'smc_bl'):
        kw.update(d_lower=g['dL'], d_upper=g['dU'])
    else:
        kw.update(beta1=g['beta1'], beta2=g['beta2'], beta3=g['beta3'], zeta=g['zeta'],
                  fuzzy=FuzzyConfig(g['e_scale'], g['de_scale'], g['delta'],
                                    enabled=ctype != 'eso_smc'))
    return ChannelGains(**kw)


@pytest.mark.parametrize('ctype,phi', [('smc', 0.0), ('smc_bl', 0.6), ('eso_smc', 0.0),
                                       ('eso_smc', 0.6), ('feso_smc', 0.0), ('feso_smc', 0.6),
                                       ('feso_smc_gyro', 0.0), ('feso_smc_gyro', 0.6)])
def test_core_law_equals_independent_reimplementation_over_a_sequence(ctype, phi):
    """Random references/measurements (|u| hits ±20 and the 2000/s rate limit): the core's u, s
    and x̂3 equal the test's own implementation of the law at every step (with and without a
    boundary layer φ for the observer types)."""
    g = dict(SEQ, phi=phi)
    g['delta3'] = g['delta'][2]
    dt, umin, umax, rate = 0.005, -20.0, 20.0, 2000.0
    core = ChannelController(_core_gains(ctype, g, umin, umax, rate), ctype)
    ref = RefLaw(ctype, g, umin, umax, rate, dt)
    rng = np.random.default_rng(14)
    y = yd = 0.0
    hit_sat = hit_rate = inside = outside = 0
    u_prev = 0.0
    for i in range(120):
        xg = 0.05 * math.sin(0.05 * i) + float(rng.normal(0, 0.002))
        xdg, xddg = float(rng.normal(0, 0.05)), float(rng.normal(0, 0.5))
        yd = 0.9 * yd + float(rng.normal(0, 0.05))
        y = y + dt * yd + float(rng.normal(0, 0.0005))
        u, tel = core.step(xg, xdg, xddg, y, yd, dt)
        ur, sr, x3r = ref.step(xg, xdg, xddg, y, yd)
        assert u == pytest.approx(ur, rel=1e-9, abs=1e-9), (i, u, ur)
        assert tel.s == pytest.approx(sr, rel=1e-9, abs=1e-9), i
        assert tel.x3_hat == pytest.approx(x3r, rel=1e-9, abs=1e-9), i
        assert tel.u == u
        hit_sat += abs(u) == 20.0
        hit_rate += abs(abs(u - u_prev) - rate * dt) < 1e-9
        inside += abs(sr) < g['phi']
        outside += abs(sr) >= g['phi']
        u_prev = u
    assert hit_sat and hit_rate, (hit_sat, hit_rate)
    if phi > 0:
        assert inside and outside, (inside, outside)


# ======================================================================= switching / sat
def test_switching_sgn_and_sat_values():
    assert (switching(2.5), switching(-1e-300), switching(0.0), switching(1e-300)) == (1.0, -1.0, 0.0, 1.0)
    assert switching(-0.0) == 0.0
    phi = 0.5
    assert switching(0.125, phi) == 0.25 and switching(-0.375, phi) == -0.75
    assert switching(0.5, phi) == 1.0 and switching(-0.5, phi) == -1.0
    assert switching(0.75, phi) == 1.0 and switching(-3.0, phi) == -1.0
    assert switching(0.0, phi) == 0.0
    # a vanishing layer is sgn
    assert switching(1e-9, 0.0) == 1.0


# ======================================================================= SMC, hand-derived
# c = 2, ε = 0.5, k = 3, b0 = 4, dL = -1, dU = 3  ->  (dU+dL)/2 = 1, (dU-dL)/2 = 2
HAND = dict(name='hand', c=2.0, epsilon=0.5, k=3.0, b0=4.0, d_lower=-1.0, d_upper=3.0)
# reference x_g = 1, ẋ_g = 0.5, ẍ_g = 0.25
XG = (1.0, 0.5, 0.25)


@pytest.mark.parametrize('y,yd,s,dhat,u', [
    # s = 2(1-0.75) + (0.5-0.25) = 0.75 > 0: d̂ = 1 - 2 = dL;  u = (0.5 + 2.25 + 0.25 + 0.5 + 1)/4
    (0.75, 0.25, 0.75, -1.0, 1.125),
    # s = 2(1-1.5) + (0.5-1) = -1.5 < 0: d̂ = 1 + 2 = dU;  u = (-0.5 - 4.5 + 0.25 - 1 - 3)/4
    (1.5, 1.0, -1.5, 3.0, -2.1875),
    # s = 0: sgn = 0, d̂ = (dU+dL)/2 = 1;  u = (0 + 0 + 0.25 + 0 - 1)/4
    (1.0, 0.5, 0.0, 1.0, -0.1875),
])
def test_smc_hand_derived_both_signs_of_s_and_the_bound_term(y, yd, s, dhat, u):
    """d̂ = (dU+dL)/2 − (dU−dL)/2·sgn(s): deleting, zeroing or flipping it changes u here."""
    ch = ChannelController(ChannelGains(**HAND), 'smc')
    out, tel = ch.step(*XG, y, yd, 0.01)
    assert (tel.s, tel.x3_hat, out) == (s, dhat, u)
    assert (tel.x1_hat, tel.x2_hat, tel.beta1, tel.beta2, tel.beta3) == (y, yd, 0.0, 0.0, 0.0)


@pytest.mark.parametrize('y,yd,s,u', [
    # φ = 3, s = 0.75 inside: sat = 0.25, d̂ = 1 - 2·0.25 = 0.5; u = (0.125+2.25+0.25+0.5-0.5)/4
    (0.75, 0.25, 0.75, 0.65625),
    # s = -1.5 inside: sat = -0.5, d̂ = 2; u = (-0.25 - 4.5 + 0.25 - 1 - 2)/4
    (1.5, 1.0, -1.5, -1.875),
    # s = 6 on the edge: sat = 1, d̂ = dL; u = (0.5 + 18 + 0.25 + 2·(0.5+1.5) + 1)/4, y = -1, ẏ = -1.5
    (-1.0, -1.5, 6.0, 5.9375),
    # s = 2(1-5) + 0 = -8 outside: sat = -1, d̂ = dU; u = (-0.5 - 24 + 0.25 + 0 - 3)/4
    (5.0, 0.5, -8.0, -6.8125),
])
def test_smc_bl_hand_derived_inside_and_outside_the_layer(y, yd, s, u):
    ch = ChannelController(ChannelGains(**HAND, boundary_layer=3.0), 'smc_bl')
    out, tel = ch.step(*XG, y, yd, 0.01)
    assert (tel.s, out) == (s, u)
    assert tel.x3_hat == 1.0 - 2.0 * max(-1.0, min(1.0, s / 3.0))


def test_smc_bl_needs_a_layer_and_smc_with_a_layer_is_the_same_law():
    with pytest.raises(ValueError, match=r'^hand\.boundary_layer: controller_type smc_bl needs a '
                                         r'boundary layer > 0, got 0\.0'):
        ChannelController(ChannelGains(**HAND), 'smc_bl')
    a = ChannelController(ChannelGains(**HAND, boundary_layer=3.0), 'smc_bl')
    b = ChannelController(ChannelGains(**HAND, boundary_layer=3.0), 'smc')
    assert a.step(*XG, 0.75, 0.25, 0.01) == b.step(*XG, 0.75, 0.25, 0.01)


def test_smc_saturation_and_rate_limit_hand_derived():
    """u_raw = 1.125 (first case above): u_max = 1 clips it; a rate of 10/s at dt = 0.01 gives
    0.1 per step from the initial 0, and the output approaches the clipped demand by 0.1 steps."""
    ch = ChannelController(ChannelGains(**HAND, u_max=1.0), 'smc')
    assert ch.step(*XG, 0.75, 0.25, 0.01)[0] == 1.0
    ch = ChannelController(ChannelGains(**HAND, u_min=-2.0, u_rate_max=10.0), 'smc')
    outs = [ch.step(*XG, 0.75, 0.25, 0.01)[0] for _ in range(13)]
    assert outs[:3] == pytest.approx([0.1, 0.2, 0.3], abs=1e-15)
    assert outs[-1] == 1.125 and outs[10] == pytest.approx(1.1, abs=1e-12)
    # negative demand -2.1875 clipped to -2: falls 0.1 per step from 1.125
    neg = [ch.step(*XG, 1.5, 1.0, 0.01)[0] for _ in range(40)]
    assert neg[0] == pytest.approx(1.025, abs=1e-12) and neg[-1] == -2.0
    # the rate step scales with dt
    ch = ChannelController(ChannelGains(**HAND, u_rate_max=10.0), 'smc')
    assert ch.step(*XG, 0.75, 0.25, 0.02)[0] == pytest.approx(0.2, abs=1e-15)


def test_output_limiter_rate_then_clip_order_and_first_call():
    lim = OutputLimiter(-1.0, 1.0, 5.0)
    assert lim.apply(3.0, 0.1) == 1.0           # no previous output: clip only
    lim.reset(2.0)                              # from outside the bounds (an applied override)
    assert lim.apply(5.0, 0.1) == 1.0           # rate first (2.5) then clip: 1.0 (clip first: 1.5)
    lim.reset(0.0)
    assert lim.apply(-5.0, 0.1) == -0.5 and lim.last == -0.5
    assert lim.apply(-5.0, 0.1) == -1.0
    free = OutputLimiter()
    free.reset(0.0)
    assert free.apply(1e9, 1.0) == 1e9
    with pytest.raises(ValueError, match=r'^OutputLimiter: u_min 1\.0 must be below u_max 1\.0$'):
        OutputLimiter(1.0, 1.0)
    with pytest.raises(ValueError, match=r'^OutputLimiter: rate_max must be > 0, got 0\.0$'):
        OutputLimiter(0.0, 1.0, 0.0)


def test_set_applied_is_what_the_next_rate_step_starts_from():
    ch = ChannelController(ChannelGains(**HAND, u_rate_max=10.0), 'smc')
    ch.set_applied(0.5)
    assert ch.u == 0.5 and ch.limiter.last == 0.5
    assert ch.step(*XG, 0.75, 0.25, 0.01)[0] == pytest.approx(0.6, abs=1e-15)
    ch.reset()
    assert ch.u == 0.0 and ch.step(*XG, 0.75, 0.25, 0.01)[0] == pytest.approx(0.1, abs=1e-15)


def test_smc_lyapunov_bound_rate_holds_for_every_disturbance_in_the_bounds():
    """With u from the law, ṡ = −ε·sgn(s) − k·s + (d̂ − x3) (eq. 10); for x3 in [dL, dU]
    s·ṡ <= −ε|s| − k s² (docs/control.md). Checked on a grid of s and x3 (continuous time)."""
    g = ChannelGains(**HAND)
    for s_target in (-2.0, -0.3, 0.4, 1.7):
        for x3 in np.linspace(-1.0, 3.0, 9):
            ch = ChannelController(g, 'smc')
            # choose y so that s = s_target with ẏ = ẋ_g: s = c·(x_g − y)
            y = XG[0] - s_target / g.c
            u, tel = ch.step(*XG, y, XG[1], 0.01)
            sdot = g.c * (XG[1] - XG[1]) + XG[2] - x3 - g.b0 * u
            assert s_target * sdot <= -g.epsilon * abs(s_target) - g.k * s_target ** 2 + 1e-12


# ======================================================================= observers, hand-derived
def test_eso_first_steps_hand_derived_linear_and_nonlinear_zone():
    """b0 = 2, β = (10, 20, 30), ζ = 0.5, λ = (0.5, 0.25), dt = 0.001 (one sub-step)."""
    eso = ESO(2.0, 10.0, 20.0, 30.0, 0.5)
    assert eso.substeps_for(0.001) == 1
    eso.reset(0.0, 0.0)
    x = eso.update(0.1, 1.0, 0.001)          # e = -0.1 inside the linear zone
    f1, f2 = -0.1 * 0.5 ** -0.5, -0.1 * 0.5 ** -0.75
    assert x == pytest.approx((0.001 * 1.0, 0.001 * (-20 * f1 + 2.0), 0.001 * (-30 * f2)), rel=1e-14)
    eso.reset(0.0, 0.0)
    x = eso.update(1.0, 1.0, 0.001)          # e = -1, |e| > ζ: fal = -1 for both exponents
    assert x == pytest.approx((0.01, 0.022, 0.03), rel=1e-14)
    eso.reset(0.25, 0.5)
    x = eso.update(0.25, -1.0, 0.001)        # e = 0: x̂1 += h·x̂2, x̂2 += h·b0·u, x̂3 still 0
    assert x == pytest.approx((0.2505, 0.498, 0.0), rel=1e-14)
    # the first update without reset starts at (y, 0, 0)
    fresh = ESO(2.0, 10.0, 20.0, 30.0, 0.5)
    assert fresh.update(3.0, 0.5, 0.001) == pytest.approx((3.0, 0.001, 0.0), rel=1e-14)


def test_eso_substeps_follow_the_euler_limit():
    eso = ESO(1.0, 300.0, 2121.32, 18803.02, 0.005)
    n = ref_substeps([(300.0, 300.0), (2121.32, 2121.32), (18803.02, 18803.02)], 0.005, 0.5, 0.25, 0.05)
    assert n > 1 and eso.substeps_for(0.05) == n
    # N sub-steps of h = dt/N, with y and u held
    ref = [0.0, 0.0, 0.0]
    eso.reset(0.0, 0.0)
    got = eso.update(0.01, 2.0, 0.05)
    h = 0.05 / n
    for _ in range(n):
        e = ref[0] - 0.01
        d = (ref[1] - 300.0 * e, ref[2] - 2121.32 * ref_fal(e, 0.5, 0.005) + 2.0,
             -18803.02 * ref_fal(e, 0.25, 0.005))
        ref = [ref[i] + h * d[i] for i in range(3)]
    assert got == pytest.approx(tuple(ref), rel=1e-12)


@pytest.mark.parametrize('cls', [ESO, FESO])
def test_full_observer_converges_to_a_constant_disturbance_in_the_bandwidth_time(cls):
    """ẍ = d + b0·u, d = 20, u = 0.3 sin t. Gao-parameterised linear-zone gains at ω_o = 100 rad/s
    (the tuned sets): x̂3 is still far from d at t = 0.5/ω_o and within 2 % of it by 10/ω_o;
    a FESO that drops x̂3 (or never moves it) fails the second check."""
    w, zeta, b0, dt, d = 100.0, 0.005, 1.15, 0.001, 20.0
    betas = (3 * w, 3 * w ** 2 * zeta ** 0.5, w ** 3 * zeta ** 0.75)
    if cls is ESO:
        obs = ESO(b0, *betas, zeta)
    else:
        obs = FESO(b0, *betas, zeta, e_scale=zeta, de_scale=100 * zeta,
                   delta_scale=tuple(0.01 * b for b in betas))
    x = v = 0.0
    est = []
    for i in range(int(0.1 / dt) + 1):
        u = 0.3 * math.sin(i * dt)
        est.append(obs.update(x, u, dt)[2])
        a = d + b0 * u
        x += v * dt + 0.5 * a * dt * dt
        v += a * dt
    assert abs(est[int(0.005 / dt)] - d) > 0.5 * d
    assert all(abs(e - d) < 0.02 * d for e in est[int(0.1 / dt):])


def test_eso_with_the_paper_gains_has_its_slow_pole():
    """Table 5 roll: linear-zone poles ≈ −0.42 rad/s and a fast pair; x̂3 of a constant d = 10 is
    below 50 % of d after 1 s (slow pole) — the documented weakness the gyro variant removes."""
    A = ESO(1.54, 79.0, 470.0, 52.0, 0.005).linear_matrix()
    slow = min(abs(np.linalg.eigvals(A).real))
    assert slow == pytest.approx(0.416, abs=0.01)
    eso = ESO(1.54, 79.0, 470.0, 52.0, 0.005)
    x = v = 0.0
    for i in range(200):
        eso.update(x, 0.0, 0.005)
        x += v * 0.005 + 0.5 * 10 * 0.005 ** 2
        v += 10 * 0.005
    assert 0.0 < eso.x_hat[2] < 5.0


# ======================================================================= the FESO tuner (eq. 16-17)
def _feso(**kw):
    base = dict(b0=1.0, beta1=10.0, beta2=20.0, beta3=30.0, zeta=0.5, e_scale=0.25,
                de_scale=5.0, delta_scale=(0.5, 1.0, 2.0))
    base.update(kw)
    return FESO(**base)


@pytest.mark.parametrize('error,sign', [('innovation', 1.0), ('negative_innovation', -1.0)])
def test_feso_beta_step_is_delta_scale_times_eq17_of_the_scaled_innovation(error, sign):
    f = _feso(error=error)
    f.update(0.0, 0.0, 0.01)                 # first update: x̂1 = y, e = 0, ė = 0 -> Δβ = 0
    assert f.beta == [10.0, 20.0, 30.0]
    f.update(0.1, 0.0, 0.01)                 # e = x̂1 − y = 0 − 0.1, ė = (e − 0)/0.01
    e = sign * -0.1
    d = ref_tuner(max(-1, min(1, e / 0.25)), max(-1, min(1, (e / 0.01) / 5.0)))
    assert f.beta == pytest.approx([10 + 0.5 * d[0], 20 + 1.0 * d[1], 30 + 2.0 * d[2]], rel=1e-14)
    assert any(abs(x) > 0.1 for x in d)


def test_feso_tracking_error_feeds_x_g_minus_y():
    f = _feso(error='tracking')
    f.update(0.0, 0.0, 0.01, x_g=0.05)       # e = 0.05, ė = 0
    d = ref_tuner(0.05 / 0.25, 0.0)
    assert f.beta == pytest.approx([10 + 0.5 * d[0], 20 + d[1], 30 + 2 * d[2]], rel=1e-14)
    f.update(0.0, 0.0, 0.01, x_g=0.02)       # e = 0.02, ė = -3
    d2 = ref_tuner(0.02 / 0.25, max(-1, -3.0 / 5.0))
    assert f.beta[2] == pytest.approx(30 + 2 * d[2] + 2 * d2[2], rel=1e-14)
    with pytest.raises(ValueError, match='x_g is required'):
        f.update(0.0, 0.0, 0.01)


def test_feso_beta_bounds_reached_exactly_and_never_crossed():
    """A constant large innovation (e = PB, ė = ZO): Tables 1-3 give PS/PB/PB -> every β rises to
    hi·β_nom and stays there; e = NB gives NS/NS/NS -> every β falls to lo·β_nom."""
    for y, target in ((-10.0, (1.5, 1.5, 1.5)), (10.0, (0.7, 1.0, 0.7))):   # Table 2 (NB, ZO) = ZO
        f = _feso(delta_scale=(3.0, 6.0, 9.0))
        f.reset(0.0)
        f.x_hat = [0.0, 0.0, 0.0]
        hist = []
        for _ in range(60):
            f.x_hat = [0.0, 0.0, 0.0]          # hold the innovation at e = −y
            f.update(y, 0.0, 0.01)
            hist.append(list(f.beta))
        for j, nom in enumerate((10.0, 20.0, 30.0)):
            col = [h[j] for h in hist]
            assert col[-1] == target[j] * nom
            assert all(0.7 * nom <= b <= 1.5 * nom for b in col)
            assert (col[0] != nom) == (target[j] != 1.0)   # moved at the first non-zero innovation


def test_feso_disabled_is_the_plain_eso_bit_for_bit():
    f = _feso(enabled=False)
    e = ESO(1.0, 10.0, 20.0, 30.0, 0.5)
    for i in range(30):
        y = 0.2 * math.sin(0.3 * i)
        assert f.update(y, 0.1, 0.01) == e.update(y, 0.1, 0.01)
    assert f.beta == [10.0, 20.0, 30.0] and f.corners() == [(10.0, 20.0, 30.0)]


def test_feso_box_corners_and_refusal_of_a_non_hurwitz_box():
    f = _feso()
    assert f.beta_box == ((7.0, 15.0), (14.0, 30.0), (21.0, 45.0))
    assert len(f.corners()) == 8 and (7.0, 30.0, 21.0) in f.corners()
    # a 0.5-2 box has a non-Hurwitz corner for these gains (β1·l2 > l3 fails at (5, 10, 60))
    with pytest.raises(ValueError, match=r'not Hurwitz at beta = \(5\.0, 10\.0, 60\.0\)'):
        _feso(beta_lo_ratio=0.5, beta_hi_ratio=2.0)
    with pytest.raises(ValueError, match='not Hurwitz'):
        ESO(1.0, 1.0, 1.0, 100.0, 1.0)


def test_tuner_levels_and_clipping_hand_derived():
    t = FuzzyGainTuner()
    assert t.evaluate(0.0, 0.0) == (0.0, 0.0, 0.0)
    assert t.evaluate(1.0, 1.0) == (1.0, 1.0, 1.0) == t.evaluate(7.0, 3.0)
    assert t.evaluate(-1.0, -1.0) == (-1.0, -1.0, -1.0) == t.evaluate(-5.0, -9.0)
    # e = PB, ė = NB: Table 1 ZO, Table 2 PS, Table 3 PS
    assert t.evaluate(1.0, -1.0) == (0.0, 0.5, 0.5)
    # e = ZO, ė = NS (Table 3's "Z0" typo read as ZO): ZO, NS, ZO
    assert t.evaluate(0.0, -0.5) == (0.0, -0.5, 0.0)
    # half-way between levels: e = 0.25 (ZO 0.5, PS 0.5), ė = 0 -> Table 1 {ZO, PS}: 0.25
    assert t.evaluate(0.25, 0.0)[0] == pytest.approx(0.25, abs=1e-15)
    mu = t.memberships(0.3)
    assert mu == pytest.approx((0.0, 0.0, 0.4, 0.6, 0.0), abs=1e-15)
    assert t.memberships(-2.0) == pytest.approx((1.0, 0.0, 0.0, 0.0, 0.0))
    assert t.memberships(1.0) == pytest.approx((0.0, 0.0, 0.0, 0.0, 1.0))
    rng = np.random.default_rng(5)
    for e, de in rng.uniform(-1.2, 1.2, (200, 2)):
        assert t.evaluate(float(e), float(de)) == pytest.approx(ref_tuner(e, de), abs=1e-15)


# ======================================================================= reduced-order ESO (gyro)
def test_reduced_eso_bandwidth_rule():
    """L = (β3·ζ^(λ2−1))^(1/3): 2 for β3 = 8, ζ = 1; 100 for the tuned sets' roll channel."""
    assert reduced_eso_bandwidth(8.0, 1.0) == pytest.approx(2.0, rel=1e-15)
    assert reduced_eso_bandwidth(1000.0 / 0.01 ** -0.75, 0.01) == pytest.approx(10.0, rel=1e-14)
    assert reduced_eso_bandwidth(18803.02, 0.005) == pytest.approx(100.0, rel=1e-5)
    assert reduced_eso_bandwidth(27.0, 0.5, 1.0) == pytest.approx(3.0, rel=1e-15)
    with pytest.raises(ValueError, match=r'^reduced_eso_bandwidth: beta3 must be finite and > 0'):
        reduced_eso_bandwidth(0.0, 0.01)


def test_reduced_eso_hand_derived_and_exact_exponential_convergence():
    """ẍ = d + b0·u with constant d, u: ẋ sampled exactly. The observer's x̂3 after n steps is
    d·(1 − e^(−n·L·T)) (the exact discretisation of x̂3' = L·(x3 − x̂3)), so it is at 63 % of d
    after 1/L and within 1 % after 5/L; L = 10 rad/s here."""
    b0, d, u, dt = 2.0, 3.0, 0.25, 0.01
    beta3 = 1000.0 / 0.01 ** -0.75
    obs = ReducedESO(b0, beta3, 0.01, enabled=False)
    assert obs.bandwidth == pytest.approx(10.0, rel=1e-14)
    xd = 0.5
    assert obs.update(0.0, xd, u, dt) == 0.0       # first update: records ẋ, x̂3 = 0
    xd += dt * (d + b0 * u)
    # ν = 0.5 + 0.01·(0 + 0.5) − (0.5 + 0.01·3.5) = −0.03; x̂3 = (1 − e^(−0.1))·0.03/0.01
    assert obs.update(0.0, xd, u, dt) == pytest.approx(3.0 * (1 - math.exp(-0.1)), rel=1e-12)
    assert obs.innovation == pytest.approx(-0.03, rel=1e-12)
    for n in range(2, 101):
        xd += dt * (d + b0 * u)
        x3 = obs.update(0.0, xd, u, dt)
        assert x3 == pytest.approx(d * (1 - math.exp(-n * 10.0 * dt)), rel=1e-9), n
    # 1/L = 10 steps: 63 %; 5/L = 50 steps: > 99 %
    obs2 = ReducedESO(b0, beta3, 0.01, enabled=False)
    xd, hist = 0.0, []
    for n in range(60):
        hist.append(obs2.update(0.0, xd, u, dt))
        xd += dt * (d + b0 * u)
    assert hist[10] == pytest.approx(d * (1 - math.exp(-1.0)), rel=1e-9)
    assert abs(hist[50] - d) < 0.01 * d


def test_reduced_eso_uses_b0_u_and_reset():
    """With ẋ constant, the 'measured' x3 is −b0·u: x̂3 goes to −b0·u, not 0 (b0·u term pinned)."""
    obs = ReducedESO(4.0, 8.0, 1.0, enabled=False)          # L = 2
    for _ in range(400):
        x3 = obs.update(0.0, 1.0, 0.5, 0.01)
    assert x3 == pytest.approx(-2.0, rel=1e-3)
    obs.reset()
    assert (obs.x3_hat, obs.initialised, obs.beta3) == (0.0, False, 8.0)
    obs.reset(0.7)
    assert obs.initialised and obs.update(0.0, 0.7 + 0.01 * (5.0 + 4.0 * 0.5), 0.5, 0.01) == \
        pytest.approx(5.0 * (1 - math.exp(-0.02)), rel=1e-9)


@pytest.mark.parametrize('error', ['innovation', 'negative_innovation', 'tracking'])
def test_reduced_eso_tuner_steps_beta3_and_l_follows(error):
    """Δβ3 = delta_scale3 · Table-3 output of (ν/de_scale, ν̇/(de_scale²/e_scale)) (rate
    innovation) or of (x_g − y)/e_scale, its ė/de_scale (tracking); L = (β3·ζ^(λ2−1))^(1/3)."""
    obs = ReducedESO(1.0, 30.0, 0.5, e_scale=0.25, de_scale=5.0, delta_scale3=2.0, error=error)
    obs.update(0.0, 0.0, 0.0, 0.01, x_g=0.0)
    assert obs.beta3 == 30.0 and obs.beta == (0.0, 0.0, 30.0)
    obs.update(0.01, 1.0, 0.0, 0.01, x_g=0.1)          # ν = 0 + 0 − 1 = −1
    if error == 'tracking':
        e, es, ds = 0.1 - 0.01, 0.25, 5.0
    else:
        e, es, ds = (-1.0 if error == 'innovation' else 1.0), 5.0, 5.0 ** 2 / 0.25
    d3 = ref_tuner(max(-1, min(1, e / es)), max(-1, min(1, (e / 0.01) / ds)))[2]
    assert d3 != 0.0
    assert obs.beta3 == pytest.approx(30.0 + 2.0 * d3, rel=1e-14)
    assert obs.bandwidth == pytest.approx(((30.0 + 2.0 * d3) * 0.5 ** -0.75) ** (1 / 3), rel=1e-14)
    if error == 'tracking':
        with pytest.raises(ValueError, match='x_g is required'):
            obs.update(0.0, 1.0, 0.0, 0.01)


def test_reduced_eso_beta3_bounds():
    for xd_step, target in ((-10.0, 1.5), (10.0, 0.7)):   # ν = −xd_step each step: PB or NB
        obs = ReducedESO(1.0, 30.0, 0.5, e_scale=0.25, de_scale=5.0, delta_scale3=9.0)
        xd, hist = 0.0, []
        for _ in range(40):
            obs.update(0.0, xd, 0.0, 0.01)
            obs.x3_hat = 0.0
            xd += xd_step
            hist.append(obs.beta3)
        assert hist[-1] == target * 30.0
        assert all(0.7 * 30.0 <= b <= 1.5 * 30.0 for b in hist)


def test_reduced_eso_refuses_bad_parameters():
    with pytest.raises(ValueError, match=r'^ReducedESO: b0 must be finite and > 0, got 0\.0$'):
        ReducedESO(0.0, 1.0, 1.0)
    with pytest.raises(ValueError, match=r'^ReducedESO: delta_scale3 must be finite and >= 0'):
        ReducedESO(1.0, 1.0, 1.0, delta_scale3=-1.0)
    with pytest.raises(ValueError, match=r'^ReducedESO: need beta_lo_ratio <= 1 <= beta_hi_ratio'):
        ReducedESO(1.0, 1.0, 1.0, beta_lo_ratio=1.2)
    with pytest.raises(ValueError, match=r'^ReducedESO: error must be one of'):
        ReducedESO(1.0, 1.0, 1.0, error='x')


GYRO = dict(HAND, beta1=10.0, beta2=20.0, beta3=8.0, zeta=1.0,
            fuzzy=FuzzyConfig(0.25, 5.0, (0.0, 0.0, 0.0)))       # L = 2, tuner step 0


def test_feso_smc_gyro_law_hand_derived():
    """x̂1 = y, x̂2 = ẏ (measured), x̂3 from the reduced-order ESO (0 at the first step):
    s = 0.75, u = (0.5 + 2.25 + 0.25 + 2·(0.5 − 0.25) − 0)/4 = 0.875 (the smc case without d̂).
    Step 2 (ẏ = 0.35): x̂3 = (1 − e^(−2·0.01))·((0.35 − 0.25)/0.01 − 4·0.875), then eq. 18."""
    ch = ChannelController(ChannelGains(**GYRO), 'feso_smc_gyro')
    u1, t1 = ch.step(*XG, 0.75, 0.25, 0.01)
    assert (u1, t1.s, t1.x1_hat, t1.x2_hat, t1.x3_hat) == (0.875, 0.75, 0.75, 0.25, 0.0)
    assert (t1.beta1, t1.beta2, t1.beta3) == (0.0, 0.0, 8.0)
    u2, t2 = ch.step(*XG, 0.75, 0.35, 0.01)
    x3 = (1 - math.exp(-0.02)) * ((0.35 - 0.25) / 0.01 - 4.0 * 0.875)
    s = 2 * 0.25 + (0.5 - 0.35)
    assert t2.x3_hat == pytest.approx(x3, rel=1e-12) and t2.s == pytest.approx(s, rel=1e-14)
    assert u2 == pytest.approx((0.5 + 3 * s + 0.25 + 2 * (0.5 - 0.35) - x3) / 4, rel=1e-12)
    # negative s: sgn = −1
    u3, t3 = ch.step(*XG, 1.5, 1.0, 0.01)
    assert t3.s < 0 and u3 == pytest.approx(
        (-0.5 + 3 * t3.s + 0.25 + 2 * (0.5 - 1.0) - t3.x3_hat) / 4, rel=1e-12)
    # the measured rate is an input: a NaN rate is a fault, the observer untouched
    before = ch.observer.x3_hat
    u4, t4 = ch.step(*XG, 1.5, math.nan, 0.01)
    assert u4 == u3 and 'ydot' in t4.fault and ch.observer.x3_hat == before
    ch.reset(0.75, 0.25)
    assert ch.u == 0.0 and ch.observer.x3_hat == 0.0 and ch.observer.initialised


def _toy_loop_without_x3(g, steps):
    """The toy loop below under eq. 18 with x̂1 = y, x̂2 = ẏ and x̂3 = 0: what a law that threw
    x̂3 away would do (written out here: the compiled law has no switch to drop it)."""
    x = v = u_last = 0.0
    dt, b0, d = 0.005, g.b0, 20.0
    for _ in range(steps):
        s = g.c * (0.0 - x) + (0.0 - v)
        sw = 1.0 if s > 0.0 else (-1.0 if s < 0.0 else 0.0)
        u = (g.epsilon * sw + g.k * s + g.c * (0.0 - v)) / b0
        u = min(max(u, u_last - g.u_rate_max * dt), u_last + g.u_rate_max * dt)
        u = u_last = min(max(u, g.u_min), g.u_max)
        a = d + b0 * u
        x += v * dt + 0.5 * a * dt * dt
        v += a * dt
    return x


def _toy_loop(g, ctype, steps):
    ch = ChannelController(g, ctype)
    x = v = 0.0
    dt, b0, d = 0.005, g.b0, 20.0
    for _ in range(steps):
        u, tel = ch.step(0.0, 0.0, 0.0, x, v, dt)
        a = d + b0 * u
        x += v * dt + 0.5 * a * dt * dt
        v += a * dt
    return x, tel.x3_hat


def test_feso_smc_gyro_rejects_a_constant_disturbance_and_feso_without_x3_does_not():
    """Toy plant ẍ = d + b0·u (exact), d = 20, tuned roll gains, 200 Hz: after 1 s the gyro
    variant's x̂3 is within 1 % of d and |x_g − x| < 2e-4 rad; the same law with x̂3 = 0
    (what a FESO that threw x̂3 away would do) sits at (d − ε)/(k·c) ≈ 3.8e-3 rad."""
    cfg = load_gains(os.path.join(CFG, 'gains_tuned6_feso_smc.yaml'), 'attitude_controller',
                     controller_type='feso_smc_gyro')
    g = cfg.attitude.channels[0]
    x, x3 = _toy_loop(g, 'feso_smc_gyro', 200)
    assert abs(x3 - 20.0) < 0.2 and abs(x) < 2e-4
    assert abs(_toy_loop_without_x3(g, 200)) > 3e-3


@pytest.mark.parametrize('ctype', ['feso_smc'])
def test_full_observer_law_uses_x3_hat_in_closed_loop(ctype):
    """Same toy test with the FESO (tuned roll gains: poles at −100): the estimate reaches d and
    the error vanishes; without x̂3 the law leaves the 3.8e-3 rad offset. (eso_smc is not in this
    test: at nominal β its observer runs one Euler sub-step per 5 ms and this toy loop
    limit-cycles between the output limits; docs/control.md, "Pinned tests".)"""
    cfg = load_gains(os.path.join(CFG, 'gains_tuned6_feso_smc.yaml'), 'attitude_controller',
                     controller_type=ctype)
    g = cfg.attitude.channels[0]
    x, x3 = _toy_loop(g, ctype, 300)
    assert abs(x3 - 20.0) < 0.4 and abs(x) < 2e-4
    assert abs(_toy_loop_without_x3(g, 300)) > 3e-3


def test_feso_law_hand_checked_from_its_observer_state():
    """eq. 18-19 against the observer estimates reported in the telemetry."""
    g = ChannelGains(**dict(GYRO, beta3=30.0, zeta=0.5))
    for ctype in ('eso_smc', 'feso_smc'):
        ch = ChannelController(g, ctype)
        for y in (0.75, 0.7, 0.9, 1.4):
            u, t = ch.step(*XG, y, None, 0.01)
            s = 2.0 * (XG[0] - t.x1_hat) + (XG[1] - t.x2_hat)
            assert t.s == pytest.approx(s, rel=1e-14, abs=1e-15)
            assert u == pytest.approx((0.5 * ref_sgn(s) + 3 * s + 0.25 + 2 * (0.5 - t.x2_hat)
                                       - t.x3_hat) / 4, rel=1e-13)
        assert t.x3_hat != 0.0
        if ctype == 'eso_smc':
            assert (t.beta1, t.beta2, t.beta3) == (10.0, 20.0, 30.0)


def test_channel_controller_refuses_bad_types_and_gains():
    with pytest.raises(ValueError, match=r'^hand: controller_type must be one of'):
        ChannelController(ChannelGains(**HAND), 'pid')
    with pytest.raises(ValueError, match=r'^x: controller_type feso_smc_gyro needs beta1'):
        ChannelController(ChannelGains('x', 1, 1, 1, 1), 'feso_smc_gyro')
    with pytest.raises(ValueError, match=r'^x: controller_type feso_smc_gyro needs fuzzy scaling$'):
        ChannelController(ChannelGains('x', 1, 1, 1, 1, beta1=1, beta2=1, beta3=1, zeta=1),
                          'feso_smc_gyro')
    with pytest.raises(ValueError, match=r'^x: controller_type smc_bl needs d_lower and d_upper$'):
        ChannelController(ChannelGains('x', 1, 1, 1, 1, boundary_layer=1.0), 'smc_bl')
    with pytest.raises(ValueError, match=r'^ChannelController: gains must be ChannelGains'):
        ChannelController({'c': 1}, 'smc')


# ======================================================================= smc_bl gain files and φ rule
def test_boundary_layer_rule_hand_derived():
    """φ = (ε + (dU − dL)/2)/(0.2·f_s): Table 5 roll at 200 Hz: (0.52 + 35)/40 = 0.888."""
    assert boundary_layer_width(0.52, -50.0, 20.0, 200.0) == pytest.approx(0.888, rel=1e-15)
    assert boundary_layer_width(1.0, -1.0, 3.0, 100.0, fraction=0.5) == pytest.approx(0.06, rel=1e-15)
    assert boundary_layer_width(2.0, 0.0, 0.0, 10.0, fraction=1.0) == 0.2
    for args, msg in (((0.0, -1, 1, 100.0), 'epsilon must be finite and > 0'),
                      ((1.0, 2, 1, 100.0), 'd_lower 2 is above d_upper 1'),
                      ((1.0, -1, 1, 0.0), 'loop_rate_hz must be finite and > 0'),
                      ((1.0, -1, 1, 100.0, 1.5), 'fraction must be <= 1')):
        with pytest.raises(ValueError, match=r'^boundary_layer_width: ' + msg):
            boundary_layer_width(*args)


LOOP_RATE = {'attitude': 200.0, 'position': 100.0, 'velocity': 100.0}


@pytest.mark.parametrize('table', ['table5', 'table6', 'tuned5', 'tuned6'])
def test_smc_bl_files_are_the_smc_files_plus_the_rule(table):
    smc = read_gain_doc(gain_file(table, 'smc'))
    bl = read_gain_doc(gain_file(table, 'smc_bl'))
    assert gain_file(table, 'smc_bl').endswith(f'_{table}_smc_bl.yaml'.replace('table', 'table', 1))
    assert set(smc) == set(bl)
    for node in smc:
        a = flatten_params(smc[node]['ros__parameters'])
        b = flatten_params(bl[node]['ros__parameters'])
        assert a['controller_type'] == 'smc' and b['controller_type'] == 'smc_bl'
        assert set(a) == set(b)
        for key in a:
            if key.endswith('boundary_layer'):
                loop = key.split('.')[0]
                want = [boundary_layer_width(a[f'{loop}.epsilon'][i], a[f'{loop}.d_lower'][i],
                                             a[f'{loop}.d_upper'][i], LOOP_RATE[loop])
                        for i in range(3)]
                assert b[key] == pytest.approx(want, rel=1e-11), key
                assert a[key] == [0.0, 0.0, 0.0]
            elif key != 'controller_type':
                assert a[key] == b[key], key
    # and they load as smc_bl
    pos, att = load_loops(table, 'smc_bl')
    assert all(ch.gains.boundary_layer > 0 for ch in att.core.channels)


def test_gyro_and_eso_types_use_the_feso_file():
    f = gain_file('table6', 'feso_smc')
    assert gain_file('table6', 'feso_smc_gyro') == f == gain_file('table6', 'eso_smc')
    assert gain_file('tuned5', 'smc').endswith('gains_tuned5_smc.yaml')
    with pytest.raises(ValueError, match=r'^table: no gain file for'):
        gain_file('table9', 'smc')


# ======================================================================= cascade glue
def test_euler_rates_against_the_kinematic_matrix():
    rng = np.random.default_rng(2)
    for _ in range(50):
        phi, th = rng.uniform(-1.2, 1.2, 2)
        w = rng.normal(0, 1, 3)
        E = np.array([[1, math.sin(phi) * math.tan(th), math.cos(phi) * math.tan(th)],
                      [0, math.cos(phi), -math.sin(phi)],
                      [0, math.sin(phi) / math.cos(th), math.cos(phi) / math.cos(th)]])
        assert euler_rates((phi, th, 0.3), tuple(w)) == pytest.approx(tuple(E @ w), rel=1e-12,
                                                                       abs=1e-14)
    assert euler_rates((0.0, 0.0, 2.0), (0.1, -0.2, 0.3)) == (0.1, -0.2, 0.3)


def test_wrap_pi_values():
    assert wrap_pi(math.pi) == -math.pi and wrap_pi(-math.pi) == -math.pi
    assert wrap_pi(1.5 * math.pi) == pytest.approx(-0.5 * math.pi)
    assert wrap_pi(-1.5 * math.pi) == pytest.approx(0.5 * math.pi)
    assert wrap_pi(0.25) == 0.25 and wrap_pi(0.25 + 4 * math.pi) == pytest.approx(0.25)


def test_tilt_to_attitude_rotation():
    f = PositionVelocityController.tilt_to_attitude
    assert f(0.1, 0.0, 0.0) == pytest.approx((0.0, -0.1))       # north tilt, heading north: pitch down
    assert f(0.0, 0.1, 0.0) == pytest.approx((0.1, 0.0))        # east: roll right
    assert f(0.1, 0.0, math.pi / 2) == pytest.approx((-0.1, 0.0), abs=1e-15)   # heading east
    assert f(0.0, 0.1, math.pi / 2) == pytest.approx((0.0, -0.1), abs=1e-15)
    r, p = f(0.03, -0.04, 0.7)
    c, s = math.cos(0.7), math.sin(0.7)
    assert (r, p) == pytest.approx((-s * 0.03 + c * -0.04, -(c * 0.03 + s * -0.04)), rel=1e-14)


def _att_cfg(ctype, **kw):
    base = {k: v for k, v in HAND.items() if k != 'name'}
    chans = tuple(ChannelGains(name=f'attitude.{n}', **dict(base, **kw)) for n in ('roll', 'pitch', 'yaw'))
    return AttitudeConfig(LoopGains('attitude', ctype, chans), (0.1, 0.2, 0.3), (0.01, 0.02, 0.03))


@pytest.mark.parametrize('ctype', ['smc', 'smc_bl', 'feso_smc_gyro'])
def test_attitude_controller_channels_and_output_map(ctype):
    """Channel i sees (x_g, ẋ_g, ẍ_g) of the setpoint, y = Euler angle, ẏ = E(φ, θ)·ω; the
    command is lat = trim0 + K0·u_roll, lon = trim1 + K1·u_pitch, tail = trim2 + K2·u_yaw."""
    kw = {'boundary_layer': 3.0} if ctype == 'smc_bl' else {}
    if ctype == 'feso_smc_gyro':
        kw = dict(beta1=10.0, beta2=20.0, beta3=8.0, zeta=1.0,
                  fuzzy=FuzzyConfig(0.25, 5.0, (0.0, 0.0, 0.0)))
    ctl = AttitudeController(_att_cfg(ctype, **kw))
    st = VehicleState((0, 0, 0), (0, 0, 0), (0.2, -0.1, 0.4), (0.3, -0.2, 0.1))
    sp = AttitudeSetpoint(0.25, -0.05, 0.5, 0.1, 0.2, 0.3, 0.01, 0.02, 0.03, collective_rad=0.123)
    res = ctl.step(st, sp, 0.005)
    rates = euler_rates(st.euler_rad, st.body_rates)
    # yaw: the reference is brought next to the (unwrapped) measurement: 0.4 + wrap(0.5 − 0.4)
    goals = ((0.25, 0.1, 0.01), (-0.05, 0.2, 0.02), (0.4 + wrap_pi(0.5 - 0.4), 0.3, 0.03))
    us = []
    for i, t in enumerate(res.telemetry):
        ch = ChannelController(ctl.channels[i].gains, ctype)
        u, t2 = ch.step(*goals[i], st.euler_rad[i], rates[i], 0.005)
        assert (u, t2.s) == (t.u, t.s)
        assert t.x2_hat == rates[i] if ctype != 'eso_smc' else True
        us.append(u)
    c = res.command
    assert c.collective_rad == 0.123
    assert c.lat_cyclic_rad == 0.01 + 0.1 * us[0]
    assert c.lon_cyclic_rad == 0.02 + 0.2 * us[1]
    assert c.tail_collective_rad == 0.03 + 0.3 * us[2]


def test_attitude_yaw_is_unwrapped_and_the_reference_brought_next_to_it():
    ctl = AttitudeController(_att_cfg('smc'))
    sp = AttitudeSetpoint(yaw=-3.1)
    ctl.step(VehicleState((0,) * 3, (0,) * 3, (0.0, 0.0, 3.1), (0,) * 3), sp, 0.005)
    r = ctl.step(VehicleState((0,) * 3, (0,) * 3, (0.0, 0.0, -3.1), (0,) * 3), sp, 0.005)
    y = 3.1 + wrap_pi(-3.1 - 3.1)                 # measured yaw, continuous: 2π − 3.1
    assert ctl._yaw_cont == pytest.approx(y, rel=1e-14)
    assert r.telemetry[2].x1_hat == pytest.approx(y, rel=1e-14)
    assert r.telemetry[2].s == pytest.approx(2.0 * 0.0, abs=1e-12)   # reference = measurement


def _pos_cfg(ctype):
    def loop(name, **kw):
        base = {k: v for k, v in HAND.items() if k != 'name'}
        chans = tuple(ChannelGains(name=f'{name}.{n}', **dict(base, **kw)) for n in ('x', 'y', 'z'))
        return LoopGains(name, ctype, chans)
    return PositionConfig(loop('position'), loop('velocity', u_min=-0.3, u_max=0.3),
                          collective_trim_rad=0.1, collective_per_u=0.5)


def test_position_velocity_channels_hand_wired():
    """Axes (north, east, up = −z_NED); position channel: x_g = p_ref, ẋ_g = v_ref, ẍ_g = a_ref,
    y = p, ẏ = v; velocity channel: x_g = v_cmd, ẋ_g = a_ref, ẍ_g = 0, y = v, ẏ = Δv/dt (0 at the
    first call); roll/pitch from the tilt rotation; collective = trim + K·u_z."""
    ctl = PositionVelocityController(_pos_cfg('smc'))
    st = VehicleState((1.0, -2.0, -10.0), (0.5, 0.25, -0.5), (0.0, 0.0, 0.3), (0.0, 0.0, 0.0))
    ref = Reference((1.5, -1.0, -11.0), (0.25, 0.0, -0.25), (0.1, 0.2, -0.3), 0.3, 0.05)
    r = ctl.step(st, ref, 0.01)
    up = (1.0, 1.0, -1.0)
    pos_ch = [ChannelController(c.gains, 'smc') for c in ctl.position]
    vel_ch = [ChannelController(c.gains, 'smc') for c in ctl.velocity]
    v_cmd, uv = [], []
    for i in range(3):
        u, _ = pos_ch[i].step(up[i] * ref.position_ned[i], up[i] * ref.velocity_ned[i],
                              up[i] * ref.accel_ned[i], up[i] * st.position_ned[i],
                              up[i] * st.velocity_ned[i], 0.01)
        v_cmd.append(u)
        w, _ = vel_ch[i].step(u, up[i] * ref.accel_ned[i], 0.0, up[i] * st.velocity_ned[i], 0.0, 0.01)
        uv.append(w)
    assert r.velocity_command == tuple(v_cmd) and r.tilt_command_ned == (uv[0], uv[1])
    roll, pitch = PositionVelocityController.tilt_to_attitude(uv[0], uv[1], 0.3)
    sp = r.setpoint
    assert (sp.roll, sp.pitch, sp.yaw, sp.yaw_rate) == (roll, pitch, 0.3, 0.05)
    assert sp.collective_rad == 0.1 + 0.5 * uv[2]
    assert (sp.roll_rate, sp.pitch_rate) == (0.0, 0.0)
    # second call: ẏ of the velocity channel = backward difference of the measured velocity
    st2 = VehicleState((1.0, -2.0, -10.0), (0.6, 0.25, -0.4), (0.0, 0.0, 0.3), (0.0, 0.0, 0.0))
    r2 = ctl.step(st2, ref, 0.01)
    acc = ((0.6 - 0.5) / 0.01, 0.0, (0.4 - 0.5) / 0.01)
    for i in range(3):
        u, _ = pos_ch[i].step(up[i] * ref.position_ned[i], up[i] * ref.velocity_ned[i],
                              up[i] * ref.accel_ned[i], up[i] * st2.position_ned[i],
                              up[i] * st2.velocity_ned[i], 0.01)
        w, t = vel_ch[i].step(u, up[i] * ref.accel_ned[i], 0.0, up[i] * st2.velocity_ned[i],
                              acc[i], 0.01)
        assert r2.velocity_telemetry[i].s == pytest.approx(t.s, rel=1e-12)
        assert r2.velocity_telemetry[i].u == pytest.approx(t.u, rel=1e-12)


def test_feso_smc_gyro_outer_loops_are_the_feso_smc_loops_bit_for_bit():
    pa, _ = load_loops('table6', 'feso_smc')
    pb, _ = load_loops('table6', 'feso_smc_gyro')
    assert all(type(c.observer) is FESO for c in pb.core.position + pb.core.velocity)
    assert all(c.observer.enabled for c in pb.core.velocity)
    rng = np.random.default_rng(9)
    for k in range(0, 60, 2):
        st = {'position_ned_m': tuple(rng.normal(0, 1, 3)), 'velocity_ned_m_s': tuple(rng.normal(0, 1, 3)),
              'velocity_body_m_s': (0.0, 0.0, 0.0), 'euler_rad': tuple(rng.normal(0, 0.1, 3)),
              'body_rates_rad_s': tuple(rng.normal(0, 0.1, 3))}
        ref = {'position_ned': (1.0, 0.0, -10.0), 'velocity_ned': (0.0, 0.0, 0.0),
               'accel_ned': (0.0, 0.0, 0.0), 'yaw_rad': 0.0, 'yaw_rate_rad_s': 0.0,
               'yaw_acc_rad_s2': 0.0, 'attitude_mode': False, 'attitude_rad': (0.0, 0.0, 0.0),
               'attitude_rate_rad_s': (0.0, 0.0, 0.0), 'attitude_acc_rad_s2': (0.0, 0.0, 0.0)}
        assert pa.answer(k, st, ref) == pb.answer(k, st, ref)


def test_feso_smc_gyro_attitude_loop_uses_the_measured_rates():
    _, att = load_loops('table6', 'feso_smc_gyro')
    assert all(type(c.observer) is ReducedESO for c in att.core.channels)
    st = {'position_ned_m': (0.0,) * 3, 'velocity_ned_m_s': (0.0,) * 3,
          'velocity_body_m_s': (0.0,) * 3, 'euler_rad': (0.1, -0.2, 0.3),
          'body_rates_rad_s': (0.05, -0.04, 0.03)}
    _, tel, _ = att.answer(0, st, AttitudeSetpoint(roll=0.1))
    rates = euler_rates(st['euler_rad'], st['body_rates_rad_s'])
    assert tuple(t.x2_hat for t in tel) == rates
    assert tuple(t.x1_hat for t in tel) == (0.1, -0.2, 0.3)
    # the tuned β3 starts at the file's β3; L from the bandwidth rule
    cfg = load_gains(gain_file('table6', 'feso_smc'), 'attitude_controller')
    for ch, g in zip(att.core.channels, cfg.attitude.channels):
        assert ch.observer.beta3_nominal == g.beta3
        assert ch.observer.bandwidth_nominal == reduced_eso_bandwidth(g.beta3, g.zeta, g.lambda2)


def test_cascade_runs_the_outer_loops_every_nth_call_with_n_dt():
    att = load_gains(os.path.join(CFG, 'gains_table6_smc.yaml'), 'attitude_controller')
    pos = load_gains(os.path.join(CFG, 'gains_table6_smc.yaml'), 'position_controller')
    cas = Cascade(att, pos, outer_decimation=3)
    solo = PositionVelocityController(pos)
    st = VehicleState((0.0, 0.0, -10.0), (0.1, 0.0, 0.0), (0.0, 0.0, 0.0), (0.0, 0.0, 0.0))
    ref = Reference((1.0, 0.0, -10.0))
    r = [cas.step(st, ref, 0.005) for _ in range(4)]
    s1 = solo.step(st, ref, 0.015)
    assert r[0].position == s1 and r[1].position is r[0].position and r[2].position is r[0].position
    assert r[3].position == solo.step(st, ref, 0.015)
    with pytest.raises(ValueError, match=r'^Cascade: outer_decimation must be an int >= 1, got 0$'):
        Cascade(att, pos, outer_decimation=0)


# ======================================================================= fal and gain validation
def test_fal_pins():
    assert fal(0.25, 0.5, 1.0) == 0.25                       # linear zone, slope 1/1
    assert fal(0.01, 0.5, 0.04) == pytest.approx(0.05)       # 0.01 / 0.04**0.5
    assert fal(-0.16, 0.5, 0.04) == pytest.approx(-0.4)      # −|e|**0.5
    assert fal(0.04, 0.25, 0.04) == pytest.approx(0.04 ** 0.25)
    arr = fal(np.array([-0.16, 0.01, 0.0]), 0.5, 0.04)
    assert arr == pytest.approx([-0.4, 0.05, 0.0])
    assert isinstance(fal(np.float64(0.01), 0.5, 0.04), float)
    with pytest.raises(ValueError, match=r'^fal: alpha must be a finite number > 0, got 0$'):
        fal(0.1, 0, 0.1)


@pytest.mark.parametrize('kw,msg', [
    (dict(c=0.0), r'^g\.c: must be > 0, got 0\.0$'),
    (dict(k=math.nan), r'^g\.k: must be finite, got nan$'),
    (dict(epsilon='1'), r"^g\.epsilon: expected a number, got '1'$"),
    (dict(d_lower=1.0), r'^g: d_lower and d_upper must be given together$'),
    (dict(d_lower=2.0, d_upper=1.0), r'^g\.d_lower: 2\.0 is above d_upper 1\.0$'),
    (dict(beta1=1.0), r'^g: beta1, beta2, beta3 and zeta must be given together$'),
    (dict(u_min=1.0, u_max=1.0), r'^g\.u_min: 1\.0 must be below u_max 1\.0$'),
    (dict(u_rate_max=0.0), r'^g\.u_rate_max: must be > 0, got 0\.0$'),
    (dict(boundary_layer=-0.1), r'^g\.boundary_layer: must be >= 0, got -0\.1$'),
    (dict(lambda1=0.0), r'^g\.lambda1: must be > 0, got 0\.0$'),
])
def test_channel_gains_validation_messages(kw, msg):
    base = dict(name='g', c=1.0, epsilon=1.0, k=1.0, b0=1.0)
    base.update(kw)
    with pytest.raises(ValueError, match=msg):
        ChannelGains(**base)


@pytest.mark.parametrize('kw,msg', [
    (dict(e_scale=0.0), r'^f\.fuzzy\.e_scale: must be > 0, got 0\.0$'),
    (dict(delta_scale=(1.0, 1.0)), r'^f\.fuzzy\.delta_scale: expected 3 values'),
    (dict(delta_scale=(1.0, -1.0, 1.0)), r'^f\.fuzzy\.delta_beta2_scale: must be >= 0, got -1\.0$'),
    (dict(beta_lo_ratio=1.1), r'^f\.fuzzy\.beta_lo_ratio: must be <= 1, got 1\.1$'),
    (dict(beta_hi_ratio=0.9), r'^f\.fuzzy\.beta_hi_ratio: must be >= 1, got 0\.9$'),
    (dict(error='e'), r"^f\.fuzzy\.error: must be one of \('innovation', 'negative_innovation', "
                      r"'tracking'\), got 'e'$"),
])
def test_fuzzy_config_validation_messages(kw, msg):
    base = dict(e_scale=1.0, de_scale=1.0, delta_scale=(1.0, 1.0, 1.0), name='f')
    base.update(kw)
    with pytest.raises(ValueError, match=msg):
        FuzzyConfig(**base)


def test_loop_gains_and_config_messages():
    ch = ChannelGains(name='a.x', **{k: v for k, v in HAND.items() if k != 'name'})
    with pytest.raises(ValueError, match=r"^a\.controller_type: must be one of \('smc', 'eso_smc', "
                                         r"'feso_smc', 'smc_bl', 'feso_smc_gyro', 'feso_smc_ro'\), got 'pid'$"):
        LoopGains('a', 'pid', (ch, ch, ch))
    with pytest.raises(ValueError, match=r'^a: expected 3 channels, got 2$'):
        LoopGains('a', 'smc', (ch, ch))
    with pytest.raises(ValueError, match=r'^attitude\.trim_rad: expected 3 values'):
        AttitudeConfig(LoopGains('a', 'smc', (ch, ch, ch)), (1.0, 1.0, 1.0), (0.0, 0.0))
    with pytest.raises(ValueError, match=r'^attitude\.output_to_blade_pitch\[1\]: must be > 0'):
        AttitudeConfig(LoopGains('a', 'smc', (ch, ch, ch)), (1.0, 0.0, 1.0))
