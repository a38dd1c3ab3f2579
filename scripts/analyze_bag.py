#!/usr/bin/env python3
"""Analyse one or several bags of the graph: metrics.json, figures (PNG), report.md, report.html
(the command line of heli_sim_pkg.analysis.cli).

    . scripts/env.sh
    python scripts/analyze_bag.py BAG [BAG...] --out DIR [--scenario NAME_OR_FILE]

Several bags (e.g. SMC and FESO-SMC on one scenario) are overlaid and compared in report.md.
Every error comes with the effort it cost (``command_activity`` of /heli/rotor_cmd: total
variation per second, steps at a travel or rate limit, power above 10 Hz), and a bag with
/heli/state_estimate gets the estimate against the truth (``estimation_error``, two figures).
``--scenario`` is used only for bags without /heli/run_info (e.g. ``ros2 bag record`` of a
partial graph). Exit status 2 with the error message on a bad bag. See docs/analysis.md.
"""
import pathlib
import sys

try:
    import heli_sim_pkg.analysis  # noqa: F401
except ImportError:  # not sourced: fall back to the source tree
    _ws = pathlib.Path(__file__).resolve().parents[1]
    sys.path[:0] = [str(_ws / p) for p in ('heli_sim_pkg', 'trajectory_pkg',
                                           'feso_smc_controller_pkg')]

from heli_sim_pkg.analysis.cli import main  # noqa: E402

if __name__ == '__main__':
    sys.exit(main())
