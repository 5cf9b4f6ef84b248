#!/usr/bin/env bash
# Per-path time through the pip package's Python vtkSurfaceGeodesicPath (pip
# vtk, in build-pip/py311-vtk-newest, made by Tools/run-pip-tests.sh) against
# the C++ filter (build/, /usr/bin/python3) on Nefertiti's vertex pairs of
# ../shared/data/reference/exact-vertex-pairs.csv, in one run: the two
# alternate for BENCH_ROUNDS rounds (default 8; each pair BENCH_REPEAT times a
# round, default 5) so that both see the same
# machine load; each pair's fastest time counts. Writes
# Data/images/pip-benchmark.png and prints the summary. Not part of the tests.
#   BENCH_DATA_DIR (default ../shared/data), BENCH_FIGURE (default the PNG above), BENCH_GLOBAL=on|off (default:
#   the filters' default), BENCH_ROUNDS.
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
data="${BENCH_DATA_DIR:-$root/../shared/data}"
build="${SURFACEGEODESICS_BUILD_DIR:-$root/build}"
venv="${SURFACEGEODESICS_PIP_DIR:-$root/build-pip}/py311-vtk-newest"
results="${SURFACEGEODESICS_PIP_DIR:-$root/build-pip}/bench-results"
rounds="${BENCH_ROUNDS:-8}"
mode=()
if [ -n "${BENCH_GLOBAL:-}" ]; then mode=(--global "$BENCH_GLOBAL"); fi
if [ ! -x "$venv/bin/python" ]; then
  echo "run-pip-benchmark: no $venv: run Tools/run-pip-tests.sh first" >&2
  exit 1
fi
mkdir -p "$results"
rm -f "$results"/nefertiti-*.json
common=(--mesh "$data/meshes/nefertiti.obj" --pairs "$data/reference/exact-vertex-pairs.csv" --repeat "${BENCH_REPEAT:-5}" "${mode[@]}")
cd "$root/Tools/benchmark"
for round in $(seq "$rounds"); do
  PYTHONPATH="$build/lib/python3.11/site-packages" /usr/bin/python3 bench_filter.py \
    --method cxx-filter --out "$results/nefertiti-cxx-$round.json" "${common[@]}"
  "$venv/bin/python" bench_filter.py --method pip-filter --out "$results/nefertiti-pip-$round.json" "${common[@]}"
done
"$venv/bin/python" make_pip_figure.py "${BENCH_FIGURE:-$root/Data/images/pip-benchmark.png}" "$results"/nefertiti-*.json
