"""Damaged bags in the analysis (issue 13; docs/recording.md): what is readable is analysed and
what is missing is stated (``Run.coverage``, metrics.json ``coverage``); a foreign bag is named
as such; an unfinished split of a killed writer is recovered (in memory by load_run, in place by
scripts/recover_bag.py) and then reads with rosbags' AnyReader."""
import json
import signal
import subprocess
import sys
from pathlib import Path

import pytest
import yaml
from rosbags.highlevel import AnyReader
from rosbags.rosbag2 import StoragePlugin, Writer
from rosbags.typesys import Stores, get_types_from_msg, get_typestore

from heli_sim_pkg.analysis import BagError, analyze, compute_metrics, load_run
from heli_sim_pkg.analysis.coverage import coverage_report_lines
from heli_sim_pkg.analysis.run import DamagedBagWarning
from heli_sim_pkg.recording.bag import GRAPH_TOPICS, SplitBagWriter, make_typestore, recover_bag

WS = Path(__file__).resolve().parents[2]
STORE = make_typestore()
T = STORE.types
RATE_HZ = 100
DURATION_S = 3.0
TOPICS = {t: GRAPH_TOPICS[t] for t in ('/heli/state', '/heli/attitude_setpoint',
                                      '/heli/reference', '/heli/run_info', '/heli/sim_status')}


