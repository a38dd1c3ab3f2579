"""Issue 23, inputs and faults: what a user injects by hand, and faults that stay where they happen.

Real processes over real DDS, each test in a domain of its own (test/conftest.py); counts come
from the nodes' counters, exit codes and logs; waits are hang guards, not timing bounds (the one
time bound, the simulator alone's first state, is read from its own status: node creation ->
state 0, which is waiting by design, not speed).

- a second graph on the domain of a running one: refused (its simulator), every node it started
  stopped, exit 1, its bag (the other run's messages only) set aside; nothing of it in the first
  run's bag (no run_info, no status, no state);
- a domain held by another run on this machine: refused before any node starts (exit 2);
- NaN and 1e6 commands and disturbances by a default-QoS publisher: every one rejected and
  counted by kind, before any staleness rule, in lockstep and in realtime; untagged ones counted
  as such;
- a spoofed (untagged) /heli/state: rejected and counted by trajectory and disturbance (no
  answer to it), and the simulator's count of other publishers stays after the spoofer left;
- a controller stopped with SIGSTOP in realtime: the watchdog (its default timeout) ends the run
  with an error naming the silent node;
- the simulator alone in realtime: state, odometry and clock at its rate, state 0 well within
  2 s of the node's creation; of two started alone, the younger gives way.
"""
import json
import math
import os
import pathlib
import signal
import subprocess
import time

import pytest
from interfaces_pkg.msg import HeliState, TrajectoryReference
from rclpy.serialization import deserialize_message
from std_msgs.msg import String

from test_graph_run import graph_processes, read_bag, scenario_file, start_graph
from test_inputs_and_isolation import HANG_GUARD_S, _final_status, _script, _sim, _wait_for

WS = pathlib.Path(__file__).resolve().parents[1]
NODES = WS / 'test' / 'nodes'
SCRIPTS = WS / 'scripts'


def _input_counts(text):
    """{node: counts} from the 'input counts:' lines a node logs when it stops."""
    out = {}
    for ln in text.splitlines():
        if ']: input counts: ' in ln:
            node = ln.split(']: input counts: ')[0].rsplit('[', 1)[1]
            out[node] = json.loads(ln.split(']: input counts: ')[1])
    return out


# ---------------------------------------------------------------------------- a refused graph
def test_a_refused_second_graph_starts_nothing_and_leaves_nothing_in_the_first_bag(ros_env, tmp_path):
    """Graph A (realtime, until stopped) runs; graph B is started on its domain. The test holds
    the domain's lock (ros_env), so no lock stops B: its simulator refuses. B's start_graph
    exits 1 saying so, no process of B is left, B's bag (only A's messages) is set aside as
    bag.other_run; A's bag holds A's run_info, statuses and states only."""
    scenario = scenario_file(tmp_path, 60.0)
    a_out, b_out = tmp_path / 'a', tmp_path / 'b'
    a = start_graph(ros_env, '--scenario', str(scenario), '--mode', 'realtime', '--duration', '0',
                    '--out', str(a_out), '--run-id', 'runA')
    try:
        assert a.returncode == 0, a.stdout + a.stderr
        t0 = time.monotonic()
        b = start_graph(ros_env, '--scenario', str(scenario), '--duration', '0', '--out', str(b_out),
                        '--run-id', 'runB')
        took = time.monotonic() - t0
        text = b.stdout + b.stderr
        assert b.returncode == 1, text
        assert 'refusing to start' in text and 'every node of this run is stopped' in text, text
        assert 'running in the background' not in text, text
        assert not graph_processes(b_out), graph_processes(b_out)
        assert not (b_out / 'graph.json').exists()
        assert (b_out / 'bag.other_run').exists() and not (b_out / 'bag').exists(), text
        print(f'refused graph: start_graph returned after {took:.1f} s')
        assert took < HANG_GUARD_S
        assert 'progress:' not in (b_out / 'logs' / 'heli_sim.log').read_text()
        assert 'progress:' in (a_out / 'logs' / 'heli_sim.log').read_text()   # A still runs
    finally:
        subprocess.run(['bash', str(SCRIPTS / 'stop_graph.sh'), str(a_out)], env=ros_env,
                       capture_output=True, timeout=HANG_GUARD_S)
    bag = read_bag(a_out / 'bag')
    infos = [json.loads(deserialize_message(raw, String).data) for raw in bag['/heli/run_info']]
    assert [i['run_id'] for i in infos] == ['runA'], infos
    statuses = [json.loads(deserialize_message(raw, String).data) for raw in bag['/heli/sim_status']]
    assert statuses and {s['run_id'] for s in statuses} == {'runA'}, {s['run_id'] for s in statuses}
    assert len({s['sim_id'] for s in statuses}) == 1
    frames = {deserialize_message(raw, HeliState).header.frame_id for raw in bag['/heli/state']}
    assert frames == {'ned;run=runA'}, frames


