"""Command activity (effort) on hand-made signals with known answers, and the limits it uses."""
import json
import math
import sys
from types import SimpleNamespace

import numpy as np
import pytest

from heli_sim_pkg.analysis import activity
from heli_sim_pkg.analysis.activity import (CHANNELS, FIELDS, ActivityLimitsError,
                                            activity_limits, command_activity,
                                            hf_power_fraction)

RATE_HZ = 200.0
N = 800  # 4 s
T = np.arange(N) / RATE_HZ
LOWER = (-0.05, -0.17, -0.17, -0.3)
UPPER = (0.25, 0.17, 0.17, 0.3)
RATES = (2.0, 2.0, 2.0, 4.0)


def _cmd(*cols):
    return np.column_stack(cols)


def _zeros():
    return np.zeros(N)


def test_activity_ramp_has_its_slope_as_total_variation():
    slope = 0.02  # rad/s, inside the travel for 4 s
    ramp = 0.01 + slope * T
    out = command_activity(T, _cmd(ramp, -ramp, slope * 3 * T, _zeros()), LOWER, UPPER, RATES)
    run = out['run']
    assert run['collective']['tv_per_s'] == pytest.approx(slope, rel=1e-12)
    assert run['lon']['tv_per_s'] == pytest.approx(slope, rel=1e-12)
    assert run['lat']['tv_per_s'] == pytest.approx(3 * slope, rel=1e-12)
    assert run['collective']['at_rate_limit_fraction'] == 0.0
    assert run['collective']['at_limit_fraction'] == 0.0
    # a ramp at exactly the rate limit: every step is rate limited
    fast = _cmd(_zeros(), _zeros(), _zeros(), -0.29 + 0.125 * T)  # 0.125 rad/s
    out2 = command_activity(T, fast, LOWER, UPPER, (1.0, 1.0, 1.0, 0.125))
    assert out2['run']['tail']['at_rate_limit_fraction'] == 1.0
    assert out2['run']['tail']['tv_per_s'] == pytest.approx(0.125, rel=1e-12)


def test_activity_square_wave_at_limits():
    k = np.arange(N)
    # collective: 25 % of the samples at the upper limit, the rest in the middle
    coll = np.where(k % 40 < 10, UPPER[0], 0.1)
    # lon: +-max square wave (all at a limit); lat: one sample beyond the limit, one within tol
    lon = np.where(k % 20 < 10, UPPER[1], LOWER[1])
    lat = np.zeros(N)
    lat[5] = 0.2                      # beyond the upper limit: counts
    lat[6] = LOWER[2] + 0.5e-3 * 0.34  # within the default tol (1e-3 of the range): counts
    lat[7] = LOWER[2] + 2e-3 * 0.34    # outside it
    out = command_activity(T, _cmd(coll, lon, lat, _zeros()), LOWER, UPPER, RATES)
    run = out['run']
    assert run['collective']['at_limit_fraction'] == 0.25
    assert run['lon']['at_limit_fraction'] == 1.0
    assert run['lat']['at_limit_fraction'] == 2 / N
    # every jump of the lon square wave is 0.34 rad in 5 ms = 68 rad/s >= 2 rad/s
    jumps = np.count_nonzero(np.diff(lon))
    assert run['lon']['at_rate_limit_fraction'] == jumps / (N - 1)
    assert run['lon']['tv_per_s'] == pytest.approx(jumps * 0.34 / (T[-1] - T[0]), rel=1e-12)
    assert out['at_limit_tol_rad']['lat'] == pytest.approx(0.34e-3)


