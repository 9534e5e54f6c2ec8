# SPDX-License-Identifier: GPL-3.0-or-later
"""hairflow.fill_layers and Field.after_layer (issue 11 §1): the layers of equation (1)."""
import numpy as np
import pytest

import hairflow
from conftest import FIG10, SMALL


def test_layers_count_the_reached_nodes_from_the_constrained_ones(small_run):
    layers = hairflow.fill_layers(small_run)
    nodes, mean, lo, hi = layers  # a namedtuple of numpy arrays
    grid = small_run.report["grid"]
    assert nodes.dtype == np.int64 and len(nodes) == len(mean) == len(lo) == len(hi) > 1
    assert nodes[0] == grid["constrained"] == len(small_run.constraints)
    assert nodes.sum() == grid["reached"]
    assert np.all(nodes > 0)
    assert np.all(lo <= mean) and np.all(mean <= hi)
    # Equation (1): no node of layer k is stronger than σ times the strongest of layer k - 1.
    sigma = small_run.document["field"]["sigma"]
    assert np.all(hi[1:] <= sigma * hi[:-1] + 1e-6)
    # hops is exactly the layer index.
    hops = np.asarray(small_run.field.hops)
    np.testing.assert_array_equal(np.bincount(hops[hops >= 0]), nodes)


def test_a_field_a_result_and_a_document_give_the_same_layers(small_run, fig10_doc):
    a = hairflow.fill_layers(small_run)
    b = hairflow.fill_layers(small_run.field)
    np.testing.assert_array_equal(a.nodes, b.nodes)
    np.testing.assert_array_equal(a.mean, b.mean)
    c = hairflow.fill_layers(FIG10)  # generated first (at the document's own wisp count)
    np.testing.assert_array_equal(a.nodes, c.nodes)


def test_after_layer_k_keeps_the_first_k_layers(small_run):
    field = small_run.field
    hops = np.asarray(field.hops)
    after0 = field.after_layer(0)
    assert isinstance(after0, hairflow.Field)
    nonzero = np.asarray(after0.magnitude) > 0
    assert nonzero.any() and np.all(np.asarray(after0.constrained)[nonzero])
    for k in (0, 3):
        partial = field.after_layer(k)
        ph = np.asarray(partial.hops)
        kept = (hops >= 0) & (hops <= k)
        np.testing.assert_array_equal(ph[kept], hops[kept])
        assert np.all(ph[hops > k] == -1)
        assert np.all(np.asarray(partial.vectors)[hops > k] == 0)
        np.testing.assert_array_equal(np.asarray(partial.vectors)[kept], np.asarray(field.vectors)[kept])
        np.testing.assert_array_equal(hairflow.fill_layers(partial).nodes, hairflow.fill_layers(field).nodes[:k + 1])
    last = len(hairflow.fill_layers(field).nodes) - 1
    np.testing.assert_array_equal(np.asarray(field.after_layer(last + 5).hops), hops)
    assert np.all(np.asarray(field.after_layer(-1).magnitude) == 0)


def test_a_bad_document_is_a_user_error():
    with pytest.raises(hairflow.Error):
        hairflow.fill_layers("no_such.json")
