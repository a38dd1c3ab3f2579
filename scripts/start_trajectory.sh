#!/usr/bin/env bash
# Start the trajectory node in the foreground; extra arguments go to the node, e.g.
#   scripts/start_trajectory.sh --ros-args -p name:=value    (parameters: see README.md)
exec "$(dirname "${BASH_SOURCE[0]}")/node.sh" trajectory "$@"
