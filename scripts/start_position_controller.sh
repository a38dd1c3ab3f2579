#!/usr/bin/env bash
# Start the position_controller node in the foreground; extra arguments go to the node, e.g.
#   scripts/start_position_controller.sh --ros-args -p name:=value    (parameters: see README.md)
exec "$(dirname "${BASH_SOURCE[0]}")/node.sh" position_controller "$@"
