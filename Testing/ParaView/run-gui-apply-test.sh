#!/bin/sh
# The user-level GUI test: TestPluginGuiApply.py under Xvfb (run-xvfb.sh).
# Usage: run-gui-apply-test.sh PARAVIEW PLUGIN_DIR MESH OUTPUT_DIR PYTHON GEODESIC_PATH
# Exits 77 (skipped) when xvfb-run, paraview, xdotool or import is missing,
# or the mesh (from the shared data) is absent.
set -u
here="$(cd "$(dirname "$0")" && pwd)"
paraview="$1" plugin_dir="$2" mesh="$3" out="$4" python="$5" cli="$6"
for tool in xvfb-run "$paraview" xdotool import; do
  if ! command -v "$tool" > /dev/null 2>&1; then
    echo "SKIPPED: $tool not found (Tools/setup-debian.sh installs it)"
    exit 77
  fi
done
if [ ! -f "$mesh" ]; then
  echo "SKIPPED: $mesh is absent (the shared meshes are not here)"
  exit 77
fi
exec timeout -k 5 170 sh "$here/run-xvfb.sh" "$python" "$here/TestPluginGuiApply.py" \
  "$paraview" "$plugin_dir" "$mesh" "$out" "$cli"
