#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Whole-process time of `hairflow generate` with the head-samples cache cold, warm and off,
beside Blender 3.4's interpolation of 10,000 hair children on the same head, in the same run.

The document is data/styles/fig11_ponytail.json on the shared scanned head (lps_head.obj) at
5 mm cells, 100 wisps x 100 strands, writing .obj. Blender's figure comes from
bench/blender_children.py (skipped, with a note, when `blender` is not installed).

Run: python3 bench/warm_run.py --hairflow build/release/app/hairflow [--runs 7]
"""
import argparse
import json
import os
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent


def timed(cmd, env=None):
    start = time.perf_counter()
    done = subprocess.run(cmd, env=env, capture_output=True, text=True)
    seconds = time.perf_counter() - start
    if done.returncode != 0:
        sys.exit(f"warm_run: {' '.join(map(str, cmd))} failed: {done.stderr.strip()}")
    return seconds


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--hairflow", default=str(ROOT / "build/release/app/hairflow"))
    parser.add_argument("--heads", default=str(ROOT.parent / "shared/data/heads"))
    parser.add_argument("--runs", type=int, default=7)
    parser.add_argument("--blender", default=shutil.which("blender"))
    args = parser.parse_args()
    head = Path(args.heads) / "lps_head.obj"
    if not head.is_file():
        sys.exit(f"warm_run: {head} not found (the shared heads live beside the repository)")

    work = Path(tempfile.mkdtemp(prefix="hf_warm_run_"))
    try:
        doc = json.loads((ROOT / "data/styles/fig11_ponytail.json").read_text())
        doc["head"]["mesh"] = str(head.resolve())
        doc["grid"]["cell"] = 0.005
        doc["wisps"]["count"], doc["wisps"]["strands"] = 100, 100
        doc_path = work / "lps_ponytail_5mm.json"
        doc_path.write_text(json.dumps(doc))
        cmd = [args.hairflow, "generate", str(doc_path), "--out", str(work / "hair.obj"),
               "--report", str(work / "report.json"), "--cache-dir", str(work / "cache")]

        cold = timed(cmd)
        report = json.loads((work / "report.json").read_text())
        warm = [timed(cmd) for _ in range(args.runs)]
        off = [timed(cmd + ["--no-cache"]) for _ in range(max(3, args.runs // 2))]
        timed(cmd)
        report_warm = json.loads((work / "report.json").read_text())
        grid = report["grid"]["dims"]
        print(f"document: fig11_ponytail on lps_head.obj, 5 mm cells ({grid[0]}x{grid[1]}x{grid[2]} nodes), "
              f"{report['wisps']} wisps, {report['strands']} strands, {report['nodes']} nodes, writing .obj")
        print(f"hairflow generate, cache off:  median {statistics.median(off):.3f} s over {len(off)} runs")
        print(f"hairflow generate, cache cold: {cold:.3f} s (samples stage {report['seconds']['samples']:.3f} s)")
        print(f"hairflow generate, cache warm: median {statistics.median(warm):.3f} s over {len(warm)} runs "
              f"(min {min(warm):.3f}, max {max(warm):.3f}; samples stage {report_warm['seconds']['samples']:.3f} s)")
        if not args.blender:
            print("blender: not installed (apt-get install blender): no comparison")
            return
        out = subprocess.run([args.blender, "-b", "--factory-startup", "--python",
                              str(ROOT / "bench/blender_children.py"), "--", str(head), str(args.runs)],
                             capture_output=True, text=True, check=True).stdout
        version = next((line for line in out.splitlines() if line.startswith("Blender ")), "Blender")
        trials = [float(line.split()[3]) for line in out.splitlines() if line.startswith("children ")]
        children = [int(line.split()[1]) for line in out.splitlines() if line.startswith("children ")]
        blender = statistics.median(trials)
        print(f"{version.strip()}: {children[0]} interpolated children, median {blender:.3f} s over "
              f"{len(trials)} trials (child interpolation alone)")
        print(f"warm hairflow generate is {blender / statistics.median(warm):.2f}x faster than Blender's "
              f"children (target >= 2.5x)")
    finally:
        shutil.rmtree(work, ignore_errors=True)


if __name__ == "__main__":
    main()
