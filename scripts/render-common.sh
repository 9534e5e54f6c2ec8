# SPDX-License-Identifier: GPL-3.0-or-later
# Shared by the figure scripts (render-fig13.sh, render-styles.sh); sourced, not run.
# After `render_setup NAME "$@"`: $repo is the repository root, $hairflow the binary (argument 1,
# default build/release/app/hairflow), $out the render folder (argument 2, default out/NAME) and
# $picture the montage (argument 3, default $out/NAME.png). Relative arguments are taken from
# the current directory, the defaults from the repository root.

repo=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
absolute() { case "$1" in /*) printf '%s\n' "$1" ;; *) printf '%s\n' "$PWD/$1" ;; esac; }

render_setup() {
  local name=$1
  hairflow=$(absolute "${2:-$repo/build/release/app/hairflow}")
  out=$(absolute "${3:-$repo/out/$name}")
  picture=$(absolute "${4:-$out/$name.png}")
  [[ -x "$hairflow" ]] || { echo "render-$name: no hairflow binary at $hairflow (build it first)" >&2; exit 1; }
  command -v montage >/dev/null || { echo "render-$name: ImageMagick's montage is needed" >&2; exit 1; }
  mkdir -p "$out" "$(dirname "$picture")"
}
