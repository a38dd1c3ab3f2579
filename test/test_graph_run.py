"""The whole graph, as a user runs it: scripts/run_experiment.sh, real processes, real DDS, a bag.

- a short lockstep scenario: every topic in the bag at the expected count, and a second run,
  composed (--compose), gives byte-identical payloads on every per-step topic;
- the same scenario in process (heli_sim_pkg.run.inprocess) gives the same states, sample for sample;
- Ctrl-C in the middle: a readable bag, complete up to the signal, no process left;
- a controller killed in the middle: the run names it, exits non-zero, leaves a readable bag.
"""
import json
import math
import os
import pathlib
import re
import signal
import subprocess
import sys
import time

import pytest
import yaml
from rosbags.highlevel import AnyReader

import heli_graph as graph
from heli_sim_pkg.recording.bag import make_typestore

WS = pathlib.Path(__file__).resolve().parents[1]
RUN = WS / 'scripts' / 'run_experiment.sh'
PER_STEP_TOPICS = ('/heli/state', '/heli/state_estimate', '/heli/odom', '/clock', '/heli/rotor_cmd',
                   '/heli/attitude_setpoint', '/heli/reference', '/heli/disturbance',
                   '/heli/observer/position', '/heli/observer/attitude')


def without_startup_repeats(steps):
    """The state steps of a bag with the startup handshake's repeats of state 0 dropped.

    A lockstep simulator sends state 0 again when its answers have not come after
    STARTUP_RESEND_S (docs/graph.md, "startup_resends"), so on a loaded machine a bag may start
    0, 0, 1, 2, ... (seen in a full suite beside other work). Only leading repeats of 0 are
    dropped: a repeat or a gap anywhere else still fails the caller's check."""
    k = 0
    while k + 1 < len(steps) and steps[k] == 0 and steps[k + 1] == 0:
        k += 1
    return steps[k:]


def scenario_file(tmp_path, duration_s, name='graph_test'):
    """An attitude-gust scenario of the paper's shape, shortened, at the default 200 Hz."""
    doc = {
        'name': name, 'description': 'graph test: 5 deg attitude hold with a moment pulse',
        'duration_s': duration_s, 'mode': 'attitude',
        'trajectory': {'type': 'attitude_step', 'target_deg': [5.0, 5.0, 5.0]},
        'disturbances': [{'type': 'pulse', 'start_s': 0.3, 'width_s': 0.3, 'moment_nm': 10.0,
                          'axes': ['x', 'y', 'z']}],
        'initial_state': {'position_ned': [0.0, 0.0, -10.0], 'yaw_deg': 0.0},
        'gains': 'table5', 'seed': 0, 'windows': {'disturbance': [0.3, 'end']},
    }
    path = tmp_path / f'{name}.yaml'
    path.write_text(yaml.safe_dump(doc))
    return path


# The run id the graph tests give run_experiment.sh (its default is a random one): two runs with
# the same inputs, the run id among them, repeat bit for bit; in-process bags get it too.
RUN_ID = 'graphtest'


def start_run(env, scenario, out, controller='feso_smc', extra=(), run_id=RUN_ID):
    return subprocess.Popen(['bash', str(RUN), '--scenario', str(scenario), '--controller', controller,
                             '--out', str(out), '--no-analysis',
                             *(() if run_id is None else ('--run-id', run_id)), *extra], env=env,
                            stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                            start_new_session=True)


# Longer than the graph's own worst start (experiment.Graph._start_recorder: 60 s, one restart
# of a hung recorder, 120 s) plus a short run: a hang then fails with the graph's message.
RUN_TIMEOUT_S = 300


def start_graph(env, *args):
    """scripts/start_graph.sh ARGS, to its return (it starts the graph in the background)."""
    return subprocess.run(['bash', str(WS / 'scripts' / 'start_graph.sh'), *args], env=env,
                          capture_output=True, text=True, timeout=RUN_TIMEOUT_S)


def run_logs(proc):
    """The last lines of every node log of the run ``proc`` (its ``--out``), for a failure message."""
    out_dir = pathlib.Path(proc.args[proc.args.index('--out') + 1])
    parts = []
    for log in sorted((out_dir / 'logs').glob('*.log')):
        lines = log.read_text(errors='replace').splitlines()
        parts.append(f'--- {log.name} ({len(lines)} lines)\n' + '\n'.join(lines[-25:]))
    return '\n'.join(parts) or f'(no node logs in {out_dir / "logs"})'