HOLD_DOMAIN = '''
import time
from heli_graph import claim_domain_id
domain, lock = claim_domain_id()
print('HOLDING', domain, flush=True)
while True:
    time.sleep(1.0)
'''


def test_a_domain_held_by_another_run_refuses_the_run_before_any_node_starts(ros_env, procs, tmp_path):
    """ROS_DOMAIN_ID set to a domain whose lock another run of this machine holds (a process that
    claimed it, not an ancestor): run_experiment.sh and start_graph.sh refuse at once, exit 2,
    naming the domain and the holder; nothing is started or written."""
    holder = procs.python('holder', [_script(tmp_path, 'hold', HOLD_DOMAIN)], ros_env)
    _wait_for(lambda: 'HOLDING' in procs.output(holder), 'the domain holder')
    domain = procs.output(holder).split('HOLDING', 1)[1].split()[0]
    env = dict(ros_env, ROS_DOMAIN_ID=domain)
    scenario = scenario_file(tmp_path, 1.0)
    for script in ('run_experiment.sh', 'start_graph.sh'):
        out = tmp_path / f'never_{script}'
        r = subprocess.run(['bash', str(SCRIPTS / script), '--scenario', str(scenario), '--out', str(out)],
                           env=env, capture_output=True, text=True, timeout=HANG_GUARD_S)
        assert r.returncode == 2, r.stdout + r.stderr
        assert f'ROS_DOMAIN_ID={domain} is in use by another run on this machine' in r.stderr, r.stderr
        assert f'pid {holder.pid} (' in r.stderr, r.stderr
        assert not out.exists(), 'something was started or written'


# ---------------------------------------------------------------------------- injected inputs
INJECTOR = '''
import math, sys, time
import heli_graph as graph
import rclpy
from interfaces_pkg.msg import Disturbance, HeliState, RotorCommand
rclpy.init()
node = rclpy.create_node('injector')
n, run_id = int(sys.argv[1]), sys.argv[2]
tagged = graph.tag_frame('ned', run_id)
# depth 10 alone = the ROS default profile (reliable, volatile): what `ros2 topic pub` offers
cmd_pub = node.create_publisher(RotorCommand, graph.TOPIC_ROTOR_CMD, 10)
dist_pub = node.create_publisher(Disturbance, graph.TOPIC_DISTURBANCE, 10)
seen = []
node.create_subscription(HeliState, graph.TOPIC_STATE, lambda m: seen.append(m.step), 10)
deadline = time.monotonic() + 120.0
while (not seen or cmd_pub.get_subscription_count() < 1 or dist_pub.get_subscription_count() < 1) \\
        and time.monotonic() < deadline:
    rclpy.spin_once(node, timeout_sec=0.05)
end = time.monotonic() + 1.0        # the reader's side of the match, too
while time.monotonic() < end:
    rclpy.spin_once(node, timeout_sec=0.05)


def command(value, frame):
    m = RotorCommand()          # state_step 0, as `ros2 topic pub` sends it: older than any state
    m.header.frame_id = frame
    m.inputs.collective = value
    return m


def disturbance(value):
    m = Disturbance()
    m.header.frame_id = tagged
    m.force.x = value
    return m


for _ in range(n):
    cmd_pub.publish(command(math.nan, tagged))
    cmd_pub.publish(command(1.0e6, tagged))
    cmd_pub.publish(command(0.1, 'ned'))       # valid, but untagged: not this run's
    dist_pub.publish(disturbance(math.nan))
    dist_pub.publish(disturbance(1.0e6))
    end = time.monotonic() + 0.05
    while time.monotonic() < end:
        rclpy.spin_once(node, timeout_sec=0.01)
print('INJECTED', n, 'at step', max(seen), flush=True)
time.sleep(1.0)
'''


