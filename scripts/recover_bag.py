#!/usr/bin/env python3
"""Recover a bag whose recorder was killed or crashed (SIGKILL, power kept, disk full).

    . scripts/env.sh
    python scripts/recover_bag.py BAG [BAG ...]

In place: every unfinished split (``BAG/.<name>_<i>.tmp/``) becomes ``BAG/<name>_<i>.mcap``
(MCAP: every complete chunk, rewritten into a valid indexed file by rosbags' MCAP writer) or
``.db3`` (sqlite3: the committed rows, the rollback journal applied); a listed file rosbags
cannot open is recovered the same way (the original kept as ``<file>.damaged``); then
``metadata.yaml`` is rebuilt from the files. Afterwards rosbags' AnyReader reads the bag. The
recorder writes out its data every ``flush_duration_s`` (1 s) of sim time, so a recovered bag
lacks at most the last second before the crash (docs/recording.md).

Needs free space about the size of the unfinished split (copy the bag off a full disk first).
Exit status: 0 recovered (or nothing to do), 2 not a bag / nothing readable.
"""
import argparse
import sys

from heli_sim_pkg.recording.bag import recover_bag


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split('\n\n')[0])
    ap.add_argument('bags', nargs='+', metavar='BAG', help='rosbag2 bag directory')
    opts = ap.parse_args(argv)
    status = 0
    for bag in opts.bags:
        try:
            res = recover_bag(bag)
        except (ValueError, OSError) as exc:
            print(f'recover_bag: {exc}', file=sys.stderr)
            status = 2
            continue
        for name, n, note in res['recovered']:
            print(f'{bag}: recovered {name}: {n} messages ({note})')
        for name, reason in res['unreadable']:
            print(f'{bag}: WARNING: {name} is unreadable and left out: {reason}')
        if not res['recovered']:
            print(f'{bag}: nothing to recover')
        print(f'{bag}: {len(res["files"])} files, {res["message_count"]} messages '
              'listed in metadata.yaml')
    return status


if __name__ == '__main__':
    sys.exit(main())
