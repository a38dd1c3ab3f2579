"""Inputs as users send them, bad parameters, the simulator alone, isolation, the realtime watchdog.

Real processes over real DDS, each test in a domain of its own (test/conftest.py). Counts come
from counters, steps and sim stamps; the waits are generous hang guards, never timing bounds.

- a publisher with the ROS default QoS (reliable, volatile, depth 10: what ``ros2 topic pub``
  offers) reaches the simulator, and its NaN command is rejected and counted; the same QoS
  reaches every other node's inputs (each answers);
- a late "echo --once" of /heli/sim_status and /heli/run_info gets the current value, no replay;
- every bad parameter is refused with one line naming it, exit 2, no traceback; an integer is
  accepted for a float parameter; so is a bad composition (a bad name, or a parameter one of the
  composed nodes refuses: the line names that node);
- the simulator alone in realtime publishes state, odometry and clock from trim;
- a second simulator on the domain is refused (naming the domain and the other node); a spoofed
  /heli/state publisher is reported;
- messages of another run id are ignored and counted;
- the realtime watchdog fires (missed commands counted, hold then trim) after command_timeout_s
  is set at run time (so the set takes effect).
"""
import json
import math
import pathlib
import re
import time

import pytest
from interfaces_pkg.msg import HeliState
from rclpy.serialization import deserialize_message
from std_msgs.msg import String

WS = pathlib.Path(__file__).resolve().parents[1]
NODES = WS / 'test' / 'nodes'
SCRIPTS = WS / 'scripts'
SIM = SCRIPTS / 'start_heli_sim.sh'
HANG_GUARD_S = 180.0


def _script(tmp_path, name, code):
    path = tmp_path / f'{name}.py'
    path.write_text(code)
    return path


def _sim(procs, env, tag, params):
    args = ['--ros-args']
    for k, v in params.items():
        args += ['-p', f'{k}:={v}']
    return procs.start(f'{tag}_sim', ['bash', SIM, *args], env)


def _logger(procs, env, tmp_path, tag, topics):
    log_file = tmp_path / f'{tag}.jsonl'
    return procs.python(f'{tag}_logger', [NODES / 'topic_logger.py', log_file, *topics], env), log_file


def _read(log_file, types):
    out = {t: [] for t in types}
    for line in log_file.read_text().splitlines():
        rec = json.loads(line)
        out[rec['topic']].append(deserialize_message(bytes.fromhex(rec['hex']), types[rec['topic']]))
    return out


def _wait_for(predicate, what, timeout_s=HANG_GUARD_S):
    deadline = time.monotonic() + timeout_s
    while time.monotonic() < deadline:
        if predicate():
            return
        time.sleep(0.1)
    pytest.fail(f'hang guard: {what} not seen within {timeout_s} s')


def _final_status(text):
    lines = [ln for ln in text.splitlines() if 'finished: {' in ln]
    return json.loads(lines[-1].split('finished: ', 1)[1]) if lines else None


# ---------------------------------------------------------------------------- default QoS
DEFAULT_QOS_COMMANDER = '''
import math, sys
import heli_graph as graph
from interfaces_pkg.msg import HeliState, RotorCommand
from rclpy.node import Node

NAN_AT = int(sys.argv[1])


def factory():
    node = Node('default_qos_commander')
    # depth 10 alone = the ROS default profile: reliable, volatile (what `ros2 topic pub` offers)
    pub = node.create_publisher(RotorCommand, graph.TOPIC_ROTOR_CMD, 10)

    def on_state(s):
        cmd = graph.copy_answer_fields(RotorCommand(), s)
        cmd.inputs = s.applied_inputs
        if s.step == NAN_AT:
            cmd.inputs.collective = math.nan
        pub.publish(cmd)

    node.create_subscription(HeliState, graph.TOPIC_STATE, on_state, 10)
    return node


graph.spin_node(factory, 'default_qos_commander')
'''


