"""The outer loops' structure (issue 22): the observer order per loop, the velocity loop's measured
acceleration, per-axis gains.

- the reduced-order position and velocity loops pinned by an independent computation (the law
  written out here in plain Python from docs/control.md, not the kernel's code);
- the ``<loop>.observer_order`` field: defaults per type, and a bad value names the file and
  the field;
- per-axis gains reach their channel (a swap test: the x and z gains exchanged, with the x and z
  inputs exchanged, exchange the x and z channel outputs bit for bit).
"""
import math

import pytest
import yaml

from feso_smc_controller_pkg.core.cascade import (PositionVelocityController, Reference,
                                                  VehicleState)
from feso_smc_controller_pkg.core.gains import (ChannelGains, FuzzyConfig, LoopGains,
                                                PositionConfig, default_observer_order)
from feso_smc_controller_pkg.loops import gain_file, load_loops, loop_configs

G = 9.80665
DT = 0.01


def _loop(name, ctype, order, gains, fuzzy=True):
    chans = []
    for i, n in enumerate(('x', 'y', 'z')):
        g = {k: (v[i] if isinstance(v, (list, tuple)) else v) for k, v in gains.items()}
        fz = FuzzyConfig(0.25, 5.0, (0.0, 0.0, 0.0)) if fuzzy else None   # tuner step 0
        chans.append(ChannelGains(name=f'{name}.{n}', fuzzy=fz, **g))
    return LoopGains(name, ctype, tuple(chans), order)


POS = dict(c=[0.6, 0.7, 0.8], epsilon=[0.01, 0.02, 0.03], k=[0.5, 0.55, 0.9], b0=[1.0, 1.1, 0.9],
           beta1=[1.5, 1.6, 1.7], beta2=[0.08, 0.09, 0.1], beta3=[0.004, 0.005, 0.006],
           zeta=[0.01, 0.01, 0.02], u_min=[-3.0, -3.0, -2.0], u_max=[3.0, 3.0, 2.0])
VEL = dict(c=[1.0, 1.2, 2.0], epsilon=[0.04, 0.05, 0.06], k=[2.8, 3.0, 4.0], b0=[G, G, 1.3],
           beta1=[15.0, 15.0, 15.0], beta2=[7.7, 7.7, 7.7], beta3=[4.1, 4.3, 6.0],
           zeta=[0.01, 0.01, 0.01], u_min=[-0.3, -0.3, -0.2], u_max=[0.3, 0.3, 0.2])


def _config(ctype='feso_smc_ro', pos_order=None, vel_order=None, tau=0.0, pos=POS, vel=VEL):
    return PositionConfig(_loop('position', ctype, pos_order, pos),
                          _loop('velocity', ctype, vel_order, vel),
                          collective_trim_rad=0.12, collective_per_u=0.4,
                          acceleration_filter_s=tau)


def _states(n):
    """A deterministic, non-trivial state sequence (NED) and reference."""
    out = []
    for j in range(n):
        t = j * DT
        p = (1.0 + 0.3 * math.sin(t), -2.0 + 0.2 * math.cos(1.3 * t), -10.0 - 0.1 * t)
        v = (0.3 * math.cos(t) + 0.01 * math.sin(37 * t), -0.26 * math.sin(1.3 * t),
             -0.1 + 0.02 * math.sin(11 * t))
        e = (0.02 * math.sin(t), -0.03 * math.cos(t), 0.4 + 0.1 * t)
        ref = Reference((1.2, -1.8, -10.5), (0.1 * t, 0.0, -0.05), (0.02, -0.01, 0.03), 0.4, 0.0)
        out.append((VehicleState(p, v, e, (0.0, 0.0, 0.0)), ref))
    return out


class _Reduced:
    """One reduced-order channel written out (docs/control.md, "Observer order"): x̂1 = y,
    x̂2 = ẏ (measured), ν = ẏ_{k−1} + T·(x̂3 + b0·u_{k−1}) − ẏ_k,
    x̂3 ← x̂3 − (1 − e^(−L·T))/T · ν with L = (β3·ζ^(λ2−1))^(1/3); the first step only records
    ẏ; then eq. 18-19 with sgn, the output clipped to [u_min, u_max]."""

    def __init__(self, g):
        self.g, self.x3, self.prev, self.u = g, 0.0, None, 0.0
        self.L = (g.beta3 * g.zeta ** (g.lambda2 - 1.0)) ** (1.0 / 3.0)

    def step(self, xg, xdg, xddg, y, ydot, dt):
        g = self.g
        if self.prev is not None:
            nu = self.prev + dt * (self.x3 + g.b0 * self.u) - ydot
            self.x3 -= (1.0 - math.exp(-self.L * dt)) / dt * nu
        self.prev = ydot
        s = g.c * (xg - y) + (xdg - ydot)
        sw = (s > 0) - (s < 0)
        u = (g.epsilon * sw + g.k * s + xddg + g.c * (xdg - ydot) - self.x3) / g.b0
        self.u = min(max(u, g.u_min), g.u_max)
        return self.u


