#!/usr/bin/env bash
# Produces the README's screenshots of the ParaView plugin:
#   plugin-panel.png  the whole paraview window: the Properties panel of
#                     Surface Geodesic Path and the path (with its two point
#                     handles) in the render view;
#   plugin-view.png   the render view alone (SaveScreenshot in the same run);
#   plugin-window.png the real paraview window right after Apply on spot.obj
#                     with the default display (path, endpoints, length
#                     annotation), as the GUI test paraview.gui.ApplyAndPick
#                     sees it (skipped without the shared meshes).
# Steps:
#  1. installs missing Debian packages (Tools/setup-debian.sh);
#  2. configures build/ like Tools/run-tests.sh and builds the plugin (-j2);
#  3. starts the paraview GUI under Xvfb with the plugin, the startup script
#     Tools/screenshot_gui.py (opens Data/terrain.vtp, applies the filter,
#     sets the camera, saves plugin-view.png) and the QtTesting events
#     Tools/screenshot_gui.xml (widen the Properties panel, then save the path
#     as a sign that the window is ready), waits for them and for the window
#     to paint, copies the screen from Xvfb's framebuffer file (-fbdir: no
#     xwd or ImageMagick needed), stops paraview;
#  4. converts the screen to plugin-panel.png cropped to the window
#     (Tools/xwd_to_png.py).
#
# Usage: Tools/make-screenshots.sh [OUTPUT_DIR]   (default: Data/images)
# Overrides: SURFACEGEODESICS_BUILD_DIR (default build/), SURFACEGEODESICS_JOBS (2),
# SURFACEGEODESICS_SHOT_MESH (default Data/terrain.vtp).
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"

if [ "${1:-}" = "--inside-xvfb" ]; then
  # Step 3, run by xvfb-run below: $2 work directory, $3 plugin directory.
  work="$2"
  plugin_dir="$3"
  # A fresh settings directory instead of --dr: the same start on every
  # machine, the main window as large as the screen, no welcome dialog.
  # The settings file is named after the full version (ParaView5.11.0.ini).
  version="$(paraview --version 2> /dev/null | sed -n 's/.*version \([0-9.]*\).*/\1/p' | head -n 1)"
  mkdir -p "$work/config/ParaView"
  printf '[General]\nGeneralSettings.ShowWelcomeDialog=0\n[MainWindow]\nSize=@Size(1600 1000)\n' \
    > "$work/config/ParaView/ParaView${version:-5.11.0}.ini"
  XDG_CONFIG_HOME="$work/config" \
    paraview --plugin-search-paths="$plugin_dir" --plugins=SurfaceGeodesics \
    --script="$root/Tools/screenshot_gui.py" \
    --test-directory="$work" --test-script="$root/Tools/screenshot_gui.xml" \
    > "$work/paraview.log" 2>&1 &
  pid=$!
  # The events end by saving path.vtk: then the window has its final layout.
  for _ in $(seq 1 240); do
    if [ -s "$work/path.vtk" ] || ! kill -0 "$pid" 2> /dev/null; then
      break
    fi
    sleep 0.5
  done
  sleep 3 # let the last repaint reach the framebuffer
  cp "$work/Xvfb_screen0" "$work/screen.xwd" || true
  kill "$pid" 2> /dev/null || true
  wait "$pid" 2> /dev/null || true
  exit 0
fi

build="${SURFACEGEODESICS_BUILD_DIR:-$root/build}"
jobs="${SURFACEGEODESICS_JOBS:-2}"
out="${1:-$root/Data/images}"
mkdir -p "$out"
out="$(cd "$out" && pwd)"

"$root/Tools/setup-debian.sh"

echo "== Building the plugin in $build"
cmake -S "$root" -B "$build" -DSURFACEGEODESICS_BUILD_PLUGIN=ON
cmake --build "$build" -j "$jobs" --target SurfaceGeodesics
plugin="$(find "$build" -path '*/plugins/SurfaceGeodesics/SurfaceGeodesics.so' | head -n 1)"
if [ -z "$plugin" ]; then
  echo "make-screenshots: the plugin library is not in $build" >&2
  exit 1
fi

work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
export SURFACEGEODESICS_SHOT_READY="$work/ready"
export SURFACEGEODESICS_SHOT_MESH="${SURFACEGEODESICS_SHOT_MESH:-$root/Data/terrain.vtp}"
export SURFACEGEODESICS_SHOT_VIEW="$out/plugin-view.png"
rm -f "$SURFACEGEODESICS_SHOT_VIEW" "$out/plugin-panel.png"

echo "== paraview under Xvfb (screen 1600x1000, framebuffer in $work)"
# -br: black root window, so that the window can be cropped out of the
# screen; -nocursor: no mouse pointer in the picture.
# `xvfb-run -a` can lose the race for a display number: retry.
for attempt in 1 2 3; do
  rm -f "$work/ready" "$work/path.vtk" "$work/screen.xwd"
  if xvfb-run -a -s "-screen 0 1600x1000x24 -br -nocursor -fbdir $work" \
    "$root/Tools/make-screenshots.sh" --inside-xvfb "$work" "$(dirname "$plugin")" &&
    [ -s "$work/screen.xwd" ]; then
    break
  fi
  if [ "$attempt" -eq 3 ]; then
    echo "make-screenshots: could not run paraview under Xvfb" >&2
    exit 1
  fi
  sleep 2
done
status="$(cat "$work/ready" 2> /dev/null || echo "FAILED: the startup script did not finish")"
echo "startup script: $status"
if [ "${status#ready}" = "$status" ]; then
  cat "$work/paraview.log" >&2
  exit 1
fi

/usr/bin/python3 "$root/Tools/xwd_to_png.py" "$work/screen.xwd" "$out/plugin-panel.png" --crop
echo "Panel screenshot: $out/plugin-panel.png"
echo "View screenshot:  $out/plugin-view.png"

# The real window after the first Apply: the GUI test's own screenshot.
mesh="${SURFACEGEODESICS_SHARED_DATA_DIR:-$root/../shared/data}/meshes/spot.obj"
if [ -f "$mesh" ]; then
  echo "== The window after Apply on $mesh (Testing/ParaView/run-gui-apply-test.sh)"
  cmake --build "$build" -j "$jobs" --target geodesic-path
  sh "$root/Testing/ParaView/run-gui-apply-test.sh" paraview "$(dirname "$plugin")" "$mesh" \
    "$work/gui" /usr/bin/python3 "$build/bin/geodesic-path"
  /usr/bin/python3 -c "import sys; from PIL import Image; \
Image.open(sys.argv[1]).crop((0, 0, 1280, 1000)).save(sys.argv[2], optimize=True)" \
    "$work/gui/gui-first-apply.png" "$out/plugin-window.png"
  echo "Window screenshot: $out/plugin-window.png"
fi
