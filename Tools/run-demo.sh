#!/usr/bin/env bash
# The README's command 1: the main job on a shipped mesh, set-up included.
#  1. installs missing Debian packages (Tools/setup-debian.sh);
#  2. configures build/ like Tools/run-tests.sh and builds the command-line
#     tool geodesic-path (-j2);
#  3. computes the geodesic path on Data/terrain.vtp between vertex 8085
#     (x, y = 0.5, 8.0) and vertex 3630 (9.5, 3.5), prints its length and
#     writes build/demo/path.vtp, plus the shortest edge path (for comparison)
#     as build/demo/edge_path.vtp;
#  4. renders mesh and paths to build/demo/path.png (pvbatch under Xvfb).
#
# Usage: Tools/run-demo.sh [--update-readme-image] [MESH WAYPOINT-OPTIONS...]
#   e.g. Tools/run-demo.sh Data/torus.vtp --ids 0 600 1200 --loop
#   --update-readme-image  also copies the picture to Data/images/demo.png
#                          (the README's; refresh it only on purpose).
# Overrides: SURFACEGEODESICS_BUILD_DIR (default build/), SURFACEGEODESICS_JOBS (2).
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${SURFACEGEODESICS_BUILD_DIR:-$root/build}"
jobs="${SURFACEGEODESICS_JOBS:-2}"

update_image=0
if [ "${1:-}" = "--update-readme-image" ]; then
  update_image=1
  shift
fi
if [ $# -gt 0 ]; then
  mesh="$1"
  shift
  waypoints=("$@")
  if [ ${#waypoints[@]} -eq 0 ]; then
    echo "run-demo: give the waypoints after the mesh, e.g. --ids 0 100" >&2
    exit 2
  fi
else
  mesh="$root/Data/terrain.vtp"
  waypoints=(--ids 8085 3630)
fi

"$root/Tools/setup-debian.sh"

echo "== Building geodesic-path in $build"
cmake -S "$root" -B "$build" -DSURFACEGEODESICS_BUILD_PLUGIN=ON
cmake --build "$build" -j "$jobs" --target geodesic-path
tool="$build/bin/geodesic-path"

demo="$build/demo"
mkdir -p "$demo"
echo "== geodesic-path $mesh ${waypoints[*]}"
summary="$("$tool" "$mesh" "${waypoints[@]}" -o "$demo/path.vtp")"
echo "$summary"
"$tool" "$mesh" "${waypoints[@]}" --initial -o "$demo/edge_path.vtp" > /dev/null

field() { sed -n "s/.*\<$1=\([^ ]*\).*/\1/p" <<< "$summary"; }
echo "Geodesic length: $(field length) (shortest edge path: $(field initial_length)," \
  "$(field iterations) relaxation passes, locally shortest: $(field locally_shortest))"
echo "Path polyline:   $demo/path.vtp ($(field points) points)"

# `xvfb-run -a` can lose the race for a free display number to another X
# server starting at the same moment (e.g. parallel pvbatch tests): retry.
rm -f "$demo/path.png"
for attempt in 1 2 3; do
  if xvfb-run -a -s "-screen 0 1024x768x24" \
    pvbatch "$root/Tools/render_path.py" "$mesh" "$demo/path.vtp" "$demo/path.png" \
    --compare "$demo/edge_path.vtp" > "$demo/render.log" 2>&1; then
    break
  fi
  if [ "$attempt" -eq 3 ]; then
    cat "$demo/render.log" >&2
    echo "run-demo: rendering failed (log above, also in $demo/render.log)" >&2
    exit 1
  fi
  sleep 2
done
echo "Picture:         $demo/path.png"

if [ "$update_image" -eq 1 ]; then
  mkdir -p "$root/Data/images"
  cp "$demo/path.png" "$root/Data/images/demo.png"
  echo "README picture:  $root/Data/images/demo.png"
fi
