"""The recorder under faults, with real processes over DDS (issue 13; docs/recording.md).

- SIGINT/SIGTERM while data keeps flowing: the recorder stops within 2 s of the signal (its own
  measurement, logged) with a complete bag: metadata and files agree, every topic holds an
  unbroken run of messages from the first one.
- SIGKILL: after ``scripts/recover_bag.py`` the bag holds every message older than 1 s of sim
  time before the kill (``flush_duration_s`` = 1.0; the wall-clock flush is turned off so that
  the sim-time bound is what is tested).
- Disk full (a 2 MiB tmpfs, when this machine lets us mount one): a clear error naming the bag
  and the free space, exit 1, every closed file readable as it is, and the unfinished split
  recovered.

The feed is test/nodes/fake_graph_publisher.py (every graph topic, 0.1 s of sim time per round,
as fast as it can: ~10x faster than real time here), so sim stamps, not wall clocks, say what was
kept. Wall-clock waits are generous hang guards only.
"""
import json
import os
import pathlib
import re
import shutil
import signal
import subprocess
import sys
import time

import pytest
import yaml
from rosbags.highlevel import AnyReader

from heli_sim_pkg.recording.bag import GRAPH_TOPICS, HEADERLESS_TYPES, header_stamp_ns, make_typestore

WS = pathlib.Path(__file__).resolve().parents[1]
HANG_S = 120.0          # hang guard for starting / ending processes
STEP_NS = 100_000_000   # the fake publisher: 0.1 s of sim time per round
N_ROUNDS = 3000         # 300 s of sim time: never runs out during a test
STAMPED = [t for t, typ in GRAPH_TOPICS.items() if typ not in HEADERLESS_TYPES]


def _wait(cond, what, timeout=HANG_S, proc=None, procs=None):
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        if cond():
            return
        if proc is not None and proc.poll() is not None:
            break
        time.sleep(0.05)
    log = procs.output(proc) if proc is not None and procs is not None else ''
    raise AssertionError(f'timed out waiting for {what}\n{log}')


def _recorder(procs, ros_env, bag, *params, name='recorder'):
    args = ['-m', 'heli_sim_pkg.nodes.recorder_node', '--ros-args', '-p', f'output:={bag}']
    for p in params:
        args += ['-p', p]
    rec = procs.python(name, args, ros_env)
    try:
        # the graph's own rule (experiment.Graph._start_recorder): a recorder still running but
        # not ready within 60 s (a start-up hang, seen about once per clean-clone run) is started
        # once more; one that exited is judged as it is
        _wait(lambda: 'recorder ready' in procs.output(rec), 'recorder ready', timeout=60.0,
              proc=rec, procs=procs)
        return rec
    except AssertionError:
        if rec.poll() is not None:
            raise
        # kept for the session's summary (conftest.pytest_terminal_summary prints every hung log)
        (procs.log_dir / f'{name}.hung.log').write_text(procs.output(rec))
    procs.stop(rec, signal.SIGKILL)
    if pathlib.Path(bag).is_dir() and not any(pathlib.Path(bag).iterdir()):
        pathlib.Path(bag).rmdir()
    rec = procs.python(name + '_again', args, ros_env)
    _wait(lambda: 'recorder ready' in procs.output(rec), 'recorder ready', proc=rec, procs=procs)
    return rec


def _publisher(procs, ros_env, tmp_path):
    return procs.python('publisher', [WS / 'test' / 'nodes' / 'fake_graph_publisher.py',
                                      tmp_path / 'expected.json', N_ROUNDS, 3], ros_env)


def _closed_files(bag):
    try:
        meta = yaml.safe_load((bag / 'metadata.yaml').read_text())
        return len(meta['rosbag2_bagfile_information']['relative_file_paths'])
    except (OSError, TypeError, KeyError, yaml.YAMLError):
        return 0


