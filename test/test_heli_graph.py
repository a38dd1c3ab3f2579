"""heli_graph: message conversions (exact round trips, ENU/FLU odometry), the step join, QoS events."""
import pathlib
import subprocess
import sys
import time

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

import heli_graph as graph
from heli_graph import convert

WS = pathlib.Path(__file__).resolve().parents[1]


def sim_outputs(roll=0.1, pitch=-0.2, yaw=2.5):
    return {'step': 7, 'stamp_ns': 35_000_000, 'position_ned_m': (1.5, -2.25, -10.0),
            'velocity_body_m_s': (3.0, 0.5, -0.25), 'velocity_ned_m_s': (0.1, 0.2, 0.3),
            'euler_rad': (roll, pitch, yaw), 'body_rates_rad_s': (0.01, -0.02, 0.03),
            'flapping_rad': (0.001, -0.002), 'mass_kg': 30.0, 'inertia_diag_kg_m2': (0.51, 0.69, 1.26),
            'applied_inputs': (0.11, 0.0, 0.01, 0.16)}


def test_state_message_round_trip_is_exact():
    out = sim_outputs()
    back = convert.state_from_msg(convert.state_msg(out))
    for key in ('step', 'stamp_ns', 'position_ned_m', 'velocity_body_m_s', 'velocity_ned_m_s',
                'euler_rad', 'body_rates_rad_s', 'mass_kg', 'inertia_diag_kg_m2'):
        assert back[key] == out[key], key


@pytest.mark.parametrize('roll,pitch,yaw', [(0.1, -0.2, 2.5), (-0.7, 0.4, -1.0), (0.0, 0.0, 0.0)])
def test_odometry_is_the_same_attitude_in_enu_flu(roll, pitch, yaw):
    out = sim_outputs(roll, pitch, yaw)
    odo = convert.odometry_msg(out)
    q = odo.pose.pose.orientation
    r_enu_flu = Rotation.from_quat([q.x, q.y, q.z, q.w]).as_matrix()
    r_ned_frd = Rotation.from_euler('ZYX', [yaw, pitch, roll]).as_matrix()
    ned_to_enu = np.array([[0, 1, 0], [1, 0, 0], [0, 0, -1]])
    frd_to_flu = np.diag([1, -1, -1])
    np.testing.assert_allclose(r_enu_flu, ned_to_enu @ r_ned_frd @ frd_to_flu.T, atol=1e-12)
    p = odo.pose.pose.position
    assert (p.x, p.y, p.z) == (-2.25, 1.5, 10.0)
    assert odo.header.frame_id == 'map' and odo.child_frame_id == 'base_link'


def test_reference_and_setpoint_round_trips_are_exact():
    ref = {'position_ned': (1.0, 2.0, -3.0), 'velocity_ned': (0.1, 0.2, 0.3), 'accel_ned': (0.0, -1.0, 2.0),
           'yaw_rad': 0.5, 'yaw_rate_rad_s': 0.01, 'yaw_acc_rad_s2': -0.02, 'attitude_mode': True,
           'attitude_rad': (0.1, 0.2, 0.3), 'attitude_rate_rad_s': (0.0, 0.1, 0.0),
           'attitude_acc_rad_s2': (0.0, 0.0, 0.5)}
    assert convert.reference_from_msg(convert.reference_msg(ref)) == ref

    class Sp:
        roll, pitch, yaw, roll_rate, pitch_rate, yaw_rate = 0.1, 0.2, 0.3, 0.4, 0.5, 0.6
        roll_acc, pitch_acc, yaw_acc, collective_rad = 0.7, 0.8, 0.9, 0.11
    fields = convert.setpoint_fields(convert.setpoint_msg(Sp))
    assert fields == {k: getattr(Sp, k) for k in convert.SETPOINT_FIELDS}


