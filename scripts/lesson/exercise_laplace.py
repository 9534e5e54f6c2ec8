#!/usr/bin/python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Exercise 2 of docs/lesson.md: the paper's propagation (equation 1) against a Laplace solve.

    PYTHONPATH=build/release/python /usr/bin/python3 scripts/lesson/exercise_laplace.py [--plot OUT.png]

Grows Fig. 10 twice, with field.method "propagation" and "laplace" (every free node the mean of
its neighbours, Fu et al. 2007), and prints for each: the solver's figures, master lengths and
stop reasons; then the angle between the two fields at the nodes both reached. With --plot it
draws the angle on the x = 0 slice and the master lengths of both.
"""
import argparse
import json
import pathlib
import sys

import numpy as np

import hairflow

REPO = pathlib.Path(__file__).resolve().parents[2]
RUN = {"wisps": 60, "strands": 4}


def angle_degrees(a, b):
    """Angle between the vectors of two (..., 3) arrays, degrees; NaN where either is zero."""
    na, nb = np.linalg.norm(a, axis=-1), np.linalg.norm(b, axis=-1)
    ok = (na > 0) & (nb > 0)
    cos = np.einsum("...i,...i->...", a, b) / np.where(ok, na * nb, 1.0)
    return np.where(ok, np.degrees(np.arccos(np.clip(cos, -1.0, 1.0))), np.nan)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--plot", type=pathlib.Path, help="draw the angle slice and the lengths")
    args = parser.parse_args()
    doc = json.loads((REPO / "data" / "styles" / "fig10_straight.json").read_text())
    runs = {}
    for method in ("propagation", "laplace"):
        doc["field"]["method"] = method
        runs[method] = run = hairflow.generate(doc, **RUN)
        nodes = np.diff(run.masters.offsets)
        stops = {k: v for k, v in run.report["stop"]["masters"].items() if v}
        print(f"{method:12s} masters: mean {nodes.mean():5.1f} nodes (min {nodes.min()}, max "
              f"{nodes.max()}), stops {stops}")
        if "laplace" in run.report:
            lap = run.report["laplace"]
            print(f"{'':12s} solver: {lap['seconds']:.3f} s, {lap['iterations']} iterations, "
                  f"residual {lap['residual']:.1e}, {lap['unknowns']} unknowns")
    a, b = runs["propagation"].field, runs["laplace"].field
    angle = angle_degrees(a.vectors, b.vectors)
    free = (a.hops > 0) & np.isfinite(angle)
    print(f"angle between the fields at {int(free.sum())} free nodes: median "
          f"{np.median(angle[free]):.1f}°, 90th percentile {np.percentile(angle[free], 90):.1f}°, "
          f"max {np.max(angle[free]):.1f}°; at constrained nodes max "
          f"{np.nanmax(np.where(a.constrained, angle, np.nan)):.2g}°")
    if args.plot:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt

        fig, axes = plt.subplots(1, 2, figsize=(11, 4.6))
        nx = a.dims[0]
        lo, cell = a.origin, a.cell
        hi = lo + cell * (np.array(a.dims) - 1)
        im = axes[0].imshow(angle[:, :, nx // 2].T, origin="lower", cmap="magma", vmin=0, vmax=180,
                            extent=[lo[2], hi[2], lo[1], hi[1]], interpolation="nearest")
        fig.colorbar(im, ax=axes[0], label="angle between the fields (degrees)")
        axes[0].set_title("propagation vs Laplace on the x = 0 slice")
        axes[0].set_xlabel("z (m), face →")
        axes[0].set_ylabel("y (m)")
        for method, run in runs.items():
            axes[1].hist(np.diff(run.masters.offsets), bins=30, alpha=0.6, label=method)
        axes[1].set_xlabel("master nodes")
        axes[1].set_ylabel("masters")
        axes[1].legend()
        axes[1].set_title("hair length from each field")
        fig.savefig(args.plot, dpi=110, bbox_inches="tight")
        print(args.plot)
    return 0


if __name__ == "__main__":
    sys.exit(main())
