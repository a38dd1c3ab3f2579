"""The end-of-run coverage check (heli_sim_pkg.recording.bag.topic_coverage, bag_stamps): a bag that misses
messages of the steps flown is named topic by topic with its sim-time gaps."""
import pytest

from heli_sim_pkg.recording.bag import GRAPH_TOPICS, SplitBagWriter, bag_stamps, topic_coverage

STEP = 5_000_000   # 200 Hz


def stamps(steps, drop=(), every=1, topics=('/heli/state', '/heli/state_estimate', '/heli/odom',
                                            '/clock', '/heli/rotor_cmd')):
    out = {}
    for t in topics:
        out[t] = [k * STEP for k in range(0, steps, every if t == '/heli/rotor_cmd' else 1)
                  if (t, k) not in drop and k not in drop]
    return out


def test_a_complete_bag_is_complete():
    cov = topic_coverage(stamps(400), STEP, 399)
    assert cov['complete'] and cov['steps'] == 400 and cov['problems'] == []
    assert cov['topics']['/heli/state']['missing_steps'] == 0


def test_missing_steps_are_named_with_their_sim_time_spans():
    drop = set(range(100, 150)) | {('/clock', 300)}
    cov = topic_coverage(stamps(400, drop=drop), STEP, 399)
    assert not cov['complete']
    assert cov['topics']['/heli/state']['missing_steps'] == 50
    assert cov['topics']['/heli/state']['gaps_s'] == [[0.5, pytest.approx(0.745)]]
    assert cov['topics']['/clock']['gaps_s'][-1] == [1.5, 1.5]
    text = '\n'.join(cov['problems'])
    assert '/heli/state: 50 of 400 steps missing (sim time 0.500-0.745 s)' in text
    assert '/clock: 51 of 400 steps missing' in text
    # the command topic's silence of 50 steps (0.25 s > GAP_MIN_S) is named too
    assert '/heli/rotor_cmd: no message over sim time 0.495-0.750 s' in text


def test_a_bag_that_ends_early_misses_the_last_steps():
    cov = topic_coverage(stamps(300), STEP, 399)
    assert cov['topics']['/heli/state']['gaps_s'] == [[1.5, pytest.approx(1.995)]]
    assert any(p.startswith('/heli/rotor_cmd: no message over sim time 1.495-1.995') for p in
               cov['problems'])


def test_a_slower_topic_is_not_a_gap_and_a_missing_state_topic_is():
    s = stamps(400, every=2)           # commands at half the state rate: their own period
    del s['/heli/odom']
    cov = topic_coverage(s, STEP, 399)
    assert cov['topics']['/heli/rotor_cmd']['gaps_s'] == []
    assert cov['problems'] == ['/heli/odom: 400 of 400 steps missing (sim time 0.000-1.995 s)']


def test_odometry_at_the_realtime_viewer_rate_is_checked_for_gaps_not_per_step():
    s = stamps(400)
    s['/heli/odom'] = [k * STEP for k in range(0, 400, 4)]          # 50 Hz: every 4th state
    assert not topic_coverage(s, STEP, 399)['complete']             # per step: 300 missing
    cov = topic_coverage(s, STEP, 399, not_per_step=('/heli/odom',))
    assert cov['complete'] and cov['topics']['/heli/odom']['missing_steps'] is None
    s['/heli/odom'] = [t for t in s['/heli/odom'] if not 1.0e9 <= t < 1.5e9]   # a 0.5-s silence
    cov = topic_coverage(s, STEP, 399, not_per_step=('/heli/odom',))
    assert cov['problems'] == ['/heli/odom: no message over sim time 0.980-1.500 s']


def test_imu_is_checked_per_step_when_the_bag_has_it():
    s = stamps(200)
    s['/heli/imu'] = [k * STEP for k in range(200) if k != 7]
    cov = topic_coverage(s, STEP, 199)
    assert cov['topics']['/heli/imu']['missing_steps'] == 1


def test_bag_stamps_reads_a_written_bag_and_names_an_unreadable_one(tmp_path):
    from heli_sim_pkg.recording.bag import make_typestore
    ts = make_typestore()
    Clock = ts.types['rosgraph_msgs/msg/Clock']
    Time = ts.types['builtin_interfaces/msg/Time']
    with SplitBagWriter(tmp_path / 'b', topics={'/clock': GRAPH_TOPICS['/clock']},
                        split_duration_s=0.2, typestore=ts) as w:
        for k in range(100):
            raw = ts.serialize_cdr(Clock(clock=Time(sec=0, nanosec=k * STEP)), Clock.__msgtype__)
            w.write('/clock', k * STEP, bytes(raw))
    got = bag_stamps(tmp_path / 'b')
    assert got['/clock'] == [k * STEP for k in range(100)]
    with pytest.raises(ValueError, match='cannot read the bag to check its coverage'):
        bag_stamps(tmp_path / 'nothing')


def _run_dir(tmp_path, mode, drop_cmd=(), drop_state=()):
    """A run directory as run_experiment leaves it: params.yaml, the simulator's final status,
    a bag (payloads are placeholders: the check reads timestamps only)."""
    import json
    import yaml
    from heli_sim_pkg.recording.bag import make_typestore
    out = tmp_path / mode
    (out / 'logs').mkdir(parents=True)
    (out / 'params.yaml').write_text(yaml.safe_dump(
        {'heli_sim': {'ros__parameters': {'mode': mode, 'state_rate_hz': 200.0}}}))
    (out / 'logs' / 'heli_sim.log').write_text(
        '[INFO] [1.0] [heli_sim]: finished: ' + json.dumps({'step': 399, 'published_step': 399}))
    topics = {t: GRAPH_TOPICS[t] for t in ('/heli/state', '/heli/state_estimate', '/heli/odom',
                                           '/clock', '/heli/rotor_cmd')}
    ts = make_typestore()
    with SplitBagWriter(out / 'bag', topics=topics, typestore=ts) as w:
        for k in range(400):
            for t in topics:
                if (t == '/heli/rotor_cmd' and k in drop_cmd) or (t == '/heli/state' and
                                                                  k in drop_state):
                    continue
                w.write(t, k * STEP, b'\x00\x01\x00\x00' + bytes(8))
    return out


@pytest.mark.parametrize('mode, expect, word', [('lockstep', False, 'ERROR'),
                                                ('realtime', True, 'WARNING')])
def test_check_coverage_a_node_silence_is_an_error_in_lockstep_a_warning_in_realtime(
        tmp_path, mode, expect, word):
    from heli_sim_pkg.run.experiment import check_coverage
    out = _run_dir(tmp_path, mode, drop_cmd=range(100, 150))
    lines = []
    assert check_coverage(out, echo=lines.append, prog='t') is expect
    assert lines[0].startswith(f't: {word}:'), lines
    assert '/heli/rotor_cmd: no message over sim time 0.495-0.750 s' in '\n'.join(lines)


def test_check_coverage_a_missing_state_is_an_error_in_realtime_too(tmp_path):
    from heli_sim_pkg.run.experiment import check_coverage
    out = _run_dir(tmp_path, 'realtime', drop_state=[7])
    lines = []
    assert check_coverage(out, echo=lines.append, prog='t') is False
    assert '/heli/state: 1 of 400 steps missing (sim time 0.035-0.035 s)' in '\n'.join(lines)