def test_step_join_answers_each_step_once_and_counts_stale_inputs():
    calls = []
    join = graph.StepJoin(('state', 'ref'), lambda k, msgs: calls.append((k, dict(msgs))) or f'ans{k}')
    assert join.put('ref', 0, 'r0') is None
    assert join.put('state', 0, 's0') == 'ans0'
    assert join.put('state', 0, 's0-again') == 'ans0'  # a repeated step: cached answer, no recompute
    assert join.put('state', 1, 's1') is None
    assert join.put('state', 2, 's2') is None
    assert join.put('ref', 2, 'r2') == 'ans2'  # step 1 never completed: dropped as stale
    assert join.stale == 1
    assert join.put('ref', 1, 'r1') is None and join.stale == 2  # older than the last answer
    assert [k for k, _ in calls] == [0, 2]


def test_incompatible_qos_is_reported_with_topic_and_policy(ros_env, procs, tmp_path):
    """A subscriber asking /clock for transient_local (it is volatile): heli_sim says so."""
    sim = procs.start('sim', ['bash', WS / 'scripts' / 'start_heli_sim.sh', '--ros-args',
                              '-p', 'min_state_subscribers:=1', '-p', 'startup_timeout_s:=30.0'], ros_env)
    code = ('import rclpy, time\n'
            'from rclpy.node import Node\n'
            'from rclpy.qos import QoSProfile, DurabilityPolicy, ReliabilityPolicy\n'
            'from rosgraph_msgs.msg import Clock\n'
            'rclpy.init(); n = Node("bad_qos")\n'
            'n.create_subscription(Clock, "/clock", lambda m: None, QoSProfile(depth=1, '
            'durability=DurabilityPolicy.TRANSIENT_LOCAL, reliability=ReliabilityPolicy.RELIABLE))\n'
            'while True: rclpy.spin_once(n, timeout_sec=0.1)\n')   # until the test stops it
    procs.python('bad_qos', ['-c', code], ros_env)
    # A hang guard, not a bound: on a loaded 2-core machine (load 26) the simulator's first log
    # line came after the old 25 s; the reader lives until teardown, so the event still comes.
    deadline = time.monotonic() + 120
    while time.monotonic() < deadline:
        log = procs.output(sim)
        if 'incompatible QoS on /clock' in log:
            break
        time.sleep(0.2)
    assert 'incompatible QoS on /clock' in log and 'DURABILITY' in log.upper(), log


PURE_MODULES = ['heli_sim_pkg.plant', 'heli_sim_pkg.sim.simulator', 'heli_sim_pkg.world.disturbances',
                'heli_sim_pkg.world.scenario', 'heli_sim_pkg.analysis', 'heli_sim_pkg.recording.bag',
                'feso_smc_controller_pkg.core', 'feso_smc_controller_pkg.loops',
                'trajectory_pkg.trajectories', 'trajectory_pkg.reference']


@pytest.mark.parametrize('module', PURE_MODULES)
def test_pure_cores_import_no_rclpy(module):
    res = subprocess.run([sys.executable, '-c', f'import sys, {module}; '
                          'print(repr("rclpy" in sys.modules))'],
                         capture_output=True, text=True)
    assert res.returncode == 0, res.stderr
    assert res.stdout.strip() == 'False', f'{module} imports rclpy'


class _Logs:
    """Collects what a RunFilter logs (it only needs ``node.get_logger()``)."""

    def __init__(self):
        self.lines = []

    def get_logger(self):
        return self

    def info(self, text, **_):
        self.lines.append(('info', text))

    def warning(self, text, **_):
        self.lines.append(('warning', text))


def _msg(frame_id):
    from interfaces_pkg.msg import RotorCommand
    m = RotorCommand()
    m.header.frame_id = frame_id
    return m


