"""SplitBagWriter round trips (mcap, sqlite3), splits, crash survival; header_stamp_ns."""
import os
import signal
import struct
import subprocess
import sys
import time

import pytest
import yaml
from rosbags.highlevel import AnyReader

import heli_sim_pkg.recording.bag as bagmod
from heli_sim_pkg.recording.bag import (GRAPH_TOPICS, SimStamper, SplitBagWriter, header_stamp_ns,
                                        make_typestore)

STORE = make_typestore()


def _clock(t_ns):
    Time = STORE.types['builtin_interfaces/msg/Time']
    msg = STORE.types['rosgraph_msgs/msg/Clock'](clock=Time(sec=t_ns // 10**9,
                                                             nanosec=t_ns % 10**9))
    return bytes(STORE.serialize_cdr(msg, 'rosgraph_msgs/msg/Clock'))


def _string(text):
    return bytes(STORE.serialize_cdr(STORE.types['std_msgs/msg/String'](data=text),
                                     'std_msgs/msg/String'))


def _messages(n, dt_ns=100_000_000):
    """(topic, t_ns, raw) for n steps: a clock and a status string per step."""
    out = []
    for k in range(n):
        out.append(('/clock', k * dt_ns, _clock(k * dt_ns)))
        out.append(('/heli/sim_status', k * dt_ns, _string(f'{{"step": {k}}}')))
    return out


def _read(bag):
    with AnyReader([bag], default_typestore=STORE) as reader:
        return [(c.topic, t, bytes(raw)) for c, t, raw in reader.messages()]


def _meta(bag):
    return yaml.safe_load((bag / 'metadata.yaml').read_text())['rosbag2_bagfile_information']


@pytest.mark.parametrize('storage,suffix', [('mcap', '.mcap'), ('sqlite3', '.db3')])
def test_bag_round_trip_bytes_counts_and_splits(tmp_path, storage, suffix):
    bag = tmp_path / 'run'
    msgs = _messages(50)  # 4.9 s of sim time
    with SplitBagWriter(bag, storage=storage, split_duration_s=1.0) as writer:
        for topic, t_ns, raw in msgs:
            writer.write(topic, t_ns, raw)
    got = _read(bag)
    assert sorted(got) == sorted(msgs)
    meta = _meta(bag)
    assert meta['version'] == 9 and meta['storage_identifier'] == storage
    assert meta['relative_file_paths'] == [f'run_{i}{suffix}' for i in range(5)]
    assert sorted(p.name for p in bag.iterdir()) == sorted(meta['relative_file_paths']
                                                            + ['metadata.yaml'])
    assert [f['message_count'] for f in meta['files']] == [20] * 5
    assert [f['starting_time']['nanoseconds_since_epoch'] for f in meta['files']] == \
        [i * 10**9 for i in range(5)]
    assert all(f['duration']['nanoseconds'] == 900_000_000 for f in meta['files'])
    assert meta['message_count'] == 100 and meta['duration']['nanoseconds'] == 4_900_000_000
    counts = {e['topic_metadata']['name']: e['message_count']
              for e in meta['topics_with_message_count']}
    assert set(counts) == set(GRAPH_TOPICS)
    assert counts['/clock'] == 50 and counts['/heli/sim_status'] == 50
    assert sum(counts.values()) == 100
    qos = {e['topic_metadata']['name']: e['topic_metadata']['offered_qos_profiles'][0]
           for e in meta['topics_with_message_count']}
    # the offered QoS recorded is the graph's own (heli_graph's constants, not literals here)
    import heli_graph
    assert (bagmod.GRAPH_DEPTH, bagmod.LATCHED_DEPTH) == (heli_graph.GRAPH_DEPTH, heli_graph.LATCHED_DEPTH)
    assert qos['/clock']['durability'] == 'volatile'
    assert qos['/clock']['depth'] == heli_graph.clock_qos().depth
    assert qos['/heli/state']['durability'] == 'transient_local'
    assert qos['/heli/state']['depth'] == heli_graph.graph_qos().depth
    assert qos['/heli/state']['reliability'] == 'reliable'
    assert qos['/heli/sim_status']['depth'] == heli_graph.latched_qos().depth
    assert qos['/heli/sim_status']['durability'] == 'transient_local'
    # the message definitions are in the files: a reader with no default typestore decodes
    with AnyReader([bag], default_typestore=None) as reader:  # definitions from the bag only
        assert 'interfaces_pkg/msg/HeliState' in reader.typestore.fielddefs
        assert reader.message_count == 100


