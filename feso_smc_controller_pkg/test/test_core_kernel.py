"""The compiled control law (core/kernel.py) equals its own Python source bit for bit.

Every compiled function keeps its Python source as ``.py_func`` (the same code mutation testing
runs with ``NUMBA_DISABLE_JIT=1``). Random channels of every law, random inputs, sequences of
steps: the state rows after each step and the returned values are compared with ``tobytes()``
(so -0.0 against 0.0 or two NaNs of different payload would fail). The pinned tests
(test_core_pinned_*.py) fix what the law computes; this file fixes that the machine code the
nodes and the runner run is that law.
"""

import math

import numpy as np
import pytest

from feso_smc_controller_pkg.core import kernel as K
from feso_smc_controller_pkg.core.cascade import AttitudeController, PositionVelocityController
from feso_smc_controller_pkg.core.fuzzy import FuzzyGainTuner
from feso_smc_controller_pkg.core.gains import (AttitudeConfig, ChannelGains, FuzzyConfig,
                                                LoopGains, PositionConfig)
from feso_smc_controller_pkg.core.smc import ChannelController

pytestmark = pytest.mark.skipif(not K.HAVE_NUMBA, reason='numba not installed')


def _compiled(f):
    return hasattr(f, 'py_func') and f.py_func is not f


needs_jit = pytest.mark.skipif(not _compiled(K.channel_step),
                               reason='JIT disabled (NUMBA_DISABLE_JIT=1): nothing to compare')


def _gains(rng, name, ctype, b0=None):
    fuzzy = FuzzyConfig(e_scale=float(rng.uniform(0.01, 0.5)), de_scale=float(rng.uniform(0.1, 5)),
                        delta_scale=tuple(float(x) for x in rng.uniform(0.0, 3.0, 3)),
                        beta_lo_ratio=0.7, beta_hi_ratio=1.5,
                        error=str(rng.choice(['innovation', 'negative_innovation', 'tracking'])))
    return ChannelGains(
        name=name, c=float(rng.uniform(0.5, 5)), epsilon=float(rng.uniform(0.01, 2)),
        k=float(rng.uniform(0.5, 10)), b0=float(b0 if b0 is not None else rng.uniform(1, 50)),
        d_lower=-float(rng.uniform(0, 3)), d_upper=float(rng.uniform(0, 3)),
        beta1=60.0, beta2=300.0, beta3=float(rng.uniform(50, 150)), zeta=float(rng.uniform(0.01, 0.1)),
        u_min=-float(rng.uniform(0.05, 1)), u_max=float(rng.uniform(0.05, 1)),
        u_rate_max=float(rng.choice([math.inf, rng.uniform(1, 50)])),
        boundary_layer=float(rng.uniform(0.01, 0.5)) if ctype == 'smc_bl' else
        float(rng.choice([0.0, 0.05])), fuzzy=fuzzy)


def _same(a, b, what):
    assert np.asarray(a, dtype=float).tobytes() == np.asarray(b, dtype=float).tobytes(), what


def _both_ways(kernel, rows, copies, *args):
    """One step compiled on ``rows`` and as Python (``.py_func``) on ``copies``: the same return
    value and the same bytes in every row afterwards."""
    assert kernel(*rows, *args) == kernel.py_func(*copies, *args), args
    for a, b in zip(rows, copies):
        _same(a, b, args)


@needs_jit
@pytest.mark.parametrize('ctype', ['smc', 'eso_smc', 'feso_smc', 'smc_bl', 'feso_smc_gyro',
                                   'feso_smc_ro'])
def test_channel_step_compiled_equals_python(ctype):
    rng = np.random.default_rng(hash(ctype) % 2**32)
    for trial in range(6):
        ch = ChannelController(_gains(rng, f'ch{trial}', ctype), ctype)
        rows = (ch._p, ch._s, ch._cells)
        copies = (ch._p, ch._s.copy(), ch._cells)      # only S is written
        for k in range(120):
            args = [float(v) for v in rng.normal(0.0, 0.3, 6)]
            dt = float(rng.choice([0.005, 0.01, 0.0123]))
            if k % 37 == 36:                 # a bad input now and then (NaN, inf, dt <= 0)
                args[int(rng.integers(0, 6))] = float(rng.choice([math.nan, math.inf]))
            if k % 53 == 52:
                dt = float(rng.choice([0.0, -0.005]))
            _both_ways(K.channel_step, rows, copies, *args[:5], dt)


