# SPDX-License-Identifier: GPL-3.0-or-later
"""hairflow.generate: counts, strand layout, roots, dict and path documents, overrides."""
import os

import numpy as np
import pytest

import hairflow
from conftest import FIG10, SMALL


def test_counts_match_the_report(small_run):
    r = small_run
    rep = r.report
    assert rep["hairflow_report"] == 1
    assert rep["wisps"] == SMALL["wisps"] == len(r.masters)
    assert rep["masters"] == len(r.masters)
    assert rep["members"] == len(r.members)
    assert rep["strands"] == len(r.strands) == len(r.masters) + len(r.members)
    assert rep["nodes"] == r.strands.points.shape[0] == r.masters.points.shape[0] + r.members.points.shape[0]
    assert rep["curves"] == len(r.document["curves"]) == 9
    assert sum(rep["stop"]["masters"].values()) == len(r.masters)
    assert sum(rep["stop"]["members"].values()) == len(r.members)
    assert rep["grid"]["dims"] == list(r.field.dims)
    assert rep["grid"]["cell"] == r.field.cell
    assert rep["grid"]["origin"] == list(r.field.origin)
    assert rep["grid"]["constrained"] == int(r.field.constrained.sum()) == len(r.constraints)
    assert rep["grid"]["blocked"] == int((r.field.hops == -2).sum())
    assert rep["grid"]["reached"] == int((r.field.hops >= 0).sum())


def test_curve_fidelity_has_one_entry_per_curve(small_run):
    figures = small_run.curve_fidelity
    assert figures == small_run.report["curve_fidelity"]
    assert [f["curve"] for f in figures] == list(range(len(small_run.document["curves"])))
    for f, curve in zip(figures, small_run.document["curves"]):
        assert f["type"] == curve["type"]
        assert f["mean_distance_mm"] >= 0.0 and 0.0 <= f["followed_share"] <= 1.0