def _read(bag):
    """{topic: sorted message indices (header stamp / 0.1 s)}, bag timestamps, metadata."""
    got = {t: [] for t in GRAPH_TOPICS}
    stamps = []
    with AnyReader([bag], default_typestore=make_typestore()) as reader:
        for conn, t_ns, raw in reader.messages():
            stamps.append(t_ns)
            if conn.topic in STAMPED:
                got[conn.topic].append(header_stamp_ns(raw) // STEP_NS)
            else:
                got[conn.topic].append(None)
        counts = {c.topic: c.msgcount for c in reader.connections}
    meta = yaml.safe_load((bag / 'metadata.yaml').read_text())['rosbag2_bagfile_information']
    return got, stamps, counts, meta


def _assert_unbroken(got, upto=None):
    """Every stamped topic holds indices 0..n-1 without a hole (and at least up to ``upto``)."""
    for topic in STAMPED:
        idx = sorted(got[topic])
        assert idx == list(range(len(idx))), (topic, idx[:5], len(idx))
        if upto is not None:
            assert idx and idx[-1] >= upto, (topic, idx[-1] if idx else None, upto)


def _log(proc):
    return proc.log_path.read_text(errors='replace')


@pytest.mark.parametrize('sig,storage', [(signal.SIGINT, 'mcap'), (signal.SIGTERM, 'sqlite3')])
def test_recorder_stops_within_2s_of_a_signal_while_data_flows(ros_env, procs, tmp_path, sig,
                                                               storage):
    bag = tmp_path / 'bag'
    rec = _recorder(procs, ros_env, bag, f'storage:={storage}')
    pub = _publisher(procs, ros_env, tmp_path)
    _wait(lambda: _closed_files(bag) >= 2, 'two closed splits (10 s of sim time)', proc=rec,
          procs=procs)
    assert pub.poll() is None, 'the publisher must still be publishing at the signal'
    t0 = time.monotonic()
    os.kill(rec.pid, sig)
    rc = rec.wait(HANG_S)
    wall_s = time.monotonic() - t0
    still_flowing = pub.poll() is None
    rec.log_file.close()
    log = _log(rec)
    assert rc == 0, log
    assert still_flowing, 'data must keep flowing until the recorder has stopped'
    m = re.search(r'stopped ([0-9.]+) s after the stop signal', log)
    assert m, log
    stop_s = float(m.group(1))
    drained = re.search(r'drained (\d+) messages in ([0-9.]+) s \(sim time ([0-9.]+) -> '
                        r'([0-9.]+) s\)', log)
    assert drained, log
    print(f'{sig.name}/{storage}: stopped {stop_s:.3f} s after the signal (own clock; '
          f'{wall_s:.3f} s to exit seen by the test), drained {drained.group(1)} messages in '
          f'{drained.group(2)} s, sim time {drained.group(3)} -> {drained.group(4)} s')
    assert stop_s <= 2.0, log
    assert wall_s < 30.0, log   # hang guard: process teardown included
    got, stamps, counts, meta = _read(bag)
    # complete: metadata and files agree, every topic unbroken from its first message
    assert meta['message_count'] == len(stamps) == sum(counts.values())
    assert {e['topic_metadata']['name']: e['message_count']
            for e in meta['topics_with_message_count']} == counts
    assert sum(f['message_count'] for f in meta['files']) == len(stamps)
    _assert_unbroken(got)
    last = max(max(got[t]) for t in STAMPED)
    assert last < N_ROUNDS - 1, 'stopped while the stream went on, not at its end'
    assert not list(bag.glob('.*.tmp')), 'a clean close leaves no unfinished split'


@pytest.mark.parametrize('storage', ['mcap', 'sqlite3'])
def test_recorder_sigkill_loses_at_most_1s_of_sim_time_after_recovery(ros_env, procs, tmp_path,
                                                                      storage):
    """The sim time at the kill is the last /heli/state an independent subscriber (topic_logger)
    got, with the publisher frozen (SIGSTOP) and given time to deliver: the recorder had then
    received everything, so what the bag lacks is what the recorder held in memory."""
    bag = tmp_path / 'bag'
    rec = _recorder(procs, ros_env, bag, f'storage:={storage}', 'flush_period_s:=0.0',
                    'flush_duration_s:=1.0', 'split_duration_s:=5.0')
    ref_file = tmp_path / 'ref.jsonl'
    logger = procs.python('logger', [WS / 'test' / 'nodes' / 'topic_logger.py', ref_file,
                                     '/heli/state:interfaces_pkg/HeliState'], ros_env)
    _wait(lambda: 'topic_logger ready' in procs.output(logger), 'topic_logger ready',
          proc=logger, procs=procs)
    pub = _publisher(procs, ros_env, tmp_path)

    def ref_lines():
        return ref_file.read_text().count('\n') if ref_file.exists() else 0

    # mid-split: one closed file (5 s) and a few seconds more of sim time in the open one
    _wait(lambda: _closed_files(bag) >= 1 and ref_lines() >= 77, '7.7 s of sim time',
          proc=rec, procs=procs)
    os.kill(pub.pid, signal.SIGSTOP)
    try:
        n, quiet_since = ref_lines(), time.monotonic()
        while time.monotonic() - quiet_since < 1.5:  # delivered: nothing new for 1.5 s
            time.sleep(0.1)
            if ref_lines() != n:
                n, quiet_since = ref_lines(), time.monotonic()
        lines = ref_file.read_text().splitlines()
        t_ref_ns = max(header_stamp_ns(bytes.fromhex(json.loads(x)['hex'])) for x in lines)
        os.killpg(rec.pid, signal.SIGKILL)
        rec.wait(HANG_S)
    finally:
        os.kill(pub.pid, signal.SIGCONT)
        procs.stop(pub, signal.SIGKILL)
    assert rec.returncode == -signal.SIGKILL
    before = _read(bag)
    before_last = max(before[0]['/heli/state']) * STEP_NS
    assert list(bag.glob('.*.tmp')), 'the killed split is left unfinished'
    out = subprocess.run([sys.executable, WS / 'scripts' / 'recover_bag.py', bag],
                         capture_output=True, text=True, timeout=HANG_S)
    assert out.returncode == 0, out.stdout + out.stderr
    assert 'recovered' in out.stdout, out.stdout
    got, stamps, counts, meta = _read(bag)
    last_ns = max(got['/heli/state']) * STEP_NS
    loss_s = (t_ref_ns - last_ns) / 1e9
    print(f'SIGKILL/{storage}: kill at sim time {t_ref_ns / 1e9:.1f} s; bag without recovery '
          f'ends at {before_last / 1e9:.1f} s (loss {(t_ref_ns - before_last) / 1e9:.1f} s), '
          f'after recover_bag.py at {last_ns / 1e9:.1f} s: loss {loss_s:.1f} s')
    assert loss_s <= 1.0 + 1e-9
    # every topic keeps every message older than 1 s before the kill
    _assert_unbroken(got, upto=(t_ref_ns - 1_000_000_000) // STEP_NS)
    assert meta['message_count'] == len(stamps) == sum(counts.values())
    assert not list(bag.glob('.*.tmp'))


def _mount_tmpfs(path, size='2M'):
    path.mkdir()
    try:
        res = subprocess.run(['mount', '-t', 'tmpfs', '-o', f'size={size}', 'tmpfs', str(path)],
                             capture_output=True, text=True, timeout=30)
    except (OSError, subprocess.TimeoutExpired) as exc:
        return f'mount failed: {exc}'
    return None if res.returncode == 0 else f'mount failed: {res.stderr.strip()}'


def test_recorder_disk_full_clear_error_and_everything_before_readable(ros_env, procs, tmp_path):
    disk = tmp_path / 'small'
    why = _mount_tmpfs(disk)
    if why:
        pytest.skip(f'cannot mount a small tmpfs here ({why})')
    try:
        bag = disk / 'bag'
        rec = _recorder(procs, ros_env, bag)
        pub = _publisher(procs, ros_env, tmp_path)
        rc = rec.wait(HANG_S)   # 2 MiB hold ~40-50 s of sim time of the fake graph
        rec.log_file.close()
        procs.stop(pub, signal.SIGKILL)
        log = _log(rec)
        assert rc == 1, log
        err = next(x for x in log.splitlines() if 'recording stopped' in x)
        print('disk full:', err)
        assert f'bag {bag}' in err and 'free space on its file system' in err, err
        assert 'No space left on device' in err or 'disk is full' in err, err
        m = re.search(r'messages up to sim time ([0-9.]+) s \(the newest on disk', err)
        assert m, err
        safe_s = float(m.group(1))
        # as it is, on the full disk: every closed file reads, the metadata agrees with them
        got, stamps, counts, meta = _read(bag)
        assert meta['message_count'] == len(stamps) == sum(counts.values()) > 0
        _assert_unbroken(got)
        closed_last = max(got['/heli/state'])
        # recovered (on a copy: the full disk has no room for it) up to what the error said
        copy = tmp_path / 'copy'
        shutil.copytree(bag, copy)
        out = subprocess.run([sys.executable, WS / 'scripts' / 'recover_bag.py', copy],
                             capture_output=True, text=True, timeout=HANG_S)
        assert out.returncode == 0, out.stdout + out.stderr
        got2, stamps2, counts2, _ = _read(copy)
        # every topic reaches the step before the newest on disk: the topics of one step arrive
        # one by one, and one of the last step's may have come after the flush (seen once in a
        # clean-clone run: /heli/state_estimate at 46.9 s when the error said 47.0 s)
        _assert_unbroken(got2, upto=int(round(safe_s * 10)) - 1)
        print(f'disk full: closed files reach {closed_last / 10:.1f} s of sim time; recovered '
              f'copy {max(got2["/heli/state"]) / 10:.1f} s; the error said {safe_s:.1f} s')
    finally:
        subprocess.run(['umount', '-l', str(disk)], capture_output=True, timeout=30)


def test_policy_names_are_rclpy_bit_flags():
    from rclpy.qos import QoSPolicyKind

    from heli_sim_pkg.nodes.recorder_node import policy_name
    assert policy_name(QoSPolicyKind.DURABILITY) == policy_name(2) == 'DURABILITY'
    assert policy_name(16) == 'RELIABILITY' and policy_name(32) == 'HISTORY'
    assert policy_name(4) == 'DEADLINE' and policy_name(8) == 'LIVELINESS'
    assert policy_name(3) == '3'   # not a flag: shown as a number


_VOLATILE_PUB = r'''
import time, rclpy
from rclpy.qos import QoSProfile, DurabilityPolicy, ReliabilityPolicy
from nav_msgs.msg import Odometry
rclpy.init()
node = rclpy.create_node('volatile_odom_publisher')
pub = node.create_publisher(Odometry, '/heli/odom', QoSProfile(
    depth=10, reliability=ReliabilityPolicy.RELIABLE, durability=DurabilityPolicy.VOLATILE))
print('publishing', flush=True)
end = time.monotonic() + 60
while time.monotonic() < end:
    rclpy.spin_once(node, timeout_sec=0.2)
'''


def test_recorder_names_the_incompatible_qos_policy(ros_env, procs, tmp_path):
    """A volatile publisher of /heli/odom against the recorder's transient_local subscription:
    the only incompatible policy is DURABILITY (rclpy flag 2, which the old table called
    DEADLINE). (/heli/state is recorded volatile since issue 23: test_realtime_faults.)"""
    rec = _recorder(procs, ros_env, tmp_path / 'bag', "topics:=['/heli/odom']")
    procs.python('volatile_pub', ['-c', _VOLATILE_PUB], ros_env)
    _wait(lambda: 'incompatible QoS on /heli/odom' in procs.output(rec),
          'the incompatible-QoS event', proc=rec, procs=procs)
    line = next(x for x in procs.output(rec).splitlines() if 'incompatible QoS' in x)
    assert 'policy DURABILITY' in line, line