def test_run_filter_takes_only_its_own_run_and_counts_untagged_and_other_runs_apart():
    logs = _Logs()
    runs = graph.RunFilter(logs, 'runA')
    assert runs.accept(_msg('ned;run=runA'), '/heli/rotor_cmd')
    # untagged while a tagged run is in progress: a spoof, or sent by hand without the tag
    assert not runs.accept(_msg(''), '/heli/rotor_cmd')      # ros2 topic pub as typed: no tag
    assert not runs.accept(_msg('ned'), '/heli/state')
    assert not runs.accept(_msg('ned;run=runB'), '/heli/rotor_cmd')
    assert not runs.accept(_msg('ned;run=runB'), '/heli/rotor_cmd')
    assert not runs.accept(_msg('ned;run=runC'), '/heli/disturbance')
    assert (runs.foreign, runs.foreign_runs, runs.untagged) == (3, {'runB': 2, 'runC': 1}, 2)
    assert runs.counts() == {'foreign_messages': 3, 'untagged_messages': 2}
    assert [kind for kind, _ in logs.lines] == ['warning'] * 5
    assert 'untagged message on /heli/rotor_cmd' in logs.lines[0][1]
    assert '"ned;run=runA"' in logs.lines[0][1]            # says how to tag a hand-sent message
    assert "run id 'runC'" in logs.lines[-1][1] and '/heli/disturbance' in logs.lines[-1][1]
    # an untagged node (run_id '') takes only untagged messages
    plain = graph.RunFilter(_Logs(), '')
    assert plain.accept(_msg('ned'), '/heli/state')
    assert not plain.accept(_msg('ned;run=runA'), '/heli/state')
    assert plain.foreign == 1 and plain.untagged == 0


def test_latest_join_answers_each_new_state_with_the_newest_other_input():
    seen = []
    join = graph.LatestJoin('state', 'setpoint', lambda k, m: seen.append((k, m['setpoint'])) or k)
    assert join.put_state(0, 'S0') is None                    # no setpoint yet: nothing to answer
    join.put_other(0, 'P0')
    join.put_other(2, 'P2')
    join.put_other(1, 'P1')                                    # older than the newest: ignored
    assert join.put_state(3, 'S3') == 3 and seen[-1] == (3, 'P2')
    assert join.put_state(3, 'S3') == 3 and len(seen) == 1     # a repeat: the cached answer
    assert join.put_state(2, 'S2') is None and join.stale == 1  # older than the last answered
    join.put_other(4, 'P4')
    assert join.put_state(5, 'S5') == 5 and seen[-1] == (5, 'P4')


def test_abandoned_shm_ports_are_removed_and_live_or_young_ones_kept(tmp_path):
    import os
    now = time.time()

    def make(name, size=0, age_s=60.0):
        path = tmp_path / name
        path.write_bytes(b'\0' * size)
        os.utime(path, (now - age_s, now - age_s))
        return path

    abandoned = make('fastrtps_port15661')
    make('fastrtps_port15661_el')
    make('sem.fastrtps_port15661_mutex', 32)
    live = make('fastrtps_port15663', 52400)        # initialised: in use or reusable, kept
    young = make('fastrtps_port15665', age_s=1.0)   # may be being created right now, kept
    other = make('fastrtps_0d2e235693007e9b')       # a writer's segment, not a port, kept
    removed = graph.remove_abandoned_shm_ports(min_age_s=10.0, shm_dir=str(tmp_path))
    assert sorted(removed) == ['fastrtps_port15661', 'fastrtps_port15661_el',
                               'sem.fastrtps_port15661_mutex']
    assert not abandoned.exists()
    assert live.exists() and young.exists() and other.exists()
    assert graph.remove_abandoned_shm_ports(shm_dir=str(tmp_path / 'none')) == []


