"""Issue 23, recording and readers under load (docs/recording.md, "Coverage check" and "Faults stay
where they happen"), over real processes and real DDS:

- a recorder starved for a few seconds (SIGSTOP) loses messages: stop_graph.sh says so, naming
  the topics and the sim-time gaps, and exits 3;
- a realtime run with the recorder SIGSTOPped, then SIGKILLed: the simulator's publishes are not
  delayed (its own measure in the final status), the flight ends normally, the recovered bag
  loses at most 1 s of sim time before the kill, and the coverage check reports the rest;
- default-QoS publishers (what ``ros2 topic pub`` offers) of a command and of a state are
  recorded;
- SIGINT to every node of a realtime graph at once (what ``ros2 launch`` does on Ctrl-C): every
  node exits 0 within 5 s and the simulator's final status is in its log.
- plain rclpy participants joining and leaving a realtime graph run with the users' environment
  (issue 29): the run flies to its end on loopback UDP, the bag complete.
- the realtime transport choice keeps a user's own profile file or discovery range, and a bad
  HELI_REALTIME_TRANSPORT is refused before anything starts.

Each run is short (a few seconds of sim time). Timing bounds are loose guards against the
failures the issue saw (a publish delayed by a reader: tens of ms or a stopped loop; a 22-s
recorder stop; a 5-s flush per publisher), not speed targets (those: scripts/bench/bench_realtime.py).
"""
import json
import os
import pathlib
import re
import signal
import subprocess
import sys
import time

from rosbags.highlevel import AnyReader

from heli_sim_pkg.recording.bag import make_typestore

WS = pathlib.Path(__file__).resolve().parents[1]
HANG_S = 300.0


def start_graph(env, out, *args):
    """scripts/start_graph.sh ARGS (the graph runs in the background); the pids by node."""
    res = subprocess.run(['bash', str(WS / 'scripts' / 'start_graph.sh'), '--out', str(out),
                          '--run-id', 'rtfaults', *args], env=env, capture_output=True,
                         text=True, timeout=HANG_S)
    assert res.returncode == 0, res.stdout + res.stderr
    return json.loads((out / 'graph.json').read_text())


def stop_graph(env, out):
    return subprocess.run(['bash', str(WS / 'scripts' / 'stop_graph.sh'), str(out)], env=env,
                          capture_output=True, text=True, timeout=HANG_S)


def log(out, node):
    path = out / 'logs' / f'{node}.log'
    return path.read_text(errors='replace') if path.exists() else ''


def wait_for(pred, what, timeout=HANG_S, out=None):
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        if pred():
            return
        time.sleep(0.05)
    logs = '' if out is None else '\n'.join(f'--- {n}\n{log(out, n)[-3000:]}' for n in
                                            ('heli_sim', 'recorder'))
    raise AssertionError(f'timed out waiting for {what}\n{logs}')


def sim_time_s(out):
    """The simulator's last progress line's sim time (0 before the first)."""
    found = re.findall(r'progress: sim ([0-9.]+) s', log(out, 'heli_sim'))
    return float(found[-1]) if found else 0.0


def final(out):
    line = [ln for ln in log(out, 'heli_sim').splitlines() if 'finished:' in ln][-1]
    return json.loads(line.split('finished:', 1)[1])


def alive(pid):
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    try:
        return pathlib.Path(f'/proc/{pid}/stat').read_text().rsplit(')', 1)[1].split()[0] != 'Z'
    except OSError:
        return False


