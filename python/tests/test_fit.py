# SPDX-License-Identifier: GPL-3.0-or-later
"""hairflow.fit and hairflow.read_strands (issue 11 §4): a round trip on our own output, strands
as arrays or a hairflow.Strands, the CLI's report, and one-line errors."""
import json
import os
import subprocess

import numpy as np
import pytest

import hairflow
from conftest import STYLES

CENTIMETRE_MM = 10.0


@pytest.fixture(scope="module")
def curly_files(tmp_path_factory):
    """fig12_curly grown with 30 wisps of 8 strands, exported as .hair and .vtp."""
    folder = tmp_path_factory.mktemp("curly")
    run = hairflow.generate(STYLES / "fig12_curly.json", wisps=30, strands=8)
    for extension in (".hair", ".vtp"):
        run.export(folder / ("hair" + extension))
    return run, folder


def check_report(report, guides):
    assert report["hairflow_fit_report"] == 1
    assert report["guides"] == guides
    assert report["curves"]["straight"] + report["curves"]["curl"] == guides
    assert len(report["guide_strands"]) == guides
    for way in ("input_to_grown", "grown_to_input"):
        d = report["distance"][way]
        assert d["points"] > 0
        assert 0.0 <= d["mean_mm"] < CENTIMETRE_MM, way
        assert d["mean_mm"] <= d["p90_mm"] <= d["max_mm"]


@pytest.mark.parametrize("extension", [".hair", ".vtp"])
def test_round_trip_on_our_own_output_regrows_within_a_centimetre(curly_files, extension):
    run, folder = curly_files
    doc, report = hairflow.fit(folder / ("hair" + extension), guides=30)
    check_report(report, 30)
    assert report["curves"]["curl"] > 0
    assert report["input"]["strands"] == len(run.strands)
    assert len(doc["curves"]) == 30 and doc["wisps"]["count"] == 30
    # The document is an ordinary one: it grows, and json writes it.
    regrown = hairflow.generate(doc)
    assert regrown.report["wisps"] == 30
    json.loads(json.dumps(doc))


def test_strands_as_arrays_or_a_strands_object_fit_alike(curly_files):
    run, folder = curly_files
    arrays = hairflow.read_strands(folder / "hair.vtp")
    assert len(arrays) == len(run.strands)
    for i in (0, len(arrays) - 1):
        np.testing.assert_allclose(arrays[i], run.strands.strand(i), atol=1e-6)  # .vtp holds float32
    from_file, _ = hairflow.fit(folder / "hair.vtp", guides=10)
    from_arrays, _ = hairflow.fit(arrays, guides=10)
    from_strands, report = hairflow.fit(run.strands, guides=10)
    assert from_file == from_arrays
    assert len(from_strands["curves"]) == 10 and report["input"]["strands"] == len(run.strands)


def test_scale_reads_centimetres(curly_files):
    run, _ = curly_files
    centimetres = [100.0 * run.strands.strand(i) for i in range(len(run.strands))]
    metres, _ = hairflow.fit(run.strands, guides=8)
    scaled, _ = hairflow.fit(centimetres, guides=8, scale=0.01)
    for a, b in zip(metres["curves"], scaled["curves"]):
        np.testing.assert_allclose(a["points"], b["points"], atol=1e-9)


def test_a_head_file_is_named_in_the_document(curly_files, tmp_path):
    cli = os.environ.get("HF_CLI")
    if not cli:
        pytest.skip("HF_CLI is not set: no command line to write the mannequin head")
    subprocess.run([cli, "head", "--out", str(tmp_path / "head.obj")], check=True, capture_output=True)
    run, _ = curly_files
    doc, report = hairflow.fit(run.strands, head=tmp_path / "head.obj", guides=30)
    assert doc["head"]["mesh"] == str(tmp_path / "head.obj")
    check_report(report, 30)


def test_the_report_matches_the_command_line(curly_files, tmp_path):
    cli = os.environ.get("HF_CLI")
    if not cli:
        pytest.skip("HF_CLI is not set")
    _, folder = curly_files
    subprocess.run([cli, "fit", str(folder / "hair.hair"), "--guides", "12", "--out", str(tmp_path / "doc.json"),
                    "--report", str(tmp_path / "r.json")], check=True, capture_output=True)
    doc, report = hairflow.fit(folder / "hair.hair", guides=12)
    written = json.loads((tmp_path / "r.json").read_text())
    assert report["distance"] == written["distance"]
    assert report["guide_strands"] == written["guide_strands"]
    assert doc == json.loads((tmp_path / "doc.json").read_text())


@pytest.mark.parametrize("call, message", [
    (lambda: hairflow.fit("no_such.hair"), "no_such.hair: cannot open (no such file)"),
    (lambda: hairflow.read_strands("field.vti"), "field.vti: .vti holds a vector field, not strands"),
    (lambda: hairflow.fit([np.zeros((3, 2))]), "strands[0]: expected an (n, 3) array of points, got (3, 2)"),
    (lambda: hairflow.fit([]), "fit: strands holds no strand"),
    (lambda: hairflow.fit([np.array([[0.0, 0.3, 0.0], [0.0, 0.31, 0.0]])], guides=0), "fit: guides= must be at least 1"),
    (lambda: hairflow.fit([np.array([[0.0, 0.3, 0.0], [0.0, 0.31, 0.0]])], scale=-1.0),
     "fit: scale= must be a positive number"),
    (lambda: hairflow.fit([np.array([[1.0, 1.0, 1.0], [1.0, 0.9, 1.0]])]),
     "fit: no strand root lies within 2.0 cm of the scalp"),
])
def test_bad_inputs_are_one_line_errors(call, message):
    with pytest.raises(hairflow.Error) as raised:
        call()
    assert str(raised.value).startswith(message)
    assert "\n" not in str(raised.value)


def test_wrong_types_are_type_errors():
    with pytest.raises(TypeError):
        hairflow.fit(3)
    with pytest.raises(TypeError):
        hairflow.fit([np.zeros((2, 3))], head=3)


def test_base_keeps_a_documents_settings_and_drops_its_curves_and_edits(curly_files):
    run, _ = curly_files
    base = json.loads((STYLES / "fig13_cut.json").read_text())
    base["grid"]["cell"] = 0.01
    doc, report = hairflow.fit(run.strands, base=base, guides=12)
    assert doc["grid"]["cell"] == 0.01 and doc["edits"] == [] and len(doc["curves"]) == 12
    check_report(report, 12)
    from_file, _ = hairflow.fit(run.strands, base=STYLES / "fig13_cut.json", guides=12)
    assert from_file["edits"] == [] and from_file["grid"] == json.loads((STYLES / "fig13_cut.json").read_text())["grid"]
    with pytest.raises(hairflow.Error, match="^no_such.json: cannot open"):
        hairflow.fit(run.strands, base="no_such.json")
    with pytest.raises(TypeError):
        hairflow.fit(run.strands, base=3)
