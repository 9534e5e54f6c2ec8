#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# The README's second command (and what CI runs): install what is missing, build every target
# with warnings as errors, run every test (GUI tests under a private Xvfb when there is no
# display), then prove the core builds and passes on its own (the core-only preset: no Qt, VTK
# or CLI11), installs as a CMake package and builds a project outside this one.
#
# Every step runs even when an earlier one failed; the script fails at the end if any did.
set -uo pipefail
cd "$(dirname "$0")/.."

scripts/install-deps.sh || exit 1
jobs=$(nproc)
failed=()

# Runs "$@" as the step named $1 (the rest is the command), recording a failure.
step() {
  local name=$1
  shift
  echo "== test.sh: $name"
  if ! "$@"; then
    echo "== test.sh: FAILED: $name"
    failed+=("$name")
    return 1
  fi
}

# ctest for preset $1 with the extra arguments, under a private Xvfb when there is no display.
run_ctest() {
  if [[ -z "${DISPLAY:-}" ]]; then
    xvfb-run -a -s "-screen 0 1920x1080x24 -noreset" ctest --preset "$@"
  else
    ctest --preset "$@"
  fi
}

# The real-head tests of preset $1: they skip (with a reason) without the shared heads, and must
# run, not skip, when the folder the build was configured with holds them, as in CI.
real_head_tests() {
  local preset=$1 dir heads junit skipped
  dir=build/$preset
  heads=$(sed -n 's/^HF_SHARED_HEADS_DIR:PATH=//p' "$dir/CMakeCache.txt")
  junit=$dir/real-heads.xml
  run_ctest "$preset" -j "$jobs" -L real-heads --output-junit "$PWD/$junit" || return 1
  skipped=$(grep -c '<skipped' "$junit" || true)
  if [[ -f "$heads/lps_head.obj" && -f "$heads/ponytail_head.obj" ]]; then
    if [[ "$skipped" -ne 0 ]]; then
      echo "test.sh: $skipped real-head tests skipped although $heads holds the heads"
      return 1
    fi
  else
    echo "test.sh: the real-head tests skipped ($skipped): no shared heads in $heads (see README)"
  fi
}

# Installs the core-only build into a temporary prefix, builds tests/consumer against it with
# find_package(HairFlow CONFIG) and checks it grows Fig. 10's 10,000 strands.
consumer() (
  prefix=$(mktemp -d)
  trap 'rm -rf "$prefix"' EXIT
  cmake --install build/core-only --prefix "$prefix/usr" >/dev/null &&
    cmake -S tests/consumer -B "$prefix/build" -G Ninja -DCMAKE_BUILD_TYPE=Release \
      -DCMAKE_PREFIX_PATH="$prefix/usr" >/dev/null &&
    cmake --build "$prefix/build" -j "$jobs" >/dev/null || return 1
  out=$("$prefix/build/hf_consumer" data/styles/fig10_straight.json) || return 1
  echo "test.sh: the consumer project printed $out"
  [[ "$out" == "10000" ]]
)

# usd-core (PyPI) for the USD read-back test, in a venv that also sees Debian's python3-vtk9; the
# test skips with a reason when it could not be installed.
if [[ ! -x build/venv-usd/bin/python3 ]] || ! build/venv-usd/bin/python3 -c "import pxr" 2>/dev/null; then
  mkdir -p build
  /usr/bin/python3 -m venv --system-site-packages build/venv-usd &&
    build/venv-usd/bin/pip install --quiet --disable-pip-version-check usd-core ||
    echo "test.sh: usd-core could not be installed: the USD read-back test will skip"
fi

if step "build (ci)" cmake --preset ci && step "build (ci)" cmake --build --preset ci -j "$jobs"; then
  step "tests (ci)" run_ctest ci -j "$jobs" -LE real-heads
  step "real-head tests (ci)" real_head_tests ci
fi

if step "build (core-only)" cmake --preset core-only &&
   step "build (core-only)" cmake --build --preset core-only -j "$jobs"; then
  step "tests (core-only)" ctest --preset core-only -j "$jobs" -LE real-heads
  step "real-head tests (core-only)" real_head_tests core-only
  step "installed package and consumer project" consumer
fi

if [[ ${#failed[@]} -ne 0 ]]; then
  printf 'test.sh: failed steps:'
  printf ' [%s]' "${failed[@]}"
  printf '\n'
  exit 1
fi
echo "test.sh: every step passed"
