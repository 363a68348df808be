# The project's ROS 2 environment, to be sourced (bash): `. scripts/ros_env.bash`.
# `make setup` sources it from the venv's activate script, so `. .venv/bin/activate` gives
# the same environment as `scripts/ros_env.sh COMMAND` (which sources it and runs COMMAND):
# - the project venv (.venv, or EXOTER_VENV) first on PATH,
# - DDS traffic on loopback only (ROS_AUTOMATIC_DISCOVERY_RANGE=LOCALHOST),
# - Fast DDS as the RMW,
# - AMENT_PREFIX_PATH includes the venv prefix (the PyPI ROS wheels lay it out as an
#   ament prefix; ament_index_python raises when AMENT_PREFIX_PATH is unset),
# - the colcon workspace ros_ws/install sourced when it exists, so executables are
#   found under ros_ws/install/<pkg>/lib/<pkg>/ as `ros2 run` finds them; its setup also
#   puts the interface packages (exoter_msgs, ament_cmake) on PYTHONPATH (their Python
#   classes), LD_LIBRARY_PATH (their typesupport libraries) and AMENT_PREFIX_PATH (their
#   .msg files).
# ROS_DOMAIN_ID is passed through (tests set their own per test). Returns 2 (and says why)
# without a venv.

_exoter_root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
_exoter_venv="${EXOTER_VENV:-$_exoter_root/.venv}"

if [[ ! -x "$_exoter_venv/bin/python" ]]; then
  echo "ros_env: no venv at $_exoter_venv; run 'make setup' first" >&2
  unset _exoter_root _exoter_venv
  return 2
fi

export VIRTUAL_ENV="$_exoter_venv"
case "$PATH:" in
  "$_exoter_venv/bin:"*) ;;  # first already (the venv's activate put it there)
  *) export PATH="$_exoter_venv/bin:$PATH" ;;
esac
export ROS_AUTOMATIC_DISCOVERY_RANGE=LOCALHOST
export RMW_IMPLEMENTATION=rmw_fastrtps_cpp
export RCUTILS_COLORIZED_OUTPUT="${RCUTILS_COLORIZED_OUTPUT:-0}"
export PYTHONUNBUFFERED=1
case ":${AMENT_PREFIX_PATH:-}:" in
  *":$_exoter_venv:"*) ;;
  *) export AMENT_PREFIX_PATH="$_exoter_venv${AMENT_PREFIX_PATH:+:$AMENT_PREFIX_PATH}" ;;
esac

if [[ -f "$_exoter_root/ros_ws/install/setup.bash" ]]; then
  # colcon's setup scripts reference unset variables; source them without -u.
  # shellcheck disable=SC1091
  COLCON_TRACE= . "$_exoter_root/ros_ws/install/setup.bash"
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
unset _exoter_root _exoter_venv
