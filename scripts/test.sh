#!/usr/bin/env bash
# Run every test of the project: the unit tests of each package and the graph-level tests in test/.
# Sets up the workspace first if needed (scripts/setup.sh is a fast no-op when nothing changed).
#
#   ./scripts/test.sh                 # everything
#   ./scripts/test.sh -k lockstep     # extra arguments go to pytest
#   ./scripts/test.sh test/           # only these paths
#   HELI_LINT=0 ./scripts/test.sh ... # without the lint step (ruff check, run first by default)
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
# The linter first (scripts/lint.sh: ruff, pinned in requirements-jazzy.txt; rules in ruff.toml,
# docs/testing.md "Lint"): on the whole tree, whatever paths are given, in well under a second.
# A finding fails the command before any test runs. HELI_LINT=0 skips it (a quick local
# iteration; CI never sets it).
if [ "${HELI_LINT:-1}" != 0 ]; then
  "$ROOT/scripts/lint.sh" || { echo "test.sh: no test was run (the lint step failed; HELI_LINT=0 skips it)" >&2; exit 1; }
fi
status=0
# Every process the run starts carries this marker in its environment (test/conftest.py adds it to
# every process a test starts; nodes inherit it even when they start sessions of their own), so
# that whatever is left behind can be found and killed after pytest, not only pytest's own group.
run_id="testsh-$$-$(date +%s%N)"   # given to pytest only (not exported: the sweep's own tools must not carry it)
# pytest runs in a session of its own, so that whatever it leaves behind can be killed with it.
# With no test path given, every package's tests and the graph tests in test/.
paths=(heli_sim_pkg/test feso_smc_controller_pkg/test trajectory_pkg/test test)
for arg in "$@"; do [ -e "${arg%%::*}" ] && { paths=(); break; }; done

marked_pids() {  # processes whose environment holds HELI_TEST_RUN=<this run>
  local f pid
  for f in /proc/[0-9]*/environ; do
    pid="${f#/proc/}"; pid="${pid%/environ}"
    { tr '\0' '\n' < "$f"; } 2>/dev/null | grep -qxF "HELI_TEST_RUN=$run_id" && echo "$pid"
  done
  return 0
}
sweep() {  # kill pytest's session and every marked process; say so if there were any
  local left=0 pids i
  # multiprocessing's resource tracker (started by an in-process pool or Dask cluster) ends on its
  # own once pytest has exited: give such helpers up to 3 s before anything counts as left behind.
  for i in $(seq 30); do
    pgrep -s "$pid" >/dev/null 2>&1 || [ -n "$(marked_pids)" ] || break
    sleep 0.1
  done
  pkill -KILL -s "$pid" 2>/dev/null && left=1
  pids="$(marked_pids)"
  if [ -n "$pids" ]; then
    left=1
    # shellcheck disable=SC2086
    ps -o pid=,args= -p "$(echo $pids | tr ' ' ,)" >&2 || true
    # shellcheck disable=SC2086
    kill -KILL $pids 2>/dev/null || true
  fi
  [ "$left" = 1 ] && echo "test.sh: killed processes left behind by the run" >&2
  return 0
}

HELI_TEST_RUN="$run_id" setsid python -m pytest -p no:cacheprovider -ra "${paths[@]}" "$@" &
pid=$!
trap 'kill -TERM -- -$pid 2>/dev/null || true; sleep 2; sweep; exit 130' INT TERM
wait $pid || status=$?
trap - INT TERM
# No process of the run may outlive it.
sweep
exit $status