def test_activity_hf_fraction_of_40hz_over_1hz_as_by_hand():
    a1, a40 = 0.05, 0.01
    x = 0.1 + a1 * np.sin(2 * math.pi * 1.0 * T) + a40 * np.sin(2 * math.pi * 40.0 * T)
    # by hand: power of a sine = A^2 / 2; both on whole periods of the 4-s span
    want = (a40 ** 2 / 2) / (a1 ** 2 / 2 + a40 ** 2 / 2)
    out = command_activity(T, _cmd(x, x - 0.1, _zeros(), _zeros()), LOWER, UPPER, RATES)
    assert out['run']['collective']['hf_power_fraction'] == pytest.approx(want, rel=1e-9)
    assert out['run']['lon']['hf_power_fraction'] == pytest.approx(want, rel=1e-9)
    assert out['hf_cutoff_hz'] == 10.0
    # only the 1 Hz sine: nothing above 10 Hz (Hann sidelobes, no end-to-start leakage)
    low = a1 * np.sin(2 * math.pi * 1.0 * T)
    assert hf_power_fraction(T, low) < 1e-12
    # a ramp (not periodic over the span) barely leaks above 10 Hz thanks to the window
    assert hf_power_fraction(T, 0.02 * T) < 1e-4
    # an alternating (Nyquist) command is all high frequency
    alt = 0.01 * (-1.0) ** np.arange(N)
    assert hf_power_fraction(T, alt) == pytest.approx(1.0, abs=1e-12)
    # a cutoff at or above Nyquist cannot be measured
    assert hf_power_fraction(T, alt, cutoff_hz=100.0) is None


def test_activity_constant_command_is_all_zeros_not_nan():
    cmd = _cmd(np.full(N, 0.1), np.full(N, 0.0), np.full(N, 0.03), np.full(N, -0.1))
    out = command_activity(T, cmd, LOWER, UPPER, RATES, windows={'w': (1.0, 2.0)})
    for span in (out['run'], out['windows']['w']):
        for ch in CHANNELS:
            assert span[ch] == {k: 0.0 for k in FIELDS}, ch
    json.dumps(out, allow_nan=False)


def test_activity_windows_are_half_open_and_empty_ones_are_none():
    x = np.where(T < 2.0, 0.0, 0.01 * np.sin(2 * math.pi * 5 * T))
    out = command_activity(T, _cmd(_zeros(), x, _zeros(), _zeros()), LOWER, UPPER, RATES,
                           windows={'quiet': (0.0, 2.0), 'busy': (2.0, 4.0), 'none': (5.0, 6.0),
                                    'one': (1.0, 1.004)})
    w = out['windows']
    assert w['quiet']['lon']['tv_per_s'] == 0.0
    busy = x[(T >= 2.0) & (T < 4.0)]
    tb = T[(T >= 2.0) & (T < 4.0)]
    assert w['busy']['lon']['tv_per_s'] == pytest.approx(
        np.sum(np.abs(np.diff(busy))) / (tb[-1] - tb[0]), rel=1e-12)
    assert w['none']['lon'] == {k: None for k in FIELDS}
    assert w['one']['lon'] == {k: None for k in FIELDS}  # a single sample
    # the whole run includes the step into the busy part
    assert out['run']['lon']['tv_per_s'] == pytest.approx(
        np.sum(np.abs(np.diff(x))) / (T[-1] - T[0]), rel=1e-12)
    assert out['samples'] == N and out['rate_limit_rad_s']['tail'] == 4.0


def test_activity_missing_commands_are_skipped():
    x = 0.02 * T
    x[100:110] = np.nan
    out = command_activity(T, _cmd(x, _zeros(), _zeros(), _zeros()), LOWER, UPPER, RATES)
    assert out['run']['collective']['tv_per_s'] == pytest.approx(0.02, rel=1e-12)
    assert out['run']['collective']['hf_power_fraction'] < 1e-4  # resampled across the gap


def test_activity_rate_limit_none_gives_none_fraction():
    x = 0.01 * np.sin(2 * math.pi * T)
    out = command_activity(T, _cmd(x, x, x, x), LOWER, UPPER, (None, None, None, 1.0))
    assert out['run']['lon']['at_rate_limit_fraction'] is None
    assert out['run']['tail']['at_rate_limit_fraction'] == 0.0