@pytest.mark.parametrize('mode', ['lockstep', 'realtime'])
def test_nan_and_1e6_inputs_by_a_default_qos_publisher_are_rejected_and_counted(
        ros_env, procs, tmp_path, mode):
    """Tagged NaN and 1e6 commands and disturbances (state_step 0, as `ros2 topic pub` sends)
    during a tagged run: every one is rejected and counted by kind, also in lockstep where they
    are older than the state (validated before the staleness rule, so none is counted stale);
    an untagged valid command is counted untagged, never flown. Realtime reads every waiting
    sample, so none is overwritten unseen."""
    n = 10
    cmdr = procs.python('cmdr', [NODES / 'commander.py', '--wobble', '0'], ros_env)
    sim = _sim(procs, ros_env, 'inj', {'mode': mode, 'duration_s': 0.0 if mode == 'realtime' else 600.0,
                                       'run_id': 'inj', 'command_timeout_s': 30.0,
                                       'min_state_subscribers': 1, 'status_period_s': 0.2})
    _wait_for(lambda: 'progress:' in procs.output(sim), 'the simulator stepping')
    inj = procs.python('inj', [_script(tmp_path, 'inj', INJECTOR), str(n), 'inj'], ros_env)
    inj.wait(timeout=HANG_GUARD_S)
    assert 'INJECTED' in procs.output(inj), procs.output(inj)
    procs.stop(sim)
    procs.stop(cmdr)
    text = procs.output(sim)
    assert sim.returncode == 0, text
    final = _final_status(text)
    got = (final['rejected_commands'], final['rejected_disturbances'], final['untagged_messages'])
    print(f'{mode}: rejected commands, disturbances, untagged {got} of {(2 * n, 2 * n, n)} sent')
    if mode == 'lockstep':     # reliable inputs: every one arrives, every one is counted
        assert got == (2 * n, 2 * n, n), final
    else:
        # best effort (docs/graph.md, "Timing"): what arrives is every one checked and counted;
        # a machine loaded far beyond its cores may lose a few on the way (none at load 8-12)
        assert all(0.8 * want <= g <= want for g, want in zip(got, (2 * n, 2 * n, n))), final
    assert final['stale_messages'] == 0 and final['foreign_messages'] == 0, final
    assert 'rejected /heli/rotor_cmd for step 0: non-finite rotor command' in text
    assert 'rejected /heli/disturbance for step 0: non-finite disturbance' in text
    assert 'rejected an untagged message on /heli/rotor_cmd' in text
    line = [ln for ln in text.splitlines() if 'progress:' in ln][-1]
    assert f'rejected: commands {got[0]}, disturbances {got[1]}, untagged {got[2]}' in line, line


# ---------------------------------------------------------------------------- spoofing
SPOOFER = '''
import sys, time
import heli_graph as graph
import rclpy
from interfaces_pkg.msg import HeliState
rclpy.init()
node = rclpy.create_node('spoofer')
n = int(sys.argv[1])
pub = node.create_publisher(HeliState, graph.TOPIC_STATE, 10)     # a plain rclpy publisher
deadline = time.monotonic() + 120.0
while pub.get_subscription_count() < 2 and time.monotonic() < deadline:   # trajectory, disturbance
    time.sleep(0.05)
time.sleep(1.0)
for k in range(n):
    m = HeliState()
    m.header.frame_id = 'ned'           # untagged
    m.step = 1_000_000 + k
    m.mass = 30.0
    m.inertia.x = m.inertia.y = m.inertia.z = 1.0
    pub.publish(m)
    time.sleep(0.02)
print('SPOOFED', n, flush=True)
time.sleep(0.5)
'''


