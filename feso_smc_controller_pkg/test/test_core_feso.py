"""Tests of the FESO-SMC core (pure Python)."""

import math
import os
import subprocess
import sys

import numpy as np
import pytest

from feso_smc_controller_pkg.core import (
    ESO, FESO, RULE_TABLES, AttitudeController, Cascade, ChannelController,
    ChannelGains, FuzzyConfig, FuzzyGainTuner, OutputLimiter, Reference, VehicleState, fal,
    load_gains)

PKG = os.path.join(os.path.dirname(__file__), '..')
CFG = os.path.join(PKG, 'config')
G = (-1.0, -0.5, 0.0, 0.5, 1.0)
NAMES = ('NB', 'NS', 'ZO', 'PS', 'PB')


# ---------------------------------------------------------------- fal (eq. 14)
def test_fal_matches_han_and_is_continuous_at_delta():
    for alpha, delta in ((0.5, 0.005), (0.25, 0.01), (1.0, 0.1)):
        for e in (-1.0, -delta, -0.3 * delta, 0.0, 0.7 * delta, delta, 2.0):
            ref = e / delta ** (1 - alpha) if abs(e) <= delta else abs(e) ** alpha * np.sign(e)
            assert fal(e, alpha, delta) == pytest.approx(ref, rel=1e-14, abs=1e-300)
        for sgn in (-1.0, 1.0):
            inside = fal(sgn * delta * (1 - 1e-12), alpha, delta)
            outside = fal(sgn * delta * (1 + 1e-12), alpha, delta)
            assert abs(inside - outside) < 1e-9
    arr = np.linspace(-0.05, 0.05, 101)
    np.testing.assert_allclose(fal(arr, 0.5, 0.01), [fal(float(x), 0.5, 0.01) for x in arr],
                               rtol=1e-14)
    with pytest.raises(ValueError, match='delta'):
        fal(0.1, 0.5, 0.0)


# ---------------------------------------------------------------- tuner
def _brute_force(e, de):
    """Independent 25-rule implementation of eq. 17."""
    def mu(x):
        x = min(1.0, max(-1.0, x))
        return [max(0.0, 1.0 - abs(x - p) / 0.5) for p in G]
    me, md = mu(e), mu(de)
    out = []
    for tab in RULE_TABLES:
        S = [0.0] * 5
        for i in range(5):
            for j in range(5):
                lv = NAMES.index(tab[i][j])
                S[lv] = max(S[lv], min(me[i], md[j]))
        out.append(sum(g * s for g, s in zip(G, S)) / sum(S))
    return out


def test_table3_typo_read_as_zo_and_tables_shape():
    assert RULE_TABLES[2][2][1] == 'ZO'
    assert all(len(t) == 5 and all(len(r) == 5 for r in t) for t in RULE_TABLES)


def test_tuner_weighted_average_equals_independent_implementation():
    tuner = FuzzyGainTuner()
    rng = np.random.default_rng(1)
    pts = [(a, b) for a in np.linspace(-1.2, 1.2, 49) for b in np.linspace(-1.2, 1.2, 49)]
    pts += [tuple(p) for p in rng.uniform(-1.5, 1.5, (500, 2))]
    for e, de in pts:
        got = tuner.evaluate(float(e), float(de))
        np.testing.assert_allclose(got, _brute_force(e, de), atol=1e-12, rtol=0)
        assert all(-1.0 <= v <= 1.0 for v in got)
    # at the grid points the rule's own level comes out: Table 1 (PB, PB) = PB
    assert tuner.evaluate(1.0, 1.0) == (1.0, 1.0, 1.0)
    assert tuner.evaluate(-1.0, -1.0) == (-1.0, -1.0, -1.0)
    with pytest.raises(ValueError, match='method'):
        FuzzyGainTuner(method='bisector')


def _skfuzzy_system(skfuzzy, ctrl, out_universe, out_mfs):
    u_in = np.linspace(-1.0, 1.0, 9)
    e = ctrl.Antecedent(u_in, 'e')
    de = ctrl.Antecedent(u_in, 'de')
    outs = [ctrl.Consequent(out_universe, f'd{j}', defuzzify_method='centroid') for j in (1, 2, 3)]
    for var in (e, de):
        for n, p in zip(NAMES, G):
            var[n] = skfuzzy.trimf(u_in, [p - 0.5, p, p + 0.5])
    for o in outs:
        for n, mf in zip(NAMES, out_mfs):
            o[n] = mf
    rules = [ctrl.Rule(e[NAMES[i]] & de[NAMES[j]], outs[t][RULE_TABLES[t][i][j]])
             for t in range(3) for i in range(5) for j in range(5)]
    return ctrl.ControlSystemSimulation(ctrl.ControlSystem(rules)), outs


