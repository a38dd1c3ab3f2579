"""The ground in the node graph (issue 26): a descent into the ground ends the lockstep graph run
as ``crashed``: heli_sim stops with the crash (time, impact speed, attitude) in its last
/heli/sim_status, the recorder's bag is readable, its analysis says ``crashed``, and the crash is
the in-process run's, field for field (a graph run and an in-process run agree sample for sample).
"""
import json
import pathlib
import subprocess

import yaml
from rclpy.serialization import deserialize_message
from rosbags.highlevel import AnyReader
from std_msgs.msg import String

from heli_sim_pkg.recording.bag import make_typestore
from heli_sim_pkg.run.inprocess import run_scenario

WS = pathlib.Path(__file__).resolve().parents[1]
RUN = WS / 'scripts' / 'run_experiment.sh'

DESCENT = {
    'name': 'ground_descent_graph',
    'description': 'descends from 1.5 m onto a reference 1 m below the ground: ends as crashed',
    'duration_s': 3.0, 'mode': 'trajectory',
    'trajectory': {'type': 'hover_hold', 'position_ned': [0.0, 0.0, 1.0]},
    'initial_state': {'position_ned': [0.0, 0.0, -1.5]},
    'gains': 'tuned6',
}


def _topic(bag_dir, topic):
    out = []
    with AnyReader([pathlib.Path(bag_dir)], default_typestore=make_typestore()) as reader:
        for conn, _t, raw in reader.messages():
            if conn.topic == topic:
                out.append(bytes(raw))
    return out


def test_descent_into_the_ground_ends_the_graph_run_as_crashed(ros_env, tmp_path):
    scenario = tmp_path / 'ground_descent_graph.yaml'
    scenario.write_text(yaml.safe_dump(DESCENT))
    out = tmp_path / 'g'
    proc = subprocess.run(['bash', str(RUN), '--scenario', str(scenario), '--controller', 'smc',
                           '--out', str(out), '--no-analysis', '--run-id', 'groundtest'],
                          env=ros_env, capture_output=True, text=True, timeout=300)
    text = proc.stdout + proc.stderr
    assert proc.returncode != 0, text
    assert 'heli_sim stopped with an error' in text and 'simulation crashed at step' in text, text
    statuses = [json.loads(deserialize_message(raw, String).data)
                for raw in _topic(out / 'bag', '/heli/sim_status')]
    final = statuses[-1]
    assert not final['finished'] and 'crashed: ground contact' in final['error']
    crash = final['crashed']
    res = run_scenario(str(scenario), 'smc')
    assert res.crashed is not None
    assert crash == res.crashed                      # JSON keeps the floats exactly
    assert crash['impact_speed_m_s'] > 0.5 and 0.5 < crash['t_s'] < 2.0
    from heli_sim_pkg.analysis.paper_report import run_result_from_bag
    r = run_result_from_bag(out / 'bag', DESCENT['name'], 'smc', exit_status=proc.returncode)
    assert r['outcome'] == 'crashed' and r['diverged_at_s'] == crash['t_s']
