#!/usr/bin/env bash
# Regenerates the baseline polylines Testing/Baselines/*.vtp from
# Testing/Baselines/cases.json with the vtkSurfaceGeodesicPath of a build.
# On purpose only: no test runs this, and a changed baseline is a reviewed
# commit.
#
#   Tools/regenerate-baselines.sh [--dry-run] [--all] [CASE ...]
#
#   (no option)  rewrite the baselines that are missing or no longer match
#   --dry-run    report which baselines would change, and how; write nothing
#   --all        rewrite the selected baselines even when they still match
#
# The build: SURFACEGEODESICS_BUILD_DIR (default <repository>/build), built
# first (cmake --build) so that the baselines come from the current sources.
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${SURFACEGEODESICS_BUILD_DIR:-$root/build}"
python=/usr/bin/python3  # Debian's VTK Python modules are built for it

if [ ! -f "$build/CMakeCache.txt" ]; then
  echo "regenerate-baselines: no build in $build; configure one (cmake -S $root -B $build)" \
       "or set SURFACEGEODESICS_BUILD_DIR" >&2
  exit 2
fi
cmake --build "$build" -j "${SURFACEGEODESICS_JOBS:-2}" >/dev/null
site_packages=("$build"/lib/python3*/site-packages)
if [ ! -d "${site_packages[0]}/surfacegeodesics" ]; then
  echo "regenerate-baselines: $build has no surfacegeodesics Python package" >&2
  exit 2
fi
export PYTHONPATH="${site_packages[0]}${PYTHONPATH:+:$PYTHONPATH}"
export SURFACEGEODESICS_DATA_DIR="$root/Data"
exec "$python" "$root/Testing/Baselines/regenerate_baselines.py" "$@"