def test_a_spoofed_state_is_rejected_and_counted_by_every_reader_and_stays_counted(
        ros_env, procs, tmp_path):
    """A tagged realtime run with trajectory and disturbance (composed); a plain publisher of
    untagged /heli/state comes, sends, and goes. Both nodes reject every spoofed state (counted
    in their input counts, no reference answers one), and the simulator's final status still
    counts the spoofer among the other /heli/state publishers seen, with its name."""
    n = 50
    log_file = tmp_path / 'ref.jsonl'
    logger = procs.python('logger', [NODES / 'topic_logger.py', log_file,
                                     '/heli/reference:interfaces_pkg/TrajectoryReference'], ros_env)
    env_nodes = procs.start('env', ['bash', SCRIPTS / 'node.sh', 'composed', 'trajectory,disturbance',
                                    '--ros-args', '-p', 'run_id:=sp', '-p', 'mode:=realtime'], ros_env)
    cmdr = procs.python('cmdr', [NODES / 'commander.py', '--wobble', '0'], ros_env)
    sim = _sim(procs, ros_env, 'sp', {'mode': 'realtime', 'duration_s': 0.0, 'run_id': 'sp',
                                      'command_timeout_s': 30.0, 'min_state_subscribers': 3,
                                      'status_period_s': 0.2})
    _wait_for(lambda: 'progress:' in procs.output(sim), 'the simulator stepping')
    spoof = procs.python('spoof', [_script(tmp_path, 'spoof', SPOOFER), str(n)], ros_env)
    spoof.wait(timeout=HANG_GUARD_S)
    assert f'SPOOFED {n}' in procs.output(spoof), procs.output(spoof)
    _wait_for(lambda: '/spoofer' in procs.output(sim), 'the simulator reporting the spoofer')
    time.sleep(1.0)                      # a few status periods after the spoofer left
    for p in (sim, cmdr, env_nodes, logger):
        procs.stop(p)
    final = _final_status(procs.output(sim))
    assert final is not None and final['error'] is None, procs.output(sim)
    assert final['other_state_publishers'] >= 1, final
    assert '/spoofer' in final['other_state_publisher_names'], final
    counts = _input_counts(procs.output(env_nodes))
    assert set(counts) == {'trajectory', 'disturbance'}, procs.output(env_nodes)
    print(f'spoofed states counted: {counts} of {n} sent')
    for node in ('trajectory', 'disturbance'):
        # realtime inputs are best effort: what arrives is checked and counted (all 50 at load
        # 8-12; 48 of 50 once at load 30 with 10-deep inputs, hence the 50-deep ones now)
        assert 0.8 * n <= counts[node]['untagged_messages'] <= n, counts
    assert 'rejected an untagged message on /heli/state while run' in procs.output(env_nodes)
    refs = [deserialize_message(bytes.fromhex(json.loads(ln)['hex']), TrajectoryReference)
            for ln in log_file.read_text().splitlines()]
    assert refs and max(r.state_step for r in refs) < 1_000_000, 'a spoofed state was answered'


# ---------------------------------------------------------------------------- watchdog
def test_a_stopped_controller_ends_a_realtime_run_naming_it(ros_env, procs, tmp_path):
    """Realtime with the default watchdog (command_timeout_s 25 ms): the commander is stopped
    with SIGSTOP after 1 s of flight. The simulator holds the last command, then the trim, and
    ends the run by itself with exit 1 and an error naming the silent node (/test_commander).
    max_consecutive_missed is raised to 100 steps so that a loaded machine's hiccup before the
    SIGSTOP cannot end the run first."""
    cmdr = procs.python('cmdr', [NODES / 'commander.py', '--wobble', '0'], ros_env)
    sim = _sim(procs, ros_env, 'wd', {'mode': 'realtime', 'duration_s': 0.0,
                                      'max_consecutive_missed': 100, 'status_period_s': 0.2,
                                      'min_state_subscribers': 1})
    _wait_for(lambda: 'progress: sim 1.' in procs.output(sim), '1 s of flight')
    assert sim.poll() is None, procs.output(sim)
    os.kill(cmdr.pid, signal.SIGSTOP)
    try:
        sim.wait(timeout=HANG_GUARD_S)
    finally:
        os.kill(cmdr.pid, signal.SIGCONT)
    text = procs.output(sim)
    assert sim.returncode == 1, text
    err = [ln for ln in text.splitlines() if 'stopped: watchdog' in ln]
    assert err and '/test_commander went silent' in err[0] and 'the run ends here' in err[0], text
    assert 'watchdog: no rotor command from /test_commander for' in text
    assert '(> command_timeout_s = 0.025 s)' in text, text     # the realtime default