def test_default_qos_publisher_reaches_the_simulator_and_its_nan_is_rejected_and_counted(
        ros_env, procs, tmp_path):
    logger, log_file = _logger(procs, ros_env, tmp_path, 'dq', ['/heli/state:interfaces_pkg/HeliState'])
    cmdr = procs.python('dq_commander', [_script(tmp_path, 'dq', DEFAULT_QOS_COMMANDER), '20'], ros_env)
    sim = _sim(procs, ros_env, 'dq', {'duration_s': 0.25, 'min_state_subscribers': 2,
                                      'command_timeout_s': 30.0})
    sim.wait(timeout=HANG_GUARD_S)
    procs.stop(logger)
    procs.stop(cmdr)
    text = procs.output(sim)
    assert sim.returncode == 0, text
    final = _final_status(text)
    n = 50
    assert final['rejected_commands'] == 1 and final['commands'] == n - 1, final
    assert final['missed_commands'] == 0, final
    assert 'rejected /heli/rotor_cmd for step 20: non-finite' in text
    assert 'incompatible QoS' not in text
    states = _read(log_file, {'/heli/state': HeliState})['/heli/state']
    assert sorted({m.step for m in states}) == list(range(n + 1))
    assert all(math.isfinite(m.applied_inputs.collective) for m in states)


# every other node answers inputs published with the default QoS
FEEDER = '''
import sys, time
import heli_graph as graph
import rclpy
from interfaces_pkg.msg import AttitudeSetpoint, HeliState, RotorCommand, TrajectoryReference, Disturbance
from rclpy.node import Node

TYPES = {'HeliState': HeliState, 'TrajectoryReference': TrajectoryReference,
         'AttitudeSetpoint': AttitudeSetpoint, 'RotorCommand': RotorCommand, 'Disturbance': Disturbance}
out_topic, out_type = sys.argv[1].split(':')
inputs = [a.split(':') for a in sys.argv[2:]]
rclpy.init()
node = Node('default_qos_feeder')
got = []
node.create_subscription(TYPES[out_type], out_topic, got.append, 10)
pubs = []
for topic, typ in inputs:
    msg = TYPES[typ]()
    msg.header.frame_id = 'ned'
    if typ == 'HeliState':
        msg.step = 0
        msg.mass = 30.0
        msg.inertia.x = msg.inertia.y = msg.inertia.z = 1.0
        msg.position.z = -10.0
    else:
        msg.state_step = 0
    if typ == 'AttitudeSetpoint':
        msg.collective = 0.1
    pubs.append((node.create_publisher(TYPES[typ], topic, 10), msg))
deadline = time.monotonic() + 120.0
while not got and time.monotonic() < deadline:
    for pub, msg in pubs:     # volatile: what is sent before the match is lost, so send again
        pub.publish(msg)
    end = time.monotonic() + 0.3
    while not got and time.monotonic() < end:
        rclpy.spin_once(node, timeout_sec=0.05)
print('ANSWERED', [m.state_step for m in got], flush=True)
'''

NODE_INPUTS = {
    'trajectory': ('/heli/reference:TrajectoryReference', ['/heli/state:HeliState'], []),
    'disturbance': ('/heli/disturbance:Disturbance', ['/heli/state:HeliState'], []),
    'position_controller': ('/heli/attitude_setpoint:AttitudeSetpoint',
                            ['/heli/state_estimate:HeliState', '/heli/reference:TrajectoryReference'],
                            ['-p', 'gains:=tuned6']),
    'attitude_controller': ('/heli/rotor_cmd:RotorCommand',
                            ['/heli/state_estimate:HeliState', '/heli/attitude_setpoint:AttitudeSetpoint'],
                            ['-p', 'gains:=tuned6']),
}


@pytest.mark.parametrize('node', sorted(NODE_INPUTS))
def test_every_input_topic_accepts_the_default_qos(ros_env, procs, tmp_path, node):
    out, inputs, args = NODE_INPUTS[node]
    proc = procs.start(node, ['bash', SCRIPTS / 'node.sh', node, '--ros-args', *args], ros_env)
    feeder = procs.python('feeder', [_script(tmp_path, 'feeder', FEEDER), out, *inputs], ros_env)
    feeder.wait(timeout=HANG_GUARD_S)
    text = procs.output(feeder)
    assert 'ANSWERED [0' in text, text + procs.output(proc)
    assert 'incompatible QoS' not in procs.output(proc)