def finish(proc, timeout=RUN_TIMEOUT_S):
    try:
        out, _ = proc.communicate(timeout=timeout)
    except subprocess.TimeoutExpired:
        os.killpg(proc.pid, signal.SIGKILL)
        out, _ = proc.communicate()
        pytest.fail(f'run_experiment.sh did not finish in {timeout} s:\n{out}\n{run_logs(proc)}')
    return proc.returncode, out


def graph_processes(out):
    """Processes still running that belong to the run in ``out`` (its params file is in their argv)."""
    found = []
    for d in pathlib.Path('/proc').iterdir():
        if not d.name.isdigit():
            continue
        try:
            cmd = (d / 'cmdline').read_bytes().replace(b'\0', b' ').decode(errors='replace')
        except OSError:
            continue
        if str(out) in cmd and int(d.name) != os.getpid():
            found.append(f'{d.name}: {cmd}')
    return found


def read_bag(bag_dir):
    """{topic: [raw bytes, ...]} in bag order, read back with rosbags."""
    out = {}
    with AnyReader([pathlib.Path(bag_dir)], default_typestore=make_typestore()) as reader:
        for conn, _t, raw in reader.messages():
            out.setdefault(conn.topic, []).append(bytes(raw))
    return out


def states(reader_topics):
    from rclpy.serialization import deserialize_message
    from interfaces_pkg.msg import HeliState
    return [deserialize_message(raw, HeliState) for raw in reader_topics['/heli/state']]


@pytest.fixture
def short_scenario(tmp_path):
    return scenario_file(tmp_path, 1.0)


def test_lockstep_run_records_every_topic_estimate_is_truth_and_repeats_every_topic_bit_for_bit(
        ros_env, tmp_path, short_scenario):
    """The first run with every node a process of its own (--separate); the second in lockstep's
    default layout, composed (the four answering nodes in two processes), repeats the first one's
    every per-step topic byte for byte."""
    code_a, out_a = finish(start_run(ros_env, short_scenario, tmp_path / 'a', extra=('--separate',)))
    assert code_a == 0, out_a
    assert '(lockstep, a process per node)' in out_a and 'composed' not in out_a, out_a
    assert sorted(p.name for p in (tmp_path / 'a' / 'logs').glob('*.log')) == [
        'attitude_controller.log', 'disturbance.log', 'heli_sim.log', 'position_controller.log',
        'recorder.log', 'trajectory.log']
    assert 'finished 1.00 s of sim time' in out_a
    bag_a = read_bag(tmp_path / 'a' / 'bag')
    for topic in PER_STEP_TOPICS:
        assert len(bag_a.get(topic, [])) == 201, (topic, len(bag_a.get(topic, [])))
    assert len(bag_a['/heli/run_info']) == 1
    assert len(bag_a['/heli/sim_status']) >= 1
    meta = yaml.safe_load((tmp_path / 'a' / 'bag' / 'metadata.yaml').read_text())
    counts = {t['topic_metadata']['name']: t['message_count']
              for t in meta['rosbag2_bagfile_information']['topics_with_message_count']}
    # the sensor topics exist in every bag but carry nothing on the ideal profile (no sensors)
    assert counts.pop('/heli/imu') == 0 and counts.pop('/heli/gnss') == 0
    assert counts.pop('/heli/gnss/fix') == 0 and counts.pop('/heli/gnss/velocity') == 0
    assert counts == {t: len(v) for t, v in bag_a.items()}, 'metadata.yaml disagrees with the files'
    assert [m.step for m in states(bag_a)] == list(range(201))
    assert {m.header.frame_id for m in states(bag_a)} == {f'ned;run={RUN_ID}'}
    # ideal profile: the controllers' input is the truth, bit for bit
    assert bag_a['/heli/state_estimate'] == bag_a['/heli/state']

    # the analysis of this real-graph bag agrees with an independent recomputation from the bag
    res = subprocess.run([sys.executable, str(WS / 'scripts' / 'analyze_bag.py'), str(tmp_path / 'a' / 'bag'),
                          '--out', str(tmp_path / 'a' / 'analysis')], capture_output=True, text=True)
    assert res.returncode == 0, res.stderr
    metrics = json.loads((tmp_path / 'a' / 'analysis' / 'metrics.json').read_text())
    for key in ('scenario', 'controller', 'sim_time_s', 'wall_time_s', 'realtime_factor',
                'attitude_max_abs_error_deg', 'attitude_rms_error_deg', 'position_max_abs_error_m',
                'position_rms_error_m', 'windows'):
        assert key in metrics, key
    assert metrics['scenario'] == 'graph_test' and metrics['controller'] == 'feso_smc'
    from interfaces_pkg.msg import AttitudeSetpoint
    from rclpy.serialization import deserialize_message
    sps = {m.state_step: m for m in (deserialize_message(r, AttitudeSetpoint)
                                     for r in bag_a['/heli/attitude_setpoint'])}
    st = states(bag_a)
    in_window = [m for m in st if 0.3 <= m.header.stamp.sec + m.header.stamp.nanosec * 1e-9 < 1.0]
    roll_err = max(abs(math.degrees(m.roll - sps[m.step].roll)) for m in in_window)
    got = metrics['windows']['disturbance']['attitude_max_abs_error_deg']['roll']
    assert abs(got - roll_err) < 1e-9, (got, roll_err)

    code_b, out_b = finish(start_run(ros_env, short_scenario, tmp_path / 'b'))
    assert code_b == 0, out_b
    assert ('composed: environment (trajectory, disturbance); flight_computer (attitude_controller, '
            'position_controller)') in out_b, out_b
    assert sorted(p.name for p in (tmp_path / 'b' / 'logs').glob('*.log')) == [
        'environment.log', 'flight_computer.log', 'heli_sim.log', 'recorder.log']
    bag_b = read_bag(tmp_path / 'b' / 'bag')
    for topic in PER_STEP_TOPICS + ('/heli/run_info',):
        assert bag_a[topic] == bag_b[topic], f'the composed run differs from the first on {topic}'
    assert not graph_processes(tmp_path / 'a') and not graph_processes(tmp_path / 'b')


