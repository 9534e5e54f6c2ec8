# SPDX-License-Identifier: GPL-3.0-or-later
"""hairflow.generate(field_method=...): the paper's propagation against a Laplace solve."""
import numpy as np
import pytest

import hairflow
from conftest import FIG10, SMALL


@pytest.fixture(scope="module")
def laplace_run():
    return hairflow.generate(FIG10, field_method="laplace", **SMALL)


def test_laplace_reports_its_solve(small_run, laplace_run):
    assert small_run.laplace is None
    assert small_run.report["field"] == {"method": "propagation"}
    assert small_run.document["field"]["method"] == "propagation"
    stats = laplace_run.laplace
    assert stats == laplace_run.report["laplace"]
    assert laplace_run.report["field"]["method"] == laplace_run.document["field"]["method"] == "laplace"
    assert set(stats) == {"seconds", "iterations", "residual", "converged", "unknowns"}
    assert stats["converged"] and stats["iterations"] > 0 and 0.0 <= stats["residual"] <= 1e-6
    rep = laplace_run.report["grid"]
    assert stats["unknowns"] == rep["reached"] - rep["constrained"]


def test_laplace_keeps_the_constraints_and_changes_the_rest(small_run, laplace_run):
    a, b = small_run.field, laplace_run.field
    assert np.array_equal(a.hops, b.hops) and np.array_equal(a.constrained, b.constrained)
    assert np.array_equal(a.vectors[a.constrained], b.vectors[b.constrained])
    free = a.hops > 0
    assert not np.allclose(a.vectors[free], b.vectors[free])
    # A harmonic field does not decay: it stays within the constraints' magnitudes (<= 1).
    assert np.all(np.isfinite(b.vectors)) and b.magnitude.max() <= 1.0 + 1e-5
    assert np.median(b.magnitude[free]) > np.median(a.magnitude[free])
    assert np.all(np.isfinite(laplace_run.strands.points))


def test_field_method_from_the_document_dict(fig10_doc):
    doc = dict(fig10_doc, field=dict(fig10_doc["field"], method="laplace"))
    assert hairflow.generate(doc, wisps=3, strands=1).laplace is not None


def test_bad_field_method(fig10_doc):
    with pytest.raises(hairflow.Error, match=r"^field\.method: unknown method \"poisson\" \(expected propagation or laplace\)$"):
        hairflow.generate(fig10_doc, field_method="poisson")
    with pytest.raises(TypeError, match="field_method= must be a str"):
        hairflow.generate(fig10_doc, field_method=1)
    doc = dict(fig10_doc, field=dict(fig10_doc["field"], method="poisson"))
    with pytest.raises(hairflow.Error, match=r"^field\.method: unknown method"):
        hairflow.generate(doc)
