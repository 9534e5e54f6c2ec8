#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# The README's first command: install what is missing, build, and run the main job on the
# built-in head with an example hairstyle (strands + a rendered PNG in out/), then open the GUI
# when there is a display and the GUI was built.
set -euo pipefail
cd "$(dirname "$0")/.."

scripts/install-deps.sh
cmake --preset release
cmake --build --preset release -j "$(nproc)"

mkdir -p out
style=data/styles/fig10_straight.json
build/release/app/hairflow generate "$style" --out out/fig10_straight.vtp out/fig10_straight.obj \
  out/fig10_straight.hair out/fig10_straight.usda out/fig10_field.vti --report out/fig10_report.json
build/release/app/hairflow render "$style" --out out/fig10_straight.png --view side
echo "setup: strands, field, report and render are in out/"

if [[ -n "${DISPLAY:-}" && -x build/release/app/hairflow-gui ]]; then
  exec build/release/app/hairflow-gui "$style"
fi