def _reference_run(cfg, seq, tau):
    """The cascade of PositionVelocityController's docstring (literal output modes), by hand."""
    up = (1.0, 1.0, -1.0)
    pos = [_Reduced(g) for g in cfg.position.channels]
    vel = [_Reduced(g) for g in cfg.velocity.channels]
    v_prev, a_f, out = None, [0.0] * 3, []
    for st, r in seq:
        p = [up[i] * st.position_ned[i] for i in range(3)]
        v = [up[i] * st.velocity_ned[i] for i in range(3)]
        if v_prev is None:
            acc = [0.0] * 3
        else:
            acc = [(v[i] - v_prev[i]) / DT for i in range(3)]
            if tau > 0.0:
                a_f = [a_f[i] + (1.0 - math.exp(-DT / tau)) * (acc[i] - a_f[i]) for i in range(3)]
                acc = list(a_f)
        v_prev = v
        v_cmd = [pos[i].step(up[i] * r.position_ned[i], up[i] * r.velocity_ned[i],
                             up[i] * r.accel_ned[i], p[i], v[i], DT) for i in range(3)]
        u = [vel[i].step(v_cmd[i], up[i] * r.accel_ned[i], 0.0, v[i], acc[i], DT)
             for i in range(3)]
        out.append((v_cmd, u[:2], cfg.collective_trim_rad + cfg.collective_per_u * u[2],
                    [c.x3 for c in pos + vel]))
    return out


@pytest.mark.parametrize('ctype, tau', [('feso_smc_ro', 0.0), ('feso_smc_ro', 0.02),
                                        ('eso_smc', 0.05), ('feso_smc', 0.0)])
def test_reduced_outer_loops_pinned_by_an_independent_computation(ctype, tau):
    """feso_smc_ro (its default: reduced), eso_smc and feso_smc with observer_order reduced: the
    same numbers as the law written out above, to 1e-12, over 60 steps (x̂3 settles from 0)."""
    order = None if ctype == 'feso_smc_ro' else 'reduced'
    cfg = _config(ctype, order, order, tau)
    assert cfg.position.observer_order == cfg.velocity.observer_order == 'reduced'
    ctl = PositionVelocityController(cfg)
    seq = _states(60)
    ref = _reference_run(cfg, seq, tau)
    moved = 0
    for (st, r), (v_cmd, tilt, col, x3) in zip(seq, ref):
        res = ctl.step(st, r, DT)
        assert res.fault == ''
        assert list(res.velocity_command) == pytest.approx(v_cmd, rel=1e-12, abs=1e-15)
        assert list(res.tilt_command_ned) == pytest.approx(tilt, rel=1e-12, abs=1e-15)
        assert res.setpoint.collective_rad == pytest.approx(col, rel=1e-12)
        tel = res.position_telemetry + res.velocity_telemetry
        assert [t.x3_hat for t in tel] == pytest.approx(x3, rel=1e-10, abs=1e-13)
        # reduced order: x̂1, x̂2 are the measurements, β1 = β2 = 0
        assert all(t.beta1 == 0.0 == t.beta2 for t in tel)
        assert tel[0].x2_hat == st.velocity_ned[0] and tel[2].x2_hat == -st.velocity_ned[2]
        moved += any(abs(t.x3_hat) > 1e-3 for t in tel)
    assert moved > 40          # the observers did something to compare


def test_the_filter_changes_only_the_velocity_loops_measured_acceleration():
    """acceleration_filter_s = 0 is the raw difference (the velocity channels' x̂2 = Δv/T);
    τ > 0 low-passes it; the position loop is untouched by τ."""
    seq = _states(20)
    a, b = (PositionVelocityController(_config(tau=t)) for t in (0.0, 0.05))
    for k, (st, r) in enumerate(seq):
        ra, rb = a.step(st, r, DT), b.step(st, r, DT)
        assert ra.position_telemetry == rb.position_telemetry
        if k >= 2:
            raw = (seq[k][0].velocity_ned[0] - seq[k - 1][0].velocity_ned[0]) / DT
            assert ra.velocity_telemetry[0].x2_hat == raw
            assert rb.velocity_telemetry[0].x2_hat != raw


def test_observer_order_defaults_per_type_and_loop():
    assert default_observer_order('feso_smc', 'position') == 'full'
    assert default_observer_order('eso_smc', 'attitude') == 'full'
    assert default_observer_order('feso_smc_gyro', 'attitude') == 'reduced'
    assert default_observer_order('feso_smc_gyro', 'velocity') == 'full'
    assert [default_observer_order('feso_smc_ro', lp) for lp in ('attitude', 'position',
                                                                 'velocity')] == ['reduced'] * 3
    assert default_observer_order('smc', 'position') is None
    # the shipped files keep the paper's structure unless they say otherwise
    for ctype in ('eso_smc', 'feso_smc', 'feso_smc_gyro'):
        att, pos, _ = loop_configs('optuna6r', ctype)
        assert (pos.position.observer_order, pos.velocity.observer_order) == ('full', 'full')
        assert att.attitude.observer_order == ('reduced' if ctype == 'feso_smc_gyro' else 'full')
    att, pos, _ = loop_configs('optuna6r', 'feso_smc_ro')
    assert {att.attitude.observer_order, pos.position.observer_order,
            pos.velocity.observer_order} == {'reduced'}
    # feso_smc_ro on a file without the field (table6: a feso_smc file) is reduced everywhere
    assert loop_configs('table6', 'feso_smc_ro')[1].velocity.observer_order == 'reduced'


