# SPDX-License-Identifier: GPL-3.0-or-later
"""Errors: hairflow.Error (a ValueError) with the CLI's one-line message; the interpreter lives on."""
import json
import os
import pathlib
import subprocess
import sys

import pytest

import hairflow
from conftest import FIG10, SMALL


def cli_message(doc_path):
    """The CLI's stderr line for a bad document, or None when the CLI is not known (HF_CLI)."""
    cli = os.environ.get("HF_CLI")
    if not cli:
        return None
    out = pathlib.Path(doc_path).with_suffix(".vtp")
    done = subprocess.run([cli, "generate", str(doc_path), "--out", str(out)], capture_output=True, text=True)
    assert done.returncode == 1
    return done.stderr


def bad(fig10_doc, path, value):
    """A copy of the Fig. 10 document with the key at `path` (a tuple) set to `value`."""
    doc = json.loads(json.dumps(fig10_doc))
    node = doc
    for key in path[:-1]:
        node = node[key]
    node[path[-1]] = value
    return doc


def test_error_is_a_value_error():
    assert issubclass(hairflow.Error, ValueError)
    assert hairflow.Error.__doc__


@pytest.mark.parametrize("path, value, start", [
    (("grid", "cell"), -1, "grid.cell: must be > 0, got -1"),
    (("wisps", "count"), 0, "wisps.count: must be in [1, 100000], got 0"),
    (("growth", "colour"), 3, "growth.colour"),
    (("curves", 0, "points"), [[0, 0, 0]], "curves[0]"),
    (("head", "mesh"), "no_such_head.obj", "head.mesh: "),
])
def test_bad_document_gives_the_cli_message(fig10_doc, tmp_path, path, value, start):
    doc = bad(fig10_doc, path, value)
    with pytest.raises(hairflow.Error) as from_dict:
        hairflow.generate(doc, **SMALL)
    file = tmp_path / "bad.json"
    file.write_text(json.dumps(doc))
    with pytest.raises(hairflow.Error) as from_file:
        hairflow.generate(file, **SMALL)
    for raised in (from_dict, from_file):
        message = str(raised.value)
        assert message.startswith(start), message
        assert "\n" not in message
    if path == ("head", "mesh"):
        # A relative mesh path resolves against the current folder for a dict, the file's folder
        # for a file.
        assert str(from_dict.value) == f"head.mesh: {pathlib.Path.cwd() / value}: no such readable file"
        assert str(from_file.value) == f"head.mesh: {tmp_path / value}: no such readable file"
    else:
        assert str(from_dict.value) == str(from_file.value)
    cli = cli_message(file)
    if cli is not None:
        assert cli.count("\n") == 1 and cli.endswith(": " + str(from_file.value) + "\n"), cli


def test_missing_and_broken_files(tmp_path):
    with pytest.raises(hairflow.Error, match="no_such.json"):
        hairflow.generate(tmp_path / "no_such.json")
    broken = tmp_path / "broken.json"
    broken.write_text("{ not json")
    with pytest.raises(hairflow.Error) as raised:
        hairflow.generate(broken)
    assert "\n" not in str(raised.value)
    cli = cli_message(broken)
    if cli is not None:
        assert cli.endswith(": " + str(raised.value) + "\n"), cli


def test_bad_overrides(fig10_doc):
    with pytest.raises(hairflow.Error, match=r"^wisps\.count: must be in \[1, 100000\], got 0$"):
        hairflow.generate(fig10_doc, wisps=0)
    with pytest.raises(hairflow.Error, match=r"^wisps\.strands: must be in \[1, 100000\], got -3$"):
        hairflow.generate(fig10_doc, strands=-3)
    with pytest.raises(hairflow.Error, match=r"^wisps\.count: 1180591620717411303424 is out of range$"):
        hairflow.generate(fig10_doc, wisps=2**70)
    with pytest.raises(hairflow.Error, match=r"^seed: must be an integer in \[0, 2\^64 - 1\], got -1$"):
        hairflow.generate(fig10_doc, seed=-1)
    with pytest.raises(hairflow.Error, match=r"^seed: "):
        hairflow.generate(fig10_doc, seed=2**64)
    assert hairflow.generate(fig10_doc, wisps=3, strands=1, seed=2**64 - 1).document["seed"] == 2**64 - 1


def test_wrong_python_types_are_type_errors(fig10_doc):
    with pytest.raises(TypeError, match="doc must be a path"):
        hairflow.generate(42)
    with pytest.raises(TypeError, match="wisps= must be an int"):
        hairflow.generate(fig10_doc, wisps="3")
    with pytest.raises(TypeError, match="strands= must be an int"):
        hairflow.generate(fig10_doc, strands=2.0)
    with pytest.raises(TypeError, match="seed= must be an int"):
        hairflow.generate(fig10_doc, seed=True)
    with pytest.raises(TypeError):
        hairflow.generate(fig10_doc, 3)  # the overrides are keyword-only
    with pytest.raises(TypeError):
        hairflow.generate(dict(fig10_doc, seed=object()))  # not JSON
    with pytest.raises(TypeError, match="value of type object, which JSON cannot hold"):
        hairflow.generate(bad(fig10_doc, ("grid", "cell"), object()))


def test_non_finite_numbers_name_their_key(fig10_doc):
    with pytest.raises(hairflow.Error, match=r"^grid\.cell: must be a finite number, got nan$"):
        hairflow.generate(bad(fig10_doc, ("grid", "cell"), float("nan")))
    with pytest.raises(hairflow.Error, match=r"^curves\[1\]\.points\[2\]\[0\]: must be a finite number, got inf$"):
        hairflow.generate(bad(fig10_doc, ("curves", 1, "points", 2, 0), float("inf")))


def test_numpy_values_in_a_dict_are_plain_json(fig10_doc):
    import numpy as np
    doc = bad(fig10_doc, ("curves", 1, "points"), np.array(fig10_doc["curves"][1]["points"]))
    doc["wisps"]["count"] = np.int64(4)
    doc["grid"]["cell"] = np.float32(0.0075)
    r = hairflow.generate(doc, strands=2)
    assert len(r.masters) == 4
    assert r.document["curves"][1]["points"] == fig10_doc["curves"][1]["points"]


def test_the_interpreter_survives_a_run_of_errors(fig10_doc):
    for value in (-1, 0, 1e-9, float("inf"), "x", None, [1], {"a": 1}):
        with pytest.raises((hairflow.Error, TypeError, ValueError)):
            hairflow.generate(bad(fig10_doc, ("grid", "cell"), value), **SMALL)
    r = hairflow.generate(fig10_doc, **SMALL)
    assert len(r.strands) == SMALL["wisps"] * SMALL["strands"]


def test_an_uncaught_error_ends_python_normally(tmp_path):
    # A separate interpreter: an uncaught hairflow.Error is a traceback and status 1, not a signal.
    code = ("import hairflow\n"
            f"hairflow.generate({str(tmp_path / 'missing.json')!r})\n")
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert done.returncode == 1, done.stderr
    assert done.stderr.strip().splitlines()[-1].startswith("hairflow.Error: ")
    assert "missing.json" in done.stderr
