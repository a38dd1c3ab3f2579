#!/usr/bin/env bash
# Start the heli_sim node in the foreground; extra arguments go to the node, e.g.
#   scripts/start_heli_sim.sh --ros-args -p name:=value    (parameters: see README.md)
exec "$(dirname "${BASH_SOURCE[0]}")/node.sh" heli_sim "$@"