def test_tuner_memberships_against_skfuzzy():
    import skfuzzy  # pinned in scripts/requirements-jazzy.txt: a missing one is a failed set-up, not a skip
    xs = np.linspace(-1.0, 1.0, 401)
    for k, p in enumerate(G):
        ref = skfuzzy.trimf(xs, [p - 0.5, p, p + 0.5])
        got = [FuzzyGainTuner.memberships(x)[k] for x in xs]
        np.testing.assert_allclose(got, ref, atol=1e-12)


def test_tuner_centroid_against_skfuzzy_mamdani():
    import skfuzzy  # pinned in scripts/requirements-jazzy.txt: a missing one is a failed set-up, not a skip
    from skfuzzy import control as ctrl
    uni = np.linspace(-1.0, 1.0, 4001)
    mfs = [skfuzzy.trimf(uni, [g - 0.5, g, g + 0.5]) for g in G]
    sim, outs = _skfuzzy_system(skfuzzy, ctrl, uni, mfs)
    tuner = FuzzyGainTuner(method='centroid')
    rng = np.random.default_rng(3)
    for e, de in rng.uniform(-1, 1, (40, 2)):
        sim.input['e'] = e
        sim.input['de'] = de
        sim.compute()
        ref = [sim.output[o.label] for o in outs]
        # skfuzzy samples the aggregate on a 0.0005 grid: discretisation error ~1e-6
        np.testing.assert_allclose(tuner.evaluate(float(e), float(de)), ref, atol=2e-6)


# ---------------------------------------------------------------- observer
def test_eso_tracks_known_disturbance():
    """ẍ = d(t) + b0·u, d = 2 + sin(2t); bandwidth-100 gains; x̂3 within 0.08 of d after 2 s
    (the expected lag error is about 3·max|ḋ|/w = 0.06)."""
    b0, dt = 2.0, 0.005
    w = 100.0  # observer bandwidth: beta = (3w, 3w^2, w^3), fal linear (lambda = 1)
    eso = ESO(b0, 3 * w, 3 * w ** 2, w ** 3, zeta=0.01, lambda1=1.0, lambda2=1.0)
    x = v = 0.0
    errs = []
    for i in range(1200):
        t = i * dt
        u = 0.5 * math.sin(3 * t)
        eso.update(x, u, dt)
        d = 2.0 + math.sin(2 * t)
        if t >= 2.0:
            errs.append(abs(eso.x_hat[2] - d))
        a = d + b0 * u
        x += v * dt + 0.5 * a * dt * dt
        v += a * dt
    assert max(errs) < 0.08


def test_eso_paper_gains_converge_slowly_but_do():
    """Table 5 roll gains: x̂3 error for a constant d = 10 below 10 % after 8 s."""
    eso = ESO(1.65, 79, 470, 52, 0.005)
    x = v = 0.0
    dt = 0.005
    for i in range(int(8 / dt)):
        eso.update(x, 0.0, dt)
        x += v * dt + 0.5 * 10 * dt * dt
        v += 10 * dt
    assert abs(eso.x_hat[2] - 10.0) < 1.0


@pytest.mark.parametrize('fname,node,loop,rate_hz', [
    ('gains_table5_feso_smc.yaml', 'attitude_controller', 'attitude', 200.0),
    ('gains_table6_feso_smc.yaml', 'attitude_controller', 'attitude', 200.0),
    ('gains_table6_feso_smc.yaml', 'position_controller', 'velocity', 100.0),
    ('gains_table6_feso_smc.yaml', 'position_controller', 'position', 100.0),
    ('gains_table6_feso_smc.yaml', 'position_controller', 'velocity', 50.0),
    ('gains_table6_feso_smc.yaml', 'position_controller', 'position', 50.0),
])
def test_discrete_observer_spectral_radius_below_one(fname, node, loop, rate_hz):
    cfg = load_gains(os.path.join(CFG, fname), node)
    dt = 1.0 / rate_hz
    for g in getattr(cfg, loop).channels:
        ch = ChannelController(g, 'feso_smc')
        obs = ch.observer
        for corner in obs.corners():
            assert obs.spectral_radius(dt, corner) < 1.0, (g.name, corner)
    # and plain Euler with one step is NOT stable for the Table 5 roll channel at 50 Hz
    if fname.startswith('gains_table5') and loop == 'attitude':
        from feso_smc_controller_pkg.core import euler_spectral_radius
        assert euler_spectral_radius(obs.linear_matrix((79, 470, 52)), 0.02, 1) > 1.0