def test_graph_run_equals_in_process_run(ros_env, tmp_path, short_scenario):
    from heli_sim_pkg.run.inprocess import run_scenario
    code, out = finish(start_run(ros_env, short_scenario, tmp_path / 'g'))
    assert code == 0, out
    graph_states = states(read_bag(tmp_path / 'g' / 'bag'))
    result = run_scenario(str(short_scenario), 'feso_smc')
    assert result.diverged is None
    assert len(result.t_s) == len(graph_states) == 201
    for k, m in enumerate(graph_states):
        assert (m.roll, m.pitch, m.yaw) == tuple(result.euler_rad[k]), f'attitude differs at step {k}'
        assert (m.position.x, m.position.y, m.position.z) == tuple(result.position_ned_m[k]), k


def wait_for_progress(proc, min_sim_s, timeout=240):
    """Read run_experiment's output until a progress line shows at least ``min_sim_s`` of sim time."""
    lines = []
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        line = proc.stdout.readline()
        if not line:
            break
        lines.append(line)
        if 'progress: sim' in line and float(line.split('progress: sim')[1].split()[0]) >= min_sim_s:
            return lines
    os.killpg(proc.pid, signal.SIGKILL)
    pytest.fail('no progress from run_experiment.sh:\n' + ''.join(lines) + '\n' + run_logs(proc))


def test_ctrl_c_leaves_a_readable_complete_bag_and_no_process(ros_env, tmp_path):
    scenario = scenario_file(tmp_path, 60.0, 'graph_long')
    out = tmp_path / 'int'
    proc = start_run(ros_env, scenario, out, run_id=None)   # as a user types it: a random run id
    head = ''.join(wait_for_progress(proc, 1.0))
    os.kill(proc.pid, signal.SIGINT)  # Ctrl-C reaches run_experiment; the nodes run in sessions of their own
    code, text = finish(proc, timeout=60)
    text = head + text
    assert code == 130, text
    assert 'interrupted' in text
    assert not graph_processes(out), graph_processes(out)
    run_id = re.search(r', run id ([0-9a-f]{8});', text)
    assert run_id, text
    bag = read_bag(out / 'bag')
    assert {m.header.frame_id for m in states(bag)} == {f'ned;run={run_id.group(1)}'}
    raw = [m.step for m in states(bag)]
    steps = without_startup_repeats(raw)
    assert len(steps) > 200 and steps == list(range(len(steps))), 'states missing before the signal'
    n = len(raw)   # a repeated state 0 is answered again (from the nodes' caches)
    for topic in ('/heli/rotor_cmd', '/heli/reference', '/heli/observer/attitude'):
        # each answers a state; the last state may have gone out unanswered when the signal came
        assert n - 1 <= len(bag[topic]) <= n, (topic, len(bag[topic]), n)


