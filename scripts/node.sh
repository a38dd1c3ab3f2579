#!/usr/bin/env bash
# Start one node of the graph in the foreground:  scripts/node.sh NODE [--ros-args ...]
# NODE: heli_sim | trajectory | disturbance | position_controller | attitude_controller | recorder
#       | composed NAME,NAME... (several answering nodes in one process: docs/graph.md, "Composition")
# The start_<node>.sh scripts call this; arguments after NODE go to the node (--ros-args -p name:=value,
# --params-file FILE, -r __node:=other_name ...).  Sets up the workspace on first use.
set -euo pipefail
HERE="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
node="${1:-}"
case "$node" in
  heli_sim|disturbance|recorder|composed) pkg=heli_sim_pkg ;;
  trajectory) pkg=trajectory_pkg ;;
  position_controller|attitude_controller) pkg=feso_smc_controller_pkg ;;
  *) echo "node.sh: unknown node '$node' (heli_sim, trajectory, disturbance, position_controller, attitude_controller, recorder, composed)" >&2; exit 2 ;;
esac
shift
[ -f "$HERE/../install/.heli_build_stamp" ] || "$HERE/setup.sh" >&2
# shellcheck disable=SC1091
. "$HERE/env.sh"
exec "$HELI_WS/install/$pkg/lib/$pkg/$node" "$@"