def test_feso_gains_stay_in_bounds():
    f = FESO(1.0, 60.0, 300.0, 100.0, 0.01, e_scale=0.01, de_scale=1.0, delta_scale=(5, 5, 5),
             beta_lo_ratio=0.5, beta_hi_ratio=2.0)
    rng = np.random.default_rng(4)
    for _ in range(2000):
        f.update(float(rng.normal(0, 1)), 0.0, 0.005)
        for b, nom in zip(f.beta, (60, 300, 100)):
            assert 0.5 * nom - 1e-12 <= b <= 2.0 * nom + 1e-12


# ---------------------------------------------------------------- SMC law
def _smc_gains(**kw):
    base = dict(name='t', c=92, epsilon=0.52, k=187, b0=1.54, d_lower=-50, d_upper=20)
    base.update(kw)
    return ChannelGains(**base)


def test_lyapunov_decreases_during_reaching():
    ch = ChannelController(_smc_gains(), 'smc')
    x, v, dt, b0 = 0.0, 0.0, 0.001, 1.54
    V = []
    for i in range(60):
        u, tel = ch.step(0.3, 0.0, 0.0, x, v, dt)
        V.append(0.5 * tel.s ** 2)
        a = 5.0 + b0 * u  # disturbance inside [dL, dU]
        x += v * dt + 0.5 * a * dt * dt
        v += a * dt
    reach = [v for v in V if v > 1e-4 * V[0]]  # reaching phase, before the chattering band
    assert len(reach) >= 20
    assert all(b < a for a, b in zip(reach[:-1], reach[1:]))
    assert V[-1] < 1e-3 * V[0]


def test_saturation_and_rate_limit():
    ch = ChannelController(_smc_gains(u_min=-1.0, u_max=2.0, u_rate_max=100.0), 'smc')
    u1, _ = ch.step(10.0, 0.0, 0.0, 0.0, 0.0, 0.005)
    assert u1 == pytest.approx(0.5)   # rate limit from 0 at 100/s
    for _ in range(20):
        u, _ = ch.step(10.0, 0.0, 0.0, 0.0, 0.0, 0.005)
    assert u == 2.0
    lim = OutputLimiter(-1.0, 1.0, 10.0)
    assert lim.apply(5.0, 0.01) == pytest.approx(1.0)
    assert lim.apply(-5.0, 0.01) == pytest.approx(0.9)


def test_nan_input_returns_last_output_and_keeps_observer():
    g = ChannelGains('t', 108, 0.65, 268, 1.65, beta1=79, beta2=470, beta3=52, zeta=0.005,
                     fuzzy=FuzzyConfig(0.005, 0.5, (0.79, 4.7, 0.52)))
    ch = ChannelController(g, 'feso_smc')
    u0, _ = ch.step(0.1, 0.0, 0.0, 0.0, None, 0.005)
    xh = list(ch.observer.x_hat)
    u1, tel = ch.step(0.1, 0.0, 0.0, float('nan'), None, 0.005)
    assert u1 == u0 and 'y' in tel.fault and ch.fault_count == 1
    assert ch.observer.x_hat == xh
    u2, tel2 = ch.step(0.1, 0.0, 0.0, 0.0, None, 0.005)
    assert tel2.fault == '' and math.isfinite(u2)


def test_cascade_nan_state_reports_fault_no_nan_out():
    att = load_gains(os.path.join(CFG, 'gains_table6_feso_smc.yaml'), 'attitude_controller')
    pos = load_gains(os.path.join(CFG, 'gains_table6_feso_smc.yaml'), 'position_controller')
    cas = Cascade(att, pos, outer_decimation=2)
    st = VehicleState((0, 0, -10), (0, 0, 0), (0, 0, 0), (0, 0, 0))
    ref = Reference((1.0, 0.5, -10.5), yaw_rad=0.1)
    r1 = cas.step(st, ref, 0.005)
    bad = VehicleState((0, 0, -10), (0, float('inf'), 0), (0, float('nan'), 0), (0, 0, 0))
    r2 = cas.step(bad, ref, 0.005)
    r3 = cas.step(bad, ref, 0.005)
    for r in (r1, r2, r3):
        assert all(math.isfinite(v) for v in (r.command.collective_rad, r.command.lon_cyclic_rad,
                                              r.command.lat_cyclic_rad, r.command.tail_collective_rad))
    assert r2.attitude.fault and r2.command == r1.command
    assert r3.position.fault and cas.outer.fault_count >= 1


