#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# The README's second command (and what CI runs): install what is missing, build every target
# with warnings as errors, run every test (GUI tests under a private Xvfb when there is no
# display), then prove the core builds and passes on its own (the core-only preset).
set -euo pipefail
cd "$(dirname "$0")/.."

scripts/install-deps.sh
jobs=$(nproc)

cmake --preset ci
cmake --build --preset ci -j "$jobs"
if [[ -z "${DISPLAY:-}" ]]; then
  xvfb-run -a -s "-screen 0 1920x1080x24 -noreset" ctest --preset ci -j "$jobs"
else
  ctest --preset ci -j "$jobs"
fi

cmake --preset core-only
cmake --build --preset core-only -j "$jobs"
ctest --preset core-only -j "$jobs"
