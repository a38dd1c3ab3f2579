# Source me:  . scripts/env.sh
# Puts the project's Python environment, the built workspace and ROS isolation defaults into the
# current shell.  Every script of the project sources it; so can users (then `python`, the nodes'
# modules and, with a system ROS 2, `ros2 topic echo` see the workspace).
# Run scripts/setup.sh first (run_demo.sh and test.sh do it for you).

_heli_root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
export HELI_WS="$_heli_root"

if [ ! -x "$_heli_root/.venv/bin/python" ] || [ ! -f "$_heli_root/install/setup.bash" ]; then
  echo "env.sh: the workspace is not set up yet: run $_heli_root/scripts/setup.sh" >&2
  return 1 2>/dev/null || exit 1
fi

# The venv: activate by hand (no prompt change, works with `set -u`).
export VIRTUAL_ENV="$_heli_root/.venv"
case ":$PATH:" in *":$VIRTUAL_ENV/bin:"*) ;; *) export PATH="$VIRTUAL_ENV/bin:$PATH" ;; esac

# The workspace overlay (sets PYTHONPATH, LD_LIBRARY_PATH, AMENT_PREFIX_PATH for the packages).
# shellcheck disable=SC1091
_heli_nounset=0; case $- in *u*) _heli_nounset=1; set +u ;; esac
. "$_heli_root/install/setup.bash"
[ "$_heli_nounset" = 1 ] && set -u

# Without a system ROS, the ROS 2 wheels live in the venv: the ament index must include it.
if [ -z "${ROS_DISTRO:-}" ] || [ -d "$VIRTUAL_ENV/share/rclpy" ] || [ -d "$VIRTUAL_ENV/share/ament_index" ]; then
  case ":${AMENT_PREFIX_PATH:-}:" in
    *":$VIRTUAL_ENV:"*) ;;
    *) export AMENT_PREFIX_PATH="${AMENT_PREFIX_PATH:+$AMENT_PREFIX_PATH:}$VIRTUAL_ENV" ;;
  esac
  export RMW_IMPLEMENTATION="${RMW_IMPLEMENTATION:-rmw_fastrtps_cpp}"
fi

# Isolation defaults: discovery on this machine only, unless the user chose otherwise.
export ROS_AUTOMATIC_DISCOVERY_RANGE="${ROS_AUTOMATIC_DISCOVERY_RANGE:-LOCALHOST}"
# Unbuffered Python output, so node logs reach files and terminals as they happen.
export PYTHONUNBUFFERED=1
unset _heli_root _heli_nounset
