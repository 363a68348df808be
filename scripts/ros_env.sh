#!/usr/bin/env bash
# Run a command in the project's ROS 2 environment (scripts/ros_env.bash says what it sets):
#   scripts/ros_env.sh COMMAND [ARGS...]
# The same environment comes from `. .venv/bin/activate` after `make setup`.
set -eo pipefail

# shellcheck disable=SC1091
. "$(dirname "${BASH_SOURCE[0]}")/ros_env.bash" || exit 2

if [[ $# -eq 0 ]]; then
  echo "usage: scripts/ros_env.sh COMMAND [ARGS...]" >&2
  exit 2
fi
exec "$@"
