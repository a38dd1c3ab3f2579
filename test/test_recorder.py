"""The recorder node with real processes and real DDS: every message, bytes identical but for
alignment padding, counts agree; the storage and topic-selection parameters through the node.

A fake publisher (test/nodes/fake_graph_publisher.py) publishes N messages on every graph topic
with the graph QoS and writes the serialized bytes it published; the recorder is stopped with
SIGINT or SIGTERM and must exit 0 with a complete bag. The waits below are hang guards (generous,
a busy machine only makes them take longer), not timing assertions.
"""
import json
import signal
import pathlib
import time

import yaml
from rosbags.highlevel import AnyReader

from heli_sim_pkg.recording.bag import GRAPH_TOPICS, header_stamp_ns, make_typestore

WS = pathlib.Path(__file__).resolve().parents[1]

N = 12
START_TIMEOUT_S = 120.0   # hang guards only


def _wait_for(procs, proc, text, timeout=START_TIMEOUT_S):
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        if text in procs.output(proc):
            return
        if proc.poll() is not None:
            break
        time.sleep(0.05)
    raise AssertionError(f'{proc.name} did not print {text!r}:\n{procs.output(proc)}')


def _start_recorder(procs, ros_env, name, bag, *params):
    args = ['-m', 'heli_sim_pkg.nodes.recorder_node', '--ros-args', '-p', f'output:={bag}']
    for p in params:
        args += ['-p', p]
    return procs.python(name, args, ros_env)


def _publish(procs, ros_env, tmp_path, readers=None):
    """Publish N messages per graph topic; ``readers`` {topic: n}: wait for n subscribers there."""
    expected_file = tmp_path / 'expected.json'
    pub = procs.python('publisher', [WS / 'test' / 'nodes' / 'fake_graph_publisher.py',
                                     expected_file, N, 7, json.dumps(readers or {})], ros_env)
    assert pub.wait(START_TIMEOUT_S) == 0, procs.output(pub)
    return json.loads(expected_file.read_text())


def _stop_recorder(procs, rec, sig):
    rc = procs.stop(rec, sig)  # closes the log file: read it from its path
    log = rec.log_path.read_text(errors='replace')
    assert rc == 0, log
    assert 'stop signal: draining' in log and 'bag closed' in log, log


def _record(procs, ros_env, tmp_path, sig):
    bag = tmp_path / 'bag'
    rec = _start_recorder(procs, ros_env, 'recorder', bag, 'split_duration_s:=0.5')
    _wait_for(procs, rec, 'recorder ready')
    expected = _publish(procs, ros_env, tmp_path)
    _stop_recorder(procs, rec, sig)
    return bag, expected


def _same_bytes_but_padding(store, typ, recorded, published):
    """True when the two CDR buffers are equal except at alignment-padding bytes.

    rclpy's serialize_message (Fast CDR) leaves the padding bytes uninitialised (seen: random
    values), so the publisher's expected file and the wire can differ there and only there; and
    the wire pads the whole payload to a multiple of 4 bytes with zeros.
    The padding positions are those where rosbags' canonical serialization (zero padding) of
    the same message holds 0 and the content bytes agree everywhere else.
    """
    extra = recorded[len(published):]
    if extra:  # the wire rounds the payload up to 4 bytes with zeros (seen with Fast DDS)
        if len(extra) > 3 or any(extra) or len(recorded) % 4:
            return False
        recorded = recorded[:len(published)]
    if len(recorded) != len(published):
        return False
    canonical = bytes(store.serialize_cdr(store.deserialize_cdr(published, typ), typ))
    if len(canonical) != len(published):
        return False
    diff = [i for i, (a, b) in enumerate(zip(recorded, published)) if a != b]
    return all(canonical[i] == 0 for i in diff) and bytes(store.serialize_cdr(
        store.deserialize_cdr(recorded, typ), typ)) == canonical


def _check_bag(bag, expected):
    got = {t: [] for t in GRAPH_TOPICS}
    store = make_typestore()
    with AnyReader([bag], default_typestore=store) as reader:
        for conn, t_ns, raw in reader.messages():
            got[conn.topic].append((t_ns, bytes(raw).hex()))
        assert {c.topic: c.msgtype for c in reader.connections} == GRAPH_TOPICS
    for topic, typ in GRAPH_TOPICS.items():
        assert len(got[topic]) == N, topic
        for (_, rec_hex), pub_hex in zip(got[topic], expected[topic]):  # order kept per topic
            assert _same_bytes_but_padding(store, typ, bytes.fromhex(rec_hex),
                                           bytes.fromhex(pub_hex)), topic
    # timestamps are sim time from the header (0.1 s per message index)
    stamps = sorted(t for t, _ in got['/heli/state'])
    assert stamps == [k * 100_000_000 for k in range(N)]
    assert [header_stamp_ns(bytes.fromhex(h)) for h in expected['/clock']] == stamps
    meta = yaml.safe_load((bag / 'metadata.yaml').read_text())['rosbag2_bagfile_information']
    assert meta['message_count'] == N * len(GRAPH_TOPICS)
    assert {e['topic_metadata']['name']: e['message_count']
            for e in meta['topics_with_message_count']} == {t: N for t in GRAPH_TOPICS}
    assert len(meta['relative_file_paths']) >= 2  # 1.2 s of sim time, split every 0.5 s
    assert sum(f['message_count'] for f in meta['files']) == N * len(GRAPH_TOPICS)


