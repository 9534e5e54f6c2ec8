#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""How well every example style (but the fig13 edit examples) reproduces its curves: the report's `curve_fidelity` and the
masters stopping at the grid's edge, one table row per curve (a markdown table).

Run: python3 bench/curve_fidelity.py [--hairflow build/release/app/hairflow]
"""
import argparse
import json
import subprocess
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--hairflow", default=str(ROOT / "build/release/app/hairflow"))
    args = parser.parse_args()
    print("| style | curve | type | wisp | mean distance | followed | curl A fitted → realised | "
          "curl P fitted → realised | through tie |")
    print("| --- | --- | --- | --- | --- | --- | --- | --- | --- |")
    with tempfile.TemporaryDirectory(prefix="hf_fidelity_") as work:
        # The fig13_* documents are Fig. 10's curves plus one edit each: measured once, as fig10.
        for doc in sorted(d for d in (ROOT / "data/styles").glob("*.json") if not d.stem.startswith("fig13")):
            report = Path(work) / f"{doc.stem}.json"
            done = subprocess.run([args.hairflow, "generate", str(doc), "--report", str(report), "--no-cache"],
                                  capture_output=True, text=True)
            if done.returncode != 0:
                sys.exit(f"curve_fidelity: {doc.name}: {done.stderr.strip()}")
            r = json.loads(report.read_text())
            left = r["stop"]["masters"]["left_grid"]
            for f in r["curve_fidelity"]:
                row = [f"{doc.stem} ({left} left the grid)", str(f["curve"]), f["type"]]
                if f["type"] == "ponytail":
                    row += ["", "", "", "", "", f"{100 * f['through_tie']:.0f} % of {f['tie_masters']}"]
                else:
                    row += [str(f["wisp"]), f"{f['mean_distance_mm']:.1f} mm", f"{100 * f['followed_share']:.0f} %"]
                    curl = f.get("curl")
                    if curl and curl["realised"]:
                        fa, fp = curl["fitted"]["amplitude"], curl["fitted"]["frequency"]
                        ra, rp = curl["realised"]["amplitude"], curl["realised"]["frequency"]
                        row += [f"{1000 * fa:.2f} → {1000 * ra:.2f} mm", f"{fp:.1f} → {rp:.1f} /m"]
                    else:
                        row += ["", ""]
                    row.append("")
                print("| " + " | ".join(row) + " |")


if __name__ == "__main__":
    main()