# a slower loop in realtime publishes its own periods only
PERIODS = '''
import sys, time
import rclpy
from interfaces_pkg.msg import AttitudeSetpoint, HeliState, ObserverState, TrajectoryReference
from rclpy.node import Node

rclpy.init()
node = Node('period_feeder')
got = {'sp': [], 'obs': []}
node.create_subscription(AttitudeSetpoint, '/heli/attitude_setpoint', lambda m: got['sp'].append(m.state_step), 100)
node.create_subscription(ObserverState, '/heli/observer/position', lambda m: got['obs'].append(m.state_step), 100)
pub_s = node.create_publisher(HeliState, '/heli/state_estimate', 10)
pub_r = node.create_publisher(TrajectoryReference, '/heli/reference', 10)

def state(k):
    m = HeliState()
    m.header.frame_id = 'ned'
    m.step = k
    m.header.stamp.nanosec = 5000000 * k
    m.mass = 30.0
    m.inertia.x = m.inertia.y = m.inertia.z = 1.0
    m.position.z = -10.0
    return m

ref = TrajectoryReference()
ref.header.frame_id = 'ned'
ref.position.z = -10.0

def spin(s):
    end = time.monotonic() + s
    while time.monotonic() < end:
        rclpy.spin_once(node, timeout_sec=0.01)

deadline = time.monotonic() + 120.0
while not got['sp'] and time.monotonic() < deadline:      # until matched: state 0 again and again
    pub_r.publish(ref)
    pub_s.publish(state(0))
    spin(0.3)
for k in range(1, 21):
    ref.state_step = k
    pub_r.publish(ref)
    spin(0.02)
    pub_s.publish(state(k))
    spin(0.05)
spin(1.0)
print('SETPOINTS', sorted(set(got['sp'])), flush=True)
print('OBSERVER', sorted(set(got['obs'])), flush=True)
'''


def test_in_realtime_a_slower_loop_publishes_only_its_own_periods(ros_env, procs, tmp_path):
    """position_controller at 100 Hz on 200 Hz states, realtime: a setpoint (and its telemetry)
    for every second state only, the states that start a loop period; the held repeats between
    them are not sent (docs/graph.md). Lockstep answers every state (the graph tests count 201
    setpoints for 201 states)."""
    proc = procs.start('pos', ['bash', SCRIPTS / 'node.sh', 'position_controller', '--ros-args',
                               '-p', 'gains:=tuned6', '-p', 'mode:=realtime'], ros_env)
    feeder = procs.python('feeder', [_script(tmp_path, 'periods', PERIODS)], ros_env)
    feeder.wait(timeout=HANG_GUARD_S)
    text = procs.output(feeder)
    lines = {ln.split(' ', 1)[0]: json.loads(ln.split(' ', 1)[1]) for ln in text.splitlines()
             if ln.startswith(('SETPOINTS', 'OBSERVER'))}
    assert set(lines) == {'SETPOINTS', 'OBSERVER'}, text + procs.output(proc)
    for name, steps in lines.items():
        assert steps and all(k % 2 == 0 for k in steps), (name, steps)
        assert len(steps) >= 8, (name, steps)          # of the 11 periods 0, 2, ..., 20


# ---------------------------------------------------------------------------- echo --once
LATE_ECHO = '''
import json, time
import heli_graph as graph
import rclpy
from interfaces_pkg.msg import HeliState
from rclpy.node import Node
from rclpy.qos import DurabilityPolicy, QoSProfile, ReliabilityPolicy
from std_msgs.msg import String

rclpy.init()
node = Node('late_echo')
# what `ros2 topic echo` asks for when every publisher offers transient_local (depth 10)
latched = QoSProfile(depth=10, reliability=ReliabilityPolicy.RELIABLE,
                     durability=DurabilityPolicy.TRANSIENT_LOCAL)
status, info, live = [], [], []
node.create_subscription(String, graph.TOPIC_SIM_STATUS, lambda m: status.append(json.loads(m.data)), latched)
node.create_subscription(String, graph.TOPIC_RUN_INFO, lambda m: info.append(json.loads(m.data)), latched)
node.create_subscription(HeliState, graph.TOPIC_STATE, lambda m: live.append(m.step), 10)
deadline = time.monotonic() + 120.0
while (not live or not status or not info) and time.monotonic() < deadline:
    rclpy.spin_once(node, timeout_sec=0.05)
first_live = live[0] if live else None
print('RESULT ' + json.dumps({'status': [s['step'] for s in status], 'info': info,
                              'first_live': first_live}), flush=True)
'''