def test_a_starved_recorder_fails_the_run_naming_the_topics_and_gaps(ros_env, tmp_path):
    """Lockstep (as fast as the graph goes): the recorder SIGSTOPped for 6 s of sim time falls
    more than its 1000-message queues behind; stop_graph.sh exits 3 and names /heli/state and its gap."""
    out = tmp_path / 'g'
    pids = start_graph(ros_env, out, '--scenario', 'paper_attitude_gust', '--controller', 'smc',
                       '--duration', '15')
    wait_for(lambda: sim_time_s(out) >= 1.0, 'the run to start', out=out)
    os.kill(pids['recorder'], signal.SIGSTOP)
    t_stop = sim_time_s(out)
    try:   # stopped for 6 s of sim time (1200 steps: more than its 1000-message queues)
        wait_for(lambda: sim_time_s(out) >= t_stop + 6.0, 'sim time to move on', out=out)
    finally:
        os.kill(pids['recorder'], signal.SIGCONT)
    wait_for(lambda: 'finished:' in log(out, 'heli_sim') or not alive(pids['heli_sim']),
             'the simulator to finish', out=out)
    res = stop_graph(ros_env, out)
    text = res.stdout + res.stderr
    steps = final(out)['step'] + 1
    assert res.returncode == 3, text
    assert 'the bag is incomplete' in text, text
    m = re.search(r'/heli/state: (\d+) of (\d+) steps missing \(sim time ([0-9.]+)-([0-9.]+) s',
                  text)
    assert m and int(m.group(2)) == steps and int(m.group(1)) > 0, text
    cov = json.loads((out / 'coverage.json').read_text())
    assert not cov['complete'] and cov['topics']['/heli/state']['missing_steps'] == int(m.group(1))
    print(f'starved recorder: {m.group(0)}')


def test_realtime_readers_stopped_and_killed_do_not_delay_the_flight(ros_env, tmp_path):
    """Realtime, 8 s: the recorder SIGSTOPped for 2 s, resumed, then SIGKILLed. The simulator's
    publishes stay short (publish_max_ms, its own wall-clock measure of every step's publishes),
    the run finishes without a watchdog or divergence, and after recover_bag.py the bag reaches
    to within 1 s of sim time of the kill; the coverage check names what is missing after it."""
    out = tmp_path / 'g'
    pids = start_graph(ros_env, out, '--scenario', 'tuned_attitude_gust', '--controller',
                       'feso_smc', '--mode', 'realtime', '--duration', '8')
    wait_for(lambda: sim_time_s(out) >= 1.0, 'the run to start', out=out)
    os.kill(pids['recorder'], signal.SIGSTOP)
    time.sleep(2.0)
    os.kill(pids['recorder'], signal.SIGCONT)
    wait_for(lambda: sim_time_s(out) >= 5.0, 'sim time 5 s', out=out)
    time.sleep(0.5)
    t_kill = sim_time_s(out)
    os.kill(pids['recorder'], signal.SIGKILL)
    wait_for(lambda: 'finished:' in log(out, 'heli_sim') or 'stopped:' in log(out, 'heli_sim'),
             'the simulator to finish', out=out)
    status = final(out)
    res = stop_graph(ros_env, out)
    text = res.stdout + res.stderr
    assert status['finished'] and status['error'] is None and status['failsafe'] is None, status
    # a reader's full queue cost a synchronous publisher ~0.5 ms per message (5-8 per step);
    # the period is 5 ms. A loose guard against a reader that blocks the loop (the issue: the
    # aircraft diverged 0.25 s after the kill), not a speed bound: seen 6.98 ms with 24 steps
    # over 2 ms beside the rest of the suite at load 11 (UDP-only transport of the tests)
    assert status['publish_max_ms'] < 20.0, status
    assert res.returncode == 3 and '/heli/state:' in text, text
    assert 'recover_bag.py' in text, text
    rec = subprocess.run([sys.executable, str(WS / 'scripts' / 'recover_bag.py'), str(out / 'bag')],
                         capture_output=True, text=True, env=ros_env, timeout=HANG_S)
    assert rec.returncode == 0, rec.stdout + rec.stderr
    with AnyReader([out / 'bag'], default_typestore=make_typestore()) as reader:
        conns = [c for c in reader.connections if c.topic == '/heli/state']
        last = max(t for _c, t, _r in reader.messages(connections=conns)) / 1e9
    # t_kill is the last progress line before the kill (sim time moves on between): a lower bound
    assert last >= t_kill - 1.0, (last, t_kill)
    print(f'realtime: publish_max_ms {status["publish_max_ms"]:.2f}, slow_publishes '
          f'{status["slow_publishes"]}, late {status["late_commands"]} of {status["commands"]}; '
          f'recorder killed at sim >= {t_kill:.2f} s, recovered bag to {last:.3f} s')