def test_bag_empty_writer_leaves_a_valid_empty_bag(tmp_path):
    bag = tmp_path / 'empty'
    SplitBagWriter(bag, storage='mcap').close()
    assert _read(bag) == []
    assert _meta(bag)['message_count'] == 0


def test_bag_writer_refuses_bad_arguments(tmp_path):
    (tmp_path / 'full').mkdir()
    (tmp_path / 'full' / 'x').write_text('x')
    with pytest.raises(ValueError, match='full exists and is not an empty directory'):
        SplitBagWriter(tmp_path / 'full')
    with pytest.raises(ValueError, match="storage: 'rosbag1'"):
        SplitBagWriter(tmp_path / 'a', storage='rosbag1')
    with pytest.raises(ValueError, match='split_duration_s: 0.0 must be > 0'):
        SplitBagWriter(tmp_path / 'b', split_duration_s=0.0)
    with pytest.raises(ValueError, match='topics: /x: type'):
        SplitBagWriter(tmp_path / 'c', topics={'/x': 'nope_msgs/msg/Nope'})
    writer = SplitBagWriter(tmp_path / 'd')
    with pytest.raises(ValueError, match="topic: '/nope'"):
        writer.write('/nope', 0, _clock(0))
    with pytest.raises(ValueError, match='timestamp_ns: -1'):
        writer.write('/clock', -1, _clock(0))
    writer.close()
    with pytest.raises(ValueError, match='already closed'):
        writer.write('/clock', 0, _clock(0))


_CRASH_SCRIPT = r'''
import sys, time
from heli_sim_pkg.recording.bag import SplitBagWriter, make_typestore
store = make_typestore()
Time = store.types['builtin_interfaces/msg/Time']
Clock = store.types['rosgraph_msgs/msg/Clock']
writer = SplitBagWriter(sys.argv[1], storage=sys.argv[2], split_duration_s=1.0, typestore=store)
k = 0
while True:
    t = k * 100_000_000
    writer.write('/clock', t, bytes(store.serialize_cdr(Clock(clock=Time(sec=t // 10**9,
        nanosec=t % 10**9)), 'rosgraph_msgs/msg/Clock')))
    if k == 35:
        print('wrote 36', flush=True)
    k += 1
    if k > 35:
        time.sleep(0.01)
'''


@pytest.mark.parametrize('storage', ['mcap', 'sqlite3'])
def test_bag_sigkill_mid_write_keeps_every_closed_split(tmp_path, storage):
    bag = tmp_path / 'crash'
    proc = subprocess.Popen([sys.executable, '-c', _CRASH_SCRIPT, str(bag), storage],
                            stdout=subprocess.PIPE, env=dict(os.environ))
    try:
        assert proc.stdout.readline().strip() == b'wrote 36'
        time.sleep(0.05)
    finally:
        proc.send_signal(signal.SIGKILL)
        proc.wait(10)
    meta = _meta(bag)
    n_files = len(meta['relative_file_paths'])
    assert n_files >= 3  # 3.5 s written: splits 0-1, 1-2, 2-3 s are closed
    got = _read(bag)
    assert len(got) == meta['message_count'] == 10 * n_files
    assert [t for _, t, _ in got] == [k * 100_000_000 for k in range(10 * n_files)]
    assert [header_stamp_ns(raw) for _, _, raw in got] == [t for _, t, _ in got]


def test_header_stamp_ns_both_byte_orders_and_errors():
    assert header_stamp_ns(_clock(12_345_678_901)) == 12_345_678_901
    big = b'\x00\x00\x00\x00' + struct.pack('>iI', 7, 5) + b'\x00' * 4
    assert header_stamp_ns(big) == 7_000_000_005
    state = STORE.types['interfaces_pkg/msg/HeliState']
    with pytest.raises(ValueError, match='too short'):
        header_stamp_ns(b'\x00\x01\x00\x00\x01')
    with pytest.raises(ValueError, match='encapsulation'):
        header_stamp_ns(b'\x07\x09\x00\x00' + b'\x00' * 8)
    assert 'header' in state.__dataclass_fields__


def test_bag_sim_stamper_uses_latest_stamp_for_strings():
    stamper = SimStamper()
    assert stamper.stamp('/heli/run_info', _string('{}')) == 0
    assert stamper.stamp('/clock', _clock(3 * 10**9)) == 3 * 10**9
    assert stamper.stamp('/clock', _clock(2 * 10**9)) == 2 * 10**9
    assert stamper.stamp('/heli/sim_status', _string('{}')) == 3 * 10**9
