#!/usr/bin/env bash
# Start the attitude_controller node in the foreground; extra arguments go to the node, e.g.
#   scripts/start_attitude_controller.sh --ros-args -p name:=value    (parameters: see README.md)
exec "$(dirname "${BASH_SOURCE[0]}")/node.sh" attitude_controller "$@"
