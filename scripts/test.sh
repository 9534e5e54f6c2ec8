#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# The README's second command (and what CI runs): install what is missing, build every target
# with warnings as errors, check the style of the changed lines, run every test (GUI tests under a private Xvfb when there is no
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

# === Style (STYLE.md §2), on the lines a change touches, so the tree is never reformatted
# wholesale: the commits since the merge-base with origin/main (when there is one) plus what is
# not committed yet; on a fresh clone there is nothing to check. HF_STYLE_BASE=<rev> picks the
# base instead (e.g. HF_STYLE_BASE=main on a branch).
style_base() {
  if [[ -n "${HF_STYLE_BASE:-}" ]]; then
    git merge-base HEAD "$HF_STYLE_BASE"
  elif git rev-parse -q --verify origin/main >/dev/null; then
    git merge-base HEAD origin/main
  else
    git rev-parse HEAD
  fi
}

# clang-format (.clang-format) on the changed lines; prints the diff it wants and how to apply it.
format_check() {
  local base out
  base=$(style_base) || return 1
  out=$(git clang-format-14 --diff --extensions h,cpp "$base" -- core widgets app python tests bench) || return 1
  if [[ -z "$out" || "$out" == "no modified files to format" ||
        "$out" == "clang-format did not modify any files" ]]; then
    return 0
  fi
  printf '%s\n' "$out"
  echo "test.sh: changed lines are not formatted: run  git clang-format-14 $base"
  return 1
}

# clang-tidy (.clang-tidy) on the changed lines of the changed .cpp files that build dir $1
# compiles (its compile_commands.json); headers are checked through the files that include them.
# A file takes clang-tidy about 8 s of CPU (Eigen, TBB, Qt headers), so to stay within a minute
# on two cores it checks at most HF_TIDY_MAX_FILES (6) files, the most recently modified first,
# and names the others.
tidy_check() {
  local base db files out max=${HF_TIDY_MAX_FILES:-6}
  base=$(style_base) || return 1
  db=build/$1/compile_commands.json
  mapfile -t files < <(git diff --name-only --diff-filter=d "$base" -- '*.cpp' |
    while read -r f; do grep -qF "\"$PWD/$f\"" "$db" && echo "$f"; done | xargs -r ls -t)
  [[ ${#files[@]} -eq 0 ]] && return 0
  if [[ ${#files[@]} -gt $max ]]; then
    echo "test.sh: clang-tidy checks $max of ${#files[@]} changed files; not checked: ${files[*]:$max}"
    files=("${files[@]:0:$max}")
  fi
  out=$(git diff -U0 "$base" -- "${files[@]}" |
    clang-tidy-diff-14.py -p1 -path "build/$1" -j "$jobs" -quiet 2>&1)
  if grep -E '^[^ ]+:[0-9]+:[0-9]+: (error|warning): ' <<<"$out"; then
    echo "test.sh: clang-tidy found the problems above on changed lines"
    return 1
  fi
}

step "style: clang-format on changed lines" format_check

# usd-core (PyPI) for the USD read-back test, in a venv that also sees Debian's python3-vtk9; the
# test skips with a reason when it could not be installed.
if [[ ! -x build/venv-usd/bin/python3 ]] || ! build/venv-usd/bin/python3 -c "import pxr" 2>/dev/null; then
  mkdir -p build
  /usr/bin/python3 -m venv --system-site-packages build/venv-usd &&
    build/venv-usd/bin/pip install --quiet --disable-pip-version-check usd-core ||
    echo "test.sh: usd-core could not be installed: the USD read-back test will skip"
fi

if step "build (ci)" cmake --preset ci && step "build (ci)" cmake --build --preset ci -j "$jobs"; then
  step "style: clang-tidy on changed lines" tidy_check ci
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