@pytest.mark.parametrize("which", ["strands", "masters", "members"])
def test_strand_arrays_are_consistent(small_run, which):
    s = getattr(small_run, which)
    count = len(s)
    assert s.points.shape == (s.offsets[-1], 3) and s.points.dtype == np.float64
    assert s.offsets.shape == (count + 1,) and s.offsets[0] == 0
    assert np.all(np.diff(s.offsets.astype(np.int64)) >= 1), "every strand has its root"
    for name, dtype in [("wisp", np.int32), ("master", np.bool_), ("stop", np.uint8)]:
        assert getattr(s, name).shape == (count,) and getattr(s, name).dtype == dtype
    assert s.s.shape == (s.points.shape[0],)
    assert np.all(s.wisp >= 0) and np.all(s.wisp < SMALL["wisps"])
    assert np.all(s.stop <= 5)
    # s runs from 0 at each root to 1 at each tip (0 for one-node strands).
    roots, tips = s.offsets[:-1], s.offsets[1:] - 1
    assert np.all(s.s[roots] == 0.0)
    long = tips > roots
    assert np.allclose(s.s[tips[long]], 1.0)
    for i in (0, count // 2, count - 1):
        assert np.array_equal(s.strand(i), s.points[s.offsets[i]:s.offsets[i + 1]])
        assert np.all(np.diff(s.s[s.offsets[i]:s.offsets[i + 1]]) > 0)


def test_masters_then_members(small_run):
    r = small_run
    k = len(r.masters)
    assert np.all(r.masters.master) and not np.any(r.members.master)
    assert np.array_equal(r.strands.master, np.r_[r.masters.master, r.members.master])
    assert np.array_equal(r.masters.wisp, np.arange(k))
    assert np.array_equal(r.strands.points[: r.masters.points.shape[0]], r.masters.points)
    assert np.array_equal(r.strands.points[r.masters.points.shape[0]:], r.members.points)


def test_roots_lie_on_the_scalp_outside_the_head(small_run):
    r = small_run
    f = r.field
    roots = r.strands.points[r.strands.offsets[:-1]]
    # Roots sit on the head's surface: the node below each root, or one beside it, is inside the
    # head (hops -2), and the root is above the hairline's lowest point of the built-in head.
    ijk = np.floor((roots - f.origin) / f.cell).astype(int)
    near_inside = []
    for i, j, k in ijk:
        block = f.hops[k - 1:k + 3, j - 1:j + 3, i - 1:i + 3]
        near_inside.append(np.any(block == -2))
    assert all(near_inside)
    centre = roots.mean(axis=0)
    assert np.all(roots[:, 1] > f.origin[1])
    assert np.all(np.linalg.norm(roots - centre, axis=1) < 0.2), "roots spread over one head"
    # Consecutive nodes are one growth step apart along masters.
    step = r.document["growth"]["step"]
    m = r.masters
    for i in range(len(m)):
        seg = np.linalg.norm(np.diff(m.strand(i), axis=0), axis=1)
        assert np.allclose(seg, step, rtol=1e-6)


def test_dict_and_path_give_the_same_result(fig10_doc):
    from_path = hairflow.generate(FIG10, **SMALL)
    from_str = hairflow.generate(str(FIG10), **SMALL)
    here = os.getcwd()
    try:
        os.chdir(FIG10.parent)  # relative mesh paths of a dict resolve against the current folder
        from_dict = hairflow.generate(fig10_doc, **SMALL)
    finally:
        os.chdir(here)
    for other in (from_str, from_dict):
        assert np.array_equal(other.strands.points, from_path.strands.points)
        assert np.array_equal(other.strands.offsets, from_path.strands.offsets)
        assert np.array_equal(other.field.vectors, from_path.field.vectors)
        assert other.document == from_path.document


def test_cache_dir_serves_the_head_samples_from_disk(tmp_path, small_run):
    assert small_run.report["samples_cache"] == "off"  # no cache unless asked for
    first = hairflow.generate(FIG10, cache_dir=tmp_path, **SMALL)
    second = hairflow.generate(FIG10, cache_dir=str(tmp_path), **SMALL)
    assert (first.report["samples_cache"], second.report["samples_cache"]) == ("miss", "hit")
    assert len(list(tmp_path.glob("samples-*.bin"))) == 1
    for run in (first, second):
        assert np.array_equal(run.strands.points, small_run.strands.points)
        assert np.array_equal(run.field.vectors, small_run.field.vectors)


def test_overrides_change_only_their_key(fig10_doc):
    base = hairflow.generate(fig10_doc, wisps=12, strands=3, seed=7)
    assert len(base.masters) == 12 and len(base.strands) == 36
    assert base.document["wisps"]["count"] == 12
    assert base.document["wisps"]["strands"] == 3
    assert base.document["seed"] == 7
    assert base.report["strands"] == 36
    again = hairflow.generate(fig10_doc, wisps=12, strands=3, seed=7)
    assert np.array_equal(again.strands.points, base.strands.points), "a seed gives one result"
    reseeded = hairflow.generate(fig10_doc, wisps=12, strands=3, seed=8)
    assert reseeded.document["seed"] == 8
    assert not np.array_equal(reseeded.strands.points, base.strands.points)
    # The dict itself is not modified by the overrides.
    assert fig10_doc["wisps"]["count"] == 100 and fig10_doc["seed"] == 1
    # The document's own values are used when no override is given.
    doc = dict(fig10_doc, wisps=dict(fig10_doc["wisps"], count=5, strands=2))
    own = hairflow.generate(doc)
    assert len(own.masters) == 5 and len(own.strands) == 10


def test_result_repr_and_docstrings(small_run):
    assert repr(small_run).startswith("<hairflow.Result: 20 wisps, 120 strands")
    assert hairflow.__doc__ and "generate" in hairflow.generate.__doc__
    for cls in (hairflow.Result, hairflow.Strands, hairflow.Field, hairflow.Constraints):
        assert cls.__doc__
        for name, member in vars(cls).items():
            if not name.startswith("_"):
                assert member.__doc__, f"{cls.__name__}.{name} has no docstring"


def test_runs_release_the_gil_and_may_run_in_threads(fig10_doc):
    import threading
    expected = hairflow.generate(fig10_doc, wisps=40, strands=20)
    results = [None, None]

    def work(slot):
        results[slot] = hairflow.generate(fig10_doc, wisps=40, strands=20)

    threads = [threading.Thread(target=work, args=(slot,)) for slot in range(2)]
    for t in threads:
        t.start()
    # While the pipelines run in C++ this thread keeps running Python (the GIL is released).
    ticks = 0
    while any(t.is_alive() for t in threads):
        ticks += 1
    for t in threads:
        t.join()
    assert ticks > 100
    for r in results:
        assert np.array_equal(r.strands.points, expected.strands.points), "concurrent runs are independent"


def test_ctrl_c_stops_a_run_and_the_module_still_works(fig10_doc):
    import _thread
    import threading
    # The head and its samples alone take longer than the timer, so the interrupt comes mid-run.
    timer = threading.Timer(0.05, _thread.interrupt_main)
    timer.start()
    try:
        with pytest.raises(KeyboardInterrupt):
            hairflow.generate(fig10_doc, wisps=2000, strands=50)
    finally:
        timer.cancel()
    assert len(hairflow.generate(fig10_doc, wisps=3, strands=2).strands) == 6


def test_report_gives_fitted_and_realised_curls():
    # Fig. 12's five curl curves: A and P fitted to each stroke and those its masters realised.
    r = hairflow.generate(FIG10.parent / "fig12_curly.json", wisps=100, strands=2)
    curls = r.report["curls"]
    assert [c["curve"] for c in curls] == [0, 1, 2, 3, 4]
    for c in curls:
        assert c["wisps"] >= c["measured"] > 0
        for key in ("amplitude", "frequency"):
            assert c["realised"][key] == pytest.approx(c["fitted"][key], rel=0.1)
