#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Installs the Debian 12 packages HairFlow needs that are not installed yet.
# Usage: scripts/install-deps.sh [--core-only]
set -euo pipefail

packages=(build-essential cmake ninja-build pkg-config libeigen3-dev libcgal-dev nlohmann-json3-dev
          libcli11-dev libtbb-dev libgtest-dev libbenchmark-dev
          pybind11-dev python3-dev python3-numpy python3-pytest python3-matplotlib python3-venv parallel
          clang-format clang-tidy)
if [[ "${1:-}" != "--core-only" ]]; then
  packages+=(libvtk9-qt-dev qtbase5-dev xvfb xauth python3-vtk9)
fi

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [[ ${#missing[@]} -eq 0 ]]; then
  echo "install-deps: all ${#packages[@]} packages present"
  exit 0
fi

sudo=()
if [[ $(id -u) -ne 0 ]]; then sudo=(sudo); fi
echo "install-deps: installing ${missing[*]}"
"${sudo[@]}" apt-get update -qq
DEBIAN_FRONTEND=noninteractive "${sudo[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