@needs_jit
@pytest.mark.parametrize('method', ['weighted_average', 'centroid'])
def test_fuzzy_tuner_compiled_equals_python(method):
    t = FuzzyGainTuner(method=method)
    rng = np.random.default_rng(7)
    pts = list(rng.uniform(-1.2, 1.2, (400, 2))) + [(x, y) for x in (-1.0, -0.5, 0.0, 0.5, 1.0)
                                                    for y in (-1.0, -0.25, 0.0, 0.75, 1.0)]
    for e, de in pts:
        e, de = K.clip_unit(float(e)), K.clip_unit(float(de))
        a = K.fuzzy_evaluate(t.cells, t.method_code, e, de)
        b = K.fuzzy_evaluate.py_func(t.cells, t.method_code, e, de)
        _same(a, b, (e, de))


def _att_config(rng, ctype):
    chans = tuple(_gains(rng, f'attitude.{n}', ctype) for n in ('roll', 'pitch', 'yaw'))
    return AttitudeConfig(LoopGains('attitude', ctype, chans),
                          tuple(float(x) for x in rng.uniform(0.5, 2, 3)),
                          tuple(float(x) for x in rng.uniform(-0.05, 0.05, 3)))


@needs_jit
@pytest.mark.parametrize('ctype', ['smc', 'eso_smc', 'feso_smc', 'smc_bl', 'feso_smc_gyro',
                                   'feso_smc_ro'])
def test_attitude_step_compiled_equals_python(ctype):
    rng = np.random.default_rng(11 + len(ctype))
    ctl = AttitudeController(_att_config(rng, ctype))
    rows = (ctl._P, ctl._S, ctl._C, ctl._A, ctl._AS)
    copies = tuple(a.copy() for a in rows)
    for k in range(200):
        x = [float(v) for v in rng.normal(0.0, 0.4, 16)]
        x[2] = float(rng.uniform(-4, 4))        # yaw crosses ±π: the unwrap is exercised
        if k % 41 == 40:
            x[int(rng.integers(0, 16))] = math.nan
        _both_ways(K.attitude_step, rows, copies, *x, 0.005)


@needs_jit
@pytest.mark.parametrize('modes', [('velocity', 'tilt'), ('velocity_rate', 'tilt'),
                                   ('velocity', 'tilt_rate'), ('velocity_rate', 'tilt_rate')])
@pytest.mark.parametrize('ctype', ['smc', 'feso_smc', 'feso_smc_ro'])
def test_position_step_compiled_equals_python(modes, ctype):
    rng = np.random.default_rng(3)
    # feso_smc_ro: the reduced-order outer loops, the filtered measured acceleration (issue 22
    # F), no feed-forward; smc (its law reads ẏ too): the differenced acceleration
    extra = (dict(acceleration_filter_s=0.03, feed_forward=False, acceleration_source='measured')
             if ctype == 'feso_smc_ro' else {})
    pos = LoopGains('position', ctype, tuple(_gains(rng, f'position.{n}', ctype) for n in 'xyz'))
    vel = LoopGains('velocity', ctype, tuple(_gains(rng, f'velocity.{n}', ctype, b0=9.80665)
                                             for n in 'xyz'))
    cfg = PositionConfig(pos, vel, collective_trim_rad=0.1, collective_per_u=0.3,
                         position_output=modes[0], velocity_output=modes[1],
                         position_command_limit=(0.5, 0.5, 0.2),
                         velocity_command_limit=(0.05, 0.05, 0.02), **extra)
    ctl = PositionVelocityController(cfg)
    rows = (ctl._P, ctl._S, ctl._C, ctl._Q, ctl._QS)
    copies = tuple(a.copy() for a in rows)
    for k in range(150):
        # position, velocity, the measured acceleration (3 each), attitude, reference ...
        x = [float(v) for v in rng.normal(0.0, 1.0, 23)]
        if k % 29 == 28:
            x[int(rng.integers(0, 23))] = math.inf
        _both_ways(K.position_step, rows, copies, *x, 0.01)


def test_small_helpers_keep_pythons_tie_and_nan_rules():
    # runs compiled and with the JIT disabled (mutation testing): the helpers themselves
    # min/max: the first argument wins a tie (signed zeros), NaN comparisons are False
    for f, pf in ((K.pmin, min), (K.pmax, max)):
        for a, b in ((0.0, -0.0), (-0.0, 0.0), (1.0, 2.0), (2.0, 1.0), (math.nan, 1.0),
                     (1.0, math.nan)):
            _same(f(a, b), pf(a, b), (f, a, b))
            _same(getattr(f, 'py_func', f)(a, b), pf(a, b), (f, a, b))
    assert K.clip_unit(math.nan) == 1.0 and K.clip_unit(-7.0) == -1.0
    assert K.clip_unit(7.0) == 1.0 and K.clip_unit(-0.25) == -0.25
    for a in (-7.0, -math.pi, -1e-300, 0.0, -0.0, 3.0, 4.0, math.pi, 1e6, 2.5, -2.5):
        _same(K.wrap_pi(a), (a + math.pi) % (2.0 * math.pi) - math.pi, a)


