"""The heli_sim node over real DDS: lockstep determinism, bad commands, missing answers, divergence.

Each test starts the real node (scripts/start_heli_sim.sh) and a scripted commander node
(test/nodes/commander.py) in their own processes and domain, and logs the serialized
per-step topics and /heli/sim_status with test/nodes/topic_logger.py. Counts come from the
lockstep protocol (docs/graph.md), never from how fast this machine is.
"""
import json
import math
import pathlib
import time

import heli_graph as graph
from rclpy.serialization import deserialize_message
from interfaces_pkg.msg import HeliState
from std_msgs.msg import String

WS = pathlib.Path(__file__).resolve().parents[1]
NODES = WS / 'test' / 'nodes'
SIM = WS / 'scripts' / 'start_heli_sim.sh'

# Every topic heli_sim publishes once per state step with the ideal profile (docs/graph.md).
# /clock first: it is volatile, and the logger's readers are announced in creation order, so the
# simulator has matched the /clock reader by the time the startup gate sees the /heli/state one.
PER_STEP_TOPICS = {graph.TOPIC_CLOCK: 'rosgraph_msgs/Clock', graph.TOPIC_ODOM: 'nav_msgs/Odometry'}
if hasattr(graph, 'TOPIC_STATE_ESTIMATE'):
    PER_STEP_TOPICS[graph.TOPIC_STATE_ESTIMATE] = 'interfaces_pkg/HeliState'
PER_STEP_TOPICS[graph.TOPIC_STATE] = 'interfaces_pkg/HeliState'



def _wait_ready(procs, proc, text, timeout_s=120.0):
    """Wait until ``proc`` printed ``text`` (a hang guard: a busy machine only makes it longer)."""
    deadline = time.monotonic() + timeout_s
    while text not in procs.output(proc):
        assert proc.poll() is None, f'{proc.name} exited:\n{procs.output(proc)}'
        assert time.monotonic() < deadline, f'{proc.name} did not print {text!r}'
        time.sleep(0.05)

def run_sim(procs, env, tmp_path, tag, sim_params, commander_args=(), timeout=120):
    """Run heli_sim to the end of its duration against the commander.

    Returns (exit code, {per-step topic: [serialized bytes, ...]}, statuses, the sim's log).
    """
    log_file = tmp_path / f'{tag}.jsonl'
    specs = [f'{t}:{typ}' for t, typ in PER_STEP_TOPICS.items()] + ['/heli/sim_status:std_msgs/String']
    logger = procs.python(f'{tag}_logger', [NODES / 'topic_logger.py', log_file, *specs], env)
    _wait_ready(procs, logger, 'topic_logger ready')
    commander = procs.python(f'{tag}_commander', [NODES / 'commander.py', *commander_args], env)
    # the gate counts the logger's /heli/state reader; the commander's reader (whichever state
    # topic it reads) gets the transient_local history when it matches later
    # and the logger's /clock reader: /clock is volatile, a reader matched late misses ticks
    # (a clean-clone CI run saw the logger's /clock reader matched only after the 3-s settle)
    args = ['--ros-args', '-p', 'min_state_subscribers:=1', '-p', 'min_clock_subscribers:=1']
    for k, v in sim_params.items():
        args += ['-p', f'{k}:={v}']
    sim = procs.start(f'{tag}_sim', ['bash', SIM, *args], env)
    sim.wait(timeout=timeout)
    procs.stop(logger)      # the logger drains what is queued before it exits
    procs.stop(commander)
    topics, status = {t: [] for t in PER_STEP_TOPICS}, []
    for line in log_file.read_text().splitlines():
        rec = json.loads(line)
        raw = bytes.fromhex(rec['hex'])
        if rec['topic'] in topics:
            topics[rec['topic']].append(raw)
        else:
            status.append(json.loads(deserialize_message(raw, String).data))
    for msgs in topics.values():   # the lockstep startup handshake may send state 0 again, as is
        while len(msgs) > 1 and msgs[1] == msgs[0]:
            del msgs[1]
    return sim.returncode, topics, status, procs.output(sim)


def _states(topics):
    return [deserialize_message(raw, HeliState) for raw in topics[graph.TOPIC_STATE]]


