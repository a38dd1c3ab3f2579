#!/usr/bin/env bash
# The demo: the paper's three experiments with the paper's gains, the project's tuned gains and on
# the realistic aircraft, each with SMC and FESO-SMC, through the real ROS 2 graph (lockstep),
# recorded, analysed; then the fair comparison: every controller type, with the gains tuned for it
# by the same study budget, on randomised scenarios none was tuned on (in process, all cores);
# all summarised in one report.
#
#   ./scripts/run_demo.sh [--out DIR] [--quick]
#
#   --out DIR   output directory (default: results/demo in the checkout; git-ignored)
#   --quick     the three paper-gain scenarios (6 graph runs instead of 18) and the small campaigns
#               (fair_comparison_quick, fair_comparison_realistic_quick: 60 runs instead of 1020)
#   (also: --scenarios NAME_OR_FILE... --controllers smc feso_smc ... --campaigns SPEC...
#    --no-campaign; see --help)
#
# Sets up the workspace first (scripts/setup.sh: idempotent, a few seconds when nothing changed).
# Output: DIR/runs/<scenario>_<controller>/bag (one bag per run, logs/, params.yaml),
# DIR/<scenario>/ (metrics.json, figures, report.md), DIR/campaign/<spec>/ (results.parquet,
# report.md, figures, worst runs as scenario files), DIR/report.md. See docs/report.md.
set -euo pipefail
HERE="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
for arg in "$@"; do
  case "$arg" in -h|--help) sed -n '2,19p' "$0"; exit 0 ;; esac
done
start=$(date +%s)
"$HERE/setup.sh"
# shellcheck disable=SC1091
. "$HERE/env.sh"
export MPLBACKEND=Agg
status=0
python -m heli_sim_pkg.campaign.demo "$@" || status=$?
echo "run_demo: total $(( $(date +%s) - start )) s (setup included)"
exit $status
