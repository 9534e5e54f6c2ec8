#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# The README's "Many hairstyles" recipe: scripts/generate-many.sh grows three documents with GNU
# parallel; every one gets its strands and report, and a broken fourth fails alone, in one line.
# Usage: generate_many_test.sh HAIRFLOW SOURCE_DIR
set -euo pipefail
hairflow=$1 src=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
mkdir "$work/docs"
for style in fig10_straight fig11_ponytail fig14_five_straight; do
  cp "$src/data/styles/$style.json" "$work/docs/"
done
export XDG_CACHE_HOME=$work/cache

"$src/scripts/generate-many.sh" "$work/docs" "$work/out" --hairflow "$hairflow" --jobs 2 --ext obj --ext vtp
for style in fig10_straight fig11_ponytail fig14_five_straight; do
  for f in "$style.obj" "$style.vtp" "$style.report.json"; do
    [[ -s "$work/out/$f" ]] || { echo "missing $f"; exit 1; }
  done
  grep -q '"strands": 10000' "$work/out/$style.report.json" || { echo "$style: not 10000 strands"; exit 1; }
done
[[ $(grep -c '^l ' "$work/out/fig10_straight.obj") -eq 10000 ]] || { echo "fig10 obj: not 10000 lines"; exit 1; }

echo '{"hairflow": 1, "grid": {"cell": -1}}' > "$work/docs/broken.json"
if "$src/scripts/generate-many.sh" "$work/docs" "$work/out2" --hairflow "$hairflow" --jobs 2; then
  echo "a broken document did not fail the batch"
  exit 1
fi
# One error line; a good document may add notes ("hairflow: note: ...") to the shared stderr.
[[ $(grep -vc '^hairflow: note: ' "$work/out2/failed.log") -eq 1 ]] || { echo "failed.log is not one error line"; exit 1; }
grep -q 'broken.json: grid.cell' "$work/out2/failed.log" || { cat "$work/out2/failed.log"; exit 1; }
[[ -s "$work/out2/fig10_straight.obj" ]] || { echo "the good documents stopped with the broken one"; exit 1; }
echo "generate_many_test: 3 documents grown, the broken one failed alone"