def test_lockstep_repeat_is_bit_identical_on_every_per_step_topic(ros_env, procs, tmp_path):
    params = {'duration_s': 1.0}
    code_a, topics_a, status_a, log_a = run_sim(procs, ros_env, tmp_path, 'a', params)
    code_b, topics_b, status_b, log_b = run_sim(procs, ros_env, tmp_path, 'b', params)
    assert code_a == 0, log_a
    assert code_b == 0, log_b
    for topic in PER_STEP_TOPICS:
        assert len(topics_a[topic]) == 201, topic  # steps 0..200 at 200 Hz
        assert topics_a[topic] == topics_b[topic], f'two lockstep runs gave different {topic} payloads'
    msgs = _states(topics_a)
    assert [m.step for m in msgs] == list(range(201))
    assert msgs[-1].header.stamp.sec == 1 and msgs[-1].header.stamp.nanosec == 0
    # the commander's wobble moved the aircraft: the states are not a trivial hold
    assert abs(msgs[-1].roll - msgs[0].roll) > 1e-4
    final = status_a[-1]
    assert final['finished'] and final['error'] is None
    assert final['missed_commands'] == 0 and final['rejected_commands'] == 0


def test_nan_command_is_rejected_and_counted_and_the_last_valid_holds(ros_env, procs, tmp_path):
    code, topics, status, log = run_sim(procs, ros_env, tmp_path, 'nan', {'duration_s': 0.5},
                                        ['--nan-at', '20'])
    assert code == 0, log
    final = status[-1]
    assert final['rejected_commands'] == 1
    assert 'rejected /heli/rotor_cmd for step 20' in log
    msgs = _states(topics)
    assert len(msgs) == 101
    # the NaN never reached the plant: inputs held, everything finite
    assert all(math.isfinite(m.applied_inputs.collective) for m in msgs)
    assert msgs[21].applied_inputs.collective == msgs[20].applied_inputs.collective


def test_missing_answers_are_counted_and_the_run_goes_on(ros_env, procs, tmp_path):
    # a timeout long enough that no answer of a live commander misses it on a busy machine;
    # 4 silent steps stay below max_consecutive_missed (25): the run goes on to its end
    code, topics, status, log = run_sim(procs, ros_env, tmp_path, 'silent',
                                        {'duration_s': 0.1, 'command_timeout_s': 0.5},
                                        ['--silent-after', '15'])
    assert code == 0, log
    final = status[-1]
    assert final['missed_commands'] == 4  # steps 16..19; state 20 ends the run unanswered
    assert final['finished'] and final['error'] is None
    assert [m.step for m in _states(topics)] == list(range(21))
    assert 'no rotor command answered step 16 within 0.5 s' in log


def test_divergence_stops_with_the_last_good_state_and_publishes_nothing_beyond(ros_env, procs, tmp_path):
    code, topics, status, log = run_sim(procs, ros_env, tmp_path, 'slam', {'duration_s': 20.0},
                                        ['--slam-at', '10'])
    assert code == 1, log
    assert 'simulation diverged' in log and 'Last good state' in log
    final = status[-1]
    assert not final['finished'] and 'diverged' in final['error']
    msgs = _states(topics)
    assert all(abs(m.roll) <= math.radians(80.0) for m in msgs), 'a state beyond the envelope was published'


def test_realtime_mode_runs_no_faster_than_the_wall_clock_and_applies_commands(ros_env, procs, tmp_path):
    code, topics, status, log = run_sim(procs, ros_env, tmp_path, 'rt',
                                        {'duration_s': 1.0, 'mode': 'realtime'})
    assert code == 0, log
    final = status[-1]
    assert final['mode'] == 'realtime' and final['finished']
    # paced by the wall clock: never faster than real time (a busy machine can only be slower,
    # so there is no upper bound here)
    assert final['wall_time_s'] >= 0.99 * final['sim_time_s'], final
    msgs = _states(topics)
    # the clock started once the commander had answered: state 0 was held and sent again until
    # then (each resend counted), then every state once, on the 5-ms grid
    steps = [m.step for m in msgs]
    repeats = steps.count(0)
    assert 1 <= repeats <= 1 + final['startup_resends'], (steps[:10], final)
    assert steps == [0] * repeats + list(range(1, 201)), steps[:10]
    assert final['startup_hold_s'] > 0, final
    msgs = msgs[repeats - 1:]
    assert [graph.stamp_ns(m.header.stamp) for m in msgs] == [k * 5_000_000 for k in range(201)]
    # the commander's answers were applied as they came: its wobble reached the plant
    assert final['commands'] >= 1 and final['late_commands'] <= final['commands']
    trim = msgs[0].applied_inputs.lon_cyclic
    assert any(m.applied_inputs.lon_cyclic != trim for m in msgs[1:])
