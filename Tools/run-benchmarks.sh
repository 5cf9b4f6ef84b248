#!/usr/bin/env bash
# Benchmarks SurfaceGeodesics against the peers a user would pick instead
# (issue 7), on the same meshes and vertex pairs in one run, and prints one
# table (also written to BENCHMARKS.md at the top of the repository):
#   ours            Tools/benchmark/bench_geodesic (C++, the VTK-free core), local mode,
#                   two threads per path (--leg-threads 2: the filter's default on 2+ cores)
#   ours-1thread    the same on one thread per path
#   ours-global     the same in the certified global mode (bench_geodesic --global)
#   meshlib         MeshLib computeGeodesicPath         (PyPI, in a venv)
#   flipout         potpourri3d EdgeFlipGeodesicSolver  (PyPI, in a venv)
#   mmp             pygeodesic exact MMP                (PyPI, in a venv)
#   vtk-dijkstra    vtkDijkstraGraphGeodesicPath        (/usr/bin/python3, ParaView's VTK)
#   paraview-fmm    ParaView's GeodesicMeasurement plugin (pvpython)
# and the cases of issue 13:
#   long-paths      corner to corner on a bumpy grid terrain of N x N vertices
#                   (make_terrain_grid.py; N = 200, 400, 800): ours (with its
#                   relaxation passes), MeshLib and FlipOut
#   requery         the C++ VTK filter on bunny-1M's far pairs, local and global
#                   mode: each Update changes only the end points, the topology
#                   is built once (bench_filter.py; needs the CMake build)
#   batch           the pairs of the bunny, Nefertiti and bunny-1M as one batch
#                   (geodesic::computePaths) on 1 and 2 threads: pairs/s, and
#                   whether both give the same results to the last bit
# and the case of issue 27:
#   fixed-cost      spot's pairs, local mode: the numpy API's time per path, the C++
#                   and pip filters' per Update that only moves the end points, and
#                   the floors of their kind (vtkPassThrough; an empty
#                   VTKPythonAlgorithmBase with the same ports) side by side
#                   (bench_fixed_cost.py; needs the CMake build and the pip
#                   environments of Tools/run-pip-tests.sh)
# Meshes: spot, stanford-bunny, nefertiti (pairs and exact lengths from
# reference/exact-vertex-pairs.csv) and the bunny midpoint-subdivided to
# 1.1M and 4.4M triangles (random far-apart pairs between original vertices,
# fixed seeds; exact lengths from MMP on the original bunny, which is the same
# surface). Not part of the test run. Takes about 30 minutes on 2 cores.
#
# Environment overrides:
#   BENCH_BUILD_DIR   where bench/, bench-venv/, bench-meshes/, bench-results/ go
#                     (default <repo>/build)
#   BENCH_DATA_DIR    shared data (meshes/, reference/) (default <repo>/../shared/data)
#   BENCH_MESH_DIR    directory of the original OBJ meshes (default $BENCH_DATA_DIR/meshes)
#   BENCH_BUDGET      seconds per method and mesh; pairs left then are skipped (default 300)
#   BENCH_METHODS     comma-separated subset of the methods above (default all); results
#                     of the other methods from an earlier run are kept, so
#                     BENCH_METHODS=ours re-measures only the C++ part
#   BENCH_MESHES      comma-separated subset of spot,stanford-bunny,nefertiti,bunny-1M,bunny-4M
#   BENCH_BIG_PAIRS   random pairs on the subdivided meshes (default 20)
#   BENCH_GRID_SIZES  comma-separated N of the long-path terrain grids (default 200,400,800)
#   BENCH_FILTER_BUILD_DIR  the CMake build whose Python module the requery case
#                     imports (default <repo>/build)
#   BENCH_CORE_REV    git revision whose Filters/Core is measured (exported with git
#                     archive into the build directory; default: the work tree's Filters/Core)
#   BENCH_CORE_DIR    or a Filters/Core directory to build the C++ benchmark against
#   BENCH_PIP_PYTHONS space-separated Pythons with the pip package for fixed-cost (default:
#                     build-pip/py311-vtk-newest and py311-vtk-oldest, where they exist)
#   BENCH_JOBS        build parallelism (default 2)
#   BENCH_WRITE_MD    1 (default): write BENCHMARKS.md; 0: only print
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
bench_src="$root/Tools/benchmark"
build="${BENCH_BUILD_DIR:-$root/build}"
data="${BENCH_DATA_DIR:-$root/../shared/data}"
mesh_dir="${BENCH_MESH_DIR:-$data/meshes}"
ref_csv="$data/reference/exact-vertex-pairs.csv"
budget="${BENCH_BUDGET:-300}"
methods="${BENCH_METHODS:-ours,ours-1thread,ours-global,meshlib,flipout,vtk-dijkstra,paraview-fmm,mmp,long-paths,requery,batch,fixed-cost}"
meshes="${BENCH_MESHES:-spot,stanford-bunny,nefertiti,bunny-1M,bunny-4M}"
big_pairs="${BENCH_BIG_PAIRS:-20}"
grid_sizes="${BENCH_GRID_SIZES:-200,400,800}"
filter_build="${BENCH_FILTER_BUILD_DIR:-$root/build}"
jobs="${BENCH_JOBS:-2}"
venv="$build/bench-venv"
bin="$build/bench"
cache="$build/bench-meshes"
results="$build/bench-results"
logs="$results/logs"
pip_specs="potpourri3d==1.4.0 meshlib==3.1.4.* pygeodesic==0.1.11 numpy"
started="$(date -u '+%Y-%m-%d %H:%M UTC')"
load_start="$(cut -d' ' -f1-3 /proc/loadavg)"
t_start=$SECONDS

