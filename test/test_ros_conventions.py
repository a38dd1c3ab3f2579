"""The ROS 2 conventions a user's tools expect (issue 27), over real DDS and real bags.

- a short lockstep run (scripts/run_experiment.sh) on the realistic profile: the bag's /tf has,
  for every state step, map -> base_link equal to /heli/state and map -> base_link_estimate equal
  to /heli/state_estimate (position exact, attitude within 1e-12 as rotation matrices built here
  independently of the conversion code); /tf_static has the fixed frames; /diagnostics is OK;
- the diagnostics levels from the simulator's status (pure): ERROR for a dead controller, WARN for
  late commands; and over DDS a run whose attitude controller never answers ends in ERROR.
"""
import json
import math
import re
import pathlib
import subprocess
import sys
import time

import numpy as np
import pytest
import yaml
from rosbags.highlevel import AnyReader

from heli_graph import conventions
from heli_sim_pkg.recording.bag import make_typestore

WS = pathlib.Path(__file__).resolve().parents[1]
RUN = WS / 'scripts' / 'run_experiment.sh'
RUN_TIMEOUT_S = 300


def scenario_file(tmp_path, duration_s, profile='realistic'):
    doc = {
        'name': 'conventions_test', 'description': 'issue 27: a short attitude hold',
        'duration_s': duration_s, 'mode': 'attitude',
        'trajectory': {'type': 'attitude_step', 'target_deg': [5.0, 5.0, 5.0]},
        'disturbances': [],
        'initial_state': {'position_ned': [1.0, 2.0, -10.0], 'yaw_deg': 30.0},
        'gains': 'tuned5r' if profile == 'realistic' else 'table5', 'seed': 0,
        'plant': {'profile': profile},
    }
    path = tmp_path / 'conventions_test.yaml'
    path.write_text(yaml.safe_dump(doc))
    return path


def run_graph(env, scenario, out, extra=()):
    proc = subprocess.run(['bash', str(RUN), '--scenario', str(scenario), '--controller', 'feso_smc',
                           '--out', str(out), '--no-analysis', '--run-id', 'conv', *extra],
                          env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                          timeout=RUN_TIMEOUT_S, start_new_session=True)
    return proc.returncode, proc.stdout


def read_bag(bag_dir):
    """{topic: [(log time ns, message), ...]} deserialized with rosbags."""
    out = {}
    with AnyReader([pathlib.Path(bag_dir)], default_typestore=make_typestore()) as reader:
        for conn, t_ns, raw in reader.messages():
            out.setdefault(conn.topic, []).append((t_ns, reader.deserialize(raw, conn.msgtype)))
    return out


def stamp_ns(stamp):
    return stamp.sec * 1_000_000_000 + stamp.nanosec


def rot_ned_frd(roll, pitch, yaw):
    """R = Rz(yaw) Ry(pitch) Rx(roll): FRD body -> NED world."""
    cr, sr, cp, sp, cy, sy = (math.cos(roll), math.sin(roll), math.cos(pitch), math.sin(pitch),
                              math.cos(yaw), math.sin(yaw))
    rz = np.array([[cy, -sy, 0], [sy, cy, 0], [0, 0, 1]])
    ry = np.array([[cp, 0, sp], [0, 1, 0], [-sp, 0, cp]])
    rx = np.array([[1, 0, 0], [0, cr, -sr], [0, sr, cr]])
    return rz @ ry @ rx