def _time(t_ns):
    return T['builtin_interfaces/msg/Time'](sec=t_ns // 10**9, nanosec=t_ns % 10**9)


def _v3(x=0.0, y=0.0, z=0.0):
    return T['geometry_msgs/msg/Vector3'](x=float(x), y=float(y), z=float(z))


def _ser(msg, topic):
    return bytes(STORE.serialize_cdr(msg, GRAPH_TOPICS[topic]))


def messages(n_steps, finished=True):
    """(topic, t_ns, raw) of a small run of the graph: n_steps states at 100 Hz of a 3-s scenario."""
    hdr = T['std_msgs/msg/Header']
    scenario = {'name': 'damaged', 'duration_s': DURATION_S, 'mode': 'trajectory',
                'windows': {}, 'evaluation': [0.0, DURATION_S]}
    out = [('/heli/run_info', 0, _ser(T['std_msgs/msg/String'](data=json.dumps(
        {'scenario': scenario, 'controller': 'smc', 'mode': 'lockstep'})), '/heli/run_info'))]
    rin = T['interfaces_pkg/msg/RotorInputs'](collective=0.1, lon_cyclic=0.0, lat_cyclic=0.0,
                                              tail_collective=0.0)
    for k in range(n_steps):
        t_ns = k * (10**9 // RATE_HZ)
        out.append(('/heli/state', t_ns, _ser(T['interfaces_pkg/msg/HeliState'](
            header=hdr(stamp=_time(t_ns), frame_id='ned'), step=k, position=_v3(0.01 * k),
            velocity_body=_v3(), velocity_ground=_v3(), roll=0.01, pitch=0.0, yaw=0.0,
            angular_velocity=_v3(), flap_lon=0.0, flap_lat=0.0, mass=30.0,
            inertia=_v3(0.5, 1.2, 1.3), applied_inputs=rin,
            acceleration_ground=_v3()), '/heli/state')))
        out.append(('/heli/attitude_setpoint', t_ns, _ser(T['interfaces_pkg/msg/AttitudeSetpoint'](
            header=hdr(stamp=_time(t_ns), frame_id='ned'), roll=0.0, pitch=0.0, yaw=0.0,
            rate=_v3(), acceleration=_v3(), collective=0.1, state_stamp=_time(t_ns),
            state_step=k), '/heli/attitude_setpoint')))
        out.append(('/heli/reference', t_ns, _ser(T['interfaces_pkg/msg/TrajectoryReference'](
            header=hdr(stamp=_time(t_ns), frame_id='ned'), position=_v3(0.01 * k + 0.1),
            velocity=_v3(), acceleration=_v3(), yaw=0.0, yaw_rate=0.0, yaw_acceleration=0.0,
            attitude_mode=False, attitude=_v3(), attitude_rate=_v3(),
            attitude_acceleration=_v3(), state_stamp=_time(t_ns), state_step=k),
            '/heli/reference')))
    last = (n_steps - 1) * (10**9 // RATE_HZ)
    out.append(('/heli/sim_status', last, _ser(T['std_msgs/msg/String'](data=json.dumps(
        {'step': n_steps - 1, 'sim_time_s': last / 1e9, 'wall_time_s': 1.0,
         'realtime_factor': 1.0, 'missed_commands': 0, 'late_commands': 0,
         'rejected_commands': 0, 'finished': finished, 'error': None})), '/heli/sim_status')))
    return out


def make_bag(path, n_steps=int(DURATION_S * RATE_HZ), storage='mcap', split=1.0, flush=None,
             finished=True):
    with SplitBagWriter(path, storage=storage, split_duration_s=split, topics=TOPICS,
                        typestore=STORE, flush_duration_s=flush) as w:
        for topic, t_ns, raw in messages(n_steps, finished):
            w.write(topic, t_ns, raw)
    return path


def _cut(path, fraction):
    data = path.read_bytes()
    path.write_bytes(data[:int(len(data) * fraction)])


def test_complete_bag_says_complete(tmp_path):
    run = load_run(make_bag(tmp_path / 'ok'))
    cov = run.coverage
    assert cov['complete'] is True and cov['problems'] == [] and cov['gaps_s'] == []
    assert cov['first_s'] == 0.0 and cov['last_s'] == pytest.approx(2.99)
    assert cov['scenario_duration_s'] == DURATION_S and cov['missing_s'] == 0.0
    assert cov['unreadable_files'] == [] and cov['recovered_files'] == []
    m = compute_metrics(run)
    assert m['coverage']['complete'] is True and m['coverage']['evaluation_fraction'] == 1.0


def test_truncated_file_is_left_out_and_the_rest_analysed(tmp_path):
    """One split (1-2 s) cut in half: a single chunk, nothing in it complete -> left out with a
    warning naming it; the other files are analysed; the gap and the file are in metrics.json
    and report.md lines."""
    bag = make_bag(tmp_path / 'cut')
    _cut(bag / 'cut_1.mcap', 0.5)
    with pytest.warns(DamagedBagWarning, match=r'unreadable, left out: cut_1\.mcap'):
        run = load_run(bag)
    cov = run.coverage
    assert cov['complete'] is False
    assert cov['unreadable_files'] == ['cut_1.mcap'] and cov['recovered_files'] == []
    assert cov['gaps_s'] == [[pytest.approx(0.99), pytest.approx(2.0)]]
    assert cov['missing_s'] == pytest.approx(1.0)
    assert len(run.state['step']) == 200 and run.controller == 'smc'
    out = analyze([bag], tmp_path / 'out')
    m = json.loads((tmp_path / 'out' / 'metrics.json').read_text())
    assert m['coverage']['unreadable_files'] == ['cut_1.mcap']
    assert m['coverage']['evaluation_fraction'] == pytest.approx(200 / 300)
    assert m['attitude_samples'] == 200
    assert out['metrics'][0]['coverage']['complete'] is False
    text = '\n'.join(coverage_report_lines(['smc'], [m]))
    assert '**no**' in text and 'cut_1.mcap' in text and 'no state from 0.990 s to 2.000 s' in text


def test_truncated_file_with_complete_chunks_is_recovered(tmp_path):
    """Chunks flushed every 0.25 s inside 1-s splits: a file cut at 70 % keeps its complete
    chunks; load_run recovers them (warning), the missing tail of that file is the gap."""
    bag = make_bag(tmp_path / 'chunks', flush=0.25)
    _cut(bag / 'chunks_1.mcap', 0.7)
    with pytest.warns(DamagedBagWarning, match=r'recovered \d+ messages of chunks_1\.mcap'):
        run = load_run(bag)
    cov = run.coverage
    assert cov['recovered_files'] == ['chunks_1.mcap'] and cov['unreadable_files'] == []
    assert cov['complete'] is False
    steps = set(run.state['step'].tolist())
    assert set(range(100)) <= steps and set(range(200, 300)) <= steps
    got = sorted(s for s in steps if 100 <= s < 200)
    assert got == list(range(100, 100 + len(got))) and 25 <= len(got) < 100
    (gap,) = cov['gaps_s']
    assert gap[0] == pytest.approx((99 + len(got)) / 100) and gap[1] == pytest.approx(2.0)


def test_incomplete_bag_is_not_reported_as_the_whole_scenario(tmp_path):
    """A run that stopped at 1.8 s of its 3-s scenario (the graph died; every file intact)."""
    run = load_run(make_bag(tmp_path / 'short', n_steps=180, finished=False))
    cov = run.coverage
    assert cov['complete'] is False and cov['sim_finished'] is False
    assert cov['last_s'] == pytest.approx(1.79) and cov['scenario_duration_s'] == DURATION_S
    assert cov['gaps_s'] == [[pytest.approx(1.79), DURATION_S]]
    assert cov['missing_s'] == pytest.approx(1.2)
    assert 'no state from 1.790 s to 3.000 s of sim time' in cov['problems']
    assert compute_metrics(run)['coverage']['evaluation_fraction'] == pytest.approx(0.6)


def test_foreign_bag_is_named_as_such(tmp_path):
    store = get_typestore(Stores.ROS2_JAZZY)
    store.register(get_types_from_msg('float64 speed\nstring name\n', 'foo_msgs/msg/Bar'))
    for plugin, name in ((StoragePlugin.MCAP, 'fmcap'), (StoragePlugin.SQLITE3, 'fdb3')):
        with Writer(tmp_path / name, version=9, storage_plugin=plugin) as w:
            c1 = w.add_connection('/chatter', 'std_msgs/msg/String', typestore=store)
            c2 = w.add_connection('/foo', 'foo_msgs/msg/Bar', typestore=store)
            w.write(c1, 1, bytes(store.serialize_cdr(store.types['std_msgs/msg/String'](
                data='hi'), 'std_msgs/msg/String')))
            w.write(c2, 2, bytes(store.serialize_cdr(store.types['foo_msgs/msg/Bar'](
                speed=1.0, name='x'), 'foo_msgs/msg/Bar')))
        with pytest.raises(BagError, match=rf'{name}: no /heli/state topic: not a bag of this '
                                           r'graph \(topics: /chatter \(std_msgs/msg/String\), '
                                           r'/foo \(foo_msgs/msg/Bar\)\)'):
            load_run(tmp_path / name)
    # same topic and type name, another definition (another version of the graph)
    other = get_typestore(Stores.ROS2_JAZZY)
    other.register(get_types_from_msg('float64 x\n', 'interfaces_pkg/msg/HeliState'))
    with Writer(tmp_path / 'oldgraph', version=9, storage_plugin=StoragePlugin.MCAP) as w:
        c = w.add_connection('/heli/state', 'interfaces_pkg/msg/HeliState', typestore=other)
        w.write(c, 1, bytes(other.serialize_cdr(other.types['interfaces_pkg/msg/HeliState'](
            x=1.0), 'interfaces_pkg/msg/HeliState')))
    with pytest.raises(BagError, match=r'oldgraph: /heli/state: the message definition differs '
                                       r"from interfaces_pkg's"):
        load_run(tmp_path / 'oldgraph')


def test_no_readable_file_is_a_clear_error(tmp_path):
    bag = make_bag(tmp_path / 'dead', split=10.0)
    _cut(bag / 'dead_0.mcap', 0.5)
    with pytest.raises(BagError, match=r'dead: cannot read the bag: no readable storage file '
                                       r'\(unreadable: dead_0\.mcap'):
        load_run(bag)
    bag = make_bag(tmp_path / 'gone', split=1.0)
    (bag / 'gone_2.mcap').unlink()
    with pytest.warns(DamagedBagWarning, match='gone_2.mcap'):
        run = load_run(bag)
    assert run.coverage['unreadable_files'] == ['gone_2.mcap']
    assert run.coverage['gaps_s'] == [[pytest.approx(1.99), DURATION_S]]


def test_damaged_sqlite3_file_is_left_out(tmp_path):
    bag = make_bag(tmp_path / 'sq', storage='sqlite3')
    (bag / 'sq_0.db3').write_bytes(b'this is not a database' * 100)
    with pytest.warns(DamagedBagWarning, match='sq_0.db3'):
        run = load_run(bag)
    assert run.coverage['unreadable_files'] == ['sq_0.db3']
    assert run.run_info is None and run.coverage['scenario_duration_s'] is None
    assert any('scenario duration unknown' in p for p in run.coverage['problems'])
    assert run.state['step'][0] == 100


def _check_with_mcap_library(bag, meta):
    """The recovered files also read with the ``mcap`` library, when it is importable (not in
    the project's venv; seen with mcap 1.6.0 installed apart: PYTHONPATH=<dir> pytest ...)."""
    try:
        from mcap.reader import make_reader
    except ImportError:
        return
    total = 0
    for name in meta['relative_file_paths']:
        with open(bag / name, 'rb') as fh:
            reader = make_reader(fh)
            n = sum(1 for _ in reader.iter_messages())
            assert n == reader.get_summary().statistics.message_count
            total += n
    assert total == meta['message_count']


_KILLED = r'''
import sys, time
sys.path.insert(0, sys.argv[3])
from test_bag_damaged import TOPICS, STORE, messages
from heli_sim_pkg.recording.bag import SplitBagWriter
w = SplitBagWriter(sys.argv[1], storage=sys.argv[2], split_duration_s=1.0, topics=TOPICS,
                   typestore=STORE, flush_duration_s=0.25)
for topic, t_ns, raw in messages(250):
    if topic != '/heli/sim_status':
        w.write(topic, t_ns, raw)
print('written', flush=True)
time.sleep(60)
'''


@pytest.mark.parametrize('storage', ['mcap', 'sqlite3'])
def test_killed_writer_unfinished_split_recovered(tmp_path, storage):
    """SIGKILL of a writer at 2.49 s of sim time (splits of 1 s, flushed every 0.25 s): load_run
    analyses the closed split and the flushed part of the unfinished one (warning); then
    recover_bag.py makes it permanent, AnyReader reads the bag, a second run changes nothing."""
    bag = tmp_path / 'killed'
    proc = subprocess.Popen([sys.executable, '-c', _KILLED, str(bag), storage,
                             str(Path(__file__).parent)], stdout=subprocess.PIPE)
    try:
        assert proc.stdout.readline().strip() == b'written'
    finally:
        proc.send_signal(signal.SIGKILL)
        proc.wait(30)
        proc.stdout.close()
    with pytest.warns(DamagedBagWarning, match=r'recovered \d+ messages of \.killed_2\.tmp'):
        run = load_run(bag)
    last = run.coverage['last_s']
    assert 2.49 - 0.25 <= last < 2.49   # less than flush_duration_s lost
    assert run.coverage['complete'] is False
    out = subprocess.run([sys.executable, str(WS / 'scripts' / 'recover_bag.py'), str(bag)],
                         capture_output=True, text=True, timeout=120)
    assert out.returncode == 0, out.stderr
    assert 'recovered killed_2' in out.stdout, out.stdout
    with AnyReader([bag], default_typestore=STORE) as reader:
        stamps = [t for c, t, _ in reader.messages() if c.topic == '/heli/state']
    assert len(stamps) == round(last * 100) + 1 and max(stamps) == round(last * 1e9)
    meta = yaml.safe_load((bag / 'metadata.yaml').read_text())['rosbag2_bagfile_information']
    assert len(meta['relative_file_paths']) == 3 and not list(bag.glob('.*.tmp'))
    again = recover_bag(bag)
    assert again['recovered'] == [] and again['message_count'] == meta['message_count']
    if storage == 'mcap':
        _check_with_mcap_library(bag, meta)
    run2 = load_run(bag)   # no warning now; still not the whole scenario
    assert run2.coverage['recovered_files'] == [] and run2.coverage['last_s'] == last
    assert run2.coverage['complete'] is False
