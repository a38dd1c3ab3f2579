"""Analyse one or several bags of the graph: metrics.json, figures (PNG), report.md, report.html.

    python scripts/analyze_bag.py BAG [BAG...] --out DIR [--scenario NAME_OR_FILE]

(``scripts/analyze_bag.py`` is this module's command line; the graph driver,
:mod:`heli_sim_pkg.run.experiment`, calls :func:`analyze_to` in process.) Several bags (e.g. SMC
and FESO-SMC on one scenario) are overlaid and compared in report.md. Every error comes with the
effort it cost (``command_activity`` of /heli/rotor_cmd: total variation per second, steps at a
travel or rate limit, power above 10 Hz), and a bag with /heli/state_estimate gets the estimate
against the truth (``estimation_error``, two figures). ``--scenario`` is used only for bags
without /heli/run_info (e.g. ``ros2 bag record`` of a partial graph). Exit status 2 with the
error message on a bad bag. See docs/analysis.md.
"""
import argparse
import sys


def analyze_to(bags, out, scenario=None, prog='analyze_bag'):
    """:func:`heli_sim_pkg.analysis.analyze` with the command line's messages; returns the exit
    status (0, or 2 with the error on stderr)."""
    from heli_sim_pkg.analysis import BagError, analyze
    try:
        result = analyze(bags, out, scenario=scenario)
    except (BagError, ValueError) as exc:
        print(f'{prog}: {exc}', file=sys.stderr)
        return 2
    print(f'{prog}: {len(result["metrics"])} run(s) -> {result["report"]} '
          f'({len(result["figures"])} figures); to open in a browser: {result["html"]}')
    return 0


def main(argv=None):
    parser = argparse.ArgumentParser(prog='analyze_bag.py', description=__doc__.split('\n')[0])
    parser.add_argument('bags', nargs='+', help='rosbag2 bag directories')
    parser.add_argument('--out', required=True, help='output directory')
    parser.add_argument('--scenario', help='scenario name or YAML file (bags without run_info)')
    args = parser.parse_args(argv)
    return analyze_to(args.bags, args.out, args.scenario)


if __name__ == '__main__':
    sys.exit(main())