def test_recorder_sigint_records_every_message_identical_but_padding(ros_env, procs, tmp_path):
    bag, expected = _record(procs, ros_env, tmp_path, signal.SIGINT)
    _check_bag(bag, expected)


def test_recorder_sigterm_closes_a_complete_bag(ros_env, procs, tmp_path):
    bag, expected = _record(procs, ros_env, tmp_path, signal.SIGTERM)
    _check_bag(bag, expected)


def test_recorder_refuses_an_existing_bag_dir(ros_env, procs, tmp_path):
    bag = tmp_path / 'old'
    bag.mkdir()
    (bag / 'metadata.yaml').write_text('keep me')
    rec = procs.python('recorder', ['-m', 'heli_sim_pkg.nodes.recorder_node', '--ros-args',
                                    '-p', f'output:={bag}'], ros_env)
    assert rec.wait(START_TIMEOUT_S) != 0
    out = procs.output(rec)
    assert str(bag) in out and 'refusing to overwrite' in out, out
    assert (bag / 'metadata.yaml').read_text() == 'keep me'


def test_recorder_requires_output(ros_env, procs):
    rec = procs.python('recorder', ['-m', 'heli_sim_pkg.nodes.recorder_node'], ros_env)
    assert rec.wait(START_TIMEOUT_S) != 0
    assert 'output: the parameter is required' in procs.output(rec)


# transient_local topics only: a late-matching reader still gets the publisher's whole history
SELECTED = ('/heli/state', '/heli/rotor_cmd')


def test_recorder_sqlite3_storage_and_topic_selection(ros_env, procs, tmp_path):
    """storage:=sqlite3 with topics:=[two topics], beside a recorder of everything (which the
    publisher needs as a reader of every topic): the selective bag holds exactly the two topics,
    all N messages each, in .db3 files, and says sqlite3 in its metadata."""
    bag_all, bag_sel = tmp_path / 'all', tmp_path / 'sel'
    rec_all = _start_recorder(procs, ros_env, 'recorder_all', bag_all, 'split_duration_s:=0.5')
    topics = '[' + ', '.join(f"'{t}'" for t in SELECTED) + ']'
    rec_sel = _start_recorder(procs, ros_env, 'recorder_sel', bag_sel, 'storage:=sqlite3',
                              f'topics:={topics}', 'split_duration_s:=0.5')
    _wait_for(procs, rec_all, 'recorder ready')
    _wait_for(procs, rec_sel, 'recorder ready: 2 topics')
    assert 'sqlite3' in procs.output(rec_sel)
    # both recorders must have matched the selected topics before the publisher goes (CI run of
    # 5a6a761: the selective one matched /heli/state after the publisher had left: 0 messages)
    expected = _publish(procs, ros_env, tmp_path, readers={t: 2 for t in SELECTED})
    _stop_recorder(procs, rec_sel, signal.SIGINT)
    _stop_recorder(procs, rec_all, signal.SIGINT)
    meta = yaml.safe_load((bag_sel / 'metadata.yaml').read_text())['rosbag2_bagfile_information']
    assert meta['storage_identifier'] == 'sqlite3'
    assert meta['relative_file_paths'] and all(p.endswith('.db3') for p in meta['relative_file_paths'])
    assert {e['topic_metadata']['name']: e['message_count']
            for e in meta['topics_with_message_count']} == {t: N for t in SELECTED}
    store = make_typestore()
    got = {t: [] for t in SELECTED}
    with AnyReader([bag_sel], default_typestore=store) as reader:
        assert sorted(c.topic for c in reader.connections) == sorted(SELECTED)
        for conn, _t_ns, raw in reader.messages():
            got[conn.topic].append(bytes(raw))
    for topic in SELECTED:
        assert len(got[topic]) == N, topic
        for rec_raw, pub_hex in zip(got[topic], expected[topic]):
            assert _same_bytes_but_padding(store, GRAPH_TOPICS[topic], rec_raw,
                                           bytes.fromhex(pub_hex)), topic
    _check_bag(bag_all, expected)   # the full recorder beside it is unaffected


def test_recorder_refuses_unknown_topics_and_storage(ros_env, procs, tmp_path):
    rec = _start_recorder(procs, ros_env, 'rec_topic', tmp_path / 'a', "topics:=['/heli/nope']")
    assert rec.wait(START_TIMEOUT_S) != 0
    out = procs.output(rec)
    assert "topics: ['/heli/nope'] are not graph topics" in out, out
    rec = _start_recorder(procs, ros_env, 'rec_storage', tmp_path / 'b', 'storage:=zip')
    assert rec.wait(START_TIMEOUT_S) != 0
    out = procs.output(rec)
    assert "storage: 'zip' is not supported (use one of mcap, sqlite3)" in out, out
    assert not (tmp_path / 'a').exists() and not (tmp_path / 'b' / 'metadata.yaml').exists()
