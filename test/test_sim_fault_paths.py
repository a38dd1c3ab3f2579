"""The heli_sim node's fault paths over real DDS: every counter and error path, QoS events.

Each test runs the real node (scripts/start_heli_sim.sh) in lockstep in a domain of its own with
a scripted commander (test/nodes/commander.py) or a small inline node, logs the serialized
/heli/state and /heli/sim_status with test/nodes/topic_logger.py and checks the counters of the
final status, the node's exit code and its log. Expected counts are derived from the protocol
(docs/graph.md), not from wall-clock timing: a busy machine makes a run slower, not different.
"""
import json
import math
import pathlib
import re
import sys
import time

from interfaces_pkg.msg import HeliState
from rclpy.serialization import deserialize_message
from std_msgs.msg import String

from heli_sim_pkg.plant import clip_inputs, load_params

WS = pathlib.Path(__file__).resolve().parents[1]
NODES = WS / 'test' / 'nodes'
SIM = WS / 'scripts' / 'start_heli_sim.sh'
STATE_RATE_HZ = 200.0   # the node's default state_rate_hz


def _start_logger(procs, env, tmp_path, tag):
    log_file = tmp_path / f'{tag}.jsonl'
    logger = procs.python(f'{tag}_logger', [NODES / 'topic_logger.py', log_file,
                                             '/heli/state:interfaces_pkg/HeliState',
                                             '/heli/sim_status:std_msgs/String'], env)
    return logger, log_file


def _read_log(log_file):
    states, status = [], []
    for line in log_file.read_text().splitlines():
        rec = json.loads(line)
        raw = bytes.fromhex(rec['hex'])
        if rec['topic'] == '/heli/state':
            states.append(deserialize_message(raw, HeliState))
        else:
            status.append(json.loads(deserialize_message(raw, String).data))
    # the lockstep startup handshake may send state 0 again (same message): keep one
    while len(states) > 1 and states[1].step == 0:
        del states[1]
    return states, status


def _sim(procs, env, tag, params):
    args = ['--ros-args']
    for k, v in params.items():
        args += ['-p', f'{k}:={v}']
    return procs.start(f'{tag}_sim', ['bash', SIM, *args], env)



def _wait_ready(procs, proc, text, timeout_s=120.0):
    """Wait until ``proc`` printed ``text`` (a hang guard: a busy machine only makes it longer)."""
    deadline = time.monotonic() + timeout_s
    while text not in procs.output(proc):
        assert proc.poll() is None, f'{proc.name} exited:\n{procs.output(proc)}'
        assert time.monotonic() < deadline, f'{proc.name} did not print {text!r}'
        time.sleep(0.05)

def run_sim(procs, env, tmp_path, tag, sim_params, others=(), timeout=120):
    """Run heli_sim until it exits (with the logger and ``others`` = [(name, argv)] running).

    Returns (exit code, states, statuses, the sim's log text).
    """
    logger, log_file = _start_logger(procs, env, tmp_path, tag)
    _wait_ready(procs, logger, 'topic_logger ready')
    started = [procs.python(f'{tag}_{name}', argv, env) for name, argv in others]
    # the logger's subscription is one of the gate's subscribers; transient_local delivers the
    # history to whoever matches late, so the gate does not need to count the others
    params = {'min_state_subscribers': 1}
    params.update(sim_params)
    sim = _sim(procs, env, tag, params)
    sim.wait(timeout=timeout)
    for proc in [*started, logger]:
        procs.stop(proc)
    states, status = _read_log(log_file)
    return sim.returncode, states, status, procs.output(sim)


def _commander(*args):
    return ('commander', [NODES / 'commander.py', *args])


def _inline(tmp_path, name, code):
    """An inline test node written to a file (argv for procs.python)."""
    path = tmp_path / f'{name}.py'
    path.write_text(code)
    return (name, [path])


