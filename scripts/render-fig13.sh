#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Reproduces the paper's Fig. 13 (wisp edits, §2.2): renders data/styles/fig13_{cut,curl,drag,
# regenerate}.json before (the same document with its edit disabled, i.e. the fig10 style) and
# after the edit, then tiles the pairs into one 4 x 2 montage with ImageMagick.
#
#   scripts/render-fig13.sh [HAIRFLOW] [OUT_DIR] [MONTAGE]
#
# HAIRFLOW defaults to build/release/app/hairflow, OUT_DIR to out/fig13 and MONTAGE to
# OUT_DIR/fig13.png. Relative arguments are taken from the current directory; the defaults from
# the repository root. To refresh the committed figure:
#
#   scripts/render-fig13.sh build/release/app/hairflow out/fig13 docs/images/fig13.png
set -euo pipefail

source "$(dirname "$0")/render-common.sh"
render_setup fig13 "$@"
montage_png=$picture
size=640   # each render is size x size
tile=480   # each montage tile (two tiles and borders make the montage about 1000 px wide)
command -v python3 >/dev/null || { echo "render-fig13: python3 is needed" >&2; exit 1; }

# edit name and the view it reads best from
edits=(cut curl drag regenerate)
declare -A view=([cut]=front [curl]=front [drag]=front [regenerate]=side)

labels=()
for name in "${edits[@]}"; do
  doc="$repo/data/styles/fig13_$name.json"
  before="$out/fig13_${name}_before.json"
  # The "before" document: the same document with every edit disabled. Relative mesh paths
  # resolve against the document's folder, so they are made absolute for the copy in $out.
  python3 - "$doc" "$before" <<'EOF'
import json, os, sys
src, dst = sys.argv[1], sys.argv[2]
with open(src) as f:
    doc = json.load(f)
folder = os.path.dirname(os.path.abspath(src))
head = doc.get("head", {})
for holder in (head, head.get("scalp", {})):
    mesh = holder.get("mesh", "")
    if mesh and not os.path.isabs(mesh):
        holder["mesh"] = os.path.join(folder, mesh)
for edit in doc.get("edits", []):
    edit["enabled"] = False
with open(dst, "w") as f:
    json.dump(doc, f, indent=2)
    f.write("\n")
EOF

  # The edit must apply: hairflow generate warns "... (edit skipped)" when it does not.
  if ! warnings=$("$hairflow" generate "$doc" 2>&1 >/dev/null); then
    echo "render-fig13: $warnings" >&2
    exit 1
  fi
  if grep -q "edit skipped" <<<"$warnings"; then
    echo "render-fig13: $doc: $warnings" >&2
    exit 1
  fi

  "$hairflow" render "$before" --out "$out/fig13_${name}_before.png" --view "${view[$name]}" \
    --width "$size" --height "$size"
  "$hairflow" render "$doc" --out "$out/fig13_${name}_after.png" --view "${view[$name]}" \
    --width "$size" --height "$size"
  labels+=(-label "$name: before" "$out/fig13_${name}_before.png"
           -label "$name: after" "$out/fig13_${name}_after.png")
done

# 4 rows (cut, curl, drag, regenerate) x 2 columns (before | after), then 8 bits and 256 colours
# to keep the PNG under a megabyte.
montage -font DejaVu-Sans -pointsize 20 -background white "${labels[@]}" \
  -tile 2x4 -geometry "${tile}x${tile}+8+6" "$out/fig13_montage_full.png"
convert "$out/fig13_montage_full.png" -depth 8 -colors 256 -define png:compression-level=9 -strip \
  "PNG8:$montage_png"
echo "render-fig13: renders in $out, montage $montage_png"
