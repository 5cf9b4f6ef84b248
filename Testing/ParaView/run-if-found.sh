#!/bin/sh
# Usage: run-if-found.sh TOOL... -- COMMAND [ARGS...]
# Runs COMMAND if every TOOL (a name on PATH or a path) exists; otherwise
# prints why and exits 77, which the ctest tests declare as SKIP_RETURN_CODE,
# so that a machine without xvfb-run or mpiexec skips them instead of failing.
while [ $# -gt 0 ] && [ "$1" != "--" ]; do
  if ! command -v "$1" > /dev/null 2>&1; then
    echo "SKIPPED: $1 not found (Tools/setup-debian.sh installs it)"
    exit 77
  fi
  shift
done
[ "${1:-}" = "--" ] && shift
exec "$@"