_DEFAULT_QOS_PUB = r'''
import sys, time, rclpy
from interfaces_pkg.msg import HeliState, RotorCommand
rclpy.init()
node = rclpy.create_node('hand_sender')
cmd = node.create_publisher(RotorCommand, '/heli/rotor_cmd', 10)     # ros2 topic pub's QoS
state = node.create_publisher(HeliState, '/heli/state', 10)
deadline = time.monotonic() + 60
while (cmd.get_subscription_count() < 1 or state.get_subscription_count() < 1) and \
        time.monotonic() < deadline:
    time.sleep(0.05)
time.sleep(1.0)
for k in range(5):
    c = RotorCommand(); c.header.frame_id = 'hand'; c.state_step = 900 + k
    c.inputs.collective = 0.123
    cmd.publish(c)
    s = HeliState(); s.header.frame_id = 'spoof'; s.step = 700 + k
    state.publish(s)
    time.sleep(0.05)
time.sleep(1.0)
print('sent', flush=True)
'''


def test_default_qos_publishers_are_recorded(ros_env, procs, tmp_path):
    """A command and a state sent with the ROS default QoS (reliable, volatile, depth 10) reach
    the bag: the recorder's /heli/rotor_cmd has a volatile subscription beside its transient-local
    one, its /heli/state is volatile; each message is written once."""
    bag = tmp_path / 'bag'
    rec = procs.python('recorder', ['-m', 'heli_sim_pkg.nodes.recorder_node', '--ros-args', '-p',
                                    f'output:={bag}'], ros_env)
    wait_for(lambda: 'recorder ready' in procs.output(rec), 'recorder ready')
    pub = procs.python('hand_sender', ['-c', _DEFAULT_QOS_PUB], ros_env)
    assert pub.wait(HANG_S) == 0, procs.output(pub)
    assert procs.stop(rec) == 0
    text = rec.log_path.read_text()
    assert 'incompatible QoS' not in text, text
    from rclpy.serialization import deserialize_message
    from interfaces_pkg.msg import HeliState, RotorCommand
    got = {'/heli/rotor_cmd': [], '/heli/state': []}
    with AnyReader([bag], default_typestore=make_typestore()) as reader:
        for conn, _t, raw in reader.messages():
            if conn.topic in got:
                got[conn.topic].append(bytes(raw))
    cmds = [deserialize_message(r, RotorCommand) for r in got['/heli/rotor_cmd']]
    sts = [deserialize_message(r, HeliState) for r in got['/heli/state']]
    assert [c.state_step for c in cmds] == [900, 901, 902, 903, 904]
    assert all(c.header.frame_id == 'hand' and abs(c.inputs.collective - 0.123) < 1e-12
               for c in cmds)
    assert [s.step for s in sts] == [700, 701, 702, 703, 704]


_ECHO = r'''
import rclpy
from interfaces_pkg.msg import HeliState
from nav_msgs.msg import Odometry
from rosgraph_msgs.msg import Clock
rclpy.init()
node = rclpy.create_node('echo_like_reader')      # what ros2 topic echo subscribes with
subs = [node.create_subscription(t, n, lambda m: None, 10) for t, n in
        ((HeliState, '/heli/state'), (HeliState, '/heli/state_estimate'),
         (Odometry, '/heli/odom'), (Clock, '/clock'))]
print('reading', flush=True)
rclpy.spin(node)
'''