command_line="Tools/run-benchmarks.sh"
for v in BENCH_BUILD_DIR BENCH_DATA_DIR BENCH_MESH_DIR BENCH_BUDGET BENCH_METHODS BENCH_MESHES \
         BENCH_BIG_PAIRS BENCH_GRID_SIZES BENCH_FILTER_BUILD_DIR BENCH_CORE_REV BENCH_CORE_DIR; do
  if [ -n "${!v:-}" ]; then command_line="$v=${!v} $command_line"; fi
done

log() { echo "== [$(date '+%H:%M:%S')] $*"; }
want() { [[ ",$methods," == *",$1,"* ]]; }

for f in "$ref_csv" "$mesh_dir/spot.obj" "$mesh_dir/stanford-bunny.obj" "$mesh_dir/nefertiti.obj"; do
  if [ ! -f "$f" ]; then
    echo "run-benchmarks: $f is missing (set BENCH_DATA_DIR or BENCH_MESH_DIR)" >&2
    exit 1
  fi
done
mkdir -p "$build" "$cache" "$results" "$logs"

# 1. The Python peers in their own virtual environment: the system Python
#    (python3-venv installed when missing) or any CPython >= 3.9 on PATH.
if want meshlib || want flipout || want mmp; then
  if [ ! -x "$venv/bin/python" ] || ! "$venv/bin/python" -c \
      "import potpourri3d, meshlib.mrmeshpy, pygeodesic.geodesic, numpy" 2>/dev/null; then
    log "creating $venv"
    base_python=""
    if /usr/bin/python3 -c "import ensurepip, venv" 2>/dev/null; then
      base_python=/usr/bin/python3
    elif command -v apt-get >/dev/null && [ "$(id -u)" = 0 ]; then
      apt-get install -y python3-venv >/dev/null || { apt-get update >/dev/null &&
        apt-get install -y python3-venv >/dev/null; }
      base_python=/usr/bin/python3
    elif command -v python3 >/dev/null && python3 -c \
        "import sys, venv, ensurepip; sys.exit(sys.version_info < (3, 9))" 2>/dev/null; then
      base_python="$(command -v python3)"
    else
      echo "run-benchmarks: need python3 -m venv (apt-get install python3-venv)" >&2
      exit 1
    fi
    rm -rf "$venv"
    "$base_python" -m venv "$venv"
    "$venv/bin/python" -m pip install --quiet --upgrade pip
    # shellcheck disable=SC2086
    "$venv/bin/python" -m pip install --quiet $pip_specs
  fi
  "$venv/bin/python" -m pip list 2>/dev/null | grep -iE "^(potpourri3d|meshlib|pygeodesic|numpy) "
fi

