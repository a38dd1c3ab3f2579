#!/usr/bin/env bash
# Run every test of the project: the unit tests of each package and the graph-level tests in test/.
# Sets up the workspace first if needed (scripts/setup.sh is a fast no-op when nothing changed).
#
#   ./scripts/test.sh                 # everything
#   ./scripts/test.sh -k lockstep     # extra arguments go to pytest
#   ./scripts/test.sh test/           # only these paths
#
# Tests that start ROS nodes each take a ROS_DOMAIN_ID of their own (test/conftest.py) with
# discovery limited to localhost, and stop every process they started, also when they fail.
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$ROOT/scripts/setup.sh"
# shellcheck disable=SC1091
. "$ROOT/scripts/env.sh"
cd "$ROOT"
# A default domain for anything that does not pick its own (the fixtures do).
export ROS_DOMAIN_ID="${ROS_DOMAIN_ID:-$(( (RANDOM % 100) + 1 ))}"
export MPLBACKEND=Agg
status=0
# pytest runs in a session of its own, so that whatever it leaves behind can be killed with it.
# With no test path given, every package's tests and the graph tests in test/.
paths=(heli_sim_pkg/test feso_smc_controller_pkg/test trajectory_pkg/test test)
for arg in "$@"; do [ -e "${arg%%::*}" ] && { paths=(); break; }; done
setsid python -m pytest -p no:cacheprovider -ra "${paths[@]}" "$@" &
pid=$!
trap 'kill -TERM -- -$pid 2>/dev/null || true' INT TERM
wait $pid || status=$?
trap - INT TERM
# No process of the run may outlive it.
if pkill -KILL -s "$pid" 2>/dev/null; then echo "test.sh: killed processes left behind by the run" >&2; fi
exit $status