@pytest.mark.parametrize('compose', [False, True], ids=['separate', 'composed'])
def test_killed_controller_is_named_and_the_bag_survives(ros_env, tmp_path, compose):
    scenario = scenario_file(tmp_path, 60.0, 'graph_kill')
    out = tmp_path / 'kill'
    proc = start_run(ros_env, scenario, out, extra=() if compose else ('--separate',))
    wait_for_progress(proc, 1.0)
    victims = [p for p in graph_processes(out) if 'attitude_controller' in p and 'bash' not in p]
    assert len(victims) == 1, graph_processes(out)
    os.kill(int(victims[0].split(':')[0]), signal.SIGKILL)
    code, text = finish(proc, timeout=60)
    assert code != 0, text
    assert ('node flight_computer (attitude_controller, position_controller) exited' if compose
            else 'node attitude_controller exited') in text, text
    assert not graph_processes(out), graph_processes(out)
    steps = without_startup_repeats([m.step for m in states(read_bag(out / 'bag'))])
    assert len(steps) > 200 and steps == list(range(len(steps)))


def test_start_graph_and_stop_graph(ros_env, tmp_path, short_scenario):
    out = tmp_path / 'bg'
    # a run id that rcl's parameter parser would read as a double unless params.yaml quotes it
    # (a clean-clone CI run drew 510876e5: every node but the simulator refused it)
    start = start_graph(ros_env, '--scenario', str(short_scenario), '--controller', 'smc',
                        '--duration', '0', '--out', str(out), '--run-id', '510876e5')
    assert start.returncode == 0, start.stdout + start.stderr
    assert 'stop it with: scripts/stop_graph.sh' in start.stdout
    try:
        deadline = time.monotonic() + 60
        while time.monotonic() < deadline and 'progress: sim 1.' not in (out / 'logs' / 'heli_sim.log').read_text():
            time.sleep(0.2)
        # lockstep's default layout: heli_sim, recorder, environment, flight_computer; and the
        # graph's supervisor (it takes the nodes down if the simulator stops with an error)
        running = graph_processes(out)
        assert len([p for p in running if '--supervise' not in p]) == 4, running
        assert len(running) == 5, running
    finally:
        stop = subprocess.run(['bash', str(WS / 'scripts' / 'stop_graph.sh'), str(out)], env=ros_env,
                              capture_output=True, text=True, timeout=120)
    assert stop.returncode == 0, stop.stdout + stop.stderr
    assert 'killed' not in stop.stdout, stop.stdout  # every node stopped on SIGINT
    assert not graph_processes(out), graph_processes(out)
    msgs = states(read_bag(out / 'bag'))
    steps = without_startup_repeats([m.step for m in msgs])
    assert len(steps) > 200 and steps == list(range(len(steps)))  # ran past the scenario's 1 s
    assert {graph.run_of(m.header.frame_id) for m in msgs} == {'510876e5'}


