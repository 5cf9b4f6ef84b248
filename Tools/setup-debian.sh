#!/usr/bin/env bash
# Installs the Debian 12 packages SurfaceGeodesics needs to build and test,
# only those that are missing (a fast no-op when everything is there), with
# --no-install-recommends. Runs apt-get through sudo when not root.
set -euo pipefail

packages=(
  cmake g++ make libgtest-dev
  paraview paraview-dev python3-paraview
  mpi-default-dev mpi-default-bin
  # Libraries paraview-dev's CMake config looks for.
  libutfcpp-dev libavcodec-dev libavformat-dev libavutil-dev libswscale-dev liblz4-dev
  libdouble-conversion-dev libexpat1-dev libfreetype-dev libgdal-dev libgl2ps-dev libglew-dev
  libhdf5-mpi-dev libjpeg-dev liblzma-dev libxml2-dev libnetcdf-dev libpng-dev libtheora-dev
  libtiff-dev libx11-dev zlib1g-dev python3-dev
  qtbase5-dev libqt5svg5-dev qttools5-dev libqt5opengl5-dev
  # Headless rendering, and the plugin's generated help pages.
  xvfb xauth qtxmlpatterns5-dev-tools
  # The GUI test drives the paraview window like a user (mouse, keys) and
  # takes screenshots of it (ImageMagick's import).
  xdotool imagemagick
)

# One dpkg query for all packages (unknown packages print nothing).
installed=" $(dpkg-query -W -f='${db:Status-Status} ${Package}\n' "${packages[@]}" 2>/dev/null |
  awk '$1 == "installed" { sub(/:.*/, "", $2); printf "%s ", $2 }' || true) "
missing=()
for package in "${packages[@]}"; do
  if [[ "$installed" != *" $package "* ]]; then
    missing+=("$package")
  fi
done
if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi

echo "setup-debian: installing ${missing[*]}"
sudo=()
if [ "$(id -u)" -ne 0 ]; then
  sudo=(sudo)
fi
export DEBIAN_FRONTEND=noninteractive
"${sudo[@]}" apt-get update
"${sudo[@]}" apt-get install -y --no-install-recommends "${missing[@]}"