def test_late_echo_once_gets_the_current_status_and_run_info_without_replay(ros_env, procs, tmp_path):
    sim = _sim(procs, ros_env, 'echo', {'mode': 'realtime', 'controller_wait_s': 0.0,
                                        'status_period_s': 0.1, 'run_id': 'echo1'})
    # 60 statuses (6 s of sim time, 1200 steps) published before the late subscriber comes
    _wait_for(lambda: procs.output(sim).count('progress:') >= 60, '60 status lines')
    echo = procs.python('echo', [_script(tmp_path, 'late_echo', LATE_ECHO)], ros_env)
    echo.wait(timeout=HANG_GUARD_S)
    text = procs.output(echo)
    result = json.loads([ln for ln in text.splitlines() if ln.startswith('RESULT ')][-1][7:])
    assert result['first_live'] is not None and result['status'], text
    # the first status it gets is the current one (one status period, 20 steps, old at most, plus
    # the delivery), not the oldest of a replayed history (1200 steps back)
    assert result['status'][0] >= result['first_live'] - 600, result
    assert result['first_live'] >= 1000, result
    assert len(result['info']) == 1 and result['info'][0]['run_id'] == 'echo1', result
    procs.stop(sim)


# ---------------------------------------------------------------------------- bad parameters
BAD = [
    ('heli_sim', 'mode:=banana', 'mode'),
    ('heli_sim', 'duration_s:=1.0e9', 'duration_s'),
    ('heli_sim', 'duration_s:=abc', 'duration_s'),
    ('heli_sim', 'seed:=-1', 'seed'),
    ('heli_sim', 'command_timeout_s:=0.0', 'command_timeout_s'),
    ('heli_sim', 'initial_position_ned:=[0.0,0.0]', 'initial_position_ned'),
    ('heli_sim', 'aircraft_file:=/nonexistent/aircraft.yaml', 'aircraft'),
    ('heli_sim', 'run_info:=[1,2]', 'run_info'),
    ('heli_sim', 'run_id:=a;b', 'run_id'),
    ('trajectory', 'trajectory:=not-json', 'trajectory'),
    ('trajectory', 'initial_yaw_deg:=1000', 'initial_yaw_deg'),
    ('disturbance', 'duration_s:=-5', 'duration_s'),
    ('position_controller', 'controller_type:=banana', 'controller_type'),
    ('attitude_controller', 'gains:=/nonexistent/gains.yaml', 'gains'),
    ('attitude_controller', 'attitude_rate_hz:=0.5', 'attitude_rate_hz'),
    # an override of a gain the file has not (the default file's feso_smc loop has no input-lag
    # model; a misspelt key) would be kept by rclpy and never applied: refused, named
    ('attitude_controller', 'attitude.input_lag_s:=[0.04,0.04,0.0]', 'attitude.input_lag_s'),
    ('position_controller', 'velocity.eps:=[1.0,1.0,1.0]', 'velocity.eps'),
    # the hint is matched within the loop's gains, not on the shared 'attitude.' prefix
    ('attitude_controller', 'attitude.epsillon:=[1.0,1.0,1.0]', "did you mean 'attitude.epsilon'?"),
]


@pytest.mark.parametrize('node,rule,name', BAD, ids=[f'{n}-{r}' for n, r, _ in BAD])
def test_bad_parameter_is_refused_in_one_line_without_a_traceback(ros_env, procs, node, rule, name):
    proc = procs.start('bad', ['bash', SCRIPTS / 'node.sh', node, '--ros-args', '-p', rule,
                               '-p', 'startup_timeout_s:=0.5'] if node == 'heli_sim' else
                       ['bash', SCRIPTS / 'node.sh', node, '--ros-args', '-p', rule], ros_env)
    proc.wait(timeout=HANG_GUARD_S)
    text = procs.output(proc)
    assert proc.returncode == 2, text
    assert 'Traceback' not in text, text
    lines = [ln for ln in text.splitlines() if ln.startswith(f'{node}: ')]
    assert len(lines) == 1 and name in lines[0], text


# composition (scripts/node.sh composed A,B): a bad name, or a parameter one of the nodes refuses,
# is one line that names the node, exit 2, no traceback (nodes already built are destroyed)
BAD_COMPOSED = [
    (['trajectory,disturbance', '--ros-args', '-p', 'trajectory:=not-json'], 'composed: trajectory: ', 'trajectory'),
    (['disturbance,trajectory', '--ros-args', '-p', 'duration_s:=-5'], 'composed: disturbance: ', 'duration_s'),
    (['trajectory,position_controller', '--ros-args', '-p', 'controller_type:=banana'],
     'composed: position_controller: ', 'controller_type'),
    (['trajectory,heli_sim'], "composed: 'heli_sim' is not a composable node", 'recorder run their own loops'),
    (['trajectory,trajectory'], 'composed: a node is named twice', 'trajectory,trajectory'),
    ([','], 'composed: no node given', 'separated by commas'),
]