def test_sigint_to_every_node_at_once_exits_0_within_5_s_with_the_final_status(ros_env, procs,
                                                                                tmp_path):
    """ros2 launch's Ctrl-C: SIGINT to every node of a realtime graph in the same moment (this
    test is their parent, as launch is), after a reader of four of the simulator's topics died
    without a word (SIGKILL: it stays matched until its lease ends and never acknowledges). The
    simulator waited up to 5 s per publisher for it (issue 23 item 10); now 2 s in all, and its
    final status is logged first. Every node exits 0 within 5 s; the recorder's figure is timed
    from the signal."""
    from heli_sim_pkg.run.experiment import prepare_graph
    from heli_sim_pkg.world.scenario import load_scenario
    out = tmp_path / 'g'
    graph = prepare_graph(load_scenario('tuned_attitude_gust'), 'feso_smc', 'realtime', out,
                          duration_s=0.0, run_id='rtfaults')
    graph.env = dict(ros_env)
    try:
        graph.start_all()
        echo = procs.python('echo', ['-c', _ECHO], ros_env)
        wait_for(lambda: 'reading' in procs.output(echo) and sim_time_s(out) >= 2.0,
                 'the run to start', out=out)
        time.sleep(1.0)                       # matched by now (the reader was up before)
        os.killpg(echo.pid, signal.SIGKILL)
        time.sleep(0.5)
        t0 = time.monotonic()
        for proc in graph.procs.values():
            os.killpg(proc.pid, signal.SIGINT)
        exits, codes = {}, {}
        while len(exits) < len(graph.procs) and time.monotonic() - t0 < 15.0:
            for node, proc in graph.procs.items():
                if node not in exits and proc.poll() is not None:
                    exits[node], codes[node] = time.monotonic() - t0, proc.returncode
            time.sleep(0.02)
    finally:
        graph.stop_all()
    assert set(exits) == set(graph.procs), exits
    assert codes == {n: 0 for n in graph.procs}, (codes, {n: log(out, n)[-1500:] for n in codes})
    assert max(exits.values()) < 5.0, exits
    status = final(out)
    assert status['error'] is None and not status['finished'], status
    m = re.search(r'stopped ([0-9.]+) s after the stop signal arrived', log(out, 'recorder'))
    assert m and float(m.group(1)) <= exits['recorder'] + 0.05, (m, exits)
    print('exit after SIGINT to all (s): ' + ', '.join(f'{n} {t:.2f}' for n, t in exits.items()))


_JOINER = r'''
import sys, time, rclpy
rclpy.init()
node = rclpy.create_node(f'joiner_{sys.argv[1]}')
end = time.monotonic() + 1.0
while time.monotonic() < end:
    rclpy.spin_once(node, timeout_sec=0.05)
print('joined', sys.argv[1], 'saw', len(node.get_node_names()), 'nodes', flush=True)
node.destroy_node()
rclpy.shutdown()
'''


def test_participants_joining_a_realtime_graph_do_not_stop_the_flight(ros_env, procs, tmp_path):
    """Issue 29: a process joining the domain (``ros2 node list``, ``topic echo``, here a plain
    rclpy node) stalled the one-hop loop for 0.15-0.34 s in some runs on Fast DDS's shared
    memory, and the watchdog ended the run (docs/graph.md, "Realtime transport"). The graph runs
    with the users' environment (scripts/env.sh: discovery range LOCALHOST, no profile file: not
    the tests' UDP profile); eight joiners start 0.6 s apart with rmw's default transports
    (shared memory too): every graph process talks loopback UDP only, the run flies its 10 s
    with no failsafe, and the bag is complete."""
    env = {k: v for k, v in ros_env.items()
           if k not in ('FASTRTPS_DEFAULT_PROFILES_FILE', 'FASTDDS_DEFAULT_PROFILES_FILE')}
    env['ROS_AUTOMATIC_DISCOVERY_RANGE'] = 'LOCALHOST'
    out = tmp_path / 'g'
    pids = start_graph(env, out, '--scenario', 'tuned_figure8', '--controller', 'smc',
                       '--mode', 'realtime', '--duration', '10')
    profile = str(WS / 'heli_sim_pkg' / 'config' / 'fastdds_realtime_udp.xml')
    for name, pid in pids.items():
        environ = dict(item.split('=', 1) for item in
                       pathlib.Path(f'/proc/{pid}/environ').read_text().split('\0') if '=' in item)
        assert environ.get('FASTRTPS_DEFAULT_PROFILES_FILE') == profile, (name, environ)
        assert environ.get('ROS_AUTOMATIC_DISCOVERY_RANGE') == 'SUBNET', (name, environ)
    wait_for(lambda: sim_time_s(out) >= 1.0, 'the run to start', out=out)
    joiners = []
    for k in range(8):
        joiners.append(procs.python(f'joiner{k}', ['-c', _JOINER, str(k)], env))
        time.sleep(0.6)
    wait_for(lambda: 'finished:' in log(out, 'heli_sim') or 'stopped:' in log(out, 'heli_sim'),
             'the simulator to finish', out=out)
    saw = [procs.output(p) for p in joiners]
    res = stop_graph(env, out)
    text = res.stdout + res.stderr
    assert 'stopped:' not in log(out, 'heli_sim'), log(out, 'heli_sim')[-3000:]
    status = final(out)
    assert status['finished'] and status['error'] is None and status['failsafe'] is None, status
    assert res.returncode == 0, text            # the coverage check: the bag has every step
    seen = [int(n) for s in saw for n in re.findall(r'saw (\d+) nodes', s)]
    assert len(seen) == 8 and max(seen) >= 3, saw    # they joined, and discovered the graph
    with AnyReader([out / 'bag'], default_typestore=make_typestore()) as reader:
        conns = [c for c in reader.connections if c.topic == '/heli/state']
        steps = {reader.deserialize(r, c.msgtype).step
                 for c, _t, r in reader.messages(connections=conns)}
    assert steps == set(range(2001)), (len(steps), min(steps), max(steps))
    print(f'realtime with 8 joiners: missed {status["missed_commands"]}, late '
          f'{status["late_commands"]} of {status["commands"]}; joiners: {saw}')