@pytest.mark.parametrize('kind', ['feso', 'reduced'])
def test_observers_use_their_tuners_method(kind):
    """A centroid tuner changes the β steps (the method reaches the compiled tuner)."""
    from feso_smc_controller_pkg.core.observer import FESO, ReducedESO
    out = {}
    for method in ('weighted_average', 'centroid'):
        t = FuzzyGainTuner(method=method)
        if kind == 'feso':
            o = FESO(1.0, 4.0, 4.0, 2.0, 1.0, e_scale=1.0, de_scale=1.0,
                     delta_scale=(1.0, 1.0, 1.0), beta_lo_ratio=0.5, beta_hi_ratio=1.5,
                     tuner=t, error='tracking')
        else:
            o = ReducedESO(1.0, 8.0, 1.0, e_scale=1.0, de_scale=1.0, delta_scale3=1.0,
                           beta_lo_ratio=0.5, beta_hi_ratio=1.5, tuner=t, error='tracking')
        betas = []
        for y, xg in ((0.0, 0.0), (0.3, 0.0), (0.1, 0.0)):
            o.update(y, 0.0, 0.0, 0.25, x_g=xg) if kind == 'reduced' else o.update(y, 0.0, 0.25, x_g=xg)
            betas.append(tuple(o.beta))
        out[method] = betas
        # the first tuned step by hand: e = x_g − y = −0.3, ė = −1.2 → clipped (−0.3, −1)
        d = t.evaluate(-0.3, -1.0)
        if kind == 'feso':
            assert betas[1] == tuple(min(max(b + dj, lo), hi) for b, dj, (lo, hi)
                                     in zip(betas[0], d, o.beta_box)), method
        else:
            assert betas[1][2] == min(max(betas[0][2] + d[2], o.beta_box[0]), o.beta_box[1])
    assert out['weighted_average'] != out['centroid']


_RUN = '''
import math, numpy as np
from feso_smc_controller_pkg.loops import load_loops
out = []
for ctype in ('smc', 'eso_smc', 'feso_smc', 'smc_bl', 'feso_smc_gyro'):
    pos, att = load_loops('tuned6', ctype, 200.0, 200.0, 100.0)
    rng = np.random.default_rng(5)
    for k in range(400):
        x = [float(v) for v in rng.normal(0.0, 0.2, 12)]
        st = {'position_ned_m': tuple(x[0:3]), 'velocity_ned_m_s': tuple(x[3:6]),
              'velocity_body_m_s': tuple(x[3:6]), 'euler_rad': tuple(x[6:9]),
              'body_rates_rad_s': tuple(x[9:12])}
        ref = {'position_ned': (0.0, 0.0, -1.0), 'velocity_ned': (0.1, 0.0, 0.0),
               'accel_ned': (0.0, 0.0, 0.0), 'yaw_rad': 0.3, 'yaw_rate_rad_s': 0.0,
               'yaw_acc_rad_s2': 0.0, 'attitude_mode': False}
        sp, ptel, _ = pos.answer(k, st, ref)
        cmd, atel, _ = att.answer(k, st, sp)
        out.append(tuple(cmd) + tuple(sp) + tuple(t.u for t in ptel + atel)
                   + tuple(t.x3_hat for t in ptel + atel))
print(np.array(out, dtype=float).tobytes().hex())
'''


@needs_jit
def test_loops_with_the_jit_disabled_give_the_same_bytes():
    """The whole controller (both loops, every law, 400 steps) in a process with
    NUMBA_DISABLE_JIT=1 (all Python, as mutation testing runs it) and in one compiled."""
    import os
    import subprocess
    import sys
    runs = []
    for disable in ('1', '0'):
        env = dict(os.environ, NUMBA_DISABLE_JIT=disable)
        runs.append(subprocess.run([sys.executable, '-c', _RUN], env=env, check=True,
                                   capture_output=True, text=True, timeout=600).stdout)
    assert len(runs[0]) > 1000 and runs[0] == runs[1]