@pytest.mark.parametrize('args,head,name', BAD_COMPOSED, ids=[a[0] + (a[-1] if len(a) > 1 else '')
                                                               for a, _h, _n in BAD_COMPOSED])
def test_bad_composition_is_refused_in_one_line_naming_the_node(ros_env, procs, args, head, name):
    proc = procs.start('bad', ['bash', SCRIPTS / 'node.sh', 'composed', *args], ros_env)
    proc.wait(timeout=HANG_GUARD_S)
    text = procs.output(proc)
    assert proc.returncode == 2, text
    assert 'Traceback' not in text, text
    lines = [ln for ln in text.splitlines() if ln.startswith('composed')]
    assert len(lines) == 1 and lines[0].startswith(head) and name in lines[0], text


def test_integer_for_a_float_parameter_is_accepted_and_the_simulator_alone_flies_trim(
        ros_env, procs, tmp_path):
    """`-p duration_s:=1` (an integer) runs; the simulator alone in realtime publishes state,
    odometry and clock from trim at its rate (no controller: open loop on the trim inputs)."""
    from nav_msgs.msg import Odometry
    from rosgraph_msgs.msg import Clock
    types = {'/clock': Clock, '/heli/odom': Odometry, '/heli/state': HeliState}
    logger, log_file = _logger(procs, ros_env, tmp_path, 'alone',
                               ['/clock:rosgraph_msgs/Clock', '/heli/odom:nav_msgs/Odometry',
                                '/heli/state:interfaces_pkg/HeliState'])
    sim = _sim(procs, ros_env, 'alone', {'mode': 'realtime', 'duration_s': 1, 'min_state_subscribers': 1,
                                         'controller_wait_s': 0, 'initial_position_ned': '[0,0,-5]'})
    sim.wait(timeout=HANG_GUARD_S)
    procs.stop(logger)
    text = procs.output(sim)
    assert sim.returncode == 0, text
    assert 'flying open loop on the trim inputs' in text
    got = _read(log_file, types)
    states = got['/heli/state']
    assert [m.step for m in states] == list(range(201))
    assert len(got['/clock']) == 201 and len(got['/heli/odom']) == 201
    assert states[0].position.z == -5.0
    trim = states[0].applied_inputs
    assert all(m.applied_inputs == trim for m in states)
    final = _final_status(text)
    assert final['finished'] and final['commands'] == 0 and final['missed_commands'] == 0


def _silent_publisher(node_name, msg_type, topic):
    """A script of a node that publishes ``msg_type`` on ``topic`` (a heli_graph constant name)
    with the graph's QoS and never sends anything: a matched publisher that stays mute."""
    return f'''
import time
import heli_graph as graph
import rclpy
from interfaces_pkg.msg import {msg_type}
rclpy.init()
node = rclpy.create_node('{node_name}')
pub = graph.make_publisher(node, {msg_type}, graph.{topic})
print('{node_name} ready', flush=True)
while rclpy.ok():
    time.sleep(0.2)
'''


MUTE_COMMANDER = _silent_publisher('mute_commander', 'RotorCommand', 'TOPIC_ROTOR_CMD')


def test_realtime_start_holds_state_0_for_a_first_command_then_starts_anyway(ros_env, procs, tmp_path):
    """Realtime start: with a command publisher that never answers, the simulator holds state 0
    and sends it again (every 50 ms) for controller_wait_s, says so, then starts the clock and
    flies the trim open loop to its end; every resend is in the status and on /heli/state."""
    logger, log_file = _logger(procs, ros_env, tmp_path, 'hold', ['/heli/state:interfaces_pkg/HeliState'])
    mute = procs.python('mute', [_script(tmp_path, 'mute', MUTE_COMMANDER)], ros_env)
    sim = _sim(procs, ros_env, 'hold', {'mode': 'realtime', 'duration_s': 0.5, 'min_state_subscribers': 1,
                                        'controller_wait_s': 1.0})
    sim.wait(timeout=HANG_GUARD_S)
    procs.stop(logger)
    procs.stop(mute)
    text = procs.output(sim)
    assert sim.returncode == 0, text
    assert 'realtime start: no valid /heli/rotor_cmd answered state 0 within controller_wait_s = 1 s' in text, text
    final = _final_status(text)
    assert final['finished'] and final['error'] is None and final['commands'] == 0, final
    assert 1.0 <= final['startup_hold_s'] < 3.0, final
    assert 10 <= final['startup_resends'] <= 21, final      # one per 50 ms of the 1-s hold
    steps = [m.step for m in _read(log_file, {'/heli/state': HeliState})['/heli/state']]
    repeats = steps.count(0)
    assert 10 <= repeats <= 1 + final['startup_resends'], (repeats, final)
    assert steps == [0] * repeats + list(range(1, 101)), steps[:30]


