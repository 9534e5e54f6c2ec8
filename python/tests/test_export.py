# SPDX-License-Identifier: GPL-3.0-or-later
"""Result.export: every CLI format by extension, the same bytes the CLI writes, counts as reported."""
import json
import os
import pathlib
import re
import struct
import subprocess

import pytest

import hairflow
from conftest import FIG10, SMALL

FORMATS = ["s.vtp", "s.obj", "s.hair", "s.usda", "f.vti"]


def test_every_format_carries_the_reported_counts(small_run, tmp_path):
    rep = small_run.report
    for name in FORMATS:
        small_run.export(tmp_path / name)
    vtp = (tmp_path / "s.vtp").read_text()
    assert f'NumberOfPoints="{rep["nodes"]}"' in vtp and f'NumberOfLines="{rep["strands"]}"' in vtp
    obj = (tmp_path / "s.obj").read_text().splitlines()
    assert sum(line.startswith("v ") for line in obj) == rep["nodes"]
    assert sum(line.startswith("l ") for line in obj) == rep["strands"]
    hair = (tmp_path / "s.hair").read_bytes()
    assert hair[:4] == b"HAIR"
    assert struct.unpack_from("<II", hair, 4) == (rep["strands"], rep["nodes"])
    usda = (tmp_path / "s.usda").read_text()
    counts = re.search(r"int\[\] curveVertexCounts = \[([^\]]*)\]", usda).group(1)
    assert len(counts.split(",")) == rep["strands"]
    vti = (tmp_path / "f.vti").read_text()
    nx, ny, nz = rep["grid"]["dims"]
    assert f'WholeExtent="0 {nx - 1} 0 {ny - 1} 0 {nz - 1}"' in vti


def test_export_writes_what_the_cli_writes(tmp_path):
    cli = os.environ.get("HF_CLI")
    if not cli:
        pytest.skip("HF_CLI (the hairflow executable) is not set; ctest sets it")
    outs = [str(tmp_path / ("cli_" + name)) for name in FORMATS]
    subprocess.run([cli, "generate", str(FIG10), "--wisps", str(SMALL["wisps"]), "--strands", str(SMALL["strands"]),
                    "--out", *outs, "--report", str(tmp_path / "cli.json"), "--no-cache"], check=True, capture_output=True)
    r = hairflow.generate(FIG10, **SMALL)
    for name in FORMATS:
        r.export(pathlib.PurePath(tmp_path / name))  # any os.PathLike
        assert (tmp_path / name).read_bytes() == (tmp_path / ("cli_" + name)).read_bytes(), name
    cli_report = json.loads((tmp_path / "cli.json").read_text())
    ours = dict(r.report)
    assert set(cli_report) == set(ours)
    del cli_report["seconds"], ours["seconds"]  # the only keys that change from run to run
    assert cli_report == ours


def test_export_errors_are_hairflow_errors(small_run, tmp_path):
    target = tmp_path / "x.xyz"
    with pytest.raises(hairflow.Error) as raised:
        small_run.export(target)
    assert str(raised.value) == f"{target}: unknown output format '.xyz' (expected .vtp, .obj, .hair, .usda or .vti)"
    assert not target.exists()
    with pytest.raises(hairflow.Error, match="no extension"):
        small_run.export(tmp_path / "noext")
    with pytest.raises(hairflow.Error, match="no_such_folder"):
        small_run.export(tmp_path / "no_such_folder" / "s.obj")
    with pytest.raises(TypeError):
        small_run.export(3)
    small_run.export(str(tmp_path / "after.obj"))  # still usable
    assert (tmp_path / "after.obj").stat().st_size > 0