def test_invalid_gains_refused():
    with pytest.raises(ValueError, match=r't\.c.*-1'):
        _smc_gains(c=-1)
    with pytest.raises(ValueError, match='b0'):
        _smc_gains(b0=0.0)
    with pytest.raises(ValueError, match='d_lower'):
        _smc_gains(d_lower=30, d_upper=20)
    with pytest.raises(ValueError, match='beta'):
        ChannelGains('t', 1, 1, 1, 1, beta1=-1, beta2=1, beta3=1, zeta=0.01)


def test_wrong_list_length_in_yaml_refused(tmp_path):
    p = tmp_path / 'bad.yaml'
    p.write_text('attitude_controller:\n  ros__parameters:\n    controller_type: smc\n'
                 '    attitude: {c: [1.0, 2.0], epsilon: [1.,1.,1.], k: [1.,1.,1.], b0: [1.,1.,1.],\n'
                 '      d_lower: [-1.,-1.,-1.], d_upper: [1.,1.,1.],\n'
                 '      output_to_blade_pitch: [1.,1.,1.], trim_rad: [0.,0.,0.]}\n')
    with pytest.raises(ValueError, match=r'attitude\.c'):
        load_gains(str(p), 'attitude_controller')


PAPER = {  # independent transcription of Tables 5 and 6
    ('gains_table5_smc.yaml', 'attitude'): dict(c=[92, 114, 105], epsilon=[0.52, 2.15, 0.55],
        k=[187, 126, 209], b0=[1.54, 0.39, 0.65], d_lower=[-50, -20, -20], d_upper=[20, 20, 50]),
    ('gains_table5_feso_smc.yaml', 'attitude'): dict(c=[108, 129, 95], epsilon=[0.65, 2.74, 0.45],
        k=[268, 96, 175], b0=[1.65, 0.52, 0.69], beta1=[79, 49, 127], beta2=[470, 71, 190],
        beta3=[52, 41, 55], zeta=[0.005, 0.01, 0.01]),
    ('gains_table6_smc.yaml', 'attitude'): dict(c=[67, 81, 77], epsilon=[0.45, 1.56, 0.58],
        k=[156, 150, 170], b0=[1.55, 0.41, 0.58], d_lower=[-50, -20, -20], d_upper=[20, 20, 50]),
    ('gains_table6_feso_smc.yaml', 'attitude'): dict(c=[52, 78, 65], epsilon=[0.35, 1.24, 0.71],
        k=[124, 128, 165], b0=[1.15, 0.32, 0.65], beta1=[74, 65, 145], beta2=[505, 61, 208],
        beta3=[64, 32, 51], zeta=[0.005, 0.01, 0.01]),
    ('gains_table6_smc.yaml', 'velocity'): dict(c=[52, 57, 72], epsilon=[1.42, 0.79, 0.55],
        k=[121, 136, 52], b0=[7.22, 9.45, 1.24], d_lower=[-10, -20, -70], d_upper=[80, 50, 50]),
    ('gains_table6_feso_smc.yaml', 'velocity'): dict(c=[45, 46, 95], epsilon=[1.15, 1.12, 0.52],
        k=[101, 105, 56], b0=[7.21, 9.35, 1.27], beta1=[412, 105, 27], beta2=[124, 112, 53],
        beta3=[42, 45, 72], zeta=[0.01, 0.01, 0.01]),
    ('gains_table6_smc.yaml', 'position'): dict(c=[99, 121, 110], epsilon=[0.77, 4.35, 1.28],
        k=[57, 60, 98], b0=[1.25, 0.84, 0.87], d_lower=[-60, -50, -40], d_upper=[180, 20, 100]),
    ('gains_table6_feso_smc.yaml', 'position'): dict(c=[87, 85, 91], epsilon=[1.25, 5.01, 2.32],
        k=[41, 65, 86], b0=[2.41, 0.79, 0.92], beta1=[30, 45, 96], beta2=[212, 79, 180],
        beta3=[101, 97, 82], zeta=[0.01, 0.01, 0.01]),
}