@pytest.mark.parametrize('kwargs, match', [
    ({'command': np.zeros((N, 3))}, 'command: expected shape'),
    ({'t_s': T[::-1].copy()}, 't_s: times must be strictly increasing'),
    ({'lower': (0.3, -0.17, -0.17, -0.3)}, 'collective: need finite lower < upper'),
    ({'rate_limit_rad_s': (0.0, 1.0, 1.0, 1.0)}, 'rate_limit_rad_s: collective: must be > 0'),
    ({'hf_cutoff_hz': 0.0}, 'hf_cutoff_hz: must be > 0'),
    ({'windows': {'w': (2.0, 1.0)}}, 'windows: w: end 1.0 < start 2.0'),
    ({'upper': (1.0, 1.0)}, 'upper: expected 4 values'),
])
def test_activity_bad_input_is_refused_naming_the_argument(kwargs, match):
    args = {'t_s': T, 'command': np.zeros((N, 4)), 'lower': LOWER, 'upper': UPPER,
            'rate_limit_rad_s': RATES}
    args.update(kwargs)
    with pytest.raises(ValueError, match=match):
        command_activity(**args)


PARAMS = SimpleNamespace(collective_min_rad=-0.05, collective_max_rad=0.25,
                         lon_cyclic_max_rad=0.17, lat_cyclic_max_rad=0.15,
                         tail_collective_min_rad=-0.3, tail_collective_max_rad=0.35)


def _profile(name, sw, tail):
    servos = None if sw is None else {'swashplate': SimpleNamespace(rate_limit_rad_s=sw),
                                      'tail': SimpleNamespace(rate_limit_rad_s=tail)}
    return SimpleNamespace(name=name, servos=servos, source_path=f'/x/profile_{name}.yaml')


def test_activity_limits_from_params_and_profile_servos():
    lo, up, rate, src = activity_limits(PARAMS, _profile('mine', 3.0, 5.0), with_source=True)
    assert lo == (-0.05, -0.17, -0.15, -0.3) and up == (0.25, 0.17, 0.15, 0.35)
    assert rate == (3.0, 3.0, 3.0, 5.0) and src == 'profile mine servos'
    assert activity_limits(PARAMS, _profile('mine', 3.0, 5.0)) == (lo, up, rate)


def test_activity_limits_fall_back_to_the_realistic_profile(monkeypatch):
    monkeypatch.setattr(activity, '_load_realistic', lambda: _profile('realistic', 6.0, 7.0))
    for prof, why in ((None, 'no profile given'), (_profile('ideal', None, None),
                                                   'profile ideal has ideal actuators')):
        _, _, rate, src = activity_limits(PARAMS, prof, with_source=True)
        assert rate == (6.0, 6.0, 6.0, 7.0) and src == f'profile realistic servos ({why})'
    monkeypatch.setattr(activity, '_load_realistic', lambda: _profile('realistic', None, None))
    with pytest.raises(ActivityLimitsError, match='realistic profile .* has no servos'):
        activity_limits(PARAMS, None)


def test_activity_limits_without_a_loadable_realistic_profile_is_a_clear_error(monkeypatch):
    from heli_sim_pkg.aircraft import profile

    def missing(name):
        raise ValueError(f'{name}: no profile named {name!r}')
    monkeypatch.setattr(profile, 'load_profile', missing)
    with pytest.raises(ActivityLimitsError, match='realistic profile cannot be loaded .*'
                                                  'pass rate limits explicitly'):
        activity_limits(PARAMS, _profile('ideal', None, None))


def test_activity_limits_shipped_realistic_profile():
    from heli_sim_pkg.aircraft import profile
    real = profile.load_profile('realistic')     # shipped: its absence is a failure, not a skip
    _, _, rate = activity_limits(PARAMS, None)
    assert rate == (real.servos['swashplate'].rate_limit_rad_s,) * 3 + (
        real.servos['tail'].rate_limit_rad_s,)
    assert all(0 < r < 100 for r in rate)