def _edited(tmp_path, base, ctype, node, loop, key, value):
    doc = yaml.safe_load(open(gain_file(base, ctype)))
    doc[node]['ros__parameters'][loop][key] = value
    path = tmp_path / 'gains_edited.yaml'
    path.write_text(yaml.safe_dump(doc))
    return str(path)


@pytest.mark.parametrize('node, loop, value, reason', [
    ('position_controller', 'velocity', 'half', r"must be one of \('full', 'reduced'\), got 'half'"),
    ('position_controller', 'position', 2, r"must be one of \('full', 'reduced'\), got 2"),
    ('attitude_controller', 'attitude', 'Reduced', r"must be one of \('full', 'reduced'\), got 'Reduced'"),
])
def test_a_bad_observer_order_names_the_file_and_the_field(tmp_path, node, loop, value, reason):
    path = _edited(tmp_path, 'optuna6r', 'feso_smc_ro', node, loop, 'observer_order', value)
    with pytest.raises(ValueError, match=rf'^{path} \({node}\): {loop}\.observer_order: {reason}$'):
        load_loops(path, 'feso_smc_ro')


def test_an_observer_order_on_a_bound_type_is_refused(tmp_path):
    path = _edited(tmp_path, 'optuna6r', 'smc', 'position_controller', 'position',
                   'observer_order', 'reduced')
    with pytest.raises(ValueError, match=rf'^{path} \(position_controller\): position\.observer_order: '
                                         r"controller_type smc has no observer, got 'reduced'"):
        load_loops(path, 'smc')


@pytest.mark.parametrize('value, reason', [(-0.01, 'must be >= 0'), ('fast', 'expected a number')])
def test_a_bad_acceleration_filter_names_the_file_and_the_field(tmp_path, value, reason):
    path = _edited(tmp_path, 'optuna6r', 'feso_smc_ro', 'position_controller', 'velocity',
                   'acceleration_filter_s', value)
    with pytest.raises(ValueError, match=rf'^{path} \(position_controller\): '
                                         rf'velocity\.acceleration_filter_s: {reason}'):
        load_loops(path, 'feso_smc_ro')


def _swap_xz(d):
    return {k: ([v[2], v[1], v[0]] if isinstance(v, list) else v) for k, v in d.items()}


@pytest.mark.parametrize('ctype, order', [('feso_smc_ro', None), ('feso_smc', 'full'),
                                          ('eso_smc', 'reduced'), ('smc', None)])
def test_per_axis_gains_reach_their_channel_swap_test(ctype, order):
    """Every per-channel array of both loops exchanged between x and z, and the x and z inputs
    exchanged (z up): the x channel's telemetry of one run is the z channel's of the other, bit
    for bit, in both loops (literal output modes: no per-axis integrator in between)."""
    extra = {} if ctype != 'smc' else dict(d_lower=[-0.1, -0.2, -0.3], d_upper=[0.2, 0.3, 0.5])
    pos, vel = dict(POS, **extra), dict(VEL, **extra)
    if ctype == 'smc':
        for d in (pos, vel):
            for k in ('beta1', 'beta2', 'beta3', 'zeta'):
                d.pop(k)
    vel = dict(vel, b0=[1.3, G, G])   # the z b0 in x: the swapped file has b0_x = 1.3
    a = PositionVelocityController(_config(ctype, order, order, 0.0, pos, vel))
    b = PositionVelocityController(_config(ctype, order, order, 0.0, _swap_xz(pos), _swap_xz(vel)))
    assert b.position[0].gains.c == a.position[2].gains.c != a.position[0].gains.c

    def swapped(st, r):
        sw = lambda v: (-v[2], v[1], -v[0])      # x north <-> z up (NED z = -up)  # noqa: E731
        return (VehicleState(sw(st.position_ned), sw(st.velocity_ned), st.euler_rad, st.body_rates),
                Reference(sw(r.position_ned), sw(r.velocity_ned), sw(r.accel_ned), r.yaw_rad,
                          r.yaw_rate_rad_s))
    differ = 0
    for st, r in _states(40):
        ra = a.step(st, r, DT)
        rb = b.step(*swapped(st, r), DT)
        for la, lb in ((ra.position_telemetry, rb.position_telemetry),
                       (ra.velocity_telemetry, rb.velocity_telemetry)):
            assert la[0] == lb[2] and la[2] == lb[0] and la[1] == lb[1]
        differ += ra.velocity_telemetry[0].u != ra.velocity_telemetry[2].u
    assert differ > 30          # the channels really are different