def test_realtime_transport_choice_keeps_the_users_settings_and_refuses_a_bad_value(ros_env,
                                                                                    tmp_path):
    """realtime_transport_env: the loopback-UDP profile only for the users' LOCALHOST range with
    no profile file of their own; HELI_REALTIME_TRANSPORT=default keeps rmw's transports; a bad
    value is refused by start_graph.sh before anything starts (exit 2, the variable named)."""
    from heli_sim_pkg.run.experiment import realtime_transport_env
    profile = str(WS / 'heli_sim_pkg' / 'config' / 'fastdds_realtime_udp.xml')
    got = realtime_transport_env({'ROS_AUTOMATIC_DISCOVERY_RANGE': 'LOCALHOST'})
    assert got == {'ROS_AUTOMATIC_DISCOVERY_RANGE': 'SUBNET', 'FASTRTPS_DEFAULT_PROFILES_FILE':
                   profile, 'FASTDDS_DEFAULT_PROFILES_FILE': profile}
    assert pathlib.Path(profile).is_file()
    for env in ({'ROS_AUTOMATIC_DISCOVERY_RANGE': 'SUBNET'}, {},
                {'ROS_AUTOMATIC_DISCOVERY_RANGE': 'LOCALHOST', 'FASTRTPS_DEFAULT_PROFILES_FILE': '/x.xml'},
                {'ROS_AUTOMATIC_DISCOVERY_RANGE': 'LOCALHOST', 'HELI_REALTIME_TRANSPORT': 'default'}):
        assert realtime_transport_env(env) == env
    env = dict(ros_env, HELI_REALTIME_TRANSPORT='shm')
    res = subprocess.run(['bash', str(WS / 'scripts' / 'start_graph.sh'), '--out',
                          str(tmp_path / 'never'), '--scenario', 'tuned_figure8', '--controller',
                          'smc', '--mode', 'realtime', '--duration', '1'], env=env,
                         capture_output=True, text=True, timeout=HANG_S)
    assert res.returncode == 2 and "HELI_REALTIME_TRANSPORT='shm' is not one of udp, default" in \
        res.stderr, res.stdout + res.stderr
    assert 'Traceback' not in res.stdout + res.stderr
    assert not (tmp_path / 'never').exists(), 'something was started or written'


def _bag_statuses(bag):
    """The /heli/sim_status dicts and the /diagnostics simulator messages of a bag, in order."""
    statuses, diags = [], []
    with AnyReader([bag], default_typestore=make_typestore()) as reader:
        conns = [c for c in reader.connections if c.topic in ('/heli/sim_status', '/diagnostics')]
        for c, _t, raw in reader.messages(connections=conns):
            msg = reader.deserialize(raw, c.msgtype)
            if c.topic == '/heli/sim_status':
                statuses.append(json.loads(msg.data))
            else:
                diags += [(s.level, s.message) for s in msg.status if s.name.startswith('heli_sim')]
    return statuses, diags