def test_bad_scenario_is_refused_before_any_node_starts(ros_env, tmp_path):
    bad = scenario_file(tmp_path, 1.0, 'graph_bad')
    doc = yaml.safe_load(bad.read_text())
    doc['disturbances'][0]['width_s'] = -1.0
    bad.write_text(yaml.safe_dump(doc))
    code, text = finish(start_run(ros_env, bad, tmp_path / 'never'))
    assert code == 2, text
    assert 'graph_bad.yaml' in text and 'disturbances[0].width_s' in text, text
    assert not (tmp_path / 'never').exists(), 'something was started or written'
    code, text = finish(start_run(ros_env, scenario_file(tmp_path, 1.0, 'graph_ok'), tmp_path / 'never',
                                  run_id='a;b'))
    assert code == 2 and "--run-id 'a;b': must be 1-64 characters" in text, text
    assert not (tmp_path / 'never').exists(), 'something was started or written'
    # start_graph.sh refuses it too, in its own name
    start = start_graph(ros_env, '--scenario', str(bad), '--out', str(tmp_path / 'never'))
    assert start.returncode == 2, start.stdout + start.stderr
    assert start.stderr.startswith('start_graph: invalid scenario: ') and 'width_s' in start.stderr, \
        start.stderr
    assert 'Traceback' not in start.stdout + start.stderr
    assert not (tmp_path / 'never').exists(), 'something was started or written'


def test_a_shared_memory_port_abandoned_by_a_killed_node_does_not_hang_the_next_run(
        ros_env, tmp_path, short_scenario):
    """The user's transports (LOCALHOST: Fast DDS adds shared memory): an empty port segment, as
    a node SIGKILLed while creating it leaves, made the first participant of that domain (the
    recorder) hang in rcl_node_init for good; the graph removes it before it starts."""
    from heli_graph import claim_domain_id
    env = {k: v for k, v in ros_env.items()
           if k not in ('FASTRTPS_DEFAULT_PROFILES_FILE', 'FASTDDS_DEFAULT_PROFILES_FILE')}
    env['ROS_AUTOMATIC_DISCOVERY_RANGE'] = 'LOCALHOST'

    def port_of(domain):   # the user-traffic unicast port of participant 0 (RTPS: PB + DG*d + d3)
        return pathlib.Path('/dev/shm') / f'fastrtps_port{7400 + 250 * domain + 11}'

    # a domain whose port-0 segment does not exist (one left by an earlier run outside the
    # tests, even a healthy one, would not be ours to replace)
    claims, domain = [], int(env['ROS_DOMAIN_ID'])
    while port_of(domain).exists() and len(claims) < 30:
        domain, lock = claim_domain_id()
        claims.append(lock)
    if port_of(domain).exists():
        pytest.skip('no claimable domain without a Fast DDS port-0 segment in /dev/shm')
    env['ROS_DOMAIN_ID'] = str(domain)
    port = port_of(domain)
    port.touch()
    old = time.time() - 60.0
    os.utime(port, (old, old))
    try:
        code, out = finish(start_run(env, short_scenario, tmp_path / 'shm'), timeout=120)
    finally:
        if port.exists() and port.stat().st_size == 0:
            port.unlink()
        for lock in claims:
            lock.close()
    assert code == 0, out
    assert f'removed 1 abandoned Fast DDS shared-memory file(s) left by a killed process ({port.name})' in out \
        or f'({port.name}, ' in out, out
    assert 'finished 1.00 s of sim time' in out


def _may_use_fifo():
    """Whether this machine lets a child of ours run under SCHED_FIFO 70 (tried, not guessed:
    a container may refuse it even to root)."""
    code = 'import os; os.sched_setscheduler(0, os.SCHED_FIFO, os.sched_param(70))'
    return subprocess.run([sys.executable, '-c', code], capture_output=True).returncode == 0