def test_fal_zone_rule_keeps_the_linear_zone_gains():
    """ζ' = 1 from ζ = 0.01 (λ1 = 0.5, λ2 = 0.25): β2' = β2·100^0.5, β3' = β3·100^0.75, so
    l2 = β2·ζ^(λ1−1) and l3 = β3·ζ^(λ2−1) are unchanged; the limit is the linear ESO (λ = 1)."""
    from feso_smc_controller_pkg.core.fal import fal, fal_zone_rule
    b2, b3, z, l1, l2 = fal_zone_rule(0.08, 0.0045, 0.01, 0.5, 0.25, 1.0)
    assert (z, l1, l2) == (1.0, 0.5, 0.25)
    assert b2 == pytest.approx(0.08 * 10.0, rel=1e-14)
    assert b3 == pytest.approx(0.0045 * 100.0 ** 0.75, rel=1e-14)
    for e in (0.003, -0.5, 0.9):     # inside both zones: the same corrections as before
        assert b2 * fal(e, 0.5, 1.0) == pytest.approx(0.08 * e * 0.01 ** -0.5, rel=1e-12)
        assert b3 * fal(e, 0.25, 1.0) == pytest.approx(0.0045 * e * 0.01 ** -0.75, rel=1e-12)
    lin = fal_zone_rule(0.08, 0.0045, 0.01, 0.5, 0.25)
    assert lin == pytest.approx((0.8, 0.0045 * 0.01 ** -0.75, 0.01, 1.0, 1.0), rel=1e-14)
    for bad, name in (((0.0, 1.0, 0.01, 0.5, 0.25), 'beta2'), ((1.0, 1.0, -1.0, 0.5, 0.25), 'zeta')):
        with pytest.raises(ValueError, match=rf'^fal_zone_rule: {name} must be a finite number > 0'):
            fal_zone_rule(*bad)
    with pytest.raises(ValueError, match=r"^fal_zone_rule: zeta_new must be a finite number > 0, got nan$"):
        fal_zone_rule(0.08, 0.0045, 0.01, 0.5, 0.25, math.nan)


def test_feso_smc_ro_finds_its_file_then_the_gyro_file_then_the_feso_smc_file():
    import os
    assert os.path.basename(gain_file('optuna6r', 'feso_smc_ro')) == 'gains_optuna6r_feso_smc_ro.yaml'
    assert os.path.basename(gain_file('optuna5r', 'feso_smc_ro')) == \
        'gains_optuna5r_feso_smc_gyro.yaml'
    assert os.path.basename(gain_file('tuned6', 'feso_smc_ro')) == 'gains_tuned6_feso_smc.yaml'


def test_the_acceleration_filter_rule_gives_the_shipped_tau():
    """τ = 1/(10·L): optuna6r's velocity β3 = 4.147691, ζ = 0.01, λ2 = 0.25 → L = 5.08 rad/s,
    τ = 0.0197 s, which the shipped feso_smc_ro file rounds to 0.02; the fastest channel sets it."""
    from feso_smc_controller_pkg.core.observer import acceleration_filter_rule
    _, pos, _ = loop_configs('optuna6r', 'feso_smc_ro')
    tau = acceleration_filter_rule(pos.velocity.channels)
    assert tau == pytest.approx(1.0 / (10.0 * (4.147691 * 0.01 ** -0.75) ** (1.0 / 3.0)), rel=1e-12)
    assert round(tau, 2) == pos.acceleration_filter_s == 0.02
    fast = _loop('velocity', 'feso_smc_ro', None, dict(VEL, beta3=[4.1, 4.3, 32.8])).channels
    assert acceleration_filter_rule(fast) == pytest.approx(
        1.0 / (10.0 * (32.8 * 0.01 ** -0.75) ** (1.0 / 3.0)), rel=1e-12)
    with pytest.raises(ValueError, match='^acceleration_filter_rule: needs velocity channels'):
        acceleration_filter_rule(loop_configs('optuna6r', 'smc')[1].velocity.channels)


# The input-lag model of the velocity loop's reduced ESO (issue 22 D, docs/control.md "Input-lag
# model"): the observer's b0·u passes through u_f' = (u − u_f)/τ_u before it predicts the rate.

def _lagged_plant(b0, tau, d, us, T, n_sub=2000):
    """The continuous channel ẋ2 = d + b0·u_f, u_f' = (u − u_f)/τ, u held over each period,
    integrated here with RK4 sub-steps (not the kernel's closed form): x2 at each period's end."""
    x2, uf, out = 0.0, 0.0, [0.0]
    h = T / n_sub
    for u in us:
        for _ in range(n_sub):
            def f(x, q):
                return d + b0 * q, (u - q) / tau
            k1 = f(x2, uf)
            k2 = f(x2 + 0.5 * h * k1[0], uf + 0.5 * h * k1[1])
            k3 = f(x2 + 0.5 * h * k2[0], uf + 0.5 * h * k2[1])
            k4 = f(x2 + h * k3[0], uf + h * k3[1])
            x2 += h / 6.0 * (k1[0] + 2 * k2[0] + 2 * k3[0] + k4[0])
            uf += h / 6.0 * (k1[1] + 2 * k2[1] + 2 * k3[1] + k4[1])
        out.append(x2)
    return out


