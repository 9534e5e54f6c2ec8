#!/usr/bin/python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Exercise 1 of docs/lesson.md: change σ and predict where hair still grows.

    PYTHONPATH=build/release/python /usr/bin/python3 scripts/lesson/exercise_sigma.py [--plot OUT.png]

One straight curve of Fig. 10 (the middle one) sets the field. Equation (1) gives a node of layer k
at most σ^k times the largest constraint, and equation (2) interpolates v(root) from the 8 nodes
around the root, so a master whose nearest of those nodes lies k layers from the curve can take even
one step only while σ^k · max|V| >= s, that is while k <= ln(s / max|V|) / ln σ. For each σ
the script prints that predicted last layer, the last root layer whose master did grow (more than its
root), and the mean master length.
"""
import argparse
import json
import math
import pathlib
import sys

import numpy as np

import hairflow

REPO = pathlib.Path(__file__).resolve().parents[2]
SIGMAS = [0.85, 0.9, 0.95, 0.97, 0.99]


def root_layers(run):
    """Per master root: the lowest layer (hops) among the 8 grid nodes around it, the nodes
    equation (2) interpolates v(root) from; -1 when none of them was reached."""
    f, m = run.field, run.masters
    roots = m.points[m.offsets[:-1]]
    base = np.floor((roots - f.origin) / f.cell).astype(int)
    nx, ny, nz = f.dims
    best = np.full(len(roots), np.iinfo(np.int32).max)
    for corner in np.ndindex(2, 2, 2):
        ijk = np.clip(base + corner, 0, [nx - 1, ny - 1, nz - 1])
        h = f.hops[ijk[:, 2], ijk[:, 1], ijk[:, 0]]
        best = np.where(h >= 0, np.minimum(best, h), best)
    return np.where(best == np.iinfo(np.int32).max, -1, best)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--plot", type=pathlib.Path, help="also draw length against root layer")
    args = parser.parse_args()
    doc = json.loads((REPO / "data" / "styles" / "fig10_straight.json").read_text())
    doc["curves"] = doc["curves"][:1]
    s = doc["growth"]["stop"]
    rows = []
    print(f"{'sigma':>6} {'predicted last layer':>21} {'last layer that grew':>21} {'mean nodes':>11}")
    for sigma in SIGMAS:
        doc["field"]["sigma"] = sigma
        run = hairflow.generate(doc, wisps=150, strands=2)
        largest = float(run.field.magnitude[run.field.constrained].max())
        predicted = math.floor(math.log(s / largest) / math.log(sigma))
        layers = root_layers(run)
        nodes = np.diff(run.masters.offsets)
        grew = layers[(nodes > 1) & (layers >= 0)]
        last = int(grew.max()) if len(grew) else -1
        rows.append((sigma, layers, nodes))
        print(f"{sigma:6.3f} {predicted:21d} {last:21d} {nodes.mean():11.1f}")
        assert last <= predicted, "a master grew past the bound of equation (1)"
    if args.plot:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt

        fig, ax = plt.subplots(figsize=(6.5, 4))
        for sigma, layers, nodes in rows:
            ax.plot(layers, nodes, ".", label=f"σ = {sigma}")
        ax.set_xlabel("layer of the root's node (hops from the curve)")
        ax.set_ylabel("master nodes")
        ax.legend()
        ax.set_title("Exercise 1 · hair length against distance from the one curve")
        fig.savefig(args.plot, dpi=110, bbox_inches="tight")
        print(args.plot)
    return 0


if __name__ == "__main__":
    sys.exit(main())