@pytest.mark.parametrize('key', list(PAPER))
def test_yaml_files_hold_exactly_the_paper_values(key):
    fname, loop = key
    node = 'attitude_controller' if loop == 'attitude' else 'position_controller'
    cfg = load_gains(os.path.join(CFG, fname), node)
    chans = getattr(cfg, loop).channels
    for field, vals in PAPER[key].items():
        assert [getattr(c, field) for c in chans] == [float(v) for v in vals], field
    for c in chans:
        assert (c.lambda1, c.lambda2) == ((0.5, 0.25) if c.has_observer else (0.5, 0.25))


def test_eso_smc_override_turns_tuner_off():
    f = os.path.join(CFG, 'gains_table5_feso_smc.yaml')
    cfg = load_gains(f, 'attitude_controller', controller_type='eso_smc')
    ctl = AttitudeController(cfg)
    assert ctl.controller_type == 'eso_smc'
    assert type(ctl.channels[0].observer) is ESO


# ---------------------------------------------------------------- toy plant comparison
def _toy(ctype, amp=10.0, dt=0.005, t_end=10.0):
    """Double integrator ẍ = d + b0·u (b = b0, exact ZOH), 5° step, rect. pulse at 5-6 s."""
    if ctype == 'smc':
        g = _smc_gains()
    else:
        cfg = load_gains(os.path.join(CFG, 'gains_table5_feso_smc.yaml'), 'attitude_controller',
                         controller_type=ctype)
        g = cfg.attitude.channels[0]
    ch = ChannelController(g, ctype)
    x = v = 0.0
    xg = math.radians(5.0)
    dev = 0.0
    for i in range(int(round(t_end / dt))):
        t = i * dt
        u, _ = ch.step(xg, 0.0, 0.0, x, v, dt)
        a = (amp if 5.0 <= t < 6.0 else 0.0) + g.b0 * u
        x += v * dt + 0.5 * a * dt * dt
        v += a * dt
        if t >= 4.5:
            dev = max(dev, abs(x - xg))
    return math.degrees(dev)


def test_toy_plant_paper_gains_measured_ratio():
    """Table 5 roll gains on the ideal toy plant. Measured, not the paper's claim:
    the SMC's bound-based switching term keeps it at ~0.08 deg, the (F)ESO-SMC at
    ~0.21 deg (the paper's ESO gains give a slow x̂3, see docs/control.md). The
    fuzzy tuner improves on the plain ESO slightly."""
    smc, eso, feso = _toy('smc'), _toy('eso_smc'), _toy('feso_smc')
    print(f'\nmax deviation after the pulse [deg]: SMC {smc:.4f}, ESO-SMC {eso:.4f}, '
          f'FESO-SMC {feso:.4f}; FESO/SMC = {feso / smc:.2f}, FESO/ESO = {feso / eso:.3f}')
    assert smc < 0.1          # the paper's SMC figure (<= 0.1 deg) is met
    assert feso < eso         # the fuzzy part helps the plain ESO
    assert feso > smc         # the paper's FESO < SMC is NOT reproduced with its gains here


# ---------------------------------------------------------------- import hygiene
def test_core_imports_no_rclpy_no_scipy_no_yaml():
    # the core imports numba (its compiled law, core/kernel.py), and numba itself pulls in
    # scipy and yaml; the core's own imports are checked with numba blocked (its pure-Python
    # fallback, which must give the same results), and rclpy never comes in either way
    code = ("import sys, feso_smc_controller_pkg.core as c; "
            "assert 'rclpy' not in sys.modules; assert c.kernel.HAVE_NUMBA")
    env = dict(os.environ, PYTHONPATH=os.path.abspath(PKG))
    subprocess.run([sys.executable, '-c', code], check=True, env=env)
    code = ("import sys; sys.modules['numba'] = None; import feso_smc_controller_pkg.core as c; "
            "assert not c.kernel.HAVE_NUMBA; "
            "assert 'rclpy' not in sys.modules; assert 'scipy' not in sys.modules; "
            "assert 'yaml' not in sys.modules; from feso_smc_controller_pkg.core import fal, FuzzyGainTuner; "
            "print(repr(FuzzyGainTuner().evaluate(0.3, -0.2)))")
    out = subprocess.run([sys.executable, '-c', code], check=True, env=env, capture_output=True,
                         text=True).stdout.strip()
    assert out == repr(FuzzyGainTuner().evaluate(0.3, -0.2))      # fallback == compiled