# ---------------------------------------------------------------------------- missed commands
def test_commander_that_stops_answering_ends_the_run_naming_the_controller(ros_env, procs, tmp_path):
    """max_consecutive_missed: after 5 unanswered steps in a row the run stops with exit 1, an
    error that names the steps and the controller, and the counter at 5."""
    code, states, status, log = run_sim(
        procs, ros_env, tmp_path, 'gone',
        {'duration_s': 5.0, 'command_timeout_s': 1.0, 'max_consecutive_missed': 5},
        [_commander('--silent-after', '10')])
    assert code == 1, log
    final = status[-1]
    assert final['missed_commands'] == 5
    expected = 'no rotor command for 5 steps in a row (steps 11..15): is attitude_controller running?'
    assert final['error'] == expected and not final['finished']
    assert expected in log and 'stopped: ' + expected in log
    # states 0..15 were published (the commander answered 0..10; 11..15 missed), none after
    assert [m.step for m in states] == list(range(16))


# ---------------------------------------------------------------------------- missed disturbances
def test_wait_for_disturbance_without_a_disturbance_node_counts_every_step(ros_env, procs, tmp_path):
    """wait_for_disturbance with no disturbance node: every step waits its timeout, counts a
    missed disturbance and goes on (commands still arrive and are applied); the run completes."""
    code, states, status, log = run_sim(
        procs, ros_env, tmp_path, 'nodist',
        {'duration_s': 0.025, 'command_timeout_s': 0.5, 'startup_timeout_s': 5.0,
         'wait_for_disturbance': 'true'},
        [_commander()])
    assert code == 0, log
    final = status[-1]
    n_steps = round(0.025 * STATE_RATE_HZ)         # steps 0..4 wait; state 5 ends the run
    assert final['finished'] and final['error'] is None
    assert final['missed_disturbances'] == n_steps
    assert final['missed_commands'] == 0 and final['commands'] == n_steps
    assert final['disturbances'] == 0
    assert 'no disturbance answered step 0 within 5.0 s' in log   # step 0: the startup timeout
    assert [m.step for m in states] == list(range(n_steps + 1))


# ---------------------------------------------------------------------------- stale messages
STALE_COMMANDER = '''
import heli_graph as graph
from interfaces_pkg.msg import HeliState, RotorCommand
from rclpy.node import Node


def factory():
    node = Node('stale_commander')
    pub = graph.make_publisher(node, RotorCommand, graph.TOPIC_ROTOR_CMD)

    def on_state(s):
        cmd = graph.copy_answer_fields(RotorCommand(), s)
        cmd.inputs = s.applied_inputs
        if s.step >= 1:        # first a repeat of the answer to the previous state (stale) ...
            old = graph.copy_answer_fields(RotorCommand(), s)
            old.state_step = s.step - 1
            old.inputs = s.applied_inputs
            pub.publish(old)
        pub.publish(cmd)       # ... then the answer to this state (same publisher: in order)

    graph.make_subscription(node, HeliState, graph.TOPIC_STATE, on_state)
    return node


graph.spin_node(factory, 'stale_commander')
'''


def test_answers_to_older_steps_are_counted_stale_and_dropped(ros_env, procs, tmp_path):
    """A message answering an older step than the current one is dropped and counted: the
    commander sends, before each answer k, a repeat for k-1 -> one stale message per step 1..N-1
    (the run ends at state N before the repeat sent in answer to it arrives)."""
    code, states, status, log = run_sim(
        procs, ros_env, tmp_path, 'stale', {'duration_s': 0.25, 'command_timeout_s': 2.0},
        [_inline(tmp_path, 'stale_commander', STALE_COMMANDER)])
    assert code == 0, log
    final = status[-1]
    n = round(0.25 * STATE_RATE_HZ)
    # a startup resend of state 0 (no answer within the handshake's period on a slow machine)
    # may add one stale answer to step 0 per resend
    resends = final.get('startup_resends', 0)
    assert n - 1 <= final['stale_messages'] <= n - 1 + resends, final
    assert final['missed_commands'] == 0 and final['commands'] == n
    assert final['finished']
    # a stale repeat never changed what the plant used: the trim holds bit for bit
    assert all(m.applied_inputs == states[0].applied_inputs for m in states)