LEAN_DRAIN = '''
import time
import rclpy
from std_msgs.msg import String
import heli_graph as graph
rclpy.init()
node = rclpy.create_node('lean_drain')
got = []
pubs = []
for topic in ('/lean_a', '/lean_b'):
    node.create_subscription(String, topic, lambda m: got.append(m.data), graph.graph_qos())
    pubs.append(node.create_publisher(String, topic, graph.graph_qos()))
deadline = time.monotonic() + 30
while min(p.get_subscription_count() for p in pubs) < 1 and time.monotonic() < deadline:
    time.sleep(0.05)
for k in range(4):
    for name, pub in zip('ab', pubs):
        pub.publish(String(data=f'{name}{k}'))
time.sleep(1.0)
graph.LeanExecutor(node).spin_once(5.0)
one = list(got)
graph.LeanExecutor(node, drain=5).spin_once(5.0)
five = list(got)
graph.LeanExecutor(node, drain=100).spin_once(5.0)
print('one', ','.join(one), 'five', ','.join(five), 'all', ','.join(got))
# a conflated input (make_input latest=True) gives only its newest message in a drained pass too
del got[:]
newest = graph.make_input(node, String, '/lean_c', lambda m: got.append(m.data), latest=True)
pub_c = node.create_publisher(String, '/lean_c', graph.graph_qos())
while pub_c.get_subscription_count() < 1 and time.monotonic() < deadline:
    time.sleep(0.05)
for k in range(4):
    pubs[0].publish(String(data=f'a{k}'))
    pub_c.publish(String(data=f'c{k}'))
time.sleep(1.0)
graph.LeanExecutor(node, drain=100).spin_once(5.0)
print('latest', ','.join(sorted(got)), 'conflated', newest.heli_conflated)
'''


def test_lean_executor_takes_one_message_per_pass_or_drains_them_in_order(ros_env):
    """The answering nodes' executor takes one message of each ready subscription per pass; the
    recorder's (drain=N) takes up to N queued messages in one pass, round robin: each topic in
    order, the topics of one step together; a conflated input (latest=True) gives its newest
    message once in a drained pass as in a plain one."""
    res = subprocess.run([sys.executable, '-c', LEAN_DRAIN], env=ros_env, capture_output=True,
                         text=True, timeout=120)
    assert res.returncode == 0, res.stderr
    assert 'one a0,b0 five a0,b0,a1,b1,a2,b2,a3 all a0,b0,a1,b1,a2,b2,a3,b3' in res.stdout, res.stdout + res.stderr
    assert 'latest a0,a1,a2,a3,c3 conflated 3' in res.stdout, res.stdout + res.stderr


LEAN_UNTIL = r'''
import time, rclpy, heli_graph as graph
from std_msgs.msg import String
rclpy.init()
node = rclpy.create_node('lean_until')
got = []
sub = node.create_subscription(String, '/lean_u', lambda m, info: got.append((m.data, info)),
                               graph.graph_qos())
sub.heli_with_info = True
pub = node.create_publisher(String, '/lean_u', graph.graph_qos())
deadline = time.monotonic() + 30
while pub.get_subscription_count() < 1 and time.monotonic() < deadline:
    time.sleep(0.05)
for k in range(250):
    pub.publish(String(data=f'u{k}'))
time.sleep(1.0)
graph.LeanExecutor(node, drain=1000, until=lambda: len(got) >= 150).spin_once(5.0)
n_until = len(got)
graph.LeanExecutor(node, drain=1000).spin_once(5.0)
seqs = [info['publication_sequence_number'] for _, info in got]
print('until', n_until, 'all', len(got), 'seq', seqs == list(range(1, 251)),
      'src', all(info['source_timestamp'] > 0 for _, info in got))
'''


def test_lean_executor_drain_ends_on_until_and_passes_message_info(ros_env):
    """The recorder's stop signal ends a drained pass early (looked at every DRAIN_CHECK = 100
    messages), and a subscription marked heli_with_info gets rmw's message info (the recorder
    recognises a dual topic's second copy by its source timestamp and sequence number)."""
    res = subprocess.run([sys.executable, '-c', LEAN_UNTIL], env=ros_env, capture_output=True,
                         text=True, timeout=120)
    assert res.returncode == 0, res.stderr
    assert 'until 200 all 250 seq True src True' in res.stdout, res.stdout + res.stderr


def _random_state_msg(r):
    from interfaces_pkg.msg import HeliState
    m = HeliState()
    m.header.frame_id = r.choice(['', 'ned', 'ned;run=' + 'x' * r.randrange(0, 64), 'né'])
    m.header.stamp.sec, m.header.stamp.nanosec = r.randrange(0, 2**31), r.randrange(0, 10**9)
    m.step = r.randrange(0, 2**64)
    for f in ('position', 'velocity_body', 'velocity_ground', 'angular_velocity', 'inertia',
              'acceleration_ground'):
        v = getattr(m, f)
        v.x, v.y, v.z = (r.uniform(-1e6, 1e6) for _ in range(3))
    m.roll, m.pitch, m.yaw, m.flap_lon, m.flap_lat, m.mass = (r.uniform(-4, 4) for _ in range(6))
    a = m.applied_inputs
    a.collective, a.lon_cyclic, a.lat_cyclic, a.tail_collective = (r.uniform(-1, 1) for _ in range(4))
    return m