def rot_of_quat(q):
    w, x, y, z = q.w, q.x, q.y, q.z
    return np.array([[1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
                     [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
                     [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)]])


ENU_OF_NED = np.array([[0, 1, 0], [1, 0, 0], [0, 0, -1]], dtype=float)
FLU_OF_FRD = np.diag([1.0, -1.0, -1.0])


def assert_transform_is_state(tf, state):
    t, q = tf.transform.translation, tf.transform.rotation
    n, e, d = state.position.x, state.position.y, state.position.z
    assert (t.x, t.y, t.z) == (e, n, -d)
    assert abs(q.w ** 2 + q.x ** 2 + q.y ** 2 + q.z ** 2 - 1.0) < 1e-12
    # the FLU body in ENU, taken back to the FRD body in NED, is the state's attitude
    r = ENU_OF_NED.T @ rot_of_quat(q) @ FLU_OF_FRD
    np.testing.assert_allclose(r, rot_ned_frd(state.roll, state.pitch, state.yaw), rtol=0, atol=1e-12)


def test_a_recorded_bag_has_tf_equal_to_the_state_at_every_step_static_frames_and_diagnostics(
        ros_env, tmp_path):
    scenario = scenario_file(tmp_path, 0.25)
    code, out = run_graph(ros_env, scenario, tmp_path / 'run')
    assert code == 0, out
    bag = read_bag(tmp_path / 'run' / 'bag')
    states = [m for _, m in bag['/heli/state']]
    estimates = {m.step: m for _, m in bag['/heli/state_estimate']}
    assert [s.step for s in states] == list(range(51))
    tfs = [m for _, m in bag['/tf']]
    assert len(tfs) == len(states)       # one /tf per state step, none at a startup resend
    differs = 0
    for state, tf in zip(states, tfs):
        truth, est = tf.transforms
        assert (truth.header.frame_id, truth.child_frame_id) == ('map', 'base_link')
        assert (est.header.frame_id, est.child_frame_id) == ('map', 'base_link_estimate')
        assert stamp_ns(truth.header.stamp) == stamp_ns(est.header.stamp) == stamp_ns(state.header.stamp)
        assert_transform_is_state(truth, state)
        assert_transform_is_state(est, estimates[state.step])
        differs += (est.transform.translation.x != truth.transform.translation.x)
    assert differs > len(states) // 2, 'realistic profile: the estimate should differ from the truth'
    # /tf's log time: the latest sim stamp seen (TFMessage has no header), never ahead of the state
    static = [m for _, m in bag['/tf_static']]
    assert len(static) == 1
    frames = {(t.header.frame_id, t.child_frame_id): t.transform for t in static[0].transforms}
    assert set(frames) == {('base_link', 'base_link_frd'), ('base_link', 'imu_link'),
                           ('base_link', 'gnss_link')}
    frd = frames[('base_link', 'base_link_frd')].rotation
    np.testing.assert_allclose(rot_of_quat(frd), FLU_OF_FRD, atol=0)
    diags = [m for _, m in bag['/diagnostics']]
    assert diags, 'no /diagnostics in the bag'
    last = diags[-1].status[0]
    assert last.name == 'heli_sim: simulator' and last.hardware_id == 'heli_sim'
    assert conventions.level_of(last) == conventions.OK, (last.message, last.values)
    values = {kv.key: kv.value for kv in last.values}
    assert values['step'] == '50' and values['finished'] == 'True'
    assert values['missed_commands'] == '0' and values['late_commands'] == '0'
    assert stamp_ns(diags[-1].header.stamp) == stamp_ns(states[-1].header.stamp)
    # the controllers' reports (with their first answer, then at most 1 Hz of wall time)
    names = {st.name: conventions.level_of(st) for _, m in bag['/diagnostics'] for st in m.status}
    assert names.get('attitude_controller: controller') == conventions.OK, names
    assert names.get('position_controller: controller') == conventions.OK, names

    # the reference as a pose in map, one per state step, equal to /heli/reference
    refs = {m.state_step: m for _, m in bag['/heli/reference']}
    poses = [m for _, m in bag['/heli/reference_pose']]
    assert len(poses) == len(refs) == len(states)
    for pose, state in zip(poses, states):
        ref = refs[state.step]
        assert stamp_ns(pose.header.stamp) == stamp_ns(ref.header.stamp) and pose.header.frame_id == 'map'
        p = pose.pose.position
        assert (p.x, p.y, p.z) == (ref.position.y, ref.position.x, -ref.position.z)
        assert ref.attitude_mode
        r = ENU_OF_NED.T @ rot_of_quat(pose.pose.orientation) @ FLU_OF_FRD
        np.testing.assert_allclose(r, rot_ned_frd(ref.attitude.x, ref.attitude.y, ref.attitude.z),
                                   rtol=0, atol=1e-12)

    # the in-process runner's bag (heli_sim_pkg.run.inprocess_bag) has the same /tf, pose and NavSatFix
    from heli_sim_pkg.run.inprocess_bag import run_to_bag
    run_to_bag(str(scenario), 'feso_smc', tmp_path / 'ip', run_id='conv')
    ip = read_bag(tmp_path / 'ip')

    def values(topic, src):
        return [repr(m) for _, m in src[topic]]
    for topic in ('/tf', '/tf_static', '/heli/reference_pose', '/heli/gnss/fix', '/heli/gnss/velocity'):
        assert values(topic, ip) == values(topic, bag), topic
    ip_diag = ip['/diagnostics'][-1][1].status[0]
    assert conventions.level_of(ip_diag) == conventions.OK and ip_diag.name == 'inprocess: simulator'

    # GNSS as users read it: a NavSatFix and a velocity twist beside every GnssFix
    from heli_sim_pkg.aircraft.profile import load_profile
    spec = load_profile('realistic').gnss
    fixes = [m for _, m in bag['/heli/gnss']]
    navsats = [m for _, m in bag['/heli/gnss/fix']]
    twists = [m for _, m in bag['/heli/gnss/velocity']]
    assert fixes and len(navsats) == len(twists) == len(fixes)
    origin = conventions.DEFAULT_GEODETIC_ORIGIN
    for fix, nav, tw in zip(fixes, navsats, twists):
        assert stamp_ns(nav.header.stamp) == stamp_ns(tw.header.stamp) == stamp_ns(fix.header.stamp)
        assert nav.header.frame_id == 'gnss_link' and tw.header.frame_id == 'map'
        assert nav.status.status == 2 and nav.status.service == 1      # GBAS (RTK) fix, GPS
        ned = conventions.geodetic_to_ned((nav.latitude, nav.longitude, nav.altitude), origin)
        np.testing.assert_allclose(ned, (fix.position.x, fix.position.y, fix.position.z),
                                   rtol=0, atol=1e-6)
        h, v = spec.horizontal_sigma_m, spec.vertical_sigma_m
        assert nav.position_covariance_type == 2                          # diagonal known
        np.testing.assert_allclose(nav.position_covariance,
                                   [h * h, 0, 0, 0, h * h, 0, 0, 0, v * v], rtol=1e-15, atol=0)
        lin = tw.twist.twist.linear
        assert (lin.x, lin.y, lin.z) == (fix.velocity.y, fix.velocity.x, -fix.velocity.z)
        cov = np.asarray(tw.twist.covariance).reshape(6, 6)
        np.testing.assert_allclose(np.diag(cov)[:3], [spec.velocity_sigma_m_s ** 2] * 2
                                   + [spec.vertical_velocity_sigma_m_s ** 2], rtol=1e-15)


def test_the_geodetic_origin_maps_to_itself_and_round_trips():
    origin = (47.3977, 8.5456, 488.0)
    lat, lon, h = conventions.ned_to_geodetic((0.0, 0.0, 0.0), origin)
    assert abs(lat - origin[0]) < 1e-12 and abs(lon - origin[1]) < 1e-12 and abs(h - origin[2]) < 1e-8
    # 111.2 km per degree of latitude there (WGS-84 meridian arc): 1 km north
    lat, lon, h = conventions.ned_to_geodetic((1000.0, 0.0, 0.0), origin)
    assert abs((lat - origin[0]) * 111_180.0 - 1000.0) < 3.0 and abs(lon - origin[1]) < 1e-9
    for ned in [(120.0, -45.0, -30.0), (-2000.0, 3000.0, 10.0)]:
        back = conventions.geodetic_to_ned(conventions.ned_to_geodetic(ned, origin), origin)
        np.testing.assert_allclose(back, ned, rtol=0, atol=1e-6)
    with pytest.raises(ValueError, match='geodetic_origin.*latitude'):
        conventions.check_geodetic_origin([95.0, 0.0, 0.0])
    with pytest.raises(ValueError, match='geodetic_origin.*3 finite'):
        conventions.check_geodetic_origin([1.0, float('nan'), 0.0])


# ---------------------------------------------------------------------- levels (pure)
BASE = {'step': 10, 'error': None, 'failsafe': None, 'finished': False, 'missed_commands': 0,
        'late_commands': 0, 'rejected_commands': 0, 'other_state_publishers': 0}


@pytest.mark.parametrize('change, previous, level, words', [
    ({}, None, conventions.OK, 'running'),
    ({'finished': True}, None, conventions.OK, 'finished'),
    ({'late_commands': 3}, None, conventions.WARN, 'late commands 3'),
    ({'late_commands': 3}, {'late_commands': 3}, conventions.OK, 'running'),   # not since the last
    ({'late_commands': 5}, {'late_commands': 3}, conventions.WARN, 'late commands 5'),
    ({'rejected_commands': 1}, None, conventions.WARN, 'rejected commands 1'),
    ({'failsafe': 'hold', 'missed_commands': 4}, None, conventions.WARN, 'last command held'),
    ({'other_state_publishers': 1}, None, conventions.WARN, 'another publisher'),
    ({'failsafe': 'trim', 'missed_commands': 25}, None, conventions.ERROR, 'trim inputs held'),
    ({'error': 'no rotor command for 25 steps in a row'}, None, conventions.ERROR, 'no rotor command'),
])
def test_simulator_diagnostics_levels(change, previous, level, words):
    status = dict(BASE, **change)
    got, text = conventions.sim_level(status, previous)
    assert (got, words in text) == (level, True), (got, text)
    msg = conventions.diagnostic_array(123_000_000, [conventions.diagnostic_status('x', got, text, status)])
    assert conventions.level_of(msg.status[0]) == level
    assert {kv.key for kv in msg.status[0].values} == set(status)
    assert (msg.header.stamp.sec, msg.header.stamp.nanosec) == (0, 123_000_000)


def test_a_dead_attitude_controller_ends_the_run_in_diagnostics_error(ros_env, tmp_path):
    """Over DDS: the simulator alone with a rotor-command publisher that never answers (the
    controller is dead): the run stops on missed commands and its last /diagnostics is ERROR."""
    env = dict(ros_env)
    silent = subprocess.Popen(
        [sys.executable, '-c', SILENT_CONTROLLER], env=env, stdout=subprocess.PIPE,
        stderr=subprocess.STDOUT, text=True, start_new_session=True)
    listener = subprocess.Popen(
        [sys.executable, '-c', DIAG_LISTENER], env=env, stdout=subprocess.PIPE,
        stderr=subprocess.STDOUT, text=True, start_new_session=True)
    try:
        sim = subprocess.run(
            [str(WS / 'scripts' / 'node.sh'), 'heli_sim', '--ros-args',
             '-p', 'duration_s:=1.0', '-p', 'command_timeout_s:=0.01', '-p', 'max_consecutive_missed:=5',
             '-p', 'startup_timeout_s:=8.0'],
            env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, timeout=120)
        assert sim.returncode != 0, sim.stdout
        assert 'no rotor command for 5 steps in a row' in sim.stdout, sim.stdout
        out, _ = listener.communicate(timeout=30)
    finally:
        for p in (silent, listener):
            if p.poll() is None:
                p.kill()
                p.communicate()
    lines = [ln for ln in out.splitlines() if ln.startswith('DIAG ')]
    assert lines, out
    level, message = lines[-1][5:].split(' ', 1)
    assert int(level) == conventions.ERROR and 'no rotor command' in message, lines


# a publisher of /heli/rotor_cmd that never publishes: the simulator's startup gate opens
SILENT_CONTROLLER = '''
import rclpy, heli_graph as graph
from interfaces_pkg.msg import RotorCommand
rclpy.init()
node = rclpy.create_node('attitude_controller')
pub = graph.make_publisher(node, RotorCommand, graph.TOPIC_ROTOR_CMD)
try:
    rclpy.spin(node)
except BaseException:
    pass
'''

# prints every /diagnostics status "DIAG level message"; exits after an ERROR or 90 s
DIAG_LISTENER = '''
import time, rclpy, heli_graph as graph
from diagnostic_msgs.msg import DiagnosticArray
from heli_graph import conventions
rclpy.init()
node = rclpy.create_node('diag_listener')
seen = []
def on(msg):
    for s in msg.status:
        print('DIAG', conventions.level_of(s), s.message, flush=True)
        seen.append(conventions.level_of(s))
node.create_subscription(DiagnosticArray, conventions.TOPIC_DIAGNOSTICS, on, graph.graph_qos())
print('READY', flush=True)
end = time.monotonic() + 90
while time.monotonic() < end and conventions.ERROR not in seen:
    rclpy.spin_once(node, timeout_sec=0.1)
'''


# ---------------------------------------------------------------------- layouts (docs/layouts/)
LAYOUTS = WS / 'docs' / 'layouts'


def _field_type(store, typ, parts, where):
    """Walk ``parts`` (field names, each with an optional [i] / [:]{filter}) through ``typ``."""
    for i, part in enumerate(parts):
        m = re.fullmatch(r'([A-Za-z_]\w*)((?:\[[^\]]*\])?(?:\{[^}]*\})?)', part)
        assert m, f'{where}: cannot read {part!r}'
        name, index = m.groups()
        fields = dict(store.fielddefs[typ][1])
        assert name in fields, f'{where}: {typ} has no field {name!r} (fields: {", ".join(fields)})'
        kind, detail = fields[name]
        if kind.name in ('ARRAY', 'SEQUENCE'):
            assert index, f'{where}: {name} is an array: an index or a filter is needed'
            kind, detail = detail[0]
        else:
            assert not index, f'{where}: {name} is not an array'
        if kind.name == 'BASE':
            assert i == len(parts) - 1, f'{where}: {name} is a {detail[0]}, it has no fields'
            assert detail[0] not in ('string',), f'{where}: {name} is a string, not a number to plot'
            return detail[0]
        typ = detail
    raise AssertionError(f'{where}: ends at the message {typ}, not at a number')


def test_the_foxglove_layout_parses_and_names_recorded_topics_and_fields():
    from heli_sim_pkg.recording.bag import RECORDED_TOPICS
    doc = json.loads((LAYOUTS / 'foxglove_heli.json').read_text())
    panels = doc['configById']

    def leaves(node):
        return [node] if isinstance(node, str) else leaves(node['first']) + leaves(node['second'])
    assert sorted(leaves(doc['layout'])) == sorted(panels)        # every panel placed, none missing
    store = make_typestore()
    checked = 0
    for pid, cfg in panels.items():
        for path in (p['value'] for p in cfg.get('paths', [])):
            topic = max((t for t in RECORDED_TOPICS if path.startswith(t + '.')), key=len, default=None)
            assert topic, f'{pid}: {path} names no recorded topic'
            _field_type(store, RECORDED_TOPICS[topic], re.split(r'\.(?![^{]*})', path[len(topic) + 1:]),
                        f'{pid}: {path}')
            checked += 1
        for key in ('topicToRender',):
            if key in cfg:
                assert cfg[key] in RECORDED_TOPICS, f'{pid}: {cfg[key]}'
        for topic in cfg.get('topics', {}):
            assert topic in RECORDED_TOPICS, f'{pid}: {topic}'
        for frame in cfg.get('transforms', {}):
            assert frame.split(':', 1)[1] in FRAMES, f'{pid}: {frame}'
    assert checked >= 20
    assert any(k.startswith('3D!') for k in panels) and any(k.startswith('Diagnostic') for k in panels)


FRAMES = {conventions.FRAME_MAP, conventions.FRAME_BASE, conventions.FRAME_ESTIMATE,
          conventions.FRAME_FRD, conventions.FRAME_IMU, conventions.FRAME_GNSS}


def test_the_plotjuggler_layout_parses_and_names_recorded_topics_and_fields():
    import xml.etree.ElementTree as ET
    from heli_sim_pkg.recording.bag import RECORDED_TOPICS
    root = ET.parse(LAYOUTS / 'plotjuggler_heli.xml').getroot()
    curves = [c.get('name') for c in root.iter('curve')]
    assert len(curves) >= 20 and root.find('tabbed_widget') is not None
    store = make_typestore()
    for name in curves:
        topic = max((t for t in RECORDED_TOPICS if name.startswith(t + '/')), key=len, default=None)
        assert topic, f'{name} names no recorded topic'
        _field_type(store, RECORDED_TOPICS[topic], name[len(topic) + 1:].split('/'), name)
    for area in root.iter('DockSplitter'):
        assert int(area.get('count')) == len(area.findall('DockArea')) == len(area.get('sizes').split(';'))


# ---------------------------------------------------------------------- use_sim_time
LATE_CLOCK_READER = '''
import sys, time, rclpy
from rclpy.node import Node
from rclpy.parameter import Parameter
rclpy.init()
node = Node('late_user', parameter_overrides=[Parameter('use_sim_time', Parameter.Type.BOOL, True)])
end = time.monotonic() + 20
seen = []
while time.monotonic() < end and len(seen) < 5:
    rclpy.spin_once(node, timeout_sec=0.05)
    now = node.get_clock().now().nanoseconds
    if now > 0 and (not seen or now > seen[-1]):
        seen.append(now)
        print('NOW', now, flush=True)
'''


def test_a_late_node_with_use_sim_time_sees_the_runs_clock(ros_env, procs):
    """A realtime simulator alone (open loop on the trim); a node started later with
    use_sim_time:=true reads the run's sim time from /clock (seconds since the start, not the
    wall clock), as rclpy's TimeSource defines it."""
    sim = procs.start('heli_sim', [str(WS / 'scripts' / 'node.sh'), 'heli_sim', '--ros-args',
                                   '-p', 'mode:=realtime', '-p', 'duration_s:=30.0',
                                   '-p', 'controller_wait_s:=0.0'], env=ros_env)
    import time
    deadline = time.monotonic() + 90
    while 'progress: sim' not in procs.output(sim):
        assert sim.poll() is None and time.monotonic() < deadline, procs.output(sim)
        time.sleep(0.2)
    out = subprocess.run([sys.executable, '-c', LATE_CLOCK_READER], env=ros_env, capture_output=True,
                         text=True, timeout=60)
    nows = [int(ln.split()[1]) for ln in out.stdout.splitlines() if ln.startswith('NOW ')]
    assert len(nows) >= 3, out.stdout + out.stderr
    assert all(0 < t < 30e9 for t in nows), nows          # sim time of a 30-s run, not 1.7e18 ns
    assert nows == sorted(nows)


# answers every state estimate with the state's own applied (trim) inputs, but stamped as the
# answer to a state 5 steps older: every command is late (realtime counts it, the command holds)
LATE_CONTROLLER = '''
import rclpy, heli_graph as graph
from interfaces_pkg.msg import HeliState, RotorCommand
rclpy.init()
node = rclpy.create_node('attitude_controller')
pub = graph.make_publisher(node, RotorCommand, graph.TOPIC_ROTOR_CMD)
def on_state(m):
    cmd = graph.copy_answer_fields(RotorCommand(), m)
    cmd.inputs = m.applied_inputs
    cmd.state_step = max(0, m.step - 5)
    pub.publish(cmd)
graph.make_input(node, HeliState, graph.TOPIC_STATE_ESTIMATE, on_state, mode='realtime')
try:
    rclpy.spin(node)
except BaseException:
    pass
'''


def test_late_commands_make_the_simulators_diagnostics_warn(ros_env, procs):
    """Over DDS, realtime: a controller whose every command answers an older state; the
    simulator's /diagnostics turn WARN naming the late commands (the run itself goes on)."""
    procs.python('late_controller', ['-c', LATE_CONTROLLER], ros_env)
    listener = procs.python('diag_listener', ['-c', DIAG_LISTENER], ros_env)
    # the listener subscribed before the simulator starts; the simulator waits for the late
    # controller's estimate reader (min_estimate_subscribers), so it is not "alone" (a simulator
    # alone steps at once: issue 23) and its discovery period lets the listener match too
    deadline = time.monotonic() + 120     # a hang guard
    while 'READY' not in procs.output(listener) and time.monotonic() < deadline:
        time.sleep(0.1)
    sim = subprocess.run(
        [str(WS / 'scripts' / 'node.sh'), 'heli_sim', '--ros-args', '-p', 'mode:=realtime',
         '-p', 'duration_s:=2.5', '-p', 'status_period_s:=0.5', '-p', 'controller_wait_s:=30.0',
         '-p', 'min_estimate_subscribers:=1'],
        env=ros_env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, timeout=120)
    assert sim.returncode == 0, sim.stdout
    time.sleep(1.0)
    procs.stop(listener)
    lines = [ln for ln in procs.output(listener).splitlines() if ln.startswith('DIAG ')]
    warns = [ln for ln in lines if ln.split()[1] == str(conventions.WARN)]
    assert warns and all('late commands' in ln for ln in warns), lines
    assert lines[-1].split()[1] == str(conventions.WARN), lines   # the end's report: the whole run
