#!/usr/bin/env bash
# The README's picture of the two modes (Data/images/global-vs-local.png): on
# Data/terrain.vtp between vertices 5450 and 8205, the certified shortest path
# (the default, global mode; red) and the local geodesic of GlobalOff()
# (black, 2.5% longer), lengths in the caption. Needs a build with the
# command-line tool (Tools/run-tests.sh or Tools/run-demo.sh makes one).
#
# Usage: Tools/make-global-image.sh [OUTPUT.png]
# Overrides: SURFACEGEODESICS_BUILD_DIR (default build/).
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${SURFACEGEODESICS_BUILD_DIR:-$root/build}"
out="${1:-$root/Data/images/global-vs-local.png}"
tool="$build/bin/geodesic-path"
mesh="$root/Data/terrain.vtp"
if [ ! -x "$tool" ]; then
  echo "make-global-image: no $tool; build first (Tools/run-tests.sh)" >&2
  exit 2
fi
work="$build/global-image"
mkdir -p "$work"
global="$("$tool" "$mesh" --ids 5450 8205 --global -o "$work/global.vtp")"
local="$("$tool" "$mesh" --ids 5450 8205 --local -o "$work/local.vtp")"
length() { sed -n 's/^length=\([^ ]*\).*/\1/p' <<< "$1"; }
echo "global: $global"
echo "local:  $local"
title="$(printf 'shortest path, certified (red): %.6f      local geodesic, GlobalOff (black): %.6f' \
  "$(length "$global")" "$(length "$local")")"
"$root/Testing/ParaView/run-xvfb.sh" pvbatch "$root/Tools/render_path.py" "$mesh" \
  "$work/global.vtp" "$out" --compare "$work/local.vtp" --title "$title" --view top
echo "wrote $out"
