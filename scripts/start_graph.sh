#!/usr/bin/env bash
# Start the whole graph in the background (each node its own process) and return:
#   scripts/start_graph.sh --scenario NAME|FILE --controller smc|eso_smc|feso_smc \
#       [--mode lockstep|realtime] [--out DIR] [--duration S (0: until stopped)] [--no-record]
# Watch it (same ROS_DOMAIN_ID) with ros2 topic echo /heli/state; stop it with scripts/stop_graph.sh DIR.
set -euo pipefail
HERE="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
[ -f "$HERE/../install/.heli_build_stamp" ] || "$HERE/setup.sh" >&2
# shellcheck disable=SC1091
. "$HERE/env.sh"
exec python -m heli_sim_pkg.run.experiment --background "$@"