# 2. The C++ benchmark (standalone project: the core only, no VTK/ParaView).
log "building $bin"
core_arg=()
head_rev="$(git -C "$root" rev-parse --short HEAD 2>/dev/null || echo unknown)"
if [ -n "${BENCH_CORE_REV:-}" ]; then
  rev="$(git -C "$root" rev-parse --short "$BENCH_CORE_REV")"
  core_copy="$build/bench-core-$rev"
  if [ ! -d "$core_copy/Filters/Core" ]; then
    mkdir -p "$core_copy"
    git -C "$root" archive "$rev" Filters/Core | tar -x -C "$core_copy"
  fi
  core_arg=(-DSURFACEGEODESICS_CORE_DIR="$core_copy/Filters/Core")
  core_note="Filters/Core of commit $rev (last changed in \
$(git -C "$root" log -1 --format=%h "$rev" -- Filters/Core))"
elif [ -n "${BENCH_CORE_DIR:-}" ]; then
  core_arg=(-DSURFACEGEODESICS_CORE_DIR="$BENCH_CORE_DIR")
  core_note="Filters/Core from $BENCH_CORE_DIR"
elif [ -n "$(git -C "$root" status --porcelain Filters/Core 2>/dev/null)" ]; then
  core_note="Filters/Core of the work tree: commit $head_rev plus uncommitted changes"
else
  core_note="Filters/Core of commit $head_rev"
fi
cmake -S "$bench_src" -B "$bin" -DCMAKE_BUILD_TYPE=Release "${core_arg[@]}" >"$logs/cmake.log"
cmake --build "$bin" -j "$jobs" >"$logs/build.log" || { tail -30 "$logs/build.log"; exit 1; }

# 3. Subdivided meshes (cached): midpoint 1 -> 4, original vertex ids kept.
bunny="$mesh_dir/stanford-bunny.obj"
bunny_points="$(grep -c '^v ' "$bunny")"
if [[ ",$meshes," == *",bunny-"* ]]; then
  if [ ! -s "$cache/bunny-1M.obj" ] || [ "$bunny" -nt "$cache/bunny-1M.obj" ]; then
    "$bin/subdivide_mesh" "$bunny" "$cache/bunny-1M.obj" 2
  fi
  if [[ ",$meshes," == *",bunny-4M,"* ]] && { [ ! -s "$cache/bunny-4M.obj" ] ||
      [ "$cache/bunny-1M.obj" -nt "$cache/bunny-4M.obj" ]; }; then
    "$bin/subdivide_mesh" "$cache/bunny-1M.obj" "$cache/bunny-4M.obj" 1
  fi
fi

# Runs one method on one mesh; a failure or timeout is logged, not fatal
# (the table shows what was measured).
run() {
  local method="$1" mesh="$2" file="$3" pairs="$4"
  shift 4
  local out="$results/$mesh--$method.json"
  rm -f "$out"
  log "$method on $mesh"
  local status=0
  timeout --kill-after=30 $((budget + 600)) "$@" --mesh "$file" --mesh-name "$label" \
    --pairs "$pairs" --out "$out" --cache "$cache" --budget "$budget" \
    >"$logs/$mesh--$method.log" 2>&1 || status=$?
  tail -1 "$logs/$mesh--$method.log"
  if [ "$status" -ne 0 ]; then
    echo "   $method on $mesh FAILED (exit $status), see $logs/$mesh--$method.log"
  fi
}

# Sets file, label (the mesh name in results) and pairs of a benchmark mesh.
mesh_files() {
  case "$1" in
    spot|stanford-bunny|nefertiti)
      file="$mesh_dir/$1.obj"; label="$1.obj"; pairs="$ref_csv" ;;
    bunny-1M|bunny-4M)
      file="$cache/$1.obj"; label="$1"; pairs="$cache/pairs-$1.csv" ;;
    *) echo "run-benchmarks: unknown mesh '$1'" >&2; exit 1 ;;
  esac
}