def test_state_view_reads_exactly_what_the_message_holds():
    """StateView (the controllers', trajectory's and disturbance's reading of /heli/state) gives
    the header, the step and convert.state_from_msg's dict of the serialized message, bit for
    bit, for any frame_id length (the step's 8-byte alignment moves with it)."""
    import random

    from rclpy.serialization import serialize_message
    r = random.Random(29)
    for _ in range(500):
        m = _random_state_msg(r)
        v = graph.StateView(serialize_message(m))
        assert (v.header.frame_id, v.step, v.header.stamp) == (m.header.frame_id, m.step,
                                                               m.header.stamp)
        assert v.stamp_ns == graph.stamp_ns(m.header.stamp)
        assert v.values() == convert.state_from_msg(m)


def test_state_view_refuses_bytes_that_are_not_a_state():
    from interfaces_pkg.msg import HeliState
    from rclpy.serialization import serialize_message
    good = serialize_message(HeliState())
    for bad, why in ((b'', 'encapsulation'), (good[:10], 'too short'),
                     (b'\x00\x07' + good[2:], 'encapsulation'),
                     (good[:-8], 'not this layout'),
                     (good[:12] + (10**6).to_bytes(4, 'little') + good[16:], 'not this layout')):
        with pytest.raises(ValueError, match=why):
            graph.StateView(bad)


VIEW_INPUT = r'''
import time, rclpy, heli_graph as graph
from interfaces_pkg.msg import HeliState
rclpy.init()
node = rclpy.create_node('view_input')
got = []
sub = graph.make_input(node, HeliState, '/view_state', got.append, latest=True,
                       accept=lambda v: v.header.frame_id == 'ned', view=graph.StateView)
pub = node.create_publisher(HeliState, '/view_state', graph.graph_qos())
deadline = time.monotonic() + 30
while pub.get_subscription_count() < 1 and time.monotonic() < deadline:
    time.sleep(0.05)
ex = graph.LeanExecutor(node)
for k, frame in ((1, 'ned'), (2, 'other')):
    m = HeliState(step=k)
    m.header.frame_id = frame
    m.position.x = 0.5 * k
    pub.publish(m)
    time.sleep(0.3)
    ex.spin_once(5.0)
pub.publish(b'\x00\x01\x00\x00garbage')        # serialized bytes that are no HeliState
time.sleep(0.3)
ex.spin_once(1.0)
m = HeliState(step=3)
m.header.frame_id = 'ned'
pub.publish(m)
time.sleep(0.3)
ex.spin_once(5.0)
print('got', [(type(v).__name__, v.step, v.values()['position_ned_m'][0]) for v in got],
      'unreadable', sub.heli_unreadable)
'''


def test_an_input_read_as_a_view_is_checked_and_bad_bytes_are_counted(ros_env):
    """make_input(view=StateView) over real DDS: the callback and the accept check get views
    (the message's values), a refused one is not delivered, and bytes that are no HeliState are
    counted in heli_unreadable and never delivered, the next good state still is."""
    res = subprocess.run([sys.executable, '-c', VIEW_INPUT], env=ros_env, capture_output=True,
                         text=True, timeout=120)
    assert res.returncode == 0, res.stderr
    assert ("got [('StateView', 1, 0.5), ('StateView', 3, 0.0)] unreadable 1"
            in res.stdout), res.stdout + res.stderr