def test_input_lag_model_first_step_hand_derived():
    """u_f0 = 0, u = 1 held over T: the prediction uses ū = 1 − (τ/T)(1 − e^(−T/τ)) and the
    state u_f = 1 − e^(−T/τ) (the closed forms of a first-order lag under a held input)."""
    from feso_smc_controller_pkg.core.observer import ReducedESO
    b0, beta3, T, tau = 2.0, 8.0, 0.01, 0.05          # L = 2 (zeta 1)
    obs = ReducedESO(b0, beta3, 1.0, enabled=False)
    obs.input_lag_s = tau
    obs.update(0.0, 0.0, 0.0, T)                       # first update: records ẏ = 0
    x3 = obs.update(0.0, 0.0, 1.0, T)                  # measured ẏ stays 0
    ubar = 1.0 - (tau / T) * (1.0 - math.exp(-T / tau))
    nu = T * b0 * ubar                                 # 0 + T·(0 + b0·ū) − 0
    assert x3 == pytest.approx(-(1.0 - math.exp(-2.0 * T)) / T * nu, rel=1e-12)
    assert obs.lagged_input == pytest.approx(1.0 - math.exp(-T / tau), rel=1e-12)
    obs.reset()
    assert obs.lagged_input == 0.0 and obs.input_lag_s == tau


def test_input_lag_model_matches_a_lagged_plant_and_without_it_the_lag_is_disturbance():
    """On a channel whose input really lags by τ (integrated here by RK4), the observer with the
    model estimates the constant disturbance as it does on a lag-free channel,
    x̂3_n = d·(1 − e^(−(n−1)LT)), whatever u does; without the model its x̂3 carries the lag."""
    from feso_smc_controller_pkg.core.observer import ReducedESO
    b0, beta3, T, tau, d = 7.2, 27.0, 0.01, 0.08, 0.4    # L = 3
    us = [0.3 * math.sin(0.7 * k) + (0.2 if k > 20 else 0.0) for k in range(60)]
    x2 = _lagged_plant(b0, tau, d, us, T)
    with_model, without = (ReducedESO(b0, beta3, 1.0, enabled=False) for _ in range(2))
    with_model.input_lag_s = tau
    with_model.update(0.0, x2[0], 0.0, T)
    without.update(0.0, x2[0], 0.0, T)
    worst_with = worst_without = 0.0
    for n, u in enumerate(us, start=1):
        a = with_model.update(0.0, x2[n], u, T)
        b = without.update(0.0, x2[n], u, T)
        expect = d * (1.0 - math.exp(-n * 3.0 * T))
        worst_with = max(worst_with, abs(a - expect))
        worst_without = max(worst_without, abs(b - expect))
    assert worst_with < 1e-9
    assert worst_without > 0.1


def test_input_lag_reaches_the_velocity_channels_only_and_zero_is_the_law_as_before():
    seq = _states(30)
    cfg0 = _config(tau=0.02)
    lagged = PositionConfig(cfg0.position, cfg0.velocity, cfg0.collective_trim_rad,
                            cfg0.collective_per_u, acceleration_filter_s=0.02,
                            input_lag_s=(0.1, 0.0, 0.05))
    explicit0 = PositionConfig(cfg0.position, cfg0.velocity, cfg0.collective_trim_rad,
                               cfg0.collective_per_u, acceleration_filter_s=0.02,
                               input_lag_s=(0.0, 0.0, 0.0))
    a, b, c = (PositionVelocityController(x) for x in (cfg0, lagged, explicit0))
    assert [ch.observer.input_lag_s for ch in b.velocity] == [0.1, 0.0, 0.05]
    assert [ch.observer.input_lag_s for ch in b.position] == [0.0, 0.0, 0.0]
    differ = False
    for st, r in seq:
        ra, rb, rc = a.step(st, r, DT), b.step(st, r, DT), c.step(st, r, DT)
        assert ra == rc                                      # 0 = no model, bit for bit
        assert ra.velocity_telemetry[1] == rb.velocity_telemetry[1]   # y: τ 0 in both
        differ |= ra.velocity_telemetry[0] != rb.velocity_telemetry[0]
    assert differ


@pytest.mark.parametrize('base, node, loop', [
    ('optuna6r', 'position_controller', 'velocity'),
    # the attitude loop's model (attitude.input_lag_s, seventh session): the same rules
    ('front9rl_a052', 'attitude_controller', 'attitude')])
@pytest.mark.parametrize('value, reason', [
    ([0.1, -0.1, 0.0], r'{loop}\.input_lag_s\[1\]: must be >= 0, got -0\.1'),
    ([0.1, 0.1], r'{loop}\.input_lag_s: expected 3 values, got \[0\.1, 0\.1\]'),
    ([0.1, 'slow', 0.0], r"{loop}\.input_lag_s\[1\]: expected a number, got 'slow'"),
])
def test_a_bad_input_lag_names_the_file_and_the_field(tmp_path, value, reason, base, node, loop):
    path = _edited(tmp_path, base, 'feso_smc_ro', node, loop, 'input_lag_s', value)
    with pytest.raises(ValueError, match=rf'^{path} \({node}\): {reason.format(loop=loop)}$'):
        load_loops(path, 'feso_smc_ro')


def test_an_input_lag_on_a_full_order_velocity_loop_is_refused(tmp_path):
    path = _edited(tmp_path, 'optuna6r', 'feso_smc', 'position_controller', 'velocity',
                   'input_lag_s', [0.1, 0.1, 0.0])
    with pytest.raises(ValueError, match=rf'^{path} \(position_controller\): velocity\.input_lag_s: '
                                         r'models the input of the reduced-order ESO; needs '
                                         r"velocity\.observer_order reduced, got 'full'"):
        load_loops(path, 'feso_smc')


