# SPDX-License-Identifier: GPL-3.0-or-later
"""The field and constraint arrays: shapes, [k, j, i] indexing, and views without copies."""
import gc

import numpy as np

import hairflow
from conftest import FIG10, SMALL


def distance_to_polyline(p, points):
    """Distance from p to the polyline through `points` (rows)."""
    a, b = points[:-1], points[1:]
    ab = b - a
    t = np.clip(np.einsum("ij,ij->i", p - a, ab) / np.einsum("ij,ij->i", ab, ab), 0.0, 1.0)
    return float(np.min(np.linalg.norm(a + t[:, None] * ab - p, axis=1)))


def test_field_shapes_and_types(small_run):
    f = small_run.field
    nx, ny, nz = f.dims
    assert f.vectors.shape == (nz, ny, nx, 3) and f.vectors.dtype == np.float32
    for name, dtype in [("magnitude", np.float32), ("constrained", np.bool_), ("hops", np.int32),
                        ("curve", np.int32)]:
        a = getattr(f, name)
        assert a.shape == (nz, ny, nx) and a.dtype == dtype, name
    assert f.origin.shape == (3,) and f.origin.dtype == np.float64
    assert f.cell == small_run.document["grid"]["cell"]
    assert np.allclose(f.magnitude, np.linalg.norm(f.vectors, axis=-1), atol=1e-6)
    # Sentinels: zero vectors where blocked (-2) or unreached (-1); curve -1 except where constrained.
    assert np.all(f.magnitude[f.hops < 0] == 0)
    assert np.all((f.curve >= 0) == f.constrained)
    assert np.all((f.hops == 0) == f.constrained)


def test_vectors_k_j_i_is_node_i_j_k(small_run):
    f, c = small_run.field, small_run.constraints
    nx, ny, nz = f.dims
    assert len(c) > 0 and c.nodes.dtype == np.int64
    assert c.vectors.shape == (len(c), 3) and c.curve.shape == (len(c),)
    assert np.all(np.diff(c.nodes) > 0), "unique, ascending"
    # A known constrained node: the core's flat index i + nx * (j + ny * k).
    for m in (0, len(c) // 2, len(c) - 1):
        n = int(c.nodes[m])
        i, j, k = n % nx, (n // nx) % ny, n // (nx * ny)
        assert f.constrained[k, j, i] and f.hops[k, j, i] == 0
        assert f.curve[k, j, i] == c.curve[m]
        assert np.array_equal(f.vectors[k, j, i], c.vectors[m])
        assert np.array_equal(f.vectors.reshape(-1, 3)[n], c.vectors[m])
    # Every constraint, through numpy's own unravelling.
    kk, jj, ii = np.unravel_index(c.nodes, f.magnitude.shape)
    assert np.array_equal(f.vectors[kk, jj, ii], c.vectors)
    assert np.array_equal(f.curve[kk, jj, ii], c.curve)
    assert int(f.constrained.sum()) == len(c)
    # Constrained nodes lie near the curves that set them: node (i, j, k) is at origin + cell * (i, j, k).
    curves = small_run.document["curves"]
    by_points = [m for m in range(len(c)) if "points" in curves[int(c.curve[m])]]
    assert by_points, "Fig. 10 has curves given by points"
    for m in (by_points[0], by_points[-1]):
        n = int(c.nodes[m])
        pos = f.origin + f.cell * np.array([n % nx, (n // nx) % ny, n // (nx * ny)])
        curve = np.array(curves[int(c.curve[m])]["points"], dtype=float)
        assert distance_to_polyline(pos, curve) < 3 * f.cell


def test_views_share_memory_and_keep_the_result_alive():
    r = hairflow.generate(FIG10, **SMALL)
    m = r.masters
    views = [m.points, m.offsets, m.wisp, m.master, m.stop,
             r.field.vectors, r.field.constrained, r.field.hops, r.field.curve,
             r.constraints.nodes, r.constraints.vectors, r.constraints.curve,
             r.strands.points, r.members.points]
    for a in views:
        assert not a.flags.owndata, "a view of the C++ array, not a copy"
        assert a.base is not None
        assert not a.flags.writeable, "the results are immutable"
    # The same array object on every access, and strand(i) is a view of points.
    assert r.masters.points is m.points
    assert np.shares_memory(m.strand(1), m.points)
    assert np.shares_memory(r.strands.strand(0), r.strands.points)
    points = m.points.copy()
    vectors = r.field.vectors.copy()
    kept_points, kept_vectors = m.points, r.field.vectors
    del r, m, views
    gc.collect()
    # Churn the allocator so freed memory would show.
    for _ in range(3):
        hairflow.generate(FIG10, wisps=5, strands=2)
    assert np.array_equal(kept_points, points)
    assert np.array_equal(kept_vectors, vectors)


def test_computed_arrays_are_read_only_copies(small_run):
    for a in (small_run.strands.s, small_run.field.magnitude, small_run.field.origin):
        assert a.flags.owndata and not a.flags.writeable


def test_curves_in_head_space(small_run):
    curves = small_run.curves
    assert len(curves) == small_run.report["curves"]
    masters = small_run.masters
    for i, c in enumerate(curves):
        assert c["type"] in ("straight", "ponytail", "curl")
        assert c["points"].ndim == 2 and c["points"].shape[1] == 3 and len(c["points"]) >= 2
        assert np.all(np.isfinite(c["points"]))
        assert c["tie_point"].shape == (3,)
        if c["type"] == "straight":
            # Straight curves start on the scalp: some master root lies within a cell of the first point.
            roots = masters.points[masters.offsets[:-1]]
            assert np.min(np.linalg.norm(roots - c["points"][0], axis=1)) < 3 * small_run.field.cell, i