@pytest.mark.parametrize('layout', ['world', 'composed', 'separate'])
def test_a_realtime_run_gives_its_nodes_the_realtime_priorities_in_order(ros_env, tmp_path,
                                                                         short_scenario, layout):
    """run_experiment.sh --mode realtime: every process gets its realtime priority (SCHED_FIFO
    where the system allows it: the simulator, then the attitude loop, the position loop, the
    reference and disturbance streams; else the same order as nice values), the processes really
    run at it, and the run flies to its end; a bad HELI_REALTIME_PRIORITY is refused before any
    node starts. The world layout (the realtime default): the simulator's process, hosting
    trajectory and disturbance, at the simulator's level, the flight computer at the attitude
    loop's; ``--compose``: the flight computer so, the environment at the streams' level;
    ``--separate``: every node at its own level.

    The clock starts only once the loop is closed: the simulator holds state 0 (sent again)
    until its first command came, so the first recorded command answers state 0 and the 0.3-s
    moment pulse is flown under control (without the hold, a clean-clone run saw the first
    setpoint at 0.68 s and diverged; and no command can answer state 0, because each controller
    sees state 0 before its other input). The observers' telemetry comes at the realtime
    telemetry rate, 50 Hz of sim time."""
    from rclpy.serialization import deserialize_message
    from interfaces_pkg.msg import ObserverState, RotorCommand
    from std_msgs.msg import String
    from heli_sim_pkg.run.experiment import COMPOSED, REALTIME_FIFO, WORLD, process_priority
    out = tmp_path / 'rt'
    if layout == 'composed':
        want = {'heli_sim': 70, 'flight_computer': 60, 'environment': 40}
        label = {g: f'{g} ({", ".join(COMPOSED[g])})' for g in COMPOSED}
        names = {g: ','.join(COMPOSED[g]) for g in COMPOSED}    # composed's argument
        assert COMPOSED['flight_computer'][0] == 'attitude_controller'   # served first
    elif layout == 'world':
        want = {'heli_sim': 70, 'flight_computer': 60}
        label = {'flight_computer': f'flight_computer ({", ".join(COMPOSED["flight_computer"])})',
                 'heli_sim': f'heli_sim ({", ".join(WORLD)})'}
        names = {'flight_computer': ','.join(COMPOSED['flight_computer']),
                 'heli_sim': ','.join(WORLD)}
        assert WORLD[0] == 'heli_sim'     # its loop serves its own inputs first
    else:
        want, label, names = dict(REALTIME_FIFO), {}, {}
    extra = ('--mode', 'realtime') + {'world': (), 'composed': ('--compose',),
                                      'separate': ('--separate',)}[layout]
    proc = start_run(ros_env, short_scenario, out, extra=extra)
    seen = {}
    deadline = time.monotonic() + RUN_TIMEOUT_S
    while proc.poll() is None and time.monotonic() < deadline and len(seen) < len(want):
        for line in graph_processes(out):             # read each process's policy while it runs
            pid, cmd = line.split(': ', 1)
            words = cmd.split(' ')
            for name in want:
                if (names[name] in words if name in names else
                        f'node.sh {name} ' in cmd or any(w.endswith(f'/{name}') for w in words)):
                    got = process_priority(int(pid))
                    if got is not None:
                        seen[name] = got
        time.sleep(0.1)
    code, text = finish(proc)
    assert code == 0 and 'finished 1.00 s of sim time' in text, text + run_logs(proc)
    bag = read_bag(out / 'bag')
    commands = [deserialize_message(raw, RotorCommand) for raw in bag['/heli/rotor_cmd']]
    assert commands and commands[0].state_step == 0, [c.state_step for c in commands[:5]]
    # the observers' telemetry at 50 Hz of sim time in realtime (telemetry_rate_hz): at most one
    # message per 20-ms period (4 states), and one for most of them; the commands every state
    for topic in ('/heli/observer/attitude', '/heli/observer/position'):
        steps = [deserialize_message(raw, ObserverState).state_step for raw in bag[topic]]
        periods = [k // 4 for k in steps]
        assert len(set(periods)) == len(periods) and len(steps) >= 0.6 * len(commands) / 4, \
            (topic, len(steps), len(commands), steps[:12])
    final = json.loads(deserialize_message(bag['/heli/sim_status'][-1], String).data)
    # a step whose newest command is older than the realtime watchdog's 25 ms is counted missed
    # (the last command holds): a loaded machine may have a few; the run must fly to its end
    assert final['finished'] and final['error'] is None and final['failsafe'] is None, final
    assert final['startup_hold_s'] > 0 and final['startup_resends'] >= 1, final
    line = next(ln for ln in text.splitlines() if 'realtime priorities:' in ln)
    if _may_use_fifo():
        for name, level in want.items():
            assert f'{label.get(name, name)} SCHED_FIFO {level}' in line, line
            assert seen.get(name) == f'SCHED_FIFO {level}', (name, seen)
        assert 'less than the asked' not in text
    else:
        assert 'less than the asked realtime priority' in text, text
    assert not graph_processes(out)
    env = dict(ros_env, HELI_REALTIME_PRIORITY='highest')
    code, text = finish(start_run(env, short_scenario, tmp_path / 'never', extra=('--mode', 'realtime')))
    assert code == 2 and 'HELI_REALTIME_PRIORITY: must be one of fifo, nice, none' in text, text
    assert not (tmp_path / 'never').exists(), 'something was started or written'


def test_one_metrics_engine_a_graph_bag_and_the_in_process_run_give_the_same_metrics(ros_env, tmp_path):
    """A 1.2-s trajectory scenario (position and attitude errors, yaw near 180 deg, a window
    starting mid-run) through the lockstep graph, analysed by the driver in process (no call
    into scripts/): the bag's metrics (bag_tracking_stats, and metrics.json's max/RMS) equal the
    same scenario's in-process RunResult.metrics bit for bit, the command activity too.
    Tolerance 0 on one machine: the graph's states equal the in-process run's bit for bit (the
    test above), the bag keeps the float64 values, time is integer ns * 1e-9 on both sides and one
    engine computes both; another CPU may differ in the last ulp of the run itself, not here."""
    from heli_sim_pkg.analysis import bag_tracking_stats, load_run
    from heli_sim_pkg.run.inprocess import run_scenario
    doc = {'name': 'graph_metrics', 'description': 'graph test: one metrics engine',
           'duration_s': 1.2, 'mode': 'trajectory',
           'trajectory': {'type': 'figure8_climb', 'size_x_m': 40.0, 'size_y_m': 20.0,
                          'period_s': 40.0, 'climb_rate_m_s': 0.3, 'ramp_s': 0.5,
                          'yaw_mode': 'fixed', 'yaw_deg': 179.0},
           'disturbances': [{'type': 'pulse', 'start_s': 0.3, 'width_s': 0.4, 'moment_nm': 10.0,
                             'axes': ['x', 'y', 'z']}],
           'initial_state': {'position_ned': [0.0, 0.0, -10.0], 'yaw_deg': 179.0},
           'gains': 'tuned6', 'seed': 0, 'windows': {'disturbance': [0.3, 1.05]}}
    scenario = tmp_path / 'graph_metrics.yaml'
    scenario.write_text(yaml.safe_dump(doc))
    proc = subprocess.Popen(['bash', str(RUN), '--scenario', str(scenario), '--controller',
                             'feso_smc', '--out', str(tmp_path / 'g'), '--run-id', RUN_ID],
                            env=ros_env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                            text=True, start_new_session=True)
    code, out = finish(proc)
    assert code == 0, out
    assert 'analyze_bag: 1 run(s) ->' in out and 'metrics and figures in' in out, out
    result = run_scenario(str(scenario), 'feso_smc')
    assert result.diverged is None and 'position_m' in result.metrics['evaluation']
    run = load_run(tmp_path / 'g' / 'bag')
    same(bag_tracking_stats(run), result.metrics)
    metrics = json.loads((tmp_path / 'g' / 'analysis' / 'metrics.json').read_text())
    same(metrics['command_activity'], json.loads(json.dumps(result.command_activity)))
    for win, got in (('evaluation', metrics), ('disturbance', metrics['windows']['disturbance'])):
        for key, err, stat in (('attitude_max_abs_error_deg', 'attitude_deg', 'max_abs'),
                               ('attitude_rms_error_deg', 'attitude_deg', 'rms'),
                               ('position_max_abs_error_m', 'position_m', 'max_abs'),
                               ('position_rms_error_m', 'position_m', 'rms')):
            assert got[key] == {ax: v[stat] for ax, v in result.metrics[win][err].items()}, (win, key)


def same(a, b, path=''):
    """a == b for nested dicts of floats, NaN (and JSON's null) equal to NaN; the path of the
    first difference in the assertion."""
    def nan(x):
        return x is None or (isinstance(x, float) and math.isnan(x))
    if isinstance(a, dict) and isinstance(b, dict):
        assert sorted(a) == sorted(b), (path, sorted(a), sorted(b))
        for k in a:
            same(a[k], b[k], f'{path}.{k}')
    elif isinstance(a, (list, tuple)) and isinstance(b, (list, tuple)):
        assert len(a) == len(b), path
        for i, (x, y) in enumerate(zip(a, b)):
            same(x, y, f'{path}[{i}]')
    elif not (nan(a) and nan(b)):
        assert a == b, (path, a, b)
