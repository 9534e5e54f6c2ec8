#!/bin/bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Digest of everything `hairflow generate` writes for the example styles, to check that a
# restructuring leaves the outputs byte-identical (issue 10).
#
# Usage: scripts/outputs-digest.sh HAIRFLOW_BINARY OUT_DIR
# Generates every data/styles/*.json with every export format (.vtp .obj .hair .usda .vti) and
# the report, then writes OUT_DIR/SHA256SUMS (reports without their "seconds" and
# "samples_cache" keys, which vary by run). Compare two builds:
#   scripts/outputs-digest.sh old/app/hairflow /tmp/a; scripts/outputs-digest.sh new/app/hairflow /tmp/b
#   diff /tmp/a/SHA256SUMS /tmp/b/SHA256SUMS      # prints nothing when the outputs are the same
# KEEP=1 keeps the generated files (about 650 MB); otherwise only the digests and reports stay.
set -euo pipefail
if [ $# -ne 2 ]; then
  echo "usage: $0 HAIRFLOW_BINARY OUT_DIR" >&2
  exit 2
fi
bin=$(realpath "$1")
out=$(realpath -m "$2")
mkdir -p "$out"
cd "$(dirname "$0")/.."
for doc in data/styles/*.json; do
  n=$(basename "$doc" .json)
  "$bin" generate "$doc" --no-cache -o "$out/$n.vtp" "$out/$n.obj" "$out/$n.hair" "$out/$n.usda" \
    "$out/$n.vti" --report "$out/$n.report.json" >/dev/null 2>&1
  python3 - "$out/$n.report.json" <<'PY'
import json, sys
p = sys.argv[1]
d = json.load(open(p))
d.pop("seconds", None)
d.pop("samples_cache", None)
json.dump(d, open(p, "w"), indent=1, sort_keys=True)
PY
done
(cd "$out" && sha256sum *.vtp *.obj *.hair *.usda *.vti *.report.json > SHA256SUMS)
[ "${KEEP:-0}" = 1 ] || (cd "$out" && rm -f *.vtp *.obj *.hair *.usda *.vti)
echo "wrote $out/SHA256SUMS"
