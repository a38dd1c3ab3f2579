"""Offline analysis on synthetic bags with known errors: metrics, windows, figures, report, errors."""
import json
import math
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import yaml

from heli_sim_pkg.analysis import BagError, analyze, compute_metrics, load_run
from heli_sim_pkg.recording.bag import GRAPH_TOPICS, SplitBagWriter, make_typestore

WS = Path(__file__).resolve().parents[2]
STORE = make_typestore()
T = STORE.types
RATE_HZ = 100
N_STEPS = 400  # 4 s
WINDOWS = {'disturbance': [1.0, 2.0], 'late': [3.0, 'end']}


def _time(t_ns):
    return T['builtin_interfaces/msg/Time'](sec=t_ns // 10**9, nanosec=t_ns % 10**9)


def _header(t_ns):
    return T['std_msgs/msg/Header'](stamp=_time(t_ns), frame_id='ned')


def _v3(x=0.0, y=0.0, z=0.0):
    return T['geometry_msgs/msg/Vector3'](x=float(x), y=float(y), z=float(z))


def truth(controller, attitude_mode=False):
    """The known signals (seeded): state, setpoint, reference per step (rad, m)."""
    rng = np.random.default_rng(1 if controller == 'smc' else 2)
    k = np.arange(N_STEPS)
    scale = 1.0 if controller == 'smc' else 0.2
    att = {'roll': 0.05 + 0.01 * np.sin(k / 7.0), 'pitch': -0.02 + 0 * k,
           'yaw': np.full(N_STEPS, math.radians(179.0))}
    sp = {'roll': att['roll'] - scale * 0.01 * rng.standard_normal(N_STEPS),
          'pitch': att['pitch'] - scale * 0.003 * rng.standard_normal(N_STEPS),
          'yaw': np.full(N_STEPS, math.radians(-179.0))}  # error +358 deg wraps to -2 deg
    pos = {'x': 0.1 * k, 'y': np.cos(k / 50.0), 'z': -10.0 - 0.01 * k}
    ref = {a: pos[a] - scale * rng.standard_normal(N_STEPS) for a in pos}
    return {'att': att, 'sp': sp, 'pos': pos, 'ref': ref, 'attitude_mode': attitude_mode}


def make_bag(path, controller='feso_smc', storage='mcap', run_info=True, status=True,
             skip_topics=(), attitude_mode=False, scenario_mode='trajectory', split=1.0,
             store=None):
    """Write a synthetic bag of the graph; return the truth dict. ``store``: the typestore
    whose message definitions the bag carries (default: today's)."""
    STORE = store or globals()['STORE']
    T = STORE.types
    tr = truth(controller, attitude_mode)
    topics = {t: typ for t, typ in GRAPH_TOPICS.items() if t not in skip_topics}
    w = SplitBagWriter(path, storage=storage, split_duration_s=split, topics=topics,
                       typestore=STORE)
    hs = T['interfaces_pkg/msg/HeliState']
    # a bag of a store before issue 22 F has no acceleration_ground
    acc = ({'acceleration_ground': _v3(0.2, -0.1, 0.05)}
           if 'acceleration_ground' in hs.__dataclass_fields__ else {})

    def put(topic, t_ns, msg):
        if topic in topics:
            w.write(topic, t_ns, bytes(STORE.serialize_cdr(msg, GRAPH_TOPICS[topic])))

    if run_info:
        scenario = {'name': 'synthetic', 'duration_s': N_STEPS / RATE_HZ, 'mode': scenario_mode,
                    'windows': dict(WINDOWS), 'evaluation': [0.5, 3.5],
                    'disturbances': [{'type': 'pulse', 'start_s': 1.0, 'width_s': 0.5},
                                     {'type': 'payload_step', 'start_s': 3.0}]}
        put('/heli/run_info', 0, T['std_msgs/msg/String'](data=json.dumps(
            {'scenario': scenario, 'controller': controller, 'mode': 'lockstep'})))
    steps = list(range(N_STEPS))
    steps.insert(10, 9)  # a repeated state: analysed once
    for k in steps:
        t_ns = k * (10**9 // RATE_HZ)
        a, p = tr['att'], tr['pos']
        rin = T['interfaces_pkg/msg/RotorInputs'](collective=0.1, lon_cyclic=0.0, lat_cyclic=0.0,
                                                  tail_collective=0.0)
        put('/heli/state', t_ns, T['interfaces_pkg/msg/HeliState'](
            header=_header(t_ns), step=k, position=_v3(p['x'][k], p['y'][k], p['z'][k]),
            velocity_body=_v3(), velocity_ground=_v3(), roll=a['roll'][k], pitch=a['pitch'][k],
            yaw=a['yaw'][k], angular_velocity=_v3(0.01, 0.0, 0.0), flap_lon=0.0, flap_lat=0.0,
            mass=30.0, inertia=_v3(0.51, 1.2, 1.3), applied_inputs=rin, **acc))
        put('/clock', t_ns, T['rosgraph_msgs/msg/Clock'](clock=_time(t_ns)))
        if k == 20:
            continue  # step 20 has no answers: excluded from the errors
        s = tr['sp']
        put('/heli/attitude_setpoint', t_ns, T['interfaces_pkg/msg/AttitudeSetpoint'](
            header=_header(t_ns), roll=s['roll'][k], pitch=s['pitch'][k], yaw=s['yaw'][k],
            rate=_v3(), acceleration=_v3(), collective=0.1, state_stamp=_time(t_ns),
            state_step=k))
        r = tr['ref']
        put('/heli/reference', t_ns, T['interfaces_pkg/msg/TrajectoryReference'](
            header=_header(t_ns), position=_v3(r['x'][k], r['y'][k], r['z'][k]),
            velocity=_v3(), acceleration=_v3(), yaw=0.0, yaw_rate=0.0, yaw_acceleration=0.0,
            attitude_mode=attitude_mode, attitude=_v3(), attitude_rate=_v3(),
            attitude_acceleration=_v3(), state_stamp=_time(t_ns), state_step=k))
        chans = [T['interfaces_pkg/msg/ObserverChannel'](
            name=n, reference=0.0, measurement=float(a[n][k]),
            x1_hat=float(a[n][k]) + 1e-3 if controller != 'smc' else math.nan,
            x2_hat=0.0, x3_hat=1.0, beta1=100.0 + k, beta2=200.0, beta3=300.0, s=0.0, u=0.0)
            for n in ('roll', 'pitch', 'yaw')]
        put('/heli/observer/attitude', t_ns, T['interfaces_pkg/msg/ObserverState'](
            header=_header(t_ns), controller_type=controller, channels=chans, fault_count=0,
            state_stamp=_time(t_ns), state_step=k))
        if status and k % 100 == 0:
            put('/heli/sim_status', t_ns, T['std_msgs/msg/String'](data=json.dumps(
                {'step': k, 'sim_time_s': k / RATE_HZ, 'wall_time_s': k / 50.0,
                 'realtime_factor': 0.5, 'missed_commands': k // 100, 'late_commands': 0,
                 'rejected_commands': 1, 'finished': False, 'error': None})))
    w.close()
    return tr


def expected_errors(tr, start_s, end_s):
    """Independent recomputation of the four error dicts over [start_s, end_s)."""
    t = np.arange(N_STEPS) / RATE_HZ
    m = (t >= start_s) & (t < end_s) & (np.arange(N_STEPS) != 20)
    out = {}
    e_att = {ax: np.degrees(tr['att'][ax] - tr['sp'][ax]) for ax in ('roll', 'pitch', 'yaw')}
    e_att['yaw'] = (e_att['yaw'] + 180.0) % 360.0 - 180.0
    out['attitude_max_abs_error_deg'] = {a: np.abs(e[m]).max() for a, e in e_att.items()}
    out['attitude_rms_error_deg'] = {a: np.sqrt(np.mean(e[m] ** 2)) for a, e in e_att.items()}
    e_pos = {ax: tr['pos'][ax] - tr['ref'][ax] for ax in ('x', 'y', 'z')}
    out['position_max_abs_error_m'] = {a: np.abs(e[m]).max() for a, e in e_pos.items()}
    out['position_rms_error_m'] = {a: np.sqrt(np.mean(e[m] ** 2)) for a, e in e_pos.items()}
    return out, int(m.sum())


def _assert_errors(got, want):
    for key, axes in want.items():
        for ax, v in axes.items():
            assert got[key][ax] == pytest.approx(v, rel=1e-9, abs=1e-12), (key, ax)


@pytest.fixture(scope='module')
def two_bags(tmp_path_factory):
    d = tmp_path_factory.mktemp('bags')
    tr_smc = make_bag(d / 'smc', 'smc', storage='sqlite3')
    tr_feso = make_bag(d / 'feso', 'feso_smc', storage='mcap')
    return d, tr_smc, tr_feso


@pytest.mark.parametrize('which', ['smc', 'feso'])
def test_analysis_metrics_match_independent_recomputation(two_bags, which):
    d, tr_smc, tr_feso = two_bags
    tr = tr_smc if which == 'smc' else tr_feso
    run = load_run(d / which)
    assert len(run.state['step']) == N_STEPS  # repeated state counted once
    m = compute_metrics(run)
    assert m['scenario'] == 'synthetic' and m['mode'] == 'lockstep'
    assert m['controller'] == ('smc' if which == 'smc' else 'feso_smc')
    assert m['evaluation'] == [0.5, 3.5]
    want, n = expected_errors(tr, 0.5, 3.5)
    _assert_errors(m, want)
    assert m['attitude_samples'] == n == m['position_samples']
    assert m['attitude_max_abs_error_deg']['yaw'] == pytest.approx(2.0)  # wrapped
    # sim_status: the LAST message
    assert m['sim_time_s'] == 3.0 and m['wall_time_s'] == 6.0 and m['realtime_factor'] == 0.5
    assert m['missed_commands'] == 3 and m['rejected_commands'] == 1 and m['error'] is None
    for name, (start, end) in WINDOWS.items():
        end = N_STEPS / RATE_HZ if end == 'end' else end
        want, n = expected_errors(tr, start, end)
        _assert_errors(m['windows'][name], want)
        assert m['windows'][name]['attitude_samples'] == n
    json.dumps(m)  # serialisable


def _store_before_22f():
    """A typestore whose HeliState is the definition before issue 22 F (no acceleration_ground),
    as a bag recorded then carries it."""
    from rosbags.typesys import Stores, get_types_from_msg, get_typestore

    from heli_sim_pkg.recording.bag import INTERFACE_MSGS, interfaces_msg_dir
    store = get_typestore(Stores.ROS2_JAZZY)
    types = {}
    for name in INTERFACE_MSGS:
        text = (interfaces_msg_dir() / f'{name}.msg').read_text(encoding='utf8')
        if name == 'HeliState':
            assert 'geometry_msgs/Vector3 acceleration_ground' in text
            text = text.replace('geometry_msgs/Vector3 acceleration_ground', '')
        types.update(get_types_from_msg(text, f'interfaces_pkg/msg/{name}'))
    store.register(types)
    return store


def test_a_bag_recorded_before_the_acceleration_field_still_reads(tmp_path, two_bags):
    """A bag whose HeliState has no acceleration_ground (its own definition, before issue 22 F)
    reads: the same metrics as today's bag of the same signals, the acceleration columns NaN;
    today's bag carries the field."""
    d, _tr_smc, _tr_feso = two_bags
    make_bag(tmp_path / 'old', 'feso_smc', storage='mcap', store=_store_before_22f())
    old, new = load_run(tmp_path / 'old'), load_run(d / 'feso')
    assert np.all(np.isnan(old.state['ax'])) and np.all(new.state['ax'] == 0.2)
    assert np.all(new.state['az'] == 0.05)
    mo, mn = compute_metrics(old), compute_metrics(new)
    for key in ('attitude_rms_error_deg', 'position_rms_error_m', 'position_max_abs_error_m'):
        assert mo[key] == mn[key], key


def test_analysis_observers_and_tables_keyed_by_step(two_bags):
    d, _tr, _ = two_bags
    run = load_run(d / 'feso')
    ch = run.observers['attitude']['channels']['roll']
    assert list(ch['step'][:3]) == [0, 1, 2] and 20 not in ch['step']
    assert ch['beta1'][5] == 105.0
    assert run.observers['attitude']['controller_type'] == 'feso_smc'
    assert 20 not in run.setpoint['step'] and len(run.setpoint['step']) == N_STEPS - 1


def test_analysis_figures_and_report_for_two_bags(two_bags, tmp_path):
    d, _, _ = two_bags
    result = analyze([d / 'smc', d / 'feso'], tmp_path / 'out')
    names = {p.name for p in result['figures']}
    assert {'attitude.png', 'attitude_error.png', 'observer_roll.png', 'observer_pitch.png',
            'observer_yaw.png', 'beta.png', 'trajectory_3d.png', 'position_error.png'} <= names
    for p in result['figures']:
        assert p.stat().st_size > 10_000, p
    report = (tmp_path / 'out' / 'report.md').read_text()
    assert '| metric | smc | feso_smc | FESO/SMC |' in report
    smc, feso = result['metrics']
    row = next(line for line in report.splitlines()
               if line.startswith('| attitude_rms_error_deg.roll |'))
    cells = [c.strip() for c in row.strip('|').split('|')]
    a, b = smc['attitude_rms_error_deg']['roll'], feso['attitude_rms_error_deg']['roll']
    assert float(cells[1]) == pytest.approx(a, rel=1e-3)
    assert float(cells[3]) == pytest.approx(b / a, rel=1e-3)
    assert b / a < 0.5  # the synthetic FESO run has 1/5 of the noise
    assert '| disturbance: position_rms_error_m.y |' in report
    assert '![attitude](attitude.png)' in report
    combined = json.loads((tmp_path / 'out' / 'metrics.json').read_text())
    assert [r['controller'] for r in combined['runs']] == ['smc', 'feso_smc']
    assert (tmp_path / 'out' / 'metrics_smc.json').is_file()


def test_analysis_attitude_mode_has_null_position_metrics(tmp_path):
    make_bag(tmp_path / 'att', attitude_mode=True, scenario_mode='attitude')
    m = compute_metrics(load_run(tmp_path / 'att'))
    assert m['position_max_abs_error_m'] is None and m['position_rms_error_m'] is None
    assert m['attitude_rms_error_deg']['roll'] > 0
    assert m['windows']['late']['position_rms_error_m'] is None


def test_analysis_without_run_info_uses_whole_run_or_scenario(tmp_path):
    make_bag(tmp_path / 'bare', run_info=False, status=False)
    run = load_run(tmp_path / 'bare')
    assert run.controller == 'feso_smc'  # from the observer
    m = compute_metrics(run)
    assert m['evaluation'] == [0.0, pytest.approx(N_STEPS / RATE_HZ)]
    assert m['windows'] == {} and m['wall_time_s'] is None and m['missed_commands'] is None
    assert m['attitude_samples'] == N_STEPS - 1
    sc = {'name': 'given', 'duration_s': 4.0, 'windows': {'w': [1.0, 2.0]}}
    m2 = compute_metrics(load_run(tmp_path / 'bare', scenario=sc))
    assert m2['scenario'] == 'given' and m2['windows']['w']['attitude_samples'] == 100


def test_analysis_cli_writes_outputs_and_fails_cleanly(tmp_path, two_bags):
    d, _, _ = two_bags
    cli = [sys.executable, str(WS / 'scripts' / 'analyze_bag.py')]
    ok = subprocess.run(cli + [str(d / 'feso'), '--out', str(tmp_path / 'o')],
                        capture_output=True, text=True, timeout=60)
    assert ok.returncode == 0, ok.stderr
    m = json.loads((tmp_path / 'o' / 'metrics.json').read_text())
    assert m['controller'] == 'feso_smc'
    bad = subprocess.run(cli + [str(tmp_path / 'nope'), '--out', str(tmp_path / 'o2')],
                         capture_output=True, text=True, timeout=60)
    assert bad.returncode == 2 and 'nope: the bag directory does not exist' in bad.stderr


def _truncate(bag):
    f = sorted(bag.glob('*.mcap'))[0]
    data = f.read_bytes()
    f.write_bytes(data[:len(data) // 2])


def test_analysis_bag_errors(tmp_path):
    with pytest.raises(BagError, match='missing: the bag directory does not exist'):
        load_run(tmp_path / 'missing')
    (tmp_path / 'nometa').mkdir()
    with pytest.raises(BagError, match='nometa: no metadata.yaml'):
        load_run(tmp_path / 'nometa')
    make_bag(tmp_path / 'trunc')
    _truncate(tmp_path / 'trunc')
    # a truncated file no longer refuses the bag: what is readable is analysed, the file named
    # (issue 13; docs/recording.md)
    from heli_sim_pkg.analysis.run import DamagedBagWarning
    with pytest.warns(DamagedBagWarning, match='trunc_0.mcap'):
        load_run(tmp_path / 'trunc')
    make_bag(tmp_path / 'nostate', skip_topics=('/heli/state',))
    with pytest.raises(BagError, match='nostate: /heli/state: required topic is missing'):
        load_run(tmp_path / 'nostate')
    make_bag(tmp_path / 'nosp', skip_topics=('/heli/attitude_setpoint',))
    with pytest.raises(BagError, match='nosp: /heli/attitude_setpoint: missing'):
        compute_metrics(load_run(tmp_path / 'nosp'))
    make_bag(tmp_path / 'noref', skip_topics=('/heli/reference',))
    with pytest.raises(BagError, match='noref: /heli/reference: missing'):
        compute_metrics(load_run(tmp_path / 'noref'))
    # a known topic with the wrong type
    w = SplitBagWriter(tmp_path / 'wrong', topics={'/heli/state': 'std_msgs/msg/String'},
                       typestore=STORE)
    w.write('/heli/state', 0, bytes(STORE.serialize_cdr(T['std_msgs/msg/String'](data='x'),
                                                        'std_msgs/msg/String')))
    w.close()
    with pytest.raises(BagError, match='wrong: /heli/state: has type std_msgs/msg/String, '
                                       'expected interfaces_pkg/msg/HeliState'):
        load_run(tmp_path / 'wrong')
    # metadata that is not YAML of a bag
    make_bag(tmp_path / 'badmeta')
    (tmp_path / 'badmeta' / 'metadata.yaml').write_text(yaml.safe_dump({'x': 1}))
    with pytest.raises(BagError, match='badmeta: cannot read the bag'):
        load_run(tmp_path / 'badmeta')
