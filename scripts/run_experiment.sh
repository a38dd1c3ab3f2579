#!/usr/bin/env bash
# Run one scenario through the real ROS 2 node graph, record it to a bag, analyse it.
#   scripts/run_experiment.sh --list
#   scripts/run_experiment.sh --scenario NAME|FILE --controller smc|smc_bl|eso_smc|feso_smc|feso_smc_gyro|feso_smc_ro \
#       [--mode lockstep|realtime] [--out DIR] [--storage mcap|sqlite3] [--no-analysis]
# Sets up the workspace on first use. See README.md ("Running experiments").
set -euo pipefail
HERE="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
[ -f "$HERE/../install/.heli_build_stamp" ] || "$HERE/setup.sh" >&2
# shellcheck disable=SC1091
. "$HERE/env.sh"
exec python -m heli_sim_pkg.run.experiment "$@"