# The random pairs' seed is the mesh's own (its place in the full list, as
# runs before this fix had it), so that a run on a subset of the meshes
# draws the same pairs as a full run.
seed_of() {
  case "$1" in
    spot) echo 8 ;; stanford-bunny) echo 9 ;; nefertiti) echo 10 ;;
    bunny-1M) echo 11 ;; bunny-4M) echo 12 ;;
  esac
}
for mesh in ${meshes//,/ }; do
  mesh_files "$mesh"
  seed="$(seed_of "$mesh")"
  if want ours; then
    out="$results/$mesh--ours.json"
    log "ours on $mesh"
    pair_args=(--pairs "$pairs")
    if [[ "$mesh" == bunny-* ]]; then
      # Far-apart pairs between vertices of the original bunny (ids below
      # its point count), whose exact distances MMP gives on the original.
      pair_args=(--random "$big_pairs" --seed "$seed" --vertex-limit "$bunny_points"
                 --write-pairs "$pairs")
    fi
    "$bin/bench_geodesic" --mesh "$file" --mesh-name "$label" "${pair_args[@]}" \
      --leg-threads 2 --json "$out" >"$logs/$mesh--ours.log" 2>&1 ||
      { tail -5 "$logs/$mesh--ours.log"; exit 1; }
    grep -E "^(load|topology|paths)" "$logs/$mesh--ours.log" | sed 's/^/   /'
  fi
  if [ ! -f "$pairs" ]; then
    echo "run-benchmarks: $pairs is missing: run with the 'ours' method first" >&2
    exit 1
  fi
  if want ours-1thread; then
    log "ours-1thread on $mesh"
    "$bin/bench_geodesic" --mesh "$file" --mesh-name "$label" --pairs "$pairs" \
      --leg-threads 1 --record-as ours-1thread --json "$results/$mesh--ours-1thread.json" \
      >"$logs/$mesh--ours-1thread.log" 2>&1 ||
      { tail -5 "$logs/$mesh--ours-1thread.log"; exit 1; }
    grep -E "^paths" "$logs/$mesh--ours-1thread.log" | sed 's/^/   /'
  fi
  if want ours-global; then
    log "ours-global on $mesh"
    "$bin/bench_geodesic" --mesh "$file" --mesh-name "$label" --pairs "$pairs" --global \
      --budget "$budget" --json "$results/$mesh--ours-global.json" \
      >"$logs/$mesh--ours-global.log" 2>&1 ||
      echo "   ours-global on $mesh FAILED, see $logs/$mesh--ours-global.log"
    grep -E "^(paths|global)" "$logs/$mesh--ours-global.log" | sed 's/^/   /'
  fi
  if want meshlib; then run meshlib "$mesh" "$file" "$pairs" \
    "$venv/bin/python" "$bench_src/bench_peers.py" --method meshlib; fi
  if want flipout; then run flipout "$mesh" "$file" "$pairs" \
    "$venv/bin/python" "$bench_src/bench_peers.py" --method flipout; fi
  if want vtk-dijkstra; then run vtk-dijkstra "$mesh" "$file" "$pairs" \
    /usr/bin/python3 "$bench_src/bench_vtk_dijkstra.py"; fi
  if want paraview-fmm; then run paraview-fmm "$mesh" "$file" "$pairs" \
    pvpython "$bench_src/bench_paraview_fmm.py"; fi
  if want mmp; then
    if [[ "$mesh" == bunny-* ]]; then
      # MMP on millions of triangles: one trial pair on bunny-1M took 150 s and
      # 4.2 GB (1.1 s on the original bunny, same length to 3e-16), so it is
      # skipped here; the exact reference is MMP on the original bunny.
      run mmp "$mesh" "$file" "$pairs" "$venv/bin/python" "$bench_src/bench_peers.py" \
        --method mmp --skip "skipped on the subdivided meshes: a trial pair on bunny-1M took \
150 s and 4.2 GB peak memory (1.1 s on the original bunny, same length to 3e-16)"
      run exact-reference "$mesh" "$bunny" "$pairs" "$venv/bin/python" \
        "$bench_src/bench_peers.py" --method mmp --as-reference
    else
      run mmp "$mesh" "$file" "$pairs" "$venv/bin/python" "$bench_src/bench_peers.py" --method mmp
    fi
  fi
done

# 3b. Long paths (issue 13): corner to corner on the terrain grids, where the
#     path gets longer as the mesh gets finer. No exact reference: the table
#     compares lengths with the shortest found.
if want long-paths; then
  for n in ${grid_sizes//,/ }; do
    label="grid-$n"
    file="$cache/$label.obj"
    pairs="$cache/pairs-$label.csv"
    if [ ! -s "$file" ] || [ "$bench_src/make_terrain_grid.py" -nt "$file" ]; then
      /usr/bin/python3 "$bench_src/make_terrain_grid.py" "$n" "$file" "$pairs"
    fi
    log "ours on $label"
    "$bin/bench_geodesic" --mesh "$file" --mesh-name "$label" --pairs "$pairs" \
      --leg-threads 2 --json "$results/$label--ours.json" >"$logs/$label--ours.log" 2>&1 ||
      echo "   ours on $label FAILED, see $logs/$label--ours.log"
    grep -E "^(topology|paths)|^ +0 " "$logs/$label--ours.log" | sed 's/^/   /'
    run meshlib "$label" "$file" "$pairs" "$venv/bin/python" "$bench_src/bench_peers.py" \
      --method meshlib
    run flipout "$label" "$file" "$pairs" "$venv/bin/python" "$bench_src/bench_peers.py" \
      --method flipout
  done
fi

# 3c. Re-query through the C++ VTK filter (issue 13): bunny-1M's far pairs,
#     only the end points change between Updates.
if want requery; then
  module="$filter_build/lib/python3.11/site-packages"
  pairs="$cache/pairs-bunny-1M.csv"
  if [ ! -d "$module/surfacegeodesics" ]; then
    echo "   requery skipped: no C++ filter module in $module (build the project first)"
  elif [ ! -s "$cache/bunny-1M.obj" ] || [ ! -f "$pairs" ]; then
    echo "   requery skipped: bunny-1M and its pairs are made by the 'ours' method on bunny-1M"
  else
    for mode in off on; do
      name=requery-local
      if [ "$mode" = on ]; then name=requery-global; fi
      log "$name on bunny-1M (the C++ VTK filter)"
      (cd "$bench_src" && PYTHONPATH="$module" timeout $((budget + 600)) /usr/bin/python3 \
        bench_filter.py --method cxx-filter --record-as "$name" --global "$mode" \
        --mesh "$cache/bunny-1M.obj" --mesh-name bunny-1M --pairs "$pairs" --cache "$cache" \
        --budget "$budget" --out "$results/bunny-1M--$name.json") \
        >"$logs/bunny-1M--$name.log" 2>&1 || echo "   $name FAILED, see $logs/bunny-1M--$name.log"
      tail -1 "$logs/bunny-1M--$name.log" | sed 's/^/   /'
    done
  fi
fi

# 3d. Many paths on threads (issue 13): each mesh's pairs as one batch, local mode.
if want batch; then
  for mesh in stanford-bunny nefertiti bunny-1M; do
    [[ ",$meshes," == *",$mesh,"* ]] || continue
    mesh_files "$mesh"
    [ -f "$pairs" ] || continue
    log "batch on $label (1 and 2 threads)"
    "$bin/bench_geodesic" --mesh "$file" --mesh-name "$label" --pairs "$pairs" --threads 2 \
      --rounds 3 >"$logs/$mesh--batch.log" 2>&1 ||
      echo "   batch on $label FAILED (or results differ), see $logs/$mesh--batch.log"
    grep -E "^pairs/s" "$logs/$mesh--batch.log" | sed 's/^/   /'
    /usr/bin/python3 - "$logs/$mesh--batch.log" "$label" "$results/$mesh" <<'PY'
import json, re, sys
log, label, stem = sys.argv[1:]
text = open(log).read()
m = re.search(r"pairs/s \(best round\): 1 thread ([0-9.]+), (\d+) threads ([0-9.]+), .*"
              r"results identical: (\w+)", text)
n = re.search(r"batch: (\d+) pairs", text)
if m and n:
    for threads, rate in ((1, m.group(1)), (int(m.group(2)), m.group(3))):
        with open("%s--batch-%d.json" % (stem, threads), "w") as f:
            json.dump({"mesh": label, "threads": threads, "paths": int(n.group(1)),
                       "pairs_per_s": float(rate), "identical": m.group(4) == "yes"}, f)
PY
  done
fi

# 3e. The fixed cost of an Update (issue 27): spot, local mode, the numpy API
#     and both filters with their floors; one line per pip environment.
if want fixed-cost; then
  module="$filter_build/lib/python3.11/site-packages"
  pip_pythons="${BENCH_PIP_PYTHONS:-}"
  if [ -z "$pip_pythons" ]; then
    for name in py311-vtk-newest py311-vtk-oldest; do
      if [ -x "$root/build-pip/$name/bin/python" ]; then
        pip_pythons="${pip_pythons:+$pip_pythons }$root/build-pip/$name/bin/python"
      fi
    done
  fi
  if [ ! -d "$module/surfacegeodesics" ] || [ -z "$pip_pythons" ]; then
    echo "   fixed-cost skipped: needs the C++ filter module in $module and a pip environment" \
      "(Tools/run-pip-tests.sh, or BENCH_PIP_PYTHONS)"
  else
    log "fixed-cost on spot (numpy API, C++ filter, pip filter)"
    fixed_args=(--mesh "$mesh_dir/spot.obj" --mesh-name spot.obj --pairs "$ref_csv" --cache "$cache")
    fixed_dir="$results/fixed-cost"  # not *.json of $results: make_table.py reads those
    rm -rf "$fixed_dir"
    mkdir -p "$fixed_dir"
    fixed_results=()
    # Three alternating runs of each side; the report takes the quietest of each.
    for run in 1 2 3; do
      (cd "$bench_src" && PYTHONPATH="$module" /usr/bin/python3 bench_fixed_cost.py --side cxx \
        "${fixed_args[@]}" --out "$fixed_dir/cxx-$run.json") | sed 's/^/   /'
      fixed_results+=("$fixed_dir/cxx-$run.json")
      k=0
      for python in $pip_pythons; do
        k=$((k + 1))
        (cd "$bench_src" && "$python" bench_fixed_cost.py --side pip "${fixed_args[@]}" \
          --out "$fixed_dir/pip-$k-$run.json") | sed 's/^/   /'
        fixed_results+=("$fixed_dir/pip-$k-$run.json")
      done
    done
    /usr/bin/python3 "$bench_src/bench_fixed_cost.py" --report "${fixed_results[@]}" \
      >"$fixed_dir/report.txt"
    sed 's/^/   /' "$fixed_dir/report.txt"
  fi
fi
fixed_cost_note=()
if [ -s "$results/fixed-cost/report.txt" ]; then
  fixed_cost_note=(--extra-note "$(tr '\n' ' ' <"$results/fixed-cost/report.txt")")
fi

# 4. The table, with the versions measured. BENCH_METHODS=none rebuilds it from the
#    results and run description of the last run.
labels=""
for mesh in ${meshes//,/ }; do
  mesh_files "$mesh"
  labels="${labels:+$labels,}$label"
done
run_info="$results/run-info.sh"
if [ "$methods" = none ]; then
  if [ ! -f "$run_info" ]; then
    echo "run-benchmarks: no earlier run in $results" >&2
    exit 1
  fi
  # shellcheck disable=SC1090
  . "$run_info"
else
  elapsed=$(( (SECONDS - t_start) / 60 ))
  load_end="$(cut -d' ' -f1-3 /proc/loadavg)"
  versions="$core_note, built by $(c++ --version | head -1) -O3 (CMake Release)"
  versions="$versions; ParaView $(pvpython --version 2>/dev/null | awk '{print $NF}' | tail -1)"
  versions="$versions with VTK $(/usr/bin/python3 -c \
    'import vtkmodules.vtkCommonCore as c; print(c.vtkVersion.GetVTKVersion())' 2>/dev/null)"
  if [ -x "$venv/bin/python" ]; then
    versions="$versions; $("$venv/bin/python" -m pip list 2>/dev/null |
      awk 'tolower($1) ~ /^(potpourri3d|meshlib|pygeodesic|numpy)$/ {printf "%s%s %s", s, $1, $2; s=", "}')"
    versions="$versions (Python $("$venv/bin/python" -c 'import platform; print(platform.python_version())'))"
  fi
  for v in command_line started load_start load_end elapsed versions labels budget; do
    printf '%s=%q\n' "$v" "${!v}"
  done >"$run_info"
fi
write_args=()
if [ "${BENCH_WRITE_MD:-1}" = 1 ]; then write_args=(--write "$root/BENCHMARKS.md"); fi
/usr/bin/python3 "$bench_src/make_table.py" --results "$results" --reference-csv "$ref_csv" \
  --meshes "$labels" --command "$command_line" --date "$started" "${write_args[@]}" \
  --long-path-meshes "grid-${grid_sizes//,/,grid-}" \
  --extra-note "Versions: $versions." --analysis "$bench_src/profile-notes.md" \
  --extra-note "Methods run one after another on a 2-core machine that other jobs may share \
(load average $load_start at the start, $load_end at the end; this run took $elapsed min): \
the times are wall-clock times (ours, also on the long paths, on two threads per path, as the \
filter runs one path on 2 cores; ours, one thread per path and every other method on one \
thread) and can be noisy." \
  --extra-note "Time budget $budget s per method and mesh; pairs left when it is spent are \
skipped (the paths column says how many were done)." \
  "${fixed_cost_note[@]}"
