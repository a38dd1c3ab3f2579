"""The second airframe's disturbance-load rule in the node graph (issue 26): a moment pulse written
for the ALIGN reaches heli_sim from the ``disturbance`` node scaled once, axis by axis, by the
inertia ratio (aircraft file ``disturbance_loads``), the values the in-process run applies, and the
graph run's states are the in-process run's, sample for sample.
"""
import pathlib
import subprocess

import numpy as np
import pytest
import yaml
from rclpy.serialization import deserialize_message
from rosbags.highlevel import AnyReader

from heli_sim_pkg.plant import aircraft_file, load_params
from heli_sim_pkg.recording.bag import make_typestore
from heli_sim_pkg.run.inprocess import run_scenario
from heli_sim_pkg.world.scenario import load_scenario
from interfaces_pkg.msg import Disturbance, HeliState

WS = pathlib.Path(__file__).resolve().parents[1]
RUN = WS / 'scripts' / 'run_experiment.sh'

PULSE = {
    'name': 'ap_pulse_graph',
    'description': 'graph test: 5 deg attitude hold on the second airframe with a 10 N m pulse',
    'duration_s': 0.8, 'mode': 'attitude',
    'trajectory': {'type': 'attitude_step', 'target_deg': [5.0, 5.0, 5.0]},
    'disturbances': [{'type': 'pulse', 'start_s': 0.3, 'width_s': 0.3, 'moment_nm': 10.0,
                      'force_n': 20.0, 'axes': ['x', 'y', 'z']}],
    'initial_state': {'position_ned': [0.0, 0.0, -10.0], 'yaw_deg': 0.0},
    'gains': 'tuned5ap', 'plant': {'aircraft': 'ardupilot_sitl_heli'}, 'seed': 0,
}


def _messages(bag_dir, topic, cls):
    out = []
    with AnyReader([pathlib.Path(bag_dir)], default_typestore=make_typestore()) as reader:
        for conn, _t, raw in reader.messages():
            if conn.topic == topic:
                out.append(deserialize_message(bytes(raw), cls))
    return out


def test_the_graph_flies_the_scaled_pulse_the_in_process_run_flies(ros_env, tmp_path):
    scenario = tmp_path / 'ap_pulse_graph.yaml'
    scenario.write_text(yaml.safe_dump(PULSE))
    out = tmp_path / 'g'
    proc = subprocess.run(['bash', str(RUN), '--scenario', str(scenario), '--controller', 'smc',
                           '--out', str(out), '--no-analysis', '--run-id', 'apload'],
                          env=ros_env, capture_output=True, text=True, timeout=300)
    assert proc.returncode == 0, proc.stdout + proc.stderr
    ap, al = load_params(aircraft_file('ardupilot_sitl_heli')), load_params()
    want_m = [10.0 * a / b for a, b in zip(ap.inertia_diag_kg_m2, al.inertia_diag_kg_m2)]
    want_f = 20.0 * ap.mass_kg / al.mass_kg
    dist = _messages(out / 'bag', '/heli/disturbance', Disturbance)
    on = [d for d in dist if d.moment.x != 0.0]
    assert len(on) == 60 and len(dist) - len(on) >= 90       # 0.3 s at 200 Hz on, the rest off
    for d in on:
        assert [d.moment.x, d.moment.y, d.moment.z] == pytest.approx(want_m, rel=1e-15)
        assert [d.force.x, d.force.y, d.force.z] == pytest.approx([want_f] * 3, rel=1e-15)
    # in process: the same scaled sample at every step, and the same states
    applied = {}
    res = run_scenario(load_scenario(str(scenario)), 'smc',
                       recorder=lambda k, out_, ref, d, *rest: applied.__setitem__(
                           k, tuple(d.moment_body_nm) + tuple(d.force_body_n)))
    by_step = {d.state_step: (d.moment.x, d.moment.y, d.moment.z, d.force.x, d.force.y, d.force.z)
               for d in dist}
    assert all(by_step[k] == applied[k] for k in by_step)
    states = _messages(out / 'bag', '/heli/state', HeliState)
    att = np.array([(s.roll, s.pitch, s.yaw) for s in states])
    assert len(att) == len(res.t_s)
    assert np.array_equal(att, res.euler_rad)