def test_jerk_feed_forward_adds_the_reference_jerk_over_b0_to_the_velocity_channels():
    """velocity.jerk_feed_forward (docs/control.md "Jerk feed-forward"): the velocity channels'
    ẍ_g is the backward difference of the reference acceleration (z up), so with the SMC law
    (no observer: the state does not depend on u) and literal output modes the velocity
    outputs differ by exactly j/b0, j = (a_ref,k − a_ref,k−1)/T; the position loop is untouched."""
    wide = dict(u_min=[-1e3] * 3, u_max=[1e3] * 3, d_lower=[-0.1, -0.2, -0.3],
                d_upper=[0.2, 0.3, 0.5])
    pos, vel = dict(POS, **wide), dict(VEL, **wide)
    for d in (pos, vel):
        for k in ('beta1', 'beta2', 'beta3', 'zeta'):
            d.pop(k)
    cfgs = [PositionConfig(_loop('position', 'smc', None, pos), _loop('velocity', 'smc', None, vel),
                           collective_trim_rad=0.12, collective_per_u=0.4, jerk_feed_forward=on)
            for on in (False, True)]
    off, on = (PositionVelocityController(c) for c in cfgs)
    a_prev = None
    for j, (st, _r) in enumerate(_states(12)):
        t = j * DT
        a = (0.5 * math.sin(2.0 * t), -0.3 * t * t, 0.2 * math.cos(3.0 * t))     # NED
        r = Reference((1.2, -1.8, -10.5), (0.1, 0.0, -0.05), a, 0.4, 0.0)
        ro, rn = off.step(st, r, DT), on.step(st, r, DT)
        assert ro.position_telemetry == rn.position_telemetry
        for i in range(3):
            jerk = 0.0 if a_prev is None else (a[i] - a_prev[i]) / DT * (-1.0 if i == 2 else 1.0)
            du = rn.velocity_telemetry[i].u - ro.velocity_telemetry[i].u
            assert du == pytest.approx(jerk / VEL['b0'][i], rel=1e-9, abs=1e-12)
        a_prev = a


def test_a_bad_jerk_feed_forward_names_the_file_and_the_field(tmp_path):
    path = _edited(tmp_path, 'optuna6r', 'feso_smc_ro', 'position_controller', 'velocity',
                   'jerk_feed_forward', 'yes')
    with pytest.raises(ValueError, match=rf'^{path} \(position_controller\): velocity\.'
                                         r"jerk_feed_forward: must be true or false, got 'yes'$"):
        load_loops(path, 'feso_smc_ro')


# --- issue 22 F: the velocity loop's acceleration source ---------------------------------------
def _accel(j):
    """A measured NED acceleration for state j of _states (not the velocity's difference)."""
    t = j * DT
    return (0.4 * math.sin(3.0 * t) + 0.05, -0.2 * math.cos(2.0 * t), 0.3 * math.sin(5.0 * t))


def _states_with_accel(n):
    return [(VehicleState(st.position_ned, st.velocity_ned, st.euler_rad, st.body_rates, _accel(j)),
             r) for j, (st, r) in enumerate(_states(n))]


def _reference_run_measured(cfg, seq, tau):
    """_reference_run with the velocity channels' ẏ = the state's acceleration (z up), filtered
    by the first-order low-pass of τ from 0 (docs/control.md, "Acceleration source")."""
    up = (1.0, 1.0, -1.0)
    pos = [_Reduced(g) for g in cfg.position.channels]
    vel = [_Reduced(g) for g in cfg.velocity.channels]
    a_f, out = [0.0] * 3, []
    for st, r in seq:
        p = [up[i] * st.position_ned[i] for i in range(3)]
        v = [up[i] * st.velocity_ned[i] for i in range(3)]
        acc = [up[i] * st.accel_ned[i] for i in range(3)]
        if tau > 0.0:
            a_f = [a_f[i] + (1.0 - math.exp(-DT / tau)) * (acc[i] - a_f[i]) for i in range(3)]
            acc = list(a_f)
        v_cmd = [pos[i].step(up[i] * r.position_ned[i], up[i] * r.velocity_ned[i],
                             up[i] * r.accel_ned[i], p[i], v[i], DT) for i in range(3)]
        u = [vel[i].step(v_cmd[i], up[i] * r.accel_ned[i], 0.0, v[i], acc[i], DT)
             for i in range(3)]
        out.append((v_cmd, u[:2], cfg.collective_trim_rad + cfg.collective_per_u * u[2], acc))
    return out


def _measured(cfg, source='measured'):
    return PositionConfig(cfg.position, cfg.velocity, cfg.collective_trim_rad, cfg.collective_per_u,
                          acceleration_filter_s=cfg.acceleration_filter_s,
                          acceleration_source=source)