# ---------------------------------------------------------------------------- isolation
SPOOF = _silent_publisher('spoofer', 'HeliState', 'TOPIC_STATE')


# Load-sensitive, not wrong: DDS may report the other publisher before its node name is
# discovered (_NODE_NAME_UNKNOWN_, seen once on a saturated machine); the refusal itself held.
@pytest.mark.flaky(reruns=2)
def test_second_simulator_on_the_domain_is_refused_and_a_spoofed_state_publisher_is_reported(
        ros_env, procs, tmp_path):
    a = _sim(procs, ros_env, 'a', {'mode': 'realtime', 'controller_wait_s': 0, 'status_period_s': 0.2})
    _wait_for(lambda: 'progress:' in procs.output(a), 'simulator A stepping')
    b = _sim(procs, ros_env, 'b', {'duration_s': 1.0, 'startup_timeout_s': 60.0})
    b.wait(timeout=HANG_GUARD_S)
    text = procs.output(b)
    assert b.returncode == 1, text
    domain = ros_env['ROS_DOMAIN_ID']
    assert re.search(rf'another simulator publishes /heli/state on ROS_DOMAIN_ID={domain} '
                     r'\(node /heli_sim\): refusing to start', text), text
    # B never stepped and sent nothing into A's domain: no status, no progress line
    assert [ln for ln in text.splitlines() if 'progress:' in ln] == [], text
    spoof = procs.python('spoof', [_script(tmp_path, 'spoof', SPOOF)], ros_env)
    _wait_for(lambda: 'another publisher of /heli/state' in procs.output(a) and
              '/spoofer' in procs.output(a), 'A reporting the spoofer')
    procs.stop(spoof)
    procs.stop(a)
    final = _final_status(procs.output(a))
    assert final is not None and final['error'] is None
    # cumulative: B's publisher and the spoofer, both gone at the end
    assert final['other_state_publishers'] >= 2 and '/spoofer' in final['other_state_publisher_names'], final


FOREIGN = '''
import math
import heli_graph as graph
import rclpy
from interfaces_pkg.msg import HeliState, RotorCommand
rclpy.init()
node = rclpy.create_node('foreign_run')
pub = graph.make_publisher(node, RotorCommand, graph.TOPIC_ROTOR_CMD)


def on_state(s):
    # an answer of another run to each of this run's steps (NaN: it must never be integrated).
    # Answering each state, rather than publishing on a timer, puts foreign answers in every
    # step's wait however fast the lockstep run goes (a 10-Hz timer once sent none in 0.25 s).
    cmd = graph.copy_answer_fields(RotorCommand(), s)
    cmd.header.frame_id = graph.tag_frame('ned', 'runB')
    cmd.inputs.collective = math.nan
    pub.publish(cmd)


graph.make_subscription(node, HeliState, graph.TOPIC_STATE, on_state)
print('foreign listening', flush=True)
rclpy.spin(node)
'''


