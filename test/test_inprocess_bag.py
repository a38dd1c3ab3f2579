"""An in-process run recorded to a bag: the graph's topics, values as in the run, analysable."""
import json
import pathlib
import subprocess
import sys

import numpy as np
import yaml
from rclpy.serialization import deserialize_message
from rosbags.highlevel import AnyReader

from heli_sim_pkg.recording.bag import make_typestore
from heli_sim_pkg.run.inprocess_bag import run_to_bag
from interfaces_pkg.msg import AttitudeSetpoint, HeliState

WS = pathlib.Path(__file__).resolve().parents[1]


def test_inprocess_bag_has_the_graph_topics_and_the_run_values(tmp_path):
    doc = {'name': 'ip_bag', 'description': 'in-process bag test', 'duration_s': 0.5,
           'mode': 'attitude', 'trajectory': {'type': 'attitude_step', 'target_deg': [5.0, 5.0, 5.0]},
           'disturbances': [{'type': 'pulse', 'start_s': 0.2, 'width_s': 0.1, 'moment_nm': 10.0,
                             'axes': ['x']}],
           'initial_state': {'position_ned': [0.0, 0.0, -10.0], 'yaw_deg': 0.0}, 'gains': 'table5',
           'windows': {'disturbance': [0.2, 'end']}}
    scenario = tmp_path / 'ip_bag.yaml'
    scenario.write_text(yaml.safe_dump(doc))
    bag = tmp_path / 'bag'
    result = run_to_bag(str(scenario), 'feso_smc', bag)
    topics = {}
    with AnyReader([bag], default_typestore=make_typestore()) as reader:
        for conn, _t, raw in reader.messages():
            topics.setdefault(conn.topic, []).append(bytes(raw))
    for topic in ('/heli/state', '/heli/odom', '/clock', '/heli/reference', '/heli/disturbance',
                  '/heli/attitude_setpoint', '/heli/rotor_cmd', '/heli/observer/position',
                  '/heli/observer/attitude'):
        assert len(topics[topic]) == 101, topic
    assert len(topics['/heli/run_info']) == 1 and len(topics['/heli/sim_status']) == 1
    states = [deserialize_message(r, HeliState) for r in topics['/heli/state']]
    np.testing.assert_array_equal([(m.roll, m.pitch, m.yaw) for m in states], result.euler_rad)
    sps = [deserialize_message(r, AttitudeSetpoint) for r in topics['/heli/attitude_setpoint']]
    assert [m.state_step for m in sps] == list(range(101))
    np.testing.assert_array_equal([(m.roll, m.pitch, m.yaw) for m in sps], result.setpoint[:, :3])

    out = tmp_path / 'analysis'
    res = subprocess.run([sys.executable, str(WS / 'scripts' / 'analyze_bag.py'), str(bag), '--out',
                          str(out)], capture_output=True, text=True)
    assert res.returncode == 0, res.stderr
    metrics = json.loads((out / 'metrics.json').read_text())
    err = np.degrees(result.euler_rad - result.setpoint[:, :3])
    win = (result.t_s >= 0.2) & (result.t_s < 0.5)  # windows are half-open (docs/analysis.md)
    got = metrics['windows']['disturbance']['attitude_max_abs_error_deg']
    for i, axis in enumerate(('roll', 'pitch', 'yaw')):
        assert abs(got[axis] - np.max(np.abs(err[win, i]))) < 1e-9, axis


def same(a, b, path=''):
    """a == b for nested dicts of floats, NaN equal to NaN (the engine's 'no step' value); the
    path of the first difference in the assertion."""
    if isinstance(a, dict) and isinstance(b, dict):
        assert sorted(a) == sorted(b), (path, sorted(a), sorted(b))
        for k in a:
            same(a[k], b[k], f'{path}.{k}')
    elif isinstance(a, float) and isinstance(b, float) and np.isnan(a) and np.isnan(b):
        pass
    else:
        assert a == b, (path, a, b)


def test_one_metrics_engine_a_run_and_its_bag_give_the_same_metrics(tmp_path):
    """Position and attitude errors of a trajectory run with a window starting mid-run: the
    run's own metrics (RunResult.metrics, the campaigns' numbers) and those of its bag
    (bag_tracking_stats, the numbers behind metrics.json) are equal bit for bit, the command
    activity too, and metrics.json carries the same max/RMS. Tolerance 0: the bag holds the run's
    float64 values, time is integer ns * 1e-9 on both sides, and one engine computes both."""
    from heli_sim_pkg.analysis import bag_tracking_stats, compute_metrics, load_run
    doc = {'name': 'ip_metrics', 'description': 'metrics engine test', 'duration_s': 1.5,
           'mode': 'trajectory',
           'trajectory': {'type': 'figure8_climb', 'size_x_m': 40.0, 'size_y_m': 20.0,
                          'period_s': 40.0, 'climb_rate_m_s': 0.3, 'ramp_s': 0.5,
                          'yaw_mode': 'fixed', 'yaw_deg': 170.0},
           'disturbances': [{'type': 'pulse', 'start_s': 0.3, 'width_s': 0.4, 'moment_nm': 10.0,
                             'axes': ['x', 'y', 'z']}],
           'initial_state': {'position_ned': [0.0, 0.0, -10.0], 'yaw_deg': 170.0},
           'gains': 'tuned6', 'seed': 0,
           'windows': {'disturbance': [0.3, 1.05], 'late': [1.0, 'end']}}
    scenario = tmp_path / 'ip_metrics.yaml'
    scenario.write_text(yaml.safe_dump(doc))
    result = run_to_bag(str(scenario), 'feso_smc', tmp_path / 'bag')
    assert result.diverged is None and 'position_m' in result.metrics['evaluation']
    run = load_run(tmp_path / 'bag')
    same(bag_tracking_stats(run), result.metrics)
    m = compute_metrics(run)
    same(m['command_activity'], result.command_activity)
    for win, got in (('evaluation', m), ('late', m['windows']['late'])):
        for key, err, stat in (('attitude_max_abs_error_deg', 'attitude_deg', 'max_abs'),
                               ('position_rms_error_m', 'position_m', 'rms')):
            want = {ax: v[stat] for ax, v in result.metrics[win][err].items()}
            assert got[key] == want, (win, key)
