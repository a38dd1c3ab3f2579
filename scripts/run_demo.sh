#!/usr/bin/env bash
# The demo: the paper's three experiments, with the paper's gains and with the project's tuned
# gains, each with SMC and FESO-SMC, through the real ROS 2 graph (lockstep), recorded, analysed,
# and summarised in one "paper vs this project" report.
#
#   ./scripts/run_demo.sh [--out DIR] [--quick]
#
#   --out DIR   output directory (default: results/demo in the checkout; git-ignored)
#   --quick     only the three paper-gain scenarios (6 runs instead of 12)
#   (also: --scenarios NAME_OR_FILE... --controllers smc feso_smc ...; see --help)
#
# Sets up the workspace first (scripts/setup.sh: idempotent, a few seconds when nothing changed).
# Output: DIR/runs/<scenario>_<controller>/bag (one bag per run, logs/, params.yaml),
# DIR/<scenario>/ (metrics.json, figures, report.md), DIR/report.md. See docs/report.md.
set -euo pipefail
HERE="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
for arg in "$@"; do
  case "$arg" in -h|--help) sed -n '2,15p' "$0"; exit 0 ;; esac
done
start=$(date +%s)
"$HERE/setup.sh"
# shellcheck disable=SC1091
. "$HERE/env.sh"
export MPLBACKEND=Agg
status=0
python -m heli_sim_pkg.demo "$@" || status=$?
echo "run_demo: total $(( $(date +%s) - start )) s (setup included)"
exit $status
