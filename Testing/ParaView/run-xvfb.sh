#!/bin/sh
# Usage: run-xvfb.sh COMMAND [ARGS...]
# Runs COMMAND under `xvfb-run -a` with a 24-bit screen (XVFB_SCREEN, default
# 1280x1024x24) and exits with its status. Exits 77 (the tests'
# SKIP_RETURN_CODE) when xvfb-run is missing. `xvfb-run -a` can lose the race
# for a free display number to another X server starting at the same moment
# (other tests, other jobs on the machine): when Xvfb itself fails to start,
# or the program finds the display taken by another server, this waits a
# little and tries again, up to 3 times.
if ! command -v xvfb-run > /dev/null 2>&1; then
  echo "SKIPPED: xvfb-run not found (Tools/setup-debian.sh installs it)"
  exit 77
fi
log="$(mktemp)"
trap 'rm -f "$log"' EXIT
for attempt in 1 2 3; do
  xvfb-run -a -s "-screen 0 ${XVFB_SCREEN:-1280x1024x24}" "$@" 2> "$log"
  status=$?
  cat "$log" >&2
  if [ "$status" -eq 0 ] || ! grep -q -e "Xvfb failed to start" -e "bad X server connection" "$log"; then
    exit "$status"
  fi
  echo "run-xvfb.sh: no usable X server (attempt $attempt), retrying" >&2
  sleep "$attempt"
done
exit "$status"
