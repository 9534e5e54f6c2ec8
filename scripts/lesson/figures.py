#!/usr/bin/python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""The pictures of docs/lesson.md, one per step of the method, from the hairflow Python module.

    PYTHONPATH=build/release/python /usr/bin/python3 scripts/lesson/figures.py --out docs/images/lesson

Every picture is drawn from a run of data/styles/fig10_straight.json (Fig. 10 of the paper: nine
straight curves) unless its step says otherwise; `--step N` makes only step N's picture. Head
coordinates are metres, y up, the face towards +z: the side views put the face on the right.
"""
import argparse
import copy
import json
import pathlib
import subprocess
import sys
import tempfile

import matplotlib

matplotlib.use("Agg")
import matplotlib.ticker  # noqa: E402
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import hairflow  # noqa: E402

REPO = pathlib.Path(__file__).resolve().parents[2]
STYLES = REPO / "data" / "styles"
FIG10 = STYLES / "fig10_straight.json"
KIND_COLOUR = {"straight": "tab:blue", "ponytail": "tab:orange", "curl": "tab:purple"}
# Small enough that every picture takes seconds, large enough to read.
LESSON_RUN = {"wisps": 60, "strands": 12}


def head_section(field, axis=0, at=None):
    """A boolean image of the head's cross-section on the slice across `axis` (0: x) through
    the coordinate `at` (the middle slice when None)."""
    nz, ny, nx = field.hops.shape
    if axis == 0:
        i = nx // 2 if at is None else int(np.clip(round((at - field.origin[0]) / field.cell), 0, nx - 1))
        return field.hops[:, :, i] == -2  # (z, y)
    return field.hops[nz // 2, :, :] == -2  # (y, x)


def extent(field, axes):
    """imshow extent of a slice spanning `axes` (two of 0, 1, 2 for x, y, z)."""
    lo = field.origin
    hi = field.origin + field.cell * (np.array(field.dims) - 1)
    a, b = axes
    return [lo[a], hi[a], lo[b], hi[b]]


def draw_head_side(ax, field, at=None):
    """The head's sagittal section (at x = `at`, the middle one when None) in grey, face on the
    right (z across, y up)."""
    section = head_section(field, 0, at)  # indexed (z, y)
    ax.imshow(section.T, origin="lower", extent=extent(field, (2, 1)), cmap="Greys", vmin=0,
              vmax=2.5, interpolation="nearest")
    ax.set_xlabel("z (m), face →")
    ax.set_ylabel("y (m)")
    ax.set_aspect("equal")


def save(fig, out, name):
    path = out / name
    fig.savefig(path, dpi=110, bbox_inches="tight")
    plt.close(fig)
    print(path)


def step1_curves(run, out):
    """Step 1: the hairstyle curves, sketched on the head and lifted into head space (§2.1)."""
    fig, axes = plt.subplots(1, 2, figsize=(10, 4.6))
    f = run.field
    draw_head_side(axes[0], f)
    for c in run.curves:
        p = c["points"]
        colour = KIND_COLOUR[c["type"]]
        axes[0].plot(p[:, 2], p[:, 1], color=colour, lw=2)
        axes[0].plot(p[0, 2], p[0, 1], "o", color=colour, ms=4)
        axes[1].plot(p[:, 0], p[:, 1], color=colour, lw=2)
        axes[1].plot(p[0, 0], p[0, 1], "o", color=colour, ms=4)
    axes[0].set_title("side: curves start on the scalp (dots)")
    axes[1].set_title("from behind (x across, y up)")
    axes[1].set_aspect("equal")
    axes[1].set_xlabel("x (m)")
    fig.suptitle(f"Step 1 · {len(run.curves)} straight curves of Fig. 10 in head space")
    save(fig, out, "step1_curves.png")


def step2_constraints(run, out):
    """Step 2: the constraints, one vector per grid node near a curve, shrinking along it."""
    f, c = run.field, run.constraints
    nx, ny, _ = f.dims
    i = c.nodes % nx
    j = (c.nodes // nx) % ny
    k = c.nodes // (nx * ny)
    pos = f.origin + f.cell * np.stack([i, j, k], axis=1)
    mag = np.linalg.norm(c.vectors, axis=1)
    fig, axes = plt.subplots(1, 2, figsize=(10, 4.6))
    draw_head_side(axes[0], f)
    q = axes[0].quiver(pos[:, 2], pos[:, 1], c.vectors[:, 2], c.vectors[:, 1], mag, cmap="viridis",
                       scale=12, width=0.004)
    fig.colorbar(q, ax=axes[0], label="|V| at the constrained node")
    axes[0].set_title(f"{len(c)} constrained nodes (side)")
    # |V| against the distance along the curve that set it: the length control of §2.1.1.
    for curve in range(len(run.curves)):
        sel = c.curve == curve
        if not np.any(sel):
            continue
        root = run.curves[curve]["points"][0]
        d = np.linalg.norm(pos[sel] - root, axis=1)
        axes[1].plot(d, mag[sel], ".", ms=3, label=f"curve {curve}")
    axes[1].axhline(run.document["growth"]["stop"], color="k", ls="--", lw=1)
    axes[1].text(0.0, run.document["growth"]["stop"], " s (growth.stop)", va="bottom")
    axes[1].set_xlabel("distance from the curve's root (m)")
    axes[1].set_ylabel("|V|")
    axes[1].set_title("the vectors shrink from root to tip")
    fig.suptitle("Step 2 · vector-field constraints: tangent direction, decreasing length")
    save(fig, out, "step2_constraints.png")


def layer_table(field):
    """Per layer k of equation (1): node count, mean and largest |V| (hops is the layer index)."""
    hops, mag = field.hops.ravel(), field.magnitude.ravel()
    reached = hops >= 0
    counts = np.bincount(hops[reached])
    sums = np.bincount(hops[reached], weights=mag[reached])
    largest = np.zeros(len(counts))
    np.maximum.at(largest, hops[reached], mag[reached])
    return counts, sums / np.maximum(counts, 1), largest


def step3_layers(run, out):
    """Step 3: equation (1) fills the grid layer by layer; |V| decays by about σ per layer."""
    f = run.field
    sigma = run.document["field"]["sigma"]
    s = run.document["growth"]["stop"]
    counts, mean, largest = layer_table(f)
    fig, axes = plt.subplots(1, 2, figsize=(11, 4.6))
    nx = f.dims[0]
    layers = f.hops[:, :, nx // 2].astype(float)  # (z, y)
    layers[layers < 0] = np.nan
    im = axes[0].imshow(layers.T, origin="lower", extent=extent(f, (2, 1)), cmap="turbo",
                        interpolation="nearest")
    axes[0].imshow(np.where(head_section(f, 0), 1.0, np.nan).T, origin="lower",
                   extent=extent(f, (2, 1)), cmap="Greys", vmin=0, vmax=2.5)
    fig.colorbar(im, ax=axes[0], label="layer k (hops)")
    axes[0].set_title("the layer that reached each node (x = 0 slice)")
    axes[0].set_xlabel("z (m), face →")
    axes[0].set_ylabel("y (m)")
    k = np.arange(len(mean))
    axes[1].semilogy(k, mean, "o-", ms=3, label="mean |V| of layer k")
    axes[1].semilogy(k, largest, "s-", ms=2, label="largest |V| of layer k")
    # |V_i| = σ |mean of set neighbours| <= σ max |V_j|: layer k can hold no more than σ^k max |V_0|.
    axes[1].semilogy(k, largest[0] * sigma**k, "--", label=f"bound σ^k · largest |V| of layer 0 (σ = {sigma})")
    axes[1].axhline(s, color="k", lw=1)
    axes[1].text(0, s, " s: hair stops below", va="bottom")
    axes2 = axes[1].twinx()
    axes2.bar(k, counts, color="grey", alpha=0.25, label="nodes in layer k")
    axes2.set_ylabel("nodes in layer k")
    axes[1].set_xlabel("layer k")
    axes[1].legend(loc="lower left", fontsize=8)
    axes[1].set_title("|V| per layer: the σ decay of equation (1)")
    fig.suptitle(f"Step 3 · equation (1): {len(mean)} layers, {int(counts.sum())} nodes reached")
    save(fig, out, "step3_layers.png")


def step4_trace(run, out):
    """Step 4: one master traced by equation (2) and the collision rule (§1.2)."""
    # The master whose growth the collision rule shaped most (ties: the longer one).
    best, trace = None, None
    for wisp in range(len(run.masters)):
        t = hairflow.trace(run, wisp)
        score = (int(np.count_nonzero(t["projected"])), len(t["p"]))
        if best is None or score > best:
            best, trace, chosen = score, t, wisp
    p, mag, projected = trace["p"], trace["magnitude"], trace["projected"]
    s = trace["s"]
    fig, axes = plt.subplots(1, 2, figsize=(11, 5.2))
    k = np.arange(len(p))
    axes[0].plot(k, mag, "-", color="tab:blue", label="|v(p)|, equation (2)")
    axes[0].plot(k[projected], mag[projected], "o", color="tab:red", ms=4,
                 label="direction projected on the scalp's tangent plane")
    axes[0].axhline(s, color="k", lw=1)
    axes[0].text(0, s, " s: growth stops below", va="bottom")
    axes[0].set_xlabel("step (strand node)")
    axes[0].set_ylabel("|v(p)|")
    axes[0].set_title(f"wisp {chosen}: {len(p)} nodes, stopped: {trace['stop']}")
    axes[0].legend(fontsize=8, loc="upper right")
    f = run.field
    # The head's coronal section through the path (x across, y up), as seen from the front.
    z = float(np.median(p[:, 2]))
    kz = int(np.clip(round((z - f.origin[2]) / f.cell), 0, f.dims[2] - 1))
    axes[1].imshow((f.hops[kz, :, :] == -2), origin="lower", extent=extent(f, (0, 1)), cmap="Greys",
                   vmin=0, vmax=2.5, interpolation="nearest")
    axes[1].set_aspect("equal")
    axes[1].set_xlabel("x (m)")
    axes[1].set_ylabel("y (m)")
    axes[1].plot(p[:, 0], p[:, 1], "-", color="tab:blue", lw=1.5)
    axes[1].plot(p[projected, 0], p[projected, 1], "o", color="tab:red", ms=3)
    # The grid nodes equation (2) read at one step, sized by their weight.
    step = int(np.flatnonzero(projected)[0]) if np.any(projected) else len(p) // 2
    n = int(trace["node_count"][step])
    nodes, weights = trace["node_positions"][step, :n], trace["weights"][step, :n]
    axes[1].scatter(nodes[:, 0], nodes[:, 1], s=600 * weights, facecolors="none",
                    edgecolors="tab:green", label=f"the {n} nodes of step {step}, sized by weight")
    lo, hi = p.min(axis=0) - 0.03, p.max(axis=0) + 0.03
    half = max(0.5 * (hi[0] - lo[0]), 0.4 * (hi[1] - lo[1]))
    middle = 0.5 * (lo[0] + hi[0])
    axes[1].set_xlim(middle - half, middle + half)
    axes[1].set_ylim(lo[1], hi[1])
    axes[1].legend(fontsize=8, loc="upper center", bbox_to_anchor=(0.5, -0.14))
    axes[1].set_title(f"the path from the front, head cut at z = {z:.3f} m; red: projected")
    fig.suptitle("Step 4 · a master grows by p_next = p + l v(p)/|v(p)| until |v(p)| < s")
    save(fig, out, "step4_trace.png")


def step5_members(run, out):
    """Step 5: one wisp, its master and the members equation (3) builds around it."""
    masters, members = run.masters, run.members
    wisp = int(np.argmax(np.diff(masters.offsets)))  # the longest master
    fig, axes = plt.subplots(1, 2, figsize=(10, 4.6), gridspec_kw={"width_ratios": [2, 1]})
    f = run.field
    draw_head_side(axes[0], f)
    for a in range(len(masters)):
        p = masters.strand(a)
        axes[0].plot(p[:, 2], p[:, 1], color="tab:brown", lw=0.6, alpha=0.5)
    mem = np.flatnonzero(members.wisp == wisp)
    for m in mem:
        p = members.strand(int(m))
        for ax in axes:
            ax.plot(p[:, 2], p[:, 1], color="tab:orange", lw=0.7)
    p = masters.strand(wisp)
    for ax in axes:
        ax.plot(p[:, 2], p[:, 1], color="k", lw=2)
    axes[0].set_title(f"every master (brown); wisp {wisp} (black, members orange)")
    axes[1].set_aspect("equal")
    axes[1].set_xlabel("z (m)")
    axes[1].xaxis.set_major_locator(matplotlib.ticker.MaxNLocator(3))
    axes[1].set_title(f"wisp {wisp}: {len(mem)} members")
    fig.suptitle("Step 5 · members by equation (3): density, length spread, deviation d(s), twist")
    save(fig, out, "step5_members.png")


def step6_edits(hairflow_bin, out):
    """Step 6: edits on wisps (§2.2), before and after, rendered by `hairflow render`."""
    names = [("fig13_cut", "cut"), ("fig13_curl", "curl"), ("fig13_drag", "drag")]
    fig, axes = plt.subplots(2, len(names), figsize=(11, 7.6))
    with tempfile.TemporaryDirectory() as tmp:
        for column, (name, title) in enumerate(names):
            doc = json.loads((STYLES / f"{name}.json").read_text())
            before = copy.deepcopy(doc)
            for edit in before["edits"]:
                edit["enabled"] = False
            for row, (version, label) in enumerate([(before, "before"), (doc, "after")]):
                path = pathlib.Path(tmp) / f"{name}_{label}.json"
                path.write_text(json.dumps(version))
                png = path.with_suffix(".png")
                subprocess.run([hairflow_bin, "render", str(path), "-o", str(png), "--view", "front",
                                "--width", "420", "--height", "420"], check=True,
                               stdout=subprocess.DEVNULL)
                ax = axes[row, column]
                ax.imshow(plt.imread(png))
                ax.set_title(f"{title}: {label}")
                ax.axis("off")
    fig.suptitle("Step 6 · edits replayed on the masters; the members of the touched wisps are rebuilt")
    save(fig, out, "step6_edits.png")


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", type=pathlib.Path, default=REPO / "docs" / "images" / "lesson")
    parser.add_argument("--hairflow", default=str(REPO / "build" / "release" / "app" / "hairflow"),
                        help="the hairflow command line, for the rendered pictures")
    parser.add_argument("--step", type=int, choices=range(1, 7), help="make only this step's picture")
    args = parser.parse_args()
    args.out.mkdir(parents=True, exist_ok=True)
    run = hairflow.generate(FIG10, **LESSON_RUN)
    steps = {1: lambda: step1_curves(run, args.out), 2: lambda: step2_constraints(run, args.out),
             3: lambda: step3_layers(run, args.out), 4: lambda: step4_trace(run, args.out), 5: lambda: step5_members(run, args.out),
             6: lambda: step6_edits(args.hairflow, args.out)}
    for n, make in steps.items():
        if args.step in (None, n):
            make()
    return 0


if __name__ == "__main__":
    sys.exit(main())