def test_a_simulator_stall_is_reported_as_the_simulators_and_the_run_goes_on(ros_env, tmp_path):
    """Issue 29 (d): the simulator's own loop stalled on purpose for 0.3 s (the test hook
    HELI_TEST_SIM_STALL; docs/graph.md, "Simulator stalls"). Before, it caught up the 60 missed
    steps at once on the last command held, and the watchdog ended the run naming
    /attitude_controller. Now the clock slips, the stall is the simulator's (its log, the
    status, /diagnostics and the bag say so), no controller is blamed, and the run flies on."""
    env = dict(ros_env, HELI_TEST_SIM_STALL='1.5:0.3')
    out = tmp_path / 'g'
    start_graph(env, out, '--scenario', 'tuned_attitude_gust', '--controller', 'feso_smc',
                '--mode', 'realtime', '--duration', '4')
    wait_for(lambda: 'finished:' in log(out, 'heli_sim') or 'stopped:' in log(out, 'heli_sim'),
             'the simulator to finish', out=out)
    text = log(out, 'heli_sim')
    res = stop_graph(env, out)
    assert 'stopped:' not in text and 'went silent' not in text, text[-3000:]
    assert 'stalling the simulator' in text and 'simulator stall:' in text, text[-3000:]
    status = final(out)
    assert status['finished'] and status['error'] is None and status['failsafe'] is None, status
    assert status['sim_stalls'] >= 1 and status['sim_stall_max_ms'] >= 280.0, status
    assert status['sim_slipped_s'] >= 0.28, status
    # the missed steps were not flown at once: sim time is behind wall time by the slip
    assert status['wall_time_s'] - status['sim_time_s'] >= 0.25, status
    # command age timed from the first state after the stall: no run of missed steps from it
    assert status['missed_commands'] < 25, status     # max_consecutive_missed's default
    assert res.returncode == 0, res.stdout + res.stderr     # the bag has every state
    statuses, diags = _bag_statuses(out / 'bag')
    assert statuses and statuses[-1]['sim_stalls'] == status['sim_stalls'], statuses[-1:]
    assert any(level in (1, b'\x01') and 'sim stalls' in message for level, message in diags), diags
    print(f'simulator stall: {status["sim_stalls"]} stall(s), longest {status["sim_stall_max_ms"]:.1f} '
          f'ms, {status["sim_slipped_s"]:.3f} s slipped, missed {status["missed_commands"]}, late '
          f'{status["late_commands"]} of {status["commands"]}')


def test_a_background_graph_goes_down_when_its_simulator_stops_with_an_error(ros_env, tmp_path):
    """Issue 29 (d): a start_graph.sh realtime run (no duration: until stopped) whose simulator
    stops with an error (here the watchdog, the flight computer SIGSTOPped) used to leave the
    other nodes running at SCHED_FIFO until stop_graph.sh. Its supervisor now takes them down
    (the recorder last: the bag is closed and readable); stop_graph.sh then only checks the
    bag. A clean end is left to stop_graph.sh as before (the other tests of this file)."""
    out = tmp_path / 'g'
    pids = start_graph(ros_env, out, '--scenario', 'tuned_attitude_gust', '--controller',
                       'feso_smc', '--mode', 'realtime', '--duration', '0')
    sup = int((out / 'supervisor.pid').read_text())
    assert alive(sup)
    wait_for(lambda: sim_time_s(out) >= 1.0, 'the run to start', out=out)
    fc = pids['flight_computer'] if 'flight_computer' in pids else pids['attitude_controller']
    os.kill(fc, signal.SIGSTOP)
    try:
        wait_for(lambda: 'stopped:' in log(out, 'heli_sim'), 'the watchdog to end the run',
                 timeout=60, out=out)
    finally:
        os.kill(fc, signal.SIGCONT)
    t0 = time.monotonic()
    wait_for(lambda: not any(alive(p) for p in pids.values()), 'every node to exit', timeout=60,
             out=out)
    took = time.monotonic() - t0
    wait_for(lambda: not alive(sup), 'the supervisor to exit', timeout=10, out=out)
    sup_log = log(out, 'supervisor')
    assert 'heli_sim stopped with an error (watchdog: no rotor command' in sup_log, sup_log
    assert 'the graph is down' in sup_log and 'killed' not in sup_log, sup_log
    assert (out / 'bag' / 'metadata.yaml').exists(), 'the recorder did not close the bag'
    res = stop_graph(ros_env, out)
    assert res.returncode in (0, 3), res.stdout + res.stderr
    assert not (out / 'graph.json').exists() and not (out / 'supervisor.pid').exists()
    print(f'background graph down {took:.2f} s after the simulator stopped; {sup_log.strip()}')