@pytest.mark.parametrize('tau', [0.0, 0.02])
def test_measured_acceleration_pinned_by_an_independent_computation(tau):
    """acceleration_source: measured: the velocity channels' x̂2 is the state's acceleration
    (NED -> up), through the filter of acceleration_filter_s; the law written out above gives
    the same commands to 1e-12 over 40 steps."""
    cfg = _measured(_config('feso_smc_ro', tau=tau))
    ctl = PositionVelocityController(cfg)
    seq = _states_with_accel(40)
    for (st, r), (v_cmd, tilt, col, acc) in zip(seq, _reference_run_measured(cfg, seq, tau)):
        res = ctl.step(st, r, DT)
        assert res.fault == ''
        assert list(res.velocity_command) == pytest.approx(v_cmd, rel=1e-12, abs=1e-15)
        assert list(res.tilt_command_ned) == pytest.approx(tilt, rel=1e-12, abs=1e-15)
        assert res.setpoint.collective_rad == pytest.approx(col, rel=1e-12)
        assert [t.x2_hat for t in res.velocity_telemetry] == pytest.approx(acc, rel=1e-12,
                                                                           abs=1e-15)


@pytest.mark.parametrize('ctype', ['smc', 'feso_smc_ro'])
def test_the_acceleration_source_reaches_the_velocity_loop(ctype):
    """The same states with an acceleration that is not the velocity's difference: differenced
    reads the difference (the acceleration is ignored), measured the acceleration; the commands
    differ, the position loop does not (a kernel that ignored Q_ACC_MEASURED fails here)."""
    if ctype == 'smc':
        wide = dict(d_lower=[-0.1, -0.2, -0.3], d_upper=[0.2, 0.3, 0.5])
        pos, vel = dict(POS, **wide), dict(VEL, **wide)
        for d in (pos, vel):
            for k in ('beta1', 'beta2', 'beta3', 'zeta'):
                d.pop(k)
        base = _config('smc', pos=pos, vel=vel)
    else:
        base = _config('feso_smc_ro')
    assert base.acceleration_source == 'differenced'
    d, m = (PositionVelocityController(_measured(base, s)) for s in ('differenced', 'measured'))
    seq = _states_with_accel(12)
    differ = 0
    for k, (st, r) in enumerate(seq):
        rd, rm = d.step(st, r, DT), m.step(st, r, DT)
        assert rd.position_telemetry == rm.position_telemetry
        up = -1.0
        assert rm.velocity_telemetry[2].x2_hat == up * st.accel_ned[2]
        if k >= 1:
            raw = (seq[k][0].velocity_ned[0] - seq[k - 1][0].velocity_ned[0]) / DT
            assert rd.velocity_telemetry[0].x2_hat == raw
        differ += rd.tilt_command_ned != rm.tilt_command_ned
    assert differ >= 10


def test_a_measured_acceleration_must_be_finite_a_differenced_one_is_not_read():
    """measured: a state without an acceleration (NaN, VehicleState's default) or with a
    non-finite one is refused (fault counted, the last command held); differenced never reads
    it, so NaN there changes nothing."""
    seq = _states_with_accel(6)
    nan = (math.nan,) * 3
    d1, d2 = (PositionVelocityController(_config('feso_smc_ro')) for _ in range(2))
    for st, r in seq:
        a, b = d1.step(st, r, DT), d2.step(st._replace(accel_ned=nan), r, DT)
        assert a == b and a.fault == ''
    m = PositionVelocityController(_measured(_config('feso_smc_ro')))
    good = m.step(seq[0][0], seq[0][1], DT)
    assert good.fault == ''
    bad = m.step(seq[1][0]._replace(accel_ned=(0.1, math.inf, 0.0)), seq[1][1], DT)
    assert bad.fault.startswith('position: non-finite') and bad.fault_count == 1
    assert bad.tilt_command_ned == good.tilt_command_ned
    assert m.step(seq[2][0]._replace(accel_ned=nan), seq[2][1], DT).fault_count == 2


@pytest.mark.parametrize('value', ['sometimes', 1, True])
def test_a_bad_acceleration_source_names_the_file_and_the_field(tmp_path, value):
    path = _edited(tmp_path, 'tracklag8r', 'feso_smc_ro', 'position_controller', 'velocity',
                   'acceleration_source', value)
    with pytest.raises(ValueError, match=rf'^{path} \(position_controller\): velocity\.'
                                         r"acceleration_source: must be one of \('differenced', "
                                         rf"'measured'\), got {value!r}$"):
        load_loops(path, 'feso_smc_ro')


def test_every_shipped_file_without_the_field_is_differenced_and_tracklag8rm_measured():
    """Old gain files fly as before: no shipped file but the tracklag8rm/tracklag10r sets (and
    front10r, issue 22 H: front points of the tracklag10r studies) names the field, and without
    it the source is differenced (Q_ACC_MEASURED 0)."""
    import glob
    import os

    from feso_smc_controller_pkg.core import kernel as K
    cfg_dir = os.path.dirname(gain_file('tracklag8r', 'smc'))
    for path in sorted(glob.glob(os.path.join(cfg_dir, 'gains_*.yaml'))):
        doc = yaml.safe_load(open(path))
        vel = ((doc.get('position_controller') or {}).get('ros__parameters') or {}).get('velocity')
        if not vel:
            continue
        name = os.path.basename(path)
        if name.startswith(('gains_tracklag8rm_', 'gains_tracklag10r_', 'gains_front10r_')):
            assert vel['acceleration_source'] == 'measured', name
        else:
            assert 'acceleration_source' not in vel, name
    for table, ctype, flag in (('tracklag8r', 'feso_smc_ro', 0.0), ('tracklag8rm', 'feso_smc_ro', 1.0),
                               ('tracklag8r', 'smc', 0.0), ('tracklag8rm', 'smc', 1.0)):
        pos = load_loops(table, ctype)[0]
        assert pos.core._Q[K.Q_ACC_MEASURED] == flag


