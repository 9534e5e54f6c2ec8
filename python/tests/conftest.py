# SPDX-License-Identifier: GPL-3.0-or-later
"""Shared fixtures of the hairflow module's tests: small runs of the repository's documents."""
import json
import pathlib

import pytest

import hairflow

REPO = pathlib.Path(__file__).resolve().parents[2]
STYLES = REPO / "data" / "styles"
FIG10 = STYLES / "fig10_straight.json"

# Small enough to keep the suite quick, large enough for every stage to do real work.
SMALL = {"wisps": 20, "strands": 6}


@pytest.fixture(scope="session")
def fig10_doc():
    """The Fig. 10 document as a dict."""
    return json.loads(FIG10.read_text())


@pytest.fixture(scope="session")
def small_run():
    """Fig. 10 grown from its file with 20 wisps of 6 strands."""
    return hairflow.generate(FIG10, **SMALL)
