"""The heli_sim node over real DDS: lockstep determinism, bad commands, missing answers, divergence.

Each test starts the real node (scripts/start_heli_sim.sh) and a scripted commander node
(test/nodes/commander.py) in their own processes and domain, and logs the serialized
/heli/state and /heli/sim_status messages with test/nodes/topic_logger.py.
"""
import json
import math
import pathlib
import time

from rclpy.serialization import deserialize_message
from interfaces_pkg.msg import HeliState
from std_msgs.msg import String

WS = pathlib.Path(__file__).resolve().parents[1]
NODES = WS / 'test' / 'nodes'
SIM = WS / 'scripts' / 'start_heli_sim.sh'


def run_sim(procs, env, tmp_path, tag, sim_params, commander_args=(), timeout=90):
    """Run heli_sim to the end of its duration against the commander; return (code, states, status, log)."""
    log_file = tmp_path / f'{tag}.jsonl'
    logger = procs.python(f'{tag}_logger', [NODES / 'topic_logger.py', log_file,
                                             '/heli/state:interfaces_pkg/HeliState',
                                             '/heli/sim_status:std_msgs/String'], env)
    commander = procs.python(f'{tag}_commander', [NODES / 'commander.py', *commander_args], env)
    args = ['--ros-args', '-p', 'min_state_subscribers:=2']
    for k, v in sim_params.items():
        args += ['-p', f'{k}:={v}']
    sim = procs.start(f'{tag}_sim', ['bash', SIM, *args], env)
    sim.wait(timeout=timeout)
    time.sleep(0.3)
    procs.stop(logger)
    procs.stop(commander)
    states, status = [], []
    for line in log_file.read_text().splitlines():
        rec = json.loads(line)
        raw = bytes.fromhex(rec['hex'])
        if rec['topic'] == '/heli/state':
            states.append(raw)
        else:
            status.append(json.loads(deserialize_message(raw, String).data))
    return sim.returncode, states, status, procs.output(sim)


def test_lockstep_runs_are_bit_identical(ros_env, procs, tmp_path):
    params = {'duration_s': 1.0}
    code_a, states_a, status_a, log_a = run_sim(procs, ros_env, tmp_path, 'a', params)
    code_b, states_b, status_b, log_b = run_sim(procs, ros_env, tmp_path, 'b', params)
    assert code_a == 0, log_a
    assert code_b == 0, log_b
    assert len(states_a) == 201  # steps 0..200 at 200 Hz
    assert states_a == states_b, 'two lockstep runs gave different /heli/state payloads'
    msgs = [deserialize_message(raw, HeliState) for raw in states_a]
    assert [m.step for m in msgs] == list(range(201))
    assert msgs[-1].header.stamp.sec == 1 and msgs[-1].header.stamp.nanosec == 0
    # the commander's wobble moved the aircraft: the states are not a trivial hold
    assert abs(msgs[-1].roll - msgs[0].roll) > 1e-4
    final = status_a[-1]
    assert final['finished'] and final['error'] is None
    assert final['missed_commands'] == 0 and final['rejected_commands'] == 0


def test_nan_command_is_rejected_and_counted(ros_env, procs, tmp_path):
    code, states, status, log = run_sim(procs, ros_env, tmp_path, 'nan', {'duration_s': 0.5},
                                        ['--nan-at', '20'])
    assert code == 0, log
    final = status[-1]
    assert final['rejected_commands'] == 1
    assert 'rejected /heli/rotor_cmd for step 20' in log
    msgs = [deserialize_message(raw, HeliState) for raw in states]
    assert len(msgs) == 101
    # the NaN never reached the plant: inputs held, everything finite
    assert all(math.isfinite(m.applied_inputs.collective) for m in msgs)
    assert msgs[21].applied_inputs.collective == msgs[20].applied_inputs.collective


def test_missing_answers_are_counted_and_the_run_goes_on(ros_env, procs, tmp_path):
    code, states, status, log = run_sim(procs, ros_env, tmp_path, 'silent',
                                        {'duration_s': 0.25, 'command_timeout_s': 0.02},
                                        ['--silent-after', '30'])
    assert code == 0, log
    final = status[-1]
    assert final['missed_commands'] == 19  # steps 31..49; state 50 ends the run unanswered
    assert len(states) == 51
    assert 'no rotor command answered step 31' in log


def test_divergence_stops_with_the_last_good_state(ros_env, procs, tmp_path):
    code, states, status, log = run_sim(procs, ros_env, tmp_path, 'slam', {'duration_s': 20.0},
                                        ['--slam-at', '10'])
    assert code == 1, log
    assert 'simulation diverged' in log and 'Last good state' in log
    final = status[-1]
    assert not final['finished'] and 'diverged' in final['error']
    msgs = [deserialize_message(raw, HeliState) for raw in states]
    assert all(abs(m.roll) <= math.radians(80.0) for m in msgs), 'a state beyond the envelope was published'


def test_realtime_mode_steps_on_the_wall_clock(ros_env, procs, tmp_path):
    t0 = time.monotonic()
    code, states, status, log = run_sim(procs, ros_env, tmp_path, 'rt',
                                        {'duration_s': 1.0, 'mode': 'realtime'})
    assert code == 0, log
    final = status[-1]
    assert final['mode'] == 'realtime' and final['finished']
    assert 0.9 <= final['wall_time_s'] <= 1.5, final  # steps on the wall clock, not as fast as it can
    assert len(states) == 201
    assert final['commands'] > 150  # the commander's answers were applied as they came
    assert final['late_commands'] <= final['commands']
    assert time.monotonic() - t0 < 60
