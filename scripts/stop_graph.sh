#!/usr/bin/env bash
# Stop a graph started by scripts/start_graph.sh: SIGINT to every node (the recorder last, once it
# has taken what is queued for it, so the bag is closed cleanly), SIGKILL after 10 s to what is
# left; then the bag is checked against the steps the simulator flew: exit 3, naming each
# incomplete topic and its sim-time gaps, when messages are missing (docs/recording.md,
# "Coverage check").   scripts/stop_graph.sh DIR
set -euo pipefail
HERE="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
[ $# -eq 1 ] || { echo "usage: scripts/stop_graph.sh DIR   (the --out of start_graph.sh)" >&2; exit 2; }
# shellcheck disable=SC1091
. "$HERE/env.sh"
exec python -m heli_sim_pkg.run.experiment --stop "$1"