def test_sim_time_rate_lets_the_first_state_of_each_period_through():
    """The realtime viewer rate (heli_graph.SimTimeRate): 50 Hz of 200 Hz states is every 4th
    state from t = 0, a repeated state (the start's resends) is not sent twice, 0 = every state."""
    rate = graph.SimTimeRate(50.0)
    sent = [k for k in [0, 0, 0] + list(range(1, 41)) if rate.due(k * 5_000_000)]
    assert sent == [0, 4, 8, 12, 16, 20, 24, 28, 32, 36, 40]
    every = graph.SimTimeRate(0.0)
    assert all(every.due(k * 5_000_000) for k in (0, 0, 1, 2))
    third = graph.SimTimeRate(200.0 / 3)            # not a whole divisor: 3 or 4 steps apart
    sent = [k for k in range(200) if third.due(k * 5_000_000)]
    assert len(sent) == 67 and set(b - a for a, b in zip(sent, sent[1:])) <= {3, 4}


def test_state_bytes_are_the_serialized_state_message():
    """The simulator's HeliState writer (heli_graph.state_bytes): the bytes rclpy serializes
    convert.state_msg(out) to, but for the padding after the frame_id (zeros; Fast CDR leaves
    its buffer's old bytes there), for any frame_id length; they read back as the message."""
    import random

    from interfaces_pkg.msg import HeliState
    from rclpy.serialization import deserialize_message, serialize_message
    r = random.Random(17)
    for _ in range(500):
        m = _random_state_msg(r)
        out = {'step': m.step, 'stamp_ns': graph.stamp_ns(m.header.stamp),
               'position_ned_m': (m.position.x, m.position.y, m.position.z),
               'velocity_body_m_s': (m.velocity_body.x, m.velocity_body.y, m.velocity_body.z),
               'velocity_ned_m_s': (m.velocity_ground.x, m.velocity_ground.y, m.velocity_ground.z),
               'euler_rad': (m.roll, m.pitch, m.yaw),
               'body_rates_rad_s': (m.angular_velocity.x, m.angular_velocity.y,
                                    m.angular_velocity.z),
               'flapping_rad': (m.flap_lon, m.flap_lat), 'mass_kg': m.mass,
               'inertia_diag_kg_m2': (m.inertia.x, m.inertia.y, m.inertia.z),
               'applied_inputs': convert.rotor_inputs_tuple(m.applied_inputs),
               'accel_ned_m_s2': (m.acceleration_ground.x, m.acceleration_ground.y,
                                  m.acceleration_ground.z)}
        msg = convert.state_msg(out)
        msg.header.frame_id = m.header.frame_id
        ours, theirs = graph.state_bytes(out, m.header.frame_id), bytearray(serialize_message(msg))
        n = len(m.header.frame_id.encode()) + 1
        pad = slice(16 + n, 16 + n + (-(12 + n)) % 8)
        theirs[pad] = bytes(pad.stop - pad.start)
        assert ours == bytes(theirs)
        assert deserialize_message(ours, HeliState) == msg


_FREEZE_PROBE = r'''
import gc
import heli_graph as graph
from rclpy.node import Node
graph.run_node(lambda: Node('freeze_probe'), 'freeze_probe',
               lambda node, stop: print('frozen', gc.get_freeze_count(), flush=True))
'''


def test_run_node_freezes_the_start_up_objects_out_of_the_collector(ros_env, procs):
    """A node's main() (heli_graph.run_node) moves what exists once the node is built (the
    imports, the node) into the collector's permanent generation, so a full collection no
    longer scans it (a 70-140 ms stall of a controller process in realtime, issue 29);
    HELI_GC_FREEZE=0 leaves it to the collector, as before."""
    got = {}
    for value in ('1', '0'):
        proc = procs.python(f'freeze{value}', ['-c', _FREEZE_PROBE],
                            dict(ros_env, HELI_GC_FREEZE=value))
        assert proc.wait(60) == 0, procs.output(proc)
        line = next(ln for ln in procs.output(proc).splitlines() if ln.startswith('frozen '))
        got[value] = int(line.split()[1])
    # rclpy and the package alone are tens of thousands of objects
    assert got['1'] > 10_000 and got['0'] == 0, got
    assert graph.freeze_start_up({'HELI_GC_FREEZE': '0'}) is False
