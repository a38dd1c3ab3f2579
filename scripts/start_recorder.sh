#!/usr/bin/env bash
# Start the recorder node in the foreground; extra arguments go to the node, e.g.
#   scripts/start_recorder.sh --ros-args -p name:=value    (parameters: see README.md)
exec "$(dirname "${BASH_SOURCE[0]}")/node.sh" recorder "$@"