def test_activity_a_bin_exactly_at_the_cutoff_is_not_above_it():
    # a 10 Hz sine sits on bin 40 (of 800 at 200 Hz); the Hann window spreads its power over
    # bins 39, 40, 41 as 1/16 : 1/4 : 1/16, so only bin 41 is above: 1/6 (5/6 if 40 counted)
    x = 0.01 * np.sin(2 * math.pi * 10.0 * T)
    assert hf_power_fraction(T, x) == pytest.approx(1 / 6, rel=1e-9)
    y = 0.01 * np.sin(2 * math.pi * 10.5 * T)  # bin 42: 41..43 all above
    assert hf_power_fraction(T, y) == pytest.approx(1.0, rel=1e-9)


@pytest.mark.parametrize('n', [2, 3, 64, 799, 800, 3001])
def test_activity_the_periodogram_is_scipys_up_to_its_scale(n):
    """_periodogram is written out for speed: it must give scipy.signal.periodogram's bins
    (frequencies exactly, powers up to the density scale 1 / (fs sum(w^2))), odd and even n."""
    from scipy.signal import get_window, periodogram
    rng = np.random.default_rng(n)
    x = np.cumsum(rng.normal(size=n)) + 0.3 * rng.normal(size=n)
    f_ref, p_ref = periodogram(x, fs=RATE_HZ, window='hann', detrend='constant',
                               return_onesided=True, scaling='density')
    f, p = activity._periodogram(x, RATE_HZ)
    scale = 1.0 / (RATE_HZ * np.sum(get_window('hann', n) ** 2))
    np.testing.assert_allclose(f, f_ref, rtol=1e-15, atol=0)
    np.testing.assert_allclose(p * scale, p_ref, rtol=1e-9, atol=1e-12 * p_ref.max())
    if n >= 64:
        edge = 10.0 * (1 + 1e-9)
        assert hf_power_fraction(np.arange(n) / RATE_HZ, x) == pytest.approx(
            p_ref[f_ref > edge].sum() / p_ref.sum(), rel=1e-12)


# ----------------------------------------------------------------------------- from a bag
BAG_N = 400        # 2 s at 200 Hz
BAG_RATE_HZ = 200
BAG_WINDOWS = {'disturbance': [0.5, 1.5], 'late': [1.5, 'end']}
SKIPPED_STEP = 20  # no command, setpoint or estimate for this state