# ---------------------------------------------------------------------------- late commands (realtime)
LATE_COMMANDER = '''
import heli_graph as graph
from interfaces_pkg.msg import HeliState, RotorCommand
from rclpy.node import Node


def factory():
    node = Node('late_commander')
    pub = graph.make_publisher(node, RotorCommand, graph.TOPIC_ROTOR_CMD)
    trim = {}

    def on_state(s):
        # every answer claims the step before the state it answers: late by construction
        trim.setdefault('u', s.applied_inputs)
        if s.step == 0:        # (no step before it: state 0 goes unanswered)
            return
        cmd = graph.copy_answer_fields(RotorCommand(), s)
        cmd.state_step = s.step - 1
        cmd.inputs.collective = trim['u'].collective
        cmd.inputs.lon_cyclic = trim['u'].lon_cyclic + 1e-4 * (s.step % 7)
        cmd.inputs.lat_cyclic = trim['u'].lat_cyclic
        cmd.inputs.tail_collective = trim['u'].tail_collective
        pub.publish(cmd)

    graph.make_subscription(node, HeliState, graph.TOPIC_STATE, on_state)
    return node


graph.spin_node(factory, 'late_commander')
'''


def test_realtime_answers_to_older_states_are_counted_late_and_still_applied(ros_env, procs, tmp_path):
    """Realtime: a command answering an older state than the last published is counted in
    ``late_commands`` and still applied (it is the newest). The commander stamps every answer
    with the step before the state it answers, so every command received is late, whatever the
    machine's timing: late_commands == commands, none missed, none stale (stale is lockstep's)."""
    code, states, status, log = run_sim(
        procs, ros_env, tmp_path, 'late',
        {'mode': 'realtime', 'duration_s': 1.0, 'controller_wait_s': 0.0,
         'command_timeout_s': 30.0},
        [_inline(tmp_path, 'late_commander', LATE_COMMANDER)])
    assert code == 0, log
    final = status[-1]
    assert final['finished'] and final['error'] is None, final
    assert final['commands'] > 0 and final['late_commands'] == final['commands'], (final, status, log)
    assert final['missed_commands'] == 0 and final['stale_messages'] == 0, final
    # applied: the lon cyclic of the states moves off the trim by the commander's 1e-4 steps
    trim_lon = states[0].applied_inputs.lon_cyclic
    offsets = {round((m.applied_inputs.lon_cyclic - trim_lon) / 1e-4) for m in states[1:]}
    assert offsets - {0} and offsets <= set(range(7)), offsets


# ---------------------------------------------------------------------------- rejected disturbances
DISTURBER = '''
import heli_graph as graph
from interfaces_pkg.msg import Disturbance, HeliState
from rclpy.node import Node


def factory():
    node = Node('test_disturber')
    pub = graph.make_publisher(node, Disturbance, graph.TOPIC_DISTURBANCE)

    def on_state(s):
        d = graph.copy_answer_fields(Disturbance(), s)
        if s.step == 5:
            d.force.x = float('nan')                 # non-finite: rejected
        if s.step == 8:
            d.override_mass_properties = True        # non-positive mass: rejected
            d.mass, d.inertia.x, d.inertia.y, d.inertia.z = -1.0, 0.5, 0.6, 1.1
        if s.step >= 10:
            d.override_mass_properties = True        # a valid payload change: applied
            d.mass, d.inertia.x, d.inertia.y, d.inertia.z = 20.0, 0.4, 0.5, 0.9
        pub.publish(d)

    graph.make_subscription(node, HeliState, graph.TOPIC_STATE, on_state)
    return node


graph.spin_node(factory, 'test_disturber')
'''


