#!/usr/bin/env bash
# Install the Debian packages the standalone Cycles build, the bundle and the Python side need.
# The same names serve bookworm (12) and trixie (13); on trixie, Blender's CMake also needs
# CMAKE_ARGS=-DPYTHON_VERSION=3.13 (docs/build.md). Idempotent: dpkg-query first, apt-get
# only for what is missing. Needs root (as CI is).
set -euo pipefail
pkgs=(make cmake ninja-build ccache g++ pkg-config xz-utils patch patchelf libfreetype-dev
      libopenimageio-dev openimageio-tools libopenexr-dev libimath-dev libtbb-dev libpugixml-dev
      libjpeg-dev libpng-dev libtiff-dev zlib1g-dev libzstd-dev libepoxy-dev python3-dev
      libboost-dev libboost-filesystem-dev libboost-regex-dev libboost-thread-dev
      libboost-date-time-dev libboost-locale-dev libboost-system-dev
      # Python side: venv, and the X11/GL runtime libraries the bpy 4.3.0 wheel links to.
      python3-venv libx11-6 libxrender1 libxxf86vm1 libxfixes3 libxi6 libxkbcommon0 libxext6
      libgl1 libsm6 libice6 libgomp1
      # The upstream series' style check (tests/test_patch_style.py, .clang-format).
      clang-format)
missing=()
for p in "${pkgs[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed' || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "install_deps: installing ${missing[*]}"
  if [ "$(id -u)" -ne 0 ]; then
    echo "install_deps: missing Debian packages (${missing[*]}); run as root or install them" >&2
    exit 1
  fi
  apt-get update -q
  DEBIAN_FRONTEND=noninteractive apt-get install -y -q --no-install-recommends "${missing[@]}"
fi