def _bag_signals():
    """The known commands (rad) and the estimate offsets of the synthetic bag."""
    k = np.arange(BAG_N)
    t = k / BAG_RATE_HZ
    rng = np.random.default_rng(7)
    cmd = np.column_stack([
        0.1 + 0.02 * np.sin(2 * math.pi * 1.0 * t),                  # smooth collective
        np.where((k // 7) % 2 == 0, 0.15, -0.15),                    # lon: bang-bang at the limits
        0.01 * np.sin(2 * math.pi * 40.0 * t) + 0.03 * np.sin(2 * math.pi * 2 * t),  # lat: 40 Hz
        0.05 + 0.002 * rng.standard_normal(BAG_N)])                  # tail: noisy
    est_off = {'x': 0.01 * np.sin(k / 9.0), 'y': -0.02 + 0 * t, 'z': 0.005 * rng.standard_normal(
        BAG_N), 'vx': 0.03 * np.cos(k / 5.0), 'vy': 0 * t, 'vz': 0.01 + 0 * t,
        'roll': 0.002 + 0 * t, 'pitch': -0.001 * np.sin(k / 3.0), 'yaw': 0 * t,
        'p': 0.01 * rng.standard_normal(BAG_N), 'q': 0 * t, 'r': 0.004 + 0 * t}
    return t, cmd, est_off


def _write_activity_bag(path, with_estimate=True, profile='realistic'):
    from heli_sim_pkg.recording.bag import GRAPH_TOPICS, SplitBagWriter, make_typestore
    store = make_typestore()
    T_ = store.types
    hs = 'interfaces_pkg/msg/HeliState'
    topics = {t: GRAPH_TOPICS[t] for t in ('/heli/state', '/heli/rotor_cmd',
                                            '/heli/attitude_setpoint', '/heli/run_info')}
    if with_estimate:
        topics['/heli/state_estimate'] = hs
    w = SplitBagWriter(path, storage='mcap', split_duration_s=0.7, topics=topics,
                       typestore=store)
    _t, cmd, off = _bag_signals()

    def put(topic, t_ns, msg):
        w.write(topic, t_ns, bytes(store.serialize_cdr(msg, topics[topic])))

    def tm(t_ns):
        return T_['builtin_interfaces/msg/Time'](sec=t_ns // 10**9, nanosec=t_ns % 10**9)

    def v3(x, y, z):
        return T_['geometry_msgs/msg/Vector3'](x=float(x), y=float(y), z=float(z))

    scenario = {'name': 'activity_synthetic', 'duration_s': BAG_N / BAG_RATE_HZ,
                'mode': 'attitude', 'windows': dict(BAG_WINDOWS), 'evaluation': [0.25, 1.75],
                'plant': {'profile': profile, 'aircraft': None,
                          'flapping_time_constant_s': None}, 'disturbances': []}
    put('/heli/run_info', 0, T_['std_msgs/msg/String'](data=json.dumps(
        {'scenario': scenario, 'controller': 'smc', 'mode': 'lockstep'})))
    rin = T_['interfaces_pkg/msg/RotorInputs'](collective=0.1, lon_cyclic=0.0, lat_cyclic=0.0,
                                               tail_collective=0.0)

    def state(k, t_ns, d):
        truth = {'x': 0.1 * k, 'y': 1.0, 'z': -10.0, 'vx': 1.0, 'vy': 0.0, 'vz': 0.0,
                 'roll': 0.01, 'pitch': 0.0, 'yaw': math.radians(179.9), 'p': 0.0, 'q': 0.0,
                 'r': 0.0}
        v = {key: truth[key] + (d[key][k] if d else 0.0) for key in truth}
        return T_[hs](header=T_['std_msgs/msg/Header'](stamp=tm(t_ns), frame_id='ned'), step=k,
                      position=v3(v['x'], v['y'], v['z']), velocity_body=v3(0, 0, 0),
                      velocity_ground=v3(v['vx'], v['vy'], v['vz']), roll=v['roll'],
                      pitch=v['pitch'], yaw=v['yaw'], angular_velocity=v3(v['p'], v['q'], v['r']),
                      flap_lon=0.0, flap_lat=0.0, mass=30.0, inertia=v3(0.5, 1.2, 1.3),
                      applied_inputs=rin, acceleration_ground=v3(0, 0, 0))

    def rotor(k, t_ns, c):
        return T_['interfaces_pkg/msg/RotorCommand'](
            header=T_['std_msgs/msg/Header'](stamp=tm(t_ns), frame_id='ned'),
            inputs=T_['interfaces_pkg/msg/RotorInputs'](
                collective=c[0], lon_cyclic=c[1], lat_cyclic=c[2], tail_collective=c[3]),
            state_stamp=tm(t_ns), state_step=k)

    for k in range(BAG_N):
        t_ns = k * (10**9 // BAG_RATE_HZ)
        put('/heli/state', t_ns, state(k, t_ns, None))
        if k == SKIPPED_STEP:
            continue
        if with_estimate:
            put('/heli/state_estimate', t_ns, state(k, t_ns, off))
        put('/heli/attitude_setpoint', t_ns, T_['interfaces_pkg/msg/AttitudeSetpoint'](
            header=T_['std_msgs/msg/Header'](stamp=tm(t_ns), frame_id='ned'), roll=0.0,
            pitch=0.0, yaw=math.radians(179.9), rate=v3(0, 0, 0), acceleration=v3(0, 0, 0),
            collective=0.1, state_stamp=tm(t_ns), state_step=k))
        if k == 50:  # a repeated answer: the last one counts
            put('/heli/rotor_cmd', t_ns, rotor(k, t_ns, (0.3, 0.0, 0.0, 0.3)))
        put('/heli/rotor_cmd', t_ns, rotor(k, t_ns, cmd[k]))
    w.close()


def _raw_commands(bag):
    """Independent of load_run: the last command of each state step and its state's stamp."""
    from rosbags.highlevel import AnyReader

    from heli_sim_pkg.recording.bag import make_typestore
    cmds, stamps = {}, {}
    with AnyReader([bag], default_typestore=make_typestore()) as reader:
        for conn, _t, raw in reader.messages():
            if conn.topic == '/heli/rotor_cmd':
                m = reader.deserialize(raw, conn.msgtype)
                i = m.inputs
                cmds[m.state_step] = (i.collective, i.lon_cyclic, i.lat_cyclic,
                                      i.tail_collective)
            elif conn.topic == '/heli/state':
                m = reader.deserialize(raw, conn.msgtype)
                stamps[m.step] = m.header.stamp.sec + 1e-9 * m.header.stamp.nanosec
    steps = sorted(cmds)
    return np.array([stamps[s] for s in steps]), np.array([cmds[s] for s in steps])


def _by_hand(t, u, lower, upper, rate):
    """tv, at-limit, at-rate-limit and > 10 Hz share by plain numpy (rfft of a periodic Hann)."""
    tv = np.sum(np.abs(np.diff(u))) / (t[-1] - t[0])
    tol = 1e-3 * (upper - lower)
    at_lim = np.mean((u <= lower + tol) | (u >= upper - tol))
    at_rate = np.mean(np.abs(np.diff(u)) / np.diff(t) >= rate * (1 - 1e-9))
    dt = 1.0 / BAG_RATE_HZ
    n = int(round((t[-1] - t[0]) / dt)) + 1
    x = np.interp(t[0] + dt * np.arange(n), t, u)  # across the skipped step
    x = x - x.mean()
    win = 0.5 - 0.5 * np.cos(2 * math.pi * np.arange(n) / n)
    p = np.abs(np.fft.rfft(win * x)) ** 2
    p[1:(n + 1) // 2] *= 2  # one-sided (the Nyquist bin of an even n is not doubled)
    f = np.fft.rfftfreq(n, dt)
    hf = p[f > 10.0 * (1 + 1e-9)].sum() / p.sum()
    return {'tv_per_s': tv, 'at_limit_fraction': at_lim, 'at_rate_limit_fraction': at_rate,
            'hf_power_fraction': hf}


@pytest.fixture(scope='module')
def activity_bag(tmp_path_factory):
    d = tmp_path_factory.mktemp('activity')
    _write_activity_bag(d / 'est')
    return d / 'est'


def test_activity_from_a_bag_equals_a_recomputation_from_the_raw_messages(activity_bag,
                                                                          tmp_path):
    from heli_sim_pkg.analysis import analyze
    from heli_sim_pkg.aircraft.profile import load_profile
    from heli_sim_pkg.plant import load_params
    result = analyze([activity_bag], tmp_path / 'out')
    m = json.loads((tmp_path / 'out' / 'metrics.json').read_text())
    assert m == json.loads(json.dumps(result['metrics'][0]))
    act = m['command_activity']
    t, cmd = _raw_commands(activity_bag)
    assert len(t) == BAG_N - 1 and cmd[50][0] != 0.3  # the skipped step; the last repeat
    p = load_params()
    servo = load_profile('realistic').servos
    lower = (p.collective_min_rad, -p.lon_cyclic_max_rad, -p.lat_cyclic_max_rad,
             p.tail_collective_min_rad)
    upper = (p.collective_max_rad, p.lon_cyclic_max_rad, p.lat_cyclic_max_rad,
             p.tail_collective_max_rad)
    rate = (servo['swashplate'].rate_limit_rad_s,) * 3 + (servo['tail'].rate_limit_rad_s,)
    assert [act['rate_limit_rad_s'][c] for c in CHANNELS] == list(rate)
    assert act['rate_limit_source'].startswith('profile realistic servos')
    duration = BAG_N / BAG_RATE_HZ
    spans = {'run': (0.0, math.inf), 'evaluation': (0.25, 1.75),
             'disturbance': (0.5, 1.5), 'late': (1.5, duration)}
    for span, (a, b) in spans.items():
        got = act['run'] if span == 'run' else act['windows'][span]
        sel = (t >= a) & (t < b)
        for i, ch in enumerate(CHANNELS):
            want = _by_hand(t[sel], cmd[sel, i], lower[i], upper[i], rate[i])
            for key, v in want.items():
                assert got[ch][key] == pytest.approx(v, rel=1e-9, abs=1e-12), (span, ch, key)
    # the signals are what they were built to be
    assert act['run']['lon']['at_limit_fraction'] == 1.0
    assert act['run']['lat']['hf_power_fraction'] > 0.05
    assert act['run']['collective']['hf_power_fraction'] < 1e-6


def test_activity_bag_estimation_error_figures_and_report(activity_bag, tmp_path):
    from heli_sim_pkg.analysis import analyze, load_run
    run = load_run(activity_bag)
    assert run.state_estimate is not None and SKIPPED_STEP not in run.state_estimate['step']
    result = analyze([activity_bag], tmp_path / 'out')
    est = result['metrics'][0]['estimation_error']
    _t, _cmd, off = _bag_signals()
    k = np.arange(BAG_N)
    t = k / BAG_RATE_HZ
    groups = {'position_m': (('x', 'y', 'z'), ('x', 'y', 'z'), 1.0),
              'velocity_m_s': (('vx', 'vy', 'vz'), ('x', 'y', 'z'), 1.0),
              'attitude_deg': (('roll', 'pitch', 'yaw'), ('roll', 'pitch', 'yaw'), 180 / math.pi),
              'rates_deg_s': (('p', 'q', 'r'), ('p', 'q', 'r'), 180 / math.pi)}
    for span, (a, b) in {'evaluation': (0.25, 1.75), 'late': (1.5, 2.0)}.items():
        e = est if span == 'evaluation' else est['windows'][span]
        sel = (t >= a) & (t < b) & (k != SKIPPED_STEP)
        assert e['samples'] == sel.sum()
        for g, (cols, axes, scale) in groups.items():
            for col, ax in zip(cols, axes):
                x = scale * off[col][sel]
                assert e[g]['rms'][ax] == pytest.approx(np.sqrt(np.mean(x ** 2)), rel=1e-6,
                                                        abs=1e-9), (span, g, ax)
                assert e[g]['max_abs'][ax] == pytest.approx(np.max(np.abs(x)), rel=1e-6,
                                                            abs=1e-9), (span, g, ax)
    names = {p.name for p in result['figures']}
    assert {'commands.png', 'effort_vs_error.png', 'estimate_vs_truth.png',
            'estimation_error.png'} <= names
    for p in result['figures']:
        assert p.stat().st_size > 10_000, p
    report = (tmp_path / 'out' / 'report.md').read_text()
    assert '## Effort beside error' in report and '## Estimation error' in report
    act = result['metrics'][0]['command_activity']
    tv = ' / '.join(f"{act['windows']['evaluation'][c]['tv_per_s']:.3g}" for c in CHANNELS)
    row = next(line for line in report.splitlines() if line.startswith('| evaluation | smc |'))
    assert tv in row and '| 100.0 |' not in row and ' / 100.0 / ' in row  # lon at its limits


def test_activity_bag_without_estimate_still_analyses(tmp_path):
    from heli_sim_pkg.analysis import analyze
    _write_activity_bag(tmp_path / 'old', with_estimate=False, profile='ideal')
    result = analyze([tmp_path / 'old'], tmp_path / 'out')
    m = result['metrics'][0]
    assert m['estimation_error'] is None
    assert m['command_activity']['rate_limit_source'] == (
        'profile realistic servos (profile ideal has ideal actuators)')
    names = {p.name for p in result['figures']}
    assert 'commands.png' in names and 'estimate_vs_truth.png' not in names
    assert '## Estimation error' not in (tmp_path / 'out' / 'report.md').read_text()


def test_activity_bag_ideal_estimate_equal_to_truth_is_said_not_plotted(tmp_path,
                                                                        monkeypatch):
    from heli_sim_pkg.analysis import analyze
    monkeypatch.setattr(sys.modules[__name__], '_bag_signals', _no_offsets)
    _write_activity_bag(tmp_path / 'ideal', profile='ideal')
    result = analyze([tmp_path / 'ideal'], tmp_path / 'out')
    est = result['metrics'][0]['estimation_error']
    assert est['identical_to_truth'] is True
    assert est['attitude_deg']['rms'] == {'roll': 0.0, 'pitch': 0.0, 'yaw': 0.0}
    names = {p.name for p in result['figures']}
    assert 'estimate_vs_truth.png' not in names and 'commands.png' in names
    report = (tmp_path / 'out' / 'report.md').read_text()
    assert 'Estimate = truth bit for bit on every step (ideal sensing' in report
    assert '| evaluation | smc | rms |' not in report


_ORIGINAL_SIGNALS = _bag_signals


def _no_offsets():
    t, cmd, off = _ORIGINAL_SIGNALS()
    return t, cmd, {k: 0.0 * v for k, v in off.items()}


# --- pinned (issue 24: survivors of the sampled mutation run of the analysis target)

def test_the_default_limit_tolerance_is_a_share_of_the_travel_width_not_of_its_sum():
    """Travel [0.1, 0.3]: the default tolerance is 1e-3 x 0.2 = 2e-4 rad (x (0.1 + 0.3) would be
    4e-4): a sample 3e-4 inside the upper limit is not at the limit, one 1e-4 inside is."""
    t = np.arange(4) * 0.01
    u = np.array([0.2, 0.3 - 3e-4, 0.2, 0.2])
    assert activity.channel_activity(t, u, 0.1, 0.3, None)['at_limit_fraction'] == 0.0
    u[1] = 0.3 - 1e-4
    assert activity.channel_activity(t, u, 0.1, 0.3, None)['at_limit_fraction'] == 0.25


def test_without_a_rate_limit_the_rate_fraction_is_none():
    t = np.arange(5) * 0.01
    out = activity.channel_activity(t, np.array([0.0, 0.1, 0.0, 0.1, 0.0]), -1.0, 1.0, None)
    assert out['at_rate_limit_fraction'] is None and out['tv_per_s'] == pytest.approx(10.0)


def test_a_gap_in_a_run_that_does_not_start_at_zero_is_regridded_on_its_own_span():
    """Non-uniform stamps from t = 5 s (a command missing from a bag): the grid covers 5 .. 5.09 s
    at the median step, 10 samples, whatever the start time."""
    t = 5.0 + np.array([0, 1, 2, 3, 5, 6, 7, 8, 9]) * 0.01
    u = np.arange(len(t), dtype=float)
    grid_u, fs = activity._uniform(t, u)
    assert len(grid_u) == 10 and fs == pytest.approx(100.0)
    np.testing.assert_allclose(grid_u, np.interp(5.0 + np.arange(10) * 0.01, t, u))


def test_command_activity_errors_name_the_argument():
    t = np.arange(5) * 0.01
    cmd = np.zeros((5, 4))
    lo, up = (-1.0,) * 4, (1.0,) * 4
    with pytest.raises(ValueError, match=r'^t_s: expected a 1-D array, got shape \(5, 1\)$'):
        activity.command_activity(t[:, None], cmd, lo, up, None)
    with pytest.raises(ValueError, match=r'^rate_limit_rad_s: lat: must be > 0'):
        activity.command_activity(t, cmd, lo, up, (1.0, 1.0, -1.0, 1.0))
    with pytest.raises(ValueError, match=r'^rate_limit_rad_s: expected 4 values .* got 3$'):
        activity.command_activity(t, cmd, lo, up, (1.0, 1.0, 1.0))