# ---------------------------------------------------------------------------- alone
def test_the_simulator_alone_in_realtime_publishes_at_once(ros_env, procs, tmp_path):
    """No parameter but the mode and a duration: state, odometry and clock at the state rate
    (one of each per step), state 0 less than 2 s after the node was created (it waits for no
    controller and settles 0.1 s: issue 23 saw a minute of silence)."""
    from nav_msgs.msg import Odometry
    from rosgraph_msgs.msg import Clock
    log_file = tmp_path / 'alone.jsonl'
    logger = procs.python('logger', [NODES / 'topic_logger.py', log_file, '/clock:rosgraph_msgs/Clock',
                                     '/heli/odom:nav_msgs/Odometry',
                                     '/heli/state:interfaces_pkg/HeliState'], ros_env)
    time.sleep(2.0)                      # the logger's participant exists before the simulator
    # 3 s: the simulator does not wait for discovery (a participant that existed before may be
    # found only after 1-2 s here); the logger then gets the states before from their
    # transient-local history (1000 deep), as a `ros2 topic echo` started first would
    sim = _sim(procs, ros_env, 'alone', {'mode': 'realtime', 'duration_s': 3.0})
    sim.wait(timeout=HANG_GUARD_S)
    time.sleep(0.5)
    procs.stop(logger)
    text = procs.output(sim)
    assert sim.returncode == 0, text
    final = _final_status(text)
    assert final['finished'] and final['commands'] == 0, final
    print(f'alone: node creation -> state 0 {final["first_state_after_s"]:.3f} s')
    assert final['first_state_after_s'] < 2.0, final
    types = {'/clock': Clock, '/heli/odom': Odometry, '/heli/state': HeliState}
    got = {t: [] for t in types}
    for line in log_file.read_text().splitlines():
        rec = json.loads(line)
        got[rec['topic']].append(deserialize_message(bytes.fromhex(rec['hex']), types[rec['topic']]))
    assert sorted({m.step for m in got['/heli/state']}) == list(range(601))
    assert len(got['/heli/odom']) >= 601
    assert got['/clock']        # volatile: the ticks after the logger matched
    assert all(math.isfinite(m.position.z) for m in got['/heli/state'])


def test_of_two_simulators_started_alone_the_younger_gives_way(ros_env, procs, tmp_path):
    """Two simulators started by hand, alone, in realtime, 0.5 s apart: neither waits out
    discovery, so the younger may step before it sees the older; it then stops by itself with
    the refusal error (the older's /heli/sim_status), or refuses at its gate. The older one
    flies on, with no error."""
    a = _sim(procs, ros_env, 'old', {'mode': 'realtime', 'status_period_s': 0.2})
    _wait_for(lambda: 'progress:' in procs.output(a), 'the first simulator stepping')
    time.sleep(0.5)
    b = _sim(procs, ros_env, 'young', {'mode': 'realtime', 'status_period_s': 0.2})
    b.wait(timeout=HANG_GUARD_S)
    text = procs.output(b)
    assert b.returncode == 1, text
    assert ('refusing to start' in text or 'started before this one, steps on' in text), text
    assert a.poll() is None, procs.output(a)
    _wait_for(lambda: procs.output(a).count('progress:') >= 10, 'more progress of the first')
    procs.stop(a)
    final = _final_status(procs.output(a))
    assert final is not None and final['error'] is None, procs.output(a)
