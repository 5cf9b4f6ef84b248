#!/usr/bin/env bash
# Runs every test of SurfaceGeodesics on Debian 12, setting up what is missing:
#  1. installs missing Debian packages (Tools/setup-debian.sh);
#  2. configures and builds the ParaView configuration in build/ and runs all
#     its tests (GoogleTest, /usr/bin/python3 VTK pipelines, pvpython and
#     pvbatch with the plugin);
#  3. configures and builds the plain-VTK configuration (no ParaView, against
#     ParaView's bundled VTK config) in build-vtk/ and runs its Python tests,
#     so that the module never silently depends on ParaView;
#  4. builds the core and its GoogleTest suite with AddressSanitizer and
#     UndefinedBehaviorSanitizer in build-sanitizers/ and runs it, and the
#     tests of the batch's threads with ThreadSanitizer;
#  5. builds the pip package's wheel and runs its tests in virtual
#     environments with pip vtk and pyvista (Tools/run-pip-tests.sh,
#     build-pip/), comparing with the C++ filter of step 2.
# Exits non-zero if any step or test fails.
# Overrides: SURFACEGEODESICS_BUILD_DIR, SURFACEGEODESICS_BUILD_VTK_DIR,
# SURFACEGEODESICS_JOBS (default 2).
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${SURFACEGEODESICS_BUILD_DIR:-$root/build}"
build_vtk="${SURFACEGEODESICS_BUILD_VTK_DIR:-$root/build-vtk}"
jobs="${SURFACEGEODESICS_JOBS:-2}"
vtk_dir=/usr/lib/x86_64-linux-gnu/cmake/paraview-5.11/vtk

"$root/Tools/setup-debian.sh"

status=0
echo "== ParaView configuration: $build"
cmake -S "$root" -B "$build" -DSURFACEGEODESICS_BUILD_PLUGIN=ON
cmake --build "$build" -j "$jobs"
(cd "$build" && ctest --output-on-failure -j "$jobs") || status=1

echo "== Plain VTK configuration: $build_vtk"
cmake -S "$root" -B "$build_vtk" -DSURFACEGEODESICS_BUILD_PLUGIN=OFF -DVTK_DIR="$vtk_dir"
cmake --build "$build_vtk" -j "$jobs"
# -L python: the Python tests (ctest adds the C++ fixture they compare against).
(cd "$build_vtk" && ctest --output-on-failure -j "$jobs" -L python) || status=1

echo "== Sanitizer build of the core (ASan + UBSan)"
"$root/Tools/run-sanitizers.sh" || status=1

echo "== pip package (pyproject.toml) with pip vtk and pyvista"
SURFACEGEODESICS_BUILD_DIR="$build" "$root/Tools/run-pip-tests.sh" || status=1

if [ "$status" -ne 0 ]; then
  echo "run-tests: some tests FAILED" >&2
else
  echo "run-tests: all tests passed"
fi
exit "$status"
