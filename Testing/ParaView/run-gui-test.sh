#!/bin/sh
# The GUI test: starts the paraview GUI under Xvfb with the plugin loaded by
# name (--plugin-search-paths/--plugins), runs TestPluginGui.py at startup
# (applies the filter from Python and checks it), plays TestPluginGuiMenu.xml
# (applies it from the Filters menu and saves the output), exits (--exit),
# then checks the saved output with TestPluginGuiCheck.py.
#
# Usage: run-gui-test.sh PARAVIEW PLUGIN_DIR MESH OUTPUT_DIR PYTHON
# (PYTHONPATH must hold the surfacegeodesics package.) Exits 77 (skipped)
# when xvfb-run or paraview is missing, 0 when every step passed.
set -u
here="$(cd "$(dirname "$0")" && pwd)"
paraview="$1" plugin_dir="$2" mesh="$3" out="$4" python="$5"
for tool in xvfb-run "$paraview"; do
  if ! command -v "$tool" > /dev/null 2>&1; then
    echo "SKIPPED: $tool not found (Tools/setup-debian.sh installs it)"
    exit 77
  fi
done

mkdir -p "$out"
result="$out/gui-result.txt"
saved="$out/gui-path.vtk"
rm -f "$result" "$saved"
# --dr: no user settings, the same start on every machine. A hung dialog
# would never let --exit happen: timeout (ctest's TIMEOUT is the backstop).
SURFACEGEODESICS_GUI_MESH="$mesh" SURFACEGEODESICS_GUI_RESULT="$result" \
  timeout -k 5 100 sh "$here/run-xvfb.sh" \
  "$paraview" --dr --plugin-search-paths="$plugin_dir" --plugins=SurfaceGeodesics \
  --script="$here/TestPluginGui.py" \
  --test-directory="$out" --test-script="$here/TestPluginGuiMenu.xml" --exit
status=$?
echo "paraview exited with $status"
if [ "$status" -eq 77 ]; then
  exit 77
fi
if [ ! -f "$result" ]; then
  echo "FAIL: the startup script wrote no result (it did not run)"
  exit 1
fi
echo "startup script: $(cat "$result")"
if [ "$status" -ne 0 ]; then
  echo "FAIL: paraview (or the menu test) failed"
  exit 1
fi
if [ "$(head -n 1 "$result")" != "passed" ]; then
  exit 1
fi
if [ ! -f "$saved" ]; then
  echo "FAIL: the menu test saved no $saved"
  exit 1
fi
exec "$python" "$here/TestPluginGuiCheck.py" "$mesh" "$saved"