def test_invalid_disturbances_are_rejected_counted_and_a_valid_mass_change_applies(
        ros_env, procs, tmp_path):
    """With wait_for_disturbance, a disturbance node answering each state: a NaN force (step 5)
    and a negative mass override (step 8) are rejected and counted (the first in the log);
    the 20 kg override from step 10 on is applied (HeliState.mass from state 11)."""
    duration = 0.075
    code, states, status, log = run_sim(
        procs, ros_env, tmp_path, 'dist',
        {'duration_s': duration, 'command_timeout_s': 2.0, 'wait_for_disturbance': 'true'},
        [_commander(), _inline(tmp_path, 'disturber', DISTURBER)])
    assert code == 0, log
    n = round(duration * STATE_RATE_HZ)
    final = status[-1]
    assert final['rejected_disturbances'] == 2
    assert final['disturbances'] == n - 2 and final['missed_disturbances'] == 0
    # the warning is throttled to one a second: the first rejection is logged, both are counted
    assert 'rejected /heli/disturbance for step 5: non-finite disturbance' in log
    assert [m.step for m in states] == list(range(n + 1))
    assert all(m.mass == 30.0 for m in states[:11])
    assert all(m.mass == 20.0 and (m.inertia.x, m.inertia.y, m.inertia.z) == (0.4, 0.5, 0.9)
               for m in states[11:])


# ---------------------------------------------------------------------------- rejected commands
def test_command_beyond_the_rejection_limit_is_rejected_counted_and_the_last_valid_holds(
        ros_env, procs, tmp_path):
    """command_reject_rad = 0.2 with a commander wobbling the cyclics by 0.25 rad: commands with
    any |blade pitch| > 0.2 are rejected (count and step in the log), valid ones beyond the
    physical 0.15 rad are saturated, and after a rejection the last valid command holds."""
    reject, wobble, duration = 0.2, 0.25, 0.1
    code, states, status, log = run_sim(
        procs, ros_env, tmp_path, 'reject',
        {'duration_s': duration, 'command_timeout_s': 2.0, 'command_reject_rad': reject},
        [_commander('--wobble', wobble)])
    assert code == 0, log
    n = round(duration * STATE_RATE_HZ)
    assert [m.step for m in states] == list(range(n + 1))
    trim = states[0].applied_inputs
    params = load_params()
    # the commander's command for step k (test/nodes/commander.py), recomputed here
    held = (trim.collective, trim.lon_cyclic, trim.lat_cyclic, trim.tail_collective)  # until a
    rejected, saturated = [], 0                                                        # valid one
    expected_applied = {}
    for k in range(n):
        w = wobble * math.sin(k / 10.0)
        cmd = (trim.collective, trim.lon_cyclic + w, trim.lat_cyclic - w, trim.tail_collective)
        if max(abs(v) for v in cmd) > reject:
            rejected.append(k)
        else:
            held = cmd
            if clip_inputs(params, cmd) != cmd:
                saturated += 1
        expected_applied[k + 1] = clip_inputs(params, held)
    assert rejected, 'the wobble must exceed the rejection limit in this run'
    final = status[-1]
    assert final['rejected_commands'] == len(rejected)
    assert final['commands'] == n - len(rejected)
    assert final['saturated_commands'] == saturated > 0
    assert f'rejected /heli/rotor_cmd for step {rejected[0]}: ' in log
    assert f'beyond the rejection limit {reject} rad' in log
    assert 'the last valid command holds' in log
    for m in states[1:]:
        a = m.applied_inputs
        assert (a.collective, a.lon_cyclic, a.lat_cyclic, a.tail_collective) == \
            expected_applied[m.step], m.step


# ---------------------------------------------------------------------------- startup timeout
def test_no_controller_within_the_startup_timeout_is_an_error_naming_the_topics(
        ros_env, procs, tmp_path):
    code, states, status, log = run_sim(
        procs, ros_env, tmp_path, 'alone', {'duration_s': 1.0, 'startup_timeout_s': 1.0})
    assert code == 1, log
    assert re.search(r'startup: no controller found within 1\.0 s \(\d+ subscriber\(s\) of '
                     r'/heli/state,[^)]* 0 publisher\(s\) of /heli/rotor_cmd\)', log), log
    assert states == [], 'a state was published although no controller was there'


