"""Command line for scenario files (no ROS needed).

Usage::

    python -m heli_sim_pkg.world.scenario_cli --list
    python -m heli_sim_pkg.world.scenario_cli --validate FILE_OR_NAME   # exit 0, or 1 + error on stderr
    python -m heli_sim_pkg.world.scenario_cli --dump FILE_OR_NAME       # resolved scenario as JSON
"""

import argparse
import json
import os
import sys

from heli_sim_pkg.world.scenario import ScenarioError, list_scenarios, load_scenario


def main(argv=None) -> int:
    """Run the CLI; returns the exit code (0 ok, 1 invalid scenario, 2 usage error)."""
    parser = argparse.ArgumentParser(prog='python -m heli_sim_pkg.world.scenario_cli',
                                     description='List, validate and dump scenario files.')
    group = parser.add_mutually_exclusive_group(required=True)
    group.add_argument('--list', action='store_true', help='print each named scenario and its description')
    group.add_argument('--validate', metavar='FILE_OR_NAME', help='validate one scenario')
    group.add_argument('--dump', metavar='FILE_OR_NAME', help='print the resolved scenario as JSON')
    args = parser.parse_args(argv)
    try:
        if args.list:
            rows = list_scenarios()
            width = max((len(n) for n, _ in rows), default=0)
            for name, desc in rows:
                print(f'{name:<{width}}  {desc}')
            return 0 if all(not d.startswith('INVALID:') for _, d in rows) else 1
        target = args.validate or args.dump
        sc = load_scenario(target)
        if args.validate:
            print(f'OK {sc.source_path}')
        else:
            print(json.dumps(sc.to_dict(), indent=2))
        return 0
    except (ScenarioError, FileNotFoundError) as exc:
        print(f'error: {exc}', file=sys.stderr)
        return 1
    except BrokenPipeError:
        # a reader that closed the pipe early (`--list | head`): not an error of ours; stdout is
        # pointed at /dev/null so that the interpreter's final flush does not raise again
        os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())
        return 0


if __name__ == '__main__':
    sys.exit(main())
