#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Renders the five example styles of the paper's experiments (Figs. 10, 11, 12, 14, 15) on the
# built-in head and tiles them into the README's picture, one row, with ImageMagick.
#
#   scripts/render-styles.sh [HAIRFLOW] [OUT_DIR] [PICTURE]
#
# HAIRFLOW defaults to build/release/app/hairflow, OUT_DIR to out/styles and PICTURE to
# OUT_DIR/styles.png. To refresh the committed picture:
#
#   scripts/render-styles.sh build/release/app/hairflow out/styles docs/images/styles.png
set -euo pipefail

source "$(dirname "$0")/render-common.sh"
render_setup styles "$@"

# style and the view it reads best from (the ponytail from the side, the rest from the front)
styles=(fig10_straight fig11_ponytail fig12_curly fig14_five_straight fig15_two_ponytails)
declare -A view=([fig11_ponytail]=side)

renders=()
for name in "${styles[@]}"; do
  "$hairflow" render "$repo/data/styles/$name.json" --out "$out/$name.png" --view "${view[$name]:-front}" \
    --width 600 --height 600
  renders+=("$out/$name.png")
done
montage -background white "${renders[@]}" -tile 5x1 -geometry 300x300+0+0 "$out/styles_full.png"
convert "$out/styles_full.png" -depth 8 -colors 256 -define png:compression-level=9 -strip "PNG8:$picture"
echo "render-styles: renders in $out, picture $picture"
