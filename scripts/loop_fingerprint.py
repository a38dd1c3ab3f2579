#!/usr/bin/env python3
"""sha256 of every recorded array, metric and counter of a fixed set of in-process runs, per run.

    python scripts/loop_fingerprint.py > before.txt     # on one commit
    python scripts/loop_fingerprint.py > after.txt      # on the other
    diff before.txt after.txt                            # empty: the same bytes

A refactoring that must leave behaviour unchanged (issue 24: the compiled loop's named inputs,
the one telemetry layout) is checked by running this on both commits on one machine: each line
names a run (scenario, controller, profile, loop) and the sha256 of its RunResult's fields that
depend on the run only (arrays by their bytes, dtype and shape; floats by ``repr``; not the wall
and CPU times). The runs cover both loops, both scenario modes, the ideal and the realistic
profile (sensors, estimator, servos, delay) and a payload change; plus the bytes of the messages
of one in-process bag, decoded (``--no-bag`` leaves it out).
"""
import argparse
import dataclasses
import hashlib
import sys
import tempfile

import numpy as np

RUNS = (  # scenario, controller, profile (None: the scenario's), duration s
    ('tuned_figure8', 'feso_smc', None, 4.0),
    ('tuned_figure8', 'smc', None, 4.0),
    ('tuned_attitude_gust', 'feso_smc_gyro', None, 3.0),
    ('tuned_attitude_payload', 'feso_smc', None, 3.0),
    ('realistic_figure8', 'feso_smc', None, 2.0),
    ('realistic_attitude_gust', 'smc_bl', None, 2.0),
)
NOT_HASHED = ('wall_time_s', 'real_time_factor', 'loop')
# bag topics that carry the wall time of the run (its speed), not its numbers
WALL_TOPICS = ('/diagnostics', '/heli/sim_status', '/heli/run_info')


def _feed(h, obj):
    if isinstance(obj, np.ndarray):
        h.update(f'{obj.dtype}{obj.shape}'.encode())
        h.update(np.ascontiguousarray(obj).tobytes())
    elif isinstance(obj, dict):
        for k in sorted(obj, key=str):
            h.update(repr(k).encode())
            _feed(h, obj[k])
    elif isinstance(obj, (list, tuple)):
        h.update(f'{type(obj).__name__}{len(obj)}'.encode())
        for x in obj:
            _feed(h, x)
    else:
        h.update(f'{type(obj).__name__}:{obj!r}'.encode())


def result_digest(res):
    h = hashlib.sha256()
    for f in dataclasses.fields(res):
        if f.name not in NOT_HASHED:
            h.update(f.name.encode())
            _feed(h, getattr(res, f.name))
    return h.hexdigest()


def bag_digest(bag_dir):
    """sha256 over every (topic, log time, decoded message) of a bag, in the bag's order, but
    for the WALL_TOPICS.

    The decoded values, not the serialized bytes: ``serialize_message`` leaves the CDR padding
    bytes as they were in memory, so two writes of one message need not be the same bytes."""
    from pathlib import Path
    from rosbags.rosbag2 import Reader
    from heli_sim_pkg.recording.bag import make_typestore
    store = make_typestore()
    h = hashlib.sha256()
    with Reader(Path(bag_dir)) as reader:
        for conn, t_ns, data in reader.messages():
            if conn.topic in WALL_TOPICS:
                continue
            h.update(conn.topic.encode())
            h.update(str(t_ns).encode())
            h.update(repr(store.deserialize_cdr(data, conn.msgtype)).encode())
    return h.hexdigest()


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split('\n')[0])
    ap.add_argument('--no-bag', action='store_true', help='leave out the in-process bag')
    args = ap.parse_args(argv)
    from heli_sim_pkg.run.inprocess import run_scenario
    for scenario, ctrl, profile, dur in RUNS:
        for loop in ('python', 'compiled'):
            res = run_scenario(scenario, ctrl, duration_s=dur, profile=profile, loop=loop)
            print(f'{scenario} {ctrl} {res.profile} {loop} {res.loop} {result_digest(res)}',
                  flush=True)
    if not args.no_bag:
        from heli_sim_pkg.run.inprocess_bag import run_to_bag
        with tempfile.TemporaryDirectory() as d:
            run_to_bag('tuned_figure8', 'feso_smc', f'{d}/bag', duration_s=1.0, run_id='fp')
            print(f'bag tuned_figure8 feso_smc {bag_digest(f"{d}/bag")}')
    return 0


if __name__ == '__main__':
    sys.exit(main())
