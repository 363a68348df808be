#!/usr/bin/env bash
# Run a command in the project's ROS 2 environment:
#   scripts/ros_env.sh COMMAND [ARGS...]
# - the project venv (.venv, made by `make setup`) first on PATH,
# - DDS traffic on loopback only (ROS_AUTOMATIC_DISCOVERY_RANGE=LOCALHOST),
# - Fast DDS as the RMW,
# - AMENT_PREFIX_PATH includes the venv prefix (the PyPI ROS wheels lay it out as an
#   ament prefix; ament_index_python raises when AMENT_PREFIX_PATH is unset),
# - the colcon workspace ros_ws/install sourced when it exists, so executables are
#   found under ros_ws/install/<pkg>/lib/<pkg>/ as `ros2 run` finds them; its setup also
#   puts the interface package exoter_msgs (ament_cmake) on PYTHONPATH (its Python classes)
#   and LD_LIBRARY_PATH (its typesupport libraries) and on AMENT_PREFIX_PATH (its .msg files).
# ROS_DOMAIN_ID is passed through (tests set their own per test).
set -eo pipefail

repo_root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
venv="${EXOTER_VENV:-$repo_root/.venv}"

if [[ ! -x "$venv/bin/python" ]]; then
  echo "ros_env.sh: no venv at $venv; run 'make setup' first" >&2
  exit 2
fi

export VIRTUAL_ENV="$venv"
export PATH="$venv/bin:$PATH"
export ROS_AUTOMATIC_DISCOVERY_RANGE=LOCALHOST
export RMW_IMPLEMENTATION=rmw_fastrtps_cpp
export RCUTILS_COLORIZED_OUTPUT="${RCUTILS_COLORIZED_OUTPUT:-0}"
export PYTHONUNBUFFERED=1
case ":${AMENT_PREFIX_PATH:-}:" in
  *":$venv:"*) ;;
  *) export AMENT_PREFIX_PATH="$venv${AMENT_PREFIX_PATH:+:$AMENT_PREFIX_PATH}" ;;
esac

if [[ -f "$repo_root/ros_ws/install/setup.bash" ]]; then
  # colcon's setup scripts reference unset variables; source them without -u.
  # shellcheck disable=SC1091
  COLCON_TRACE= . "$repo_root/ros_ws/install/setup.bash"
  # ament's library_path hook leaves a trailing ':' when LD_LIBRARY_PATH was empty, and an
  # empty entry means the current directory: drop empty entries.
  for _var in LD_LIBRARY_PATH PYTHONPATH; do
    _val="${!_var:-}"
    while [[ "$_val" == *::* ]]; do _val="${_val//::/:}"; done
    _val="${_val#:}"
    _val="${_val%:}"
    if [[ -n "$_val" ]]; then export "$_var=$_val"; else unset "$_var"; fi
  done
  unset _var _val
fi

if [[ $# -eq 0 ]]; then
  echo "usage: scripts/ros_env.sh COMMAND [ARGS...]" >&2
  exit 2
fi
exec "$@"