# --- the attitude loop's input-lag model (attitude.input_lag_s; seventh session) -----------------

def _attitude_run(path, ctype, n=40):
    """Telemetry rows of an AttitudeController built from a gain file, over a fixed sequence of
    states (a roll/pitch wobble the setpoint does not follow)."""
    from feso_smc_controller_pkg.core.cascade import AttitudeController, AttitudeSetpoint, VehicleState
    from feso_smc_controller_pkg.core.gains import load_gains
    ctl = AttitudeController(load_gains(path, 'attitude_controller', ctype))
    rows = []
    for k in range(n):
        e = (0.05 * math.sin(0.3 * k), -0.04 * math.cos(0.2 * k), 0.01 * k)
        w = (0.3 * math.cos(0.3 * k), 0.2 * math.sin(0.2 * k), 0.1)
        st = VehicleState((0.0, 0.0, -10.0), (0.0, 0.0, 0.0), e, w)
        res = ctl.step(st, AttitudeSetpoint(0.02, -0.01, 0.0), 0.005)
        rows.append((res.command, res.telemetry))
    return ctl, rows


def test_attitude_input_lag_reaches_its_channels_and_zero_is_the_law_as_before(tmp_path):
    """attitude.input_lag_s sets each attitude channel's reduced-ESO input lag (the law pinned
    above for the velocity loop: the same kernel function); an explicit 0 flies bit for bit as a
    file without the key; a lag on one channel changes that channel's observer and leaves the
    others' telemetry equal."""
    base = gain_file('front9rl_a052', 'feso_smc_ro')
    zero = _edited(tmp_path, 'front9rl_a052', 'feso_smc_ro', 'attitude_controller', 'attitude',
                   'input_lag_s', [0.0, 0.0, 0.0])
    ctl0, r0 = _attitude_run(base, 'feso_smc_ro')
    _, rz = _attitude_run(zero, 'feso_smc_ro')
    assert r0 == rz
    (tmp_path / 'one').mkdir()
    one = _edited(tmp_path / 'one', 'front9rl_a052', 'feso_smc_ro', 'attitude_controller',
                  'attitude', 'input_lag_s', [0.0, 0.068, 0.0])
    ctl1, r1 = _attitude_run(one, 'feso_smc_ro')
    assert [ch.observer.input_lag_s for ch in ctl0.channels] == [0.0, 0.0, 0.0]
    assert [ch.observer.input_lag_s for ch in ctl1.channels] == [0.0, 0.068, 0.0]
    assert all(a[1][0] == b[1][0] and a[1][2] == b[1][2] for a, b in zip(r0, r1))
    assert any(a[1][1] != b[1][1] for a, b in zip(r0, r1))
    # the shipped base of the stage-2 study carries the nominal chain's lags
    ctlu, _ = _attitude_run(gain_file('front9rl_a052u', 'feso_smc_ro'), 'feso_smc_ro', n=1)
    assert [ch.observer.input_lag_s for ch in ctlu.channels] == [0.068, 0.068, 0.013]


@pytest.mark.parametrize('value, reason', [
    ([0.05, -0.01, 0.0], r'attitude\.input_lag_s\[1\]: must be >= 0, got -0\.01'),
    ([0.05, 0.05], r'attitude\.input_lag_s: expected 3 values, got \[0\.05, 0\.05\]'),
    ([0.05, 'slow', 0.0], r"attitude\.input_lag_s\[1\]: expected a number, got 'slow'"),
])
def test_a_bad_attitude_input_lag_names_the_file_and_the_field(tmp_path, value, reason):
    path = _edited(tmp_path, 'front9rl_a052', 'feso_smc_ro', 'attitude_controller', 'attitude',
                   'input_lag_s', value)
    with pytest.raises(ValueError, match=rf'^{path} \(attitude_controller\): {reason}$'):
        load_loops(path, 'feso_smc_ro')


@pytest.mark.parametrize('ctype, order', [('feso_smc', "'full'"), ('smc', 'no observer')])
def test_an_attitude_input_lag_without_a_reduced_observer_is_refused(tmp_path, ctype, order):
    path = _edited(tmp_path, 'tracklag9r', ctype, 'attitude_controller', 'attitude',
                   'input_lag_s', [0.05, 0.05, 0.0])
    with pytest.raises(ValueError, match=rf'^{path} \(attitude_controller\): attitude\.input_lag_s: '
                                         r'models the input of the reduced-order ESO; needs '
                                         rf"attitude\.observer_order reduced, got {order} "
                                         rf'\(controller_type {ctype}\)'):
        load_loops(path, ctype)
