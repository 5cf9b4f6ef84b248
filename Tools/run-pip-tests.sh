#!/usr/bin/env bash
# Tests of the pip package (pyproject.toml, Python/): builds the wheel with
# `pip wheel .` for Python 3.11 and 3.12, installs it into fresh virtual
# environments with pip's vtk (the newest, and the oldest the package
# claims) and pyvista, and runs Testing/Pip with pytest in each:
#   py311-vtk-newest  Python 3.11, vtk 9.7.2, pyvista, pygeodesic (the exact oracle)
#   py311-vtk-oldest  Python 3.11, vtk 9.3.1, numpy 1.26, pyvista 0.44
#   py312-vtk-newest  Python 3.12, vtk 9.7.2, pyvista
# The tests compare with the C++ filter of the CMake build
# (SURFACEGEODESICS_BUILD_DIR, default build/, made by Tools/run-tests.sh)
# and load the ParaView Python plugin in Debian's pvpython from a
# `pip install --target` of the wheel. Everything goes to build-pip/
# (SURFACEGEODESICS_PIP_DIR), pip's download cache included, so that
# nothing outside the clone is reused. Exits non-zero if any test fails.
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
out="${SURFACEGEODESICS_PIP_DIR:-$root/build-pip}"
export SURFACEGEODESICS_BUILD_DIR="${SURFACEGEODESICS_BUILD_DIR:-$root/build}"
export CMAKE_BUILD_PARALLEL_LEVEL="${SURFACEGEODESICS_JOBS:-2}"
export PIP_CACHE_DIR="$out/pip-cache" PIP_DISABLE_PIP_VERSION_CHECK=1 PIP_NO_INPUT=1
vtk_newest=9.7.2
vtk_oldest=9.3.1

# A CPython of the given version that can make virtual environments:
# pythonX.Y on PATH, else pyenv's.
find_python() {
  local version="$1" candidate
  for candidate in "$(command -v "python$version" || true)" /root/.pyenv/versions/"$version".*/bin/python3; do
    if [ -n "$candidate" ] && [ -x "$candidate" ] && "$candidate" -c "import venv, ensurepip" 2>/dev/null; then
      echo "$candidate"
      return 0
    fi
  done
  return 1
}

# make_venv NAME PYTHON PACKAGES...: a fresh environment with the packages.
make_venv() {
  local name="$1" python="$2"
  shift 2
  local started=$SECONDS
  rm -rf "$out/$name"
  "$python" -m venv "$out/$name"
  "$out/$name/bin/python" -m pip install -q "$@"
  echo "$name: installed in $((SECONDS - started)) s"
}

# build_wheel PYTHON: `pip wheel .` into $out/wheels; prints the wheel's path.
build_wheel() {
  local python="$1" tag
  tag="$("$python" -c 'import sys; print("cp%d%d" % sys.version_info[:2])')"
  rm -rf "$out/wheel-$tag"
  "$python" -m venv "$out/wheel-$tag"
  local started=$SECONDS
  "$out/wheel-$tag/bin/python" -m pip wheel -q --no-deps -w "$out/wheels" "$root" >&2
  echo "pip wheel . ($tag): $((SECONDS - started)) s" >&2
  ls "$out"/wheels/surfacegeodesics-*-"$tag"-*.whl
}

mkdir -p "$out"
rm -rf "$out/wheels"
status=0
started=$SECONDS
python311="$(find_python 3.11)" || { echo "run-pip-tests: no Python 3.11 with venv" >&2; exit 1; }
wheel311="$(build_wheel "$python311")"

# ParaView's Python (Debian's pvpython, Python 3.11) loads the package from here.
rm -rf "$out/paraview-site"
"$out/wheel-cp311/bin/python" -m pip install -q --no-deps --target "$out/paraview-site" "$wheel311"
export SURFACEGEODESICS_PARAVIEW_SITE="$out/paraview-site"

run_pytest() {
  local name="$1"
  echo "== pip package tests: $name ($("$out/$name/bin/python" -c 'import sys, vtk, numpy, pyvista
print("Python %d.%d.%d" % sys.version_info[:3], "vtk", vtk.__version__, "numpy", numpy.__version__, "pyvista", pyvista.__version__)'))"
  (cd "$root/Testing/Pip" && "$out/$name/bin/python" -m pytest -q -p no:cacheprovider "$root/Testing/Pip") || status=1
}

# The downloads and the 3.12 build overlap: the oldest environment and the
# 3.12 wheel + environment are made in the background (logs in $out/*.log)
# while the newest 3.11 environment is made and tested in the foreground.
make_venv py311-vtk-oldest "$python311" "$wheel311" "vtk==$vtk_oldest" "numpy==1.26.*" \
  "pyvista==0.44.*" pytest tqdm > "$out/py311-vtk-oldest.log" 2>&1 &
oldest_job=$!
python312="$(find_python 3.12 || true)"
if [ -n "$python312" ]; then
  (wheel312="$(build_wheel "$python312")" &&
    make_venv py312-vtk-newest "$python312" "$wheel312[test]" "vtk==$vtk_newest") > "$out/py312-vtk-newest.log" 2>&1 &
  py312_job=$!
fi

# pygeodesic (exact MMP) is the oracle of test_exact_oracle.py, in this one.
make_venv py311-vtk-newest "$python311" "$wheel311[test]" "vtk==$vtk_newest" "pygeodesic==0.1.11"
run_pytest py311-vtk-newest

# run_after_job JOB NAME: the tests of the environment a background job made.
run_after_job() {
  if wait "$1"; then
    cat "$out/$2.log"
    run_pytest "$2"
  else
    cat "$out/$2.log" >&2
    echo "run-pip-tests: making $2 failed" >&2
    status=1
  fi
}
run_after_job "$oldest_job" py311-vtk-oldest
if [ -n "$python312" ]; then
  run_after_job "$py312_job" py312-vtk-newest
else
  echo "run-pip-tests: no Python 3.12 with venv on this machine: its run is skipped" >&2
fi

echo "run-pip-tests: $((SECONDS - started)) s"
exit "$status"
