#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# A Slurm job array that grows one hairstyle document per task (no scheduler of our own):
#   ls /data/styles/*.json > docs.txt
#   sbatch --array=1-$(wc -l < docs.txt)%64 scripts/slurm/generate-array.sbatch docs.txt /data/out
# Task N takes line N of the list and writes OUT/NAME.obj, OUT/NAME.vtp and OUT/NAME.report.json.
# Point HAIRFLOW at the binary (default: hairflow on PATH) and, on a shared file system, give the
# tasks one cache folder (XDG_CACHE_HOME) so a head's samples are built once for all of them.
#SBATCH --job-name=hairflow
#SBATCH --cpus-per-task=2
#SBATCH --mem=4G
#SBATCH --time=00:10:00
#SBATCH --output=hairflow-%A_%a.log
set -euo pipefail

list=$1 out=$2
doc=$(sed -n "${SLURM_ARRAY_TASK_ID}p" "$list")
[[ -n $doc ]] || { echo "no line ${SLURM_ARRAY_TASK_ID} in $list" >&2; exit 1; }
name=$(basename "$doc" .json)
mkdir -p "$out"
exec "${HAIRFLOW:-hairflow}" generate "$doc" --out "$out/$name.obj" "$out/$name.vtp" \
  --report "$out/$name.report.json"
