# SPDX-License-Identifier: GPL-3.0-or-later
"""hairflow.trace: one master's growth step by step, as numpy arrays (issue 11 §2)."""
import json
import os
import subprocess

import numpy as np
import pytest

import hairflow
from conftest import FIG10, SMALL

WEIGHT_SUM_TOL = 1e-12
VECTOR_TOL = 1e-12


def test_every_trace_is_its_master(small_run):
    """Fig. 10 has no curl, ponytail or edit: the masters are the grown masters, node for node."""
    masters = small_run.masters
    for wisp in range(len(masters)):
        t = hairflow.trace(small_run, wisp)
        assert t["wisp"] == wisp and t["wisps"] == len(masters)
        assert not t["gathered"]
        np.testing.assert_array_equal(t["p"], masters.strand(wisp))
        assert t["stop"] == ["weak_field", "max_nodes", "left_grid", "collision"][masters.stop[wisp]]


def test_arrays_keep_the_trace_promises(small_run):
    for wisp in range(len(small_run.masters)):
        t = hairflow.trace(small_run, wisp)
        n = len(t["p"])
        assert t["p"].shape == (n, 3) and t["v"].shape == (n, 3) and t["magnitude"].shape == (n,)
        assert t["weights"].shape == (n, 8) and t["nodes"].shape == (n, 8)
        assert t["node_positions"].shape == (n, 8, 3) and t["node_vectors"].shape == (n, 8, 3)
        assert t["projected"].dtype == np.bool_ and t["projected"].shape == (n,)
        used = np.arange(8)[None, :] < t["node_count"][:, None]
        assert np.all(t["weights"] >= 0)
        assert np.all(t["weights"][~used] == 0) and np.all(t["nodes"][~used] == -1)
        has = t["node_count"] > 0
        np.testing.assert_allclose(t["weights"][has].sum(axis=1), 1.0, rtol=0, atol=WEIGHT_SUM_TOL)
        weighted = np.einsum("nk,nkc->nc", t["weights"], t["node_vectors"])
        np.testing.assert_allclose(weighted, t["v"], rtol=0, atol=VECTOR_TOL)
        np.testing.assert_allclose(np.linalg.norm(t["v"], axis=1), t["magnitude"], rtol=0, atol=VECTOR_TOL)
        assert np.all(t["magnitude"][:-1] >= t["s"]), "growth went on below s"
        if t["stop"] == "weak_field":
            assert t["magnitude"][-1] < t["s"]
        # A projected direction lies in the scalp's tangent plane.
        dots = np.einsum("nc,nc->n", t["after"], t["normal"])
        assert np.all(np.abs(dots[t["projected"]]) < 1e-9)
        assert np.all(t["saw_surface"][t["projected"]])
        # The segments are l long.
        if n > 1:
            np.testing.assert_allclose(np.linalg.norm(np.diff(t["p"], axis=0), axis=1), t["l"], rtol=0, atol=1e-9)


def test_a_document_is_generated_first(small_run):
    t = hairflow.trace(FIG10, 3, **SMALL)
    np.testing.assert_array_equal(t["p"], small_run.masters.strand(3))
    doc = json.loads(FIG10.read_text())  # the built-in head: no mesh path to resolve
    np.testing.assert_array_equal(hairflow.trace(doc, 3, **SMALL)["p"], t["p"])


def test_matches_the_cli(tmp_path, small_run):
    cli = os.environ.get("HF_CLI")
    if not cli:
        pytest.skip("HF_CLI is not set")
    out = tmp_path / "t.json"
    done = subprocess.run([cli, "trace", str(FIG10), "--wisp", "5", "--wisps", "20", "--strands", "6",
                           "--out", str(out), "--no-cache"], capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    data = json.loads(out.read_text())
    t = hairflow.trace(small_run, 5)
    assert data["stop"] == t["stop"] and data["nodes"] == len(t["p"])
    np.testing.assert_array_equal(np.array([s["p"] for s in data["steps"]]), t["p"])
    np.testing.assert_array_equal(np.array([s["magnitude"] for s in data["steps"]]), t["magnitude"])


def test_bad_wisp_names_the_range(small_run):
    with pytest.raises(hairflow.Error, match=r"^wisp 20: the hairstyle has 20 wisps \(0 to 19\)$"):
        hairflow.trace(small_run, 20)
    with pytest.raises(hairflow.Error, match=r"^wisp -1: the hairstyle has 20 wisps \(0 to 19\)$"):
        hairflow.trace(small_run, -1)
    with pytest.raises(TypeError, match="wisp must be an int"):
        hairflow.trace(small_run, 1.5)
    with pytest.raises(TypeError, match="go with a document"):
        hairflow.trace(small_run, 1, wisps=3)
    with pytest.raises(hairflow.Error, match="no_such.json"):
        hairflow.trace("no_such.json", 0)