def test_messages_of_another_run_are_ignored_and_counted(ros_env, procs, tmp_path):
    logger, log_file = _logger(procs, ros_env, tmp_path, 'runs', ['/heli/state:interfaces_pkg/HeliState'])
    foreign = procs.python('foreign', [_script(tmp_path, 'foreign', FOREIGN)], ros_env)
    _wait_for(lambda: 'foreign listening' in procs.output(foreign), 'the foreign node')
    cmdr = procs.python('cmdr', [NODES / 'commander.py'], ros_env)
    # the trajectory node of run A answers only states of run A
    traj = procs.start('traj', ['bash', SCRIPTS / 'node.sh', 'trajectory', '--ros-args',
                                '-p', 'run_id:=runA'], ros_env)
    sim = _sim(procs, ros_env, 'runs', {'duration_s': 0.25, 'min_state_subscribers': 4,
                                        'run_id': 'runA', 'command_timeout_s': 30.0})
    sim.wait(timeout=HANG_GUARD_S)
    for p in (foreign, cmdr, traj, logger):
        procs.stop(p)
    text = procs.output(sim)
    assert sim.returncode == 0, text
    final = _final_status(text)
    assert final['run_id'] == 'runA'
    assert final['foreign_messages'] > 0, final
    assert final['rejected_commands'] == 0 and final['missed_commands'] == 0, final
    assert final['commands'] == 50
    assert "ignored a message on /heli/rotor_cmd of another run (run id 'runB'" in text
    states = _read(log_file, {'/heli/state': HeliState})['/heli/state']
    assert states and all(m.header.frame_id == 'ned;run=runA' for m in states)
    assert all(math.isfinite(m.applied_inputs.collective) for m in states)

    # a trajectory node of another run ignores these states (and counts them)
    other = procs.start('traj_b', ['bash', SCRIPTS / 'node.sh', 'trajectory', '--ros-args',
                                   '-p', 'run_id:=runB', '-r', '__node:=trajectory_b'], ros_env)
    replay = procs.python('replay', [_script(tmp_path, 'replay', REPLAY), log_file], ros_env)
    replay.wait(timeout=HANG_GUARD_S)
    procs.stop(other)
    assert 'ANSWERS 0' in procs.output(replay), procs.output(replay)
    assert "ignored a message on /heli/state of another run (run id 'runA'" in procs.output(other)


REPLAY = '''
import json, sys, time
import heli_graph as graph
import rclpy
from interfaces_pkg.msg import HeliState, TrajectoryReference
from rclpy.serialization import deserialize_message
rclpy.init()
node = rclpy.create_node('replay')
answers = []
node.create_subscription(TrajectoryReference, graph.TOPIC_REFERENCE, answers.append, 10)
pub = node.create_publisher(HeliState, graph.TOPIC_STATE, 10)
deadline = time.monotonic() + 60.0
while pub.get_subscription_count() == 0 and time.monotonic() < deadline:
    rclpy.spin_once(node, timeout_sec=0.05)
lines = open(sys.argv[1]).read().splitlines()
states = [deserialize_message(bytes.fromhex(json.loads(line)['hex']), HeliState) for line in lines[:20]]
for _ in range(10):       # volatile reader: send again, as a late match loses what came before
    for m in states:
        pub.publish(m)
    rclpy.spin_once(node, timeout_sec=0.2)
end = time.monotonic() + 2.0
while time.monotonic() < end:
    rclpy.spin_once(node, timeout_sec=0.05)
print('ANSWERS', len(answers), flush=True)
'''


# ---------------------------------------------------------------------------- watchdog
PARAM_SET = '''
import sys
import rclpy
from rclpy.node import Node
from rclpy.parameter import Parameter
from rcl_interfaces.srv import SetParameters
rclpy.init()
n = Node('param_setter')
client = n.create_client(SetParameters, '/heli_sim/set_parameters')
assert client.wait_for_service(timeout_sec=60.0), 'no parameter service'
req = SetParameters.Request(parameters=[Parameter(sys.argv[1], value=float(sys.argv[2])).to_parameter_msg()])
for _ in range(6):   # a response sent before its reader was matched is lost: ask again
    fut = client.call_async(req)
    rclpy.spin_until_future_complete(n, fut, timeout_sec=20.0)
    if fut.result() is not None:
        break
res = fut.result().results[0]
print('SET', res.successful, res.reason, flush=True)
'''


