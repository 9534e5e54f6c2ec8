#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Plots |v| on a slice of the Fig. 10 field with the hair near it, and saves a PNG.

Grows data/styles/fig10_straight.json with the hairflow module, takes the grid plane nearest
``--at`` along ``--normal`` (default: the coronal plane z = 0, through the ears), and draws |v| on
it, the head (grey, the nodes inside it), the roots within two cells of the plane and the master
strands where they cross that slab.

Usage: PYTHONPATH=build/<preset>/python python3 examples/field_slice.py [OUT.png] [--normal x|z] [--at METRES]
"""
import argparse
import pathlib
import sys

import matplotlib

matplotlib.use("Agg")  # files only, no display needed
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import hairflow  # noqa: E402

REPO = pathlib.Path(__file__).resolve().parents[1]
DOCUMENT = REPO / "data" / "styles" / "fig10_straight.json"
AXES = "xyz"


def main(argv):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("out", nargs="?", default="field_slice.png", help="PNG file to write")
    parser.add_argument("--normal", choices=["x", "z"], default="z",
                        help="axis normal to the slice: z (coronal, seen from the front) or x (sagittal)")
    parser.add_argument("--at", type=float, default=0.0, help="position of the slice along its normal, metres")
    args = parser.parse_args(argv)

    result = hairflow.generate(DOCUMENT)
    field = result.field
    normal = AXES.index(args.normal)
    across = 0 if normal == 2 else 2  # the horizontal axis of the plot: x for a coronal slice, z for a sagittal one
    index = int(np.clip(np.rint((args.at - field.origin[normal]) / field.cell), 0, field.dims[normal] - 1))
    at = field.origin[normal] + field.cell * index

    # vectors[k, j, i] is node (i, j, k): a slice at i = index is [:, :, index] (indexed [k, j]),
    # one at k = index is [index] (indexed [j, i]). Transpose to [j, across] so y goes up.
    if normal == 2:
        magnitude, hops = field.magnitude[index], field.hops[index]
    else:
        magnitude, hops = field.magnitude[:, :, index].T, field.hops[:, :, index].T
    inside = hops == -2
    h0, y0, c = field.origin[across], field.origin[1], field.cell
    extent = (h0 - c / 2, h0 + c * (field.dims[across] - 0.5), y0 - c / 2, y0 + c * (field.dims[1] - 0.5))

    fig, ax = plt.subplots(figsize=(7.6, 5.8), dpi=100)
    image = ax.imshow(np.ma.masked_where(inside, magnitude), origin="lower", extent=extent, cmap="viridis",
                      vmin=0.0, vmax=max(1e-9, float(magnitude.max())), interpolation="nearest")
    ax.imshow(np.ma.masked_where(~inside, np.ones_like(magnitude)), origin="lower", extent=extent,
              cmap="Greys", vmin=0.0, vmax=2.5, interpolation="nearest")
    fig.colorbar(image, ax=ax, shrink=0.85, label="|v| (field magnitude)")

    # The hair in a slab of +-2 cells around the slice: the roots in it, and the masters' nodes in
    # it (a master that leaves the slab is cut where it leaves).
    slab = 2 * c
    strands = result.strands
    roots = strands.points[strands.offsets[:-1]]
    in_slab = np.abs(roots[:, normal] - at) < slab
    masters = result.masters
    for w in range(len(masters)):
        strand = masters.strand(w).copy()
        strand[np.abs(strand[:, normal] - at) >= slab] = np.nan
        ax.plot(strand[:, across], strand[:, 1], color="orange", linewidth=1.0, alpha=0.9)
    ax.plot([], [], color="orange", linewidth=1.0, label="masters, where they cross the slab")
    members = in_slab & ~strands.master
    ax.scatter(roots[members, across], roots[members, 1], s=3, c="white", linewidths=0,
               label=f"member roots in the slab ({int(members.sum())})")
    master_roots = roots[in_slab & strands.master]
    ax.scatter(master_roots[:, across], master_roots[:, 1], s=24, c="orangered", edgecolors="black",
               linewidths=0.5, zorder=3, label=f"master roots in the slab ({len(master_roots)})")

    view = "coronal" if normal == 2 else "sagittal"
    seen = " (seen from the front)" if normal == 2 else " (seen from the head's right)"
    ax.set_title(f"Fig. 10: |v| on the {view} slice {args.normal} = {at:+.3f} m{seen}\n"
                 f"hair within ±{slab * 100:.1f} cm of it; {result.report['strands']} strands in all",
                 fontsize=11)
    # Seen from the front (from +z), +x is on the right: the head's left.
    ax.set_xlabel("x (m), the head's left towards +x" if normal == 2 else "z (m), the face towards +z")
    ax.set_ylabel("y (m), up")
    ax.set_aspect("equal")
    ax.legend(loc="upper left", fontsize=8, framealpha=0.85)
    ax.text(0.99, 0.01, "grey: inside the head", transform=ax.transAxes, ha="right", va="bottom", fontsize=8,
            color="white")
    fig.tight_layout()
    out = pathlib.Path(args.out)
    fig.savefig(out)
    print(f"field_slice: wrote {out} ({view} slice {index} of {field.dims[normal]}, {args.normal} = {at:+.4f} m)")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
