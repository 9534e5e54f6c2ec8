#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Grows every hairstyle document in a folder on all cores with GNU parallel (Debian `parallel`):
# one `hairflow generate` per document, writing OUT/NAME.EXT for each --ext and OUT/NAME.report.json.
# The processes share the head-samples cache, so documents on the same head and grid build the
# samples once. Exit status 1 when any document failed; their one-line errors are in OUT/failed.log.
#
# Usage: scripts/generate-many.sh DOCS_DIR OUT_DIR [--hairflow PATH] [--jobs N] [--ext obj] ...
set -euo pipefail

if [[ $# -lt 2 ]]; then
  echo "usage: $0 DOCS_DIR OUT_DIR [--hairflow PATH] [--jobs N] [--ext EXT]..." >&2
  exit 2
fi
docs=$1 out=$2
shift 2
hairflow=$(dirname "$0")/../build/release/app/hairflow
jobs=$(nproc)
exts=()
while [[ $# -gt 0 ]]; do
  case $1 in
    --hairflow) hairflow=$2; shift 2 ;;
    --jobs) jobs=$2; shift 2 ;;
    --ext) exts+=("$2"); shift 2 ;;
    *) echo "$0: unknown option $1" >&2; exit 2 ;;
  esac
done
[[ ${#exts[@]} -gt 0 ]] || exts=(obj)
command -v parallel >/dev/null || { echo "$0: GNU parallel is missing (apt-get install parallel)" >&2; exit 1; }
[[ -x $hairflow ]] || { echo "$0: no hairflow at $hairflow (build it, or pass --hairflow)" >&2; exit 1; }
mkdir -p "$out"

outputs=()
for e in "${exts[@]}"; do outputs+=("$out/{/.}.$e"); done
shopt -s nullglob
files=("$docs"/*.json)
[[ ${#files[@]} -gt 0 ]] || { echo "$0: no .json documents in $docs" >&2; exit 1; }
# --halt never: every document runs; --joblog records each one's exit status.
status=0
parallel --will-cite --halt never --jobs "$jobs" --joblog "$out/jobs.log" \
  "$hairflow" generate {} --out "${outputs[@]}" --report "$out/{/.}.report.json" \
  '2>>' "$out/failed.log" ::: "${files[@]}" || status=$?
ok=$(awk 'NR > 1 && $7 == 0' "$out/jobs.log" | wc -l)
echo "generate-many: $ok of ${#files[@]} documents grown into $out"
exit $((status == 0 ? 0 : 1))