def test_startup_gate_names_missing_state_subscribers(ros_env, procs, tmp_path):
    """A commander is there but fewer /heli/state subscribers than min_state_subscribers."""
    code, states, status, log = run_sim(
        procs, ros_env, tmp_path, 'few', {'duration_s': 1.0, 'startup_timeout_s': 3.0,
                                          'min_state_subscribers': 50},
        [_commander()])
    assert code == 1, log
    assert re.search(r'startup: no controller found within 3\.0 s \(\d+ subscriber\(s\) of '
                     r'/heli/state,[^)]* \d+ publisher\(s\) of /heli/rotor_cmd\)', log), log
    assert states == []


def test_startup_gate_waits_for_the_clock_readers_it_is_asked_for(ros_env, procs, tmp_path):
    """/clock is volatile: a reader matched after the start misses the first ticks, so the gate
    waits for min_clock_subscribers (run_experiment asks for the recorder's). This logger reads
    no /clock: the gate never opens, and the error says how many /clock readers there were."""
    code, states, status, log = run_sim(
        procs, ros_env, tmp_path, 'clock', {'duration_s': 1.0, 'startup_timeout_s': 3.0,
                                            'min_clock_subscribers': 1}, [_commander()])
    assert code == 1, log
    assert 'waiting for 1 subscriber(s) of /heli/state, 0 of /heli/state_estimate, 1 of /clock' in log, log
    # the commander's publisher may not be discovered within the 3 s on a loaded machine (seen
    # in a full suite beside another): what is checked is the count of /clock readers, 0
    assert re.search(r'startup: no controller found within 3\.0 s \(\d+ subscriber\(s\) of '
                     r'/heli/state, \d+ of /heli/state_estimate, 0 of /clock, \d+ publisher\(s\) of '
                     r'/heli/rotor_cmd\)', log), log
    assert states == []


# ---------------------------------------------------------------------------- QoS events
QOS_MISMATCH = '''
import time
import heli_graph as graph
import rclpy
from interfaces_pkg.msg import HeliState, RotorCommand
from rclpy.duration import Duration
from rclpy.node import Node
from rclpy.qos import DurabilityPolicy, QoSProfile, ReliabilityPolicy

rclpy.init()
node = Node('qos_mismatch')
# offers best effort: the simulator's reliable /heli/rotor_cmd subscription cannot match it
pub = node.create_publisher(RotorCommand, graph.TOPIC_ROTOR_CMD,
                            QoSProfile(depth=10, reliability=ReliabilityPolicy.BEST_EFFORT,
                                       durability=DurabilityPolicy.VOLATILE))
# requests a 1 ms deadline: the simulator's /heli/state publisher offers none (infinite)
sub = node.create_subscription(HeliState, graph.TOPIC_STATE, lambda m: None,
                               QoSProfile(depth=10, deadline=Duration(seconds=0.001)))
print('qos_mismatch ready', flush=True)
while rclpy.ok():
    rclpy.spin_once(node, timeout_sec=0.1)
'''


def test_incompatible_qos_is_logged_with_topic_and_policy_on_both_sides(ros_env, procs, tmp_path):
    """A best-effort publisher of /heli/rotor_cmd (the simulator subscribes reliable) and a
    subscriber of /heli/state requesting a deadline: the simulator logs both, naming the topic
    and the policy; the mismatched publisher delivers nothing, so the run ends missing commands."""
    code, states, status, log = run_sim(
        procs, ros_env, tmp_path, 'qos',
        {'duration_s': 1.0, 'startup_timeout_s': 4.0, 'command_timeout_s': 0.05,
         'max_consecutive_missed': 1},
        [_inline(tmp_path, 'qos_mismatch', QOS_MISMATCH)])
    assert code == 1, log
    assert re.search(r'incompatible QoS on /heli/rotor_cmd: a publisher does not offer the '
                     r'RELIABILITY policy this subscription requests \(\d+ so far\)', log), log
    assert re.search(r'incompatible QoS on /heli/state: a subscriber requests a DEADLINE policy '
                     r'this publisher does not offer \(\d+ so far\)', log), log
    assert status[-1]['missed_commands'] == 1 and status[-1]['commands'] == 0


if __name__ == '__main__':  # pragma: no cover
    sys.exit('run with pytest')