def test_realtime_watchdog_fires_after_command_timeout_set_at_run_time(ros_env, procs, tmp_path):
    """A controller that stops answering in realtime: with command_timeout_s = 600 s nothing is
    missed; once it is set to 0.1 s at run time (the set takes effect), the watchdog counts the
    missed steps, holds the last command, then (after max_consecutive_missed) holds trim, names
    the controller and ends the run."""
    logger, log_file = _logger(procs, ros_env, tmp_path, 'wd', ['/heli/sim_status:std_msgs/String'])
    sim = _sim(procs, ros_env, 'wd', {'mode': 'realtime', 'command_timeout_s': 600.0,
                                      'max_consecutive_missed': 20, 'status_period_s': 0.2,
                                      'min_state_subscribers': 1})
    # set while the simulator waits for its controller (the parameter services are served then)
    setter = procs.python('set', [_script(tmp_path, 'set', PARAM_SET), 'command_timeout_s', '0.1'], ros_env)
    setter.wait(timeout=HANG_GUARD_S)
    assert 'SET True' in procs.output(setter), procs.output(setter) + procs.output(sim)
    assert 'progress: sim' not in procs.output(sim), 'the simulator started before the set'
    # the controller answers states 0..100 (trim, no wobble), then stalls
    cmdr = procs.python('cmdr', [NODES / 'commander.py', '--silent-after', '100', '--wobble', '0'],
                        ros_env)
    sim.wait(timeout=HANG_GUARD_S)       # the watchdog ends the run by itself
    procs.stop(sim)
    procs.stop(cmdr)
    procs.stop(logger)
    text = procs.output(sim)
    assert sim.returncode == 1, text     # the run ends with the watchdog's error
    assert 'parameter command_timeout_s set to 0.1: in effect now' in text
    assert 'last command held' in text
    assert 'is attitude_controller running?' in text
    final = [json.loads(m.data) for m in _read(log_file, {'/heli/sim_status': String})['/heli/sim_status']][-1]
    assert final['missed_commands'] >= 20 and final['failsafe'] == 'trim', final
    assert 'watchdog' in final['error']


# ---------------------------------------------------------------------------- param dump / load
DUMP_LOAD = '''
import sys, yaml
import rclpy
from rclpy.node import Node
from rclpy.parameter import parameter_dict_from_yaml_file, parameter_value_to_python
from rcl_interfaces.srv import GetParameters, ListParameters, SetParameters
rclpy.init()
n = Node('dump_load')
target, path = sys.argv[1], sys.argv[2]

def call(srv, name, req):
    c = n.create_client(srv, f'/{target}/{name}')
    assert c.wait_for_service(timeout_sec=60.0), name
    for _ in range(6):   # a response sent before its reader was matched is lost: ask again
        fut = c.call_async(req)
        rclpy.spin_until_future_complete(n, fut, timeout_sec=20.0)
        if fut.result() is not None:
            return fut.result()
    raise SystemExit(f'no response from /{target}/{name}')

names = sorted(call(ListParameters, 'list_parameters', ListParameters.Request()).result.names)
values = call(GetParameters, 'get_parameters', GetParameters.Request(names=names)).values
# what `ros2 param dump` writes: {node: {ros__parameters: {name: value}}}
dump = {f'/{target}': {'ros__parameters': {k: parameter_value_to_python(v) for k, v in zip(names, values)}}}
open(path, 'w').write(yaml.dump(dump, default_flow_style=False))
# what `ros2 param load` does with it (rclpy.parameter.parameter_dict_from_yaml_file), then set
params = list(parameter_dict_from_yaml_file(path).values())
res = call(SetParameters, 'set_parameters', SetParameters.Request(parameters=params)).results
print('LOADED', len(params), 'ok', sum(r.successful for r in res), flush=True)
'''


def test_param_dump_of_the_json_parameters_loads_back_without_a_crash(ros_env, procs, tmp_path):
    info = json.dumps({'scenario': {'name': 'x', 'trajectory': {'type': 'hover_hold'}}, 'mode': 'realtime'})
    # on the command line a JSON value must reach rcl as a YAML string (quoted), as in a params file
    # lockstep with no controller: it waits at the startup gate, serving its parameters
    sim = _sim(procs, ros_env, 'dump', {'startup_timeout_s': 3000.0, 'run_info': f"'{info}'"})
    traj = procs.start('traj', ['bash', SCRIPTS / 'node.sh', 'trajectory', '--ros-args', '-p',
                                'trajectory:=\'{"type": "hover_hold", "position_ned": [0, 0, -5]}\''],
                       ros_env)
    for node in ('heli_sim', 'trajectory'):
        client = procs.python(f'dl_{node}', [_script(tmp_path, 'dump_load', DUMP_LOAD), node,
                                             tmp_path / f'{node}.yaml'], ros_env)
        client.wait(timeout=HANG_GUARD_S)
        text = procs.output(client)
        assert client.returncode == 0 and 'LOADED' in text, text
        assert 'Traceback' not in text
    dumped = yaml_load(tmp_path / 'trajectory.yaml')['/trajectory']['ros__parameters']['trajectory']
    assert json.loads(dumped) == [{'type': 'hover_hold', 'position_ned': [0, 0, -5]}]
    assert sim.poll() is None and traj.poll() is None


def yaml_load(path):
    import yaml
    return yaml.safe_load(pathlib.Path(path).read_text())
