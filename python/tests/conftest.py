"""Shared fixtures: the repository, the hxtube binary, and a small sweep's results file."""

import json
import os
import subprocess
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
BINARY = Path(os.environ.get("HXTUBE_BINARY", ROOT / "build" / "hxtube"))

# A 3 x 2 grid of short transients (the C++ suite's small sweep), with a bundle of two tubes.
SMALL_SWEEP = {
    "base": {"initial": {"y_m": 0.17e-3, "vz_m_per_s": 0.34}, "integration": {"duration_s": 0.004}},
    "axes": [{"path": "/support/K_N_per_m", "start": 1e6, "stop": 1e8, "num": 3, "scale": "log", "name": "K"},
             {"path": "/support/friction/mu0", "values": [0.2, 0.4]}],
    "tubes": [{"name": "tight", "set": {"/support/clearance_m": 0.25e-3}},
              {"name": "loose", "set": {"/support/clearance_m": 0.3e-3}}],
    "analyses": {"transient": {}},
}


def hxtube_cli(*args, check=True):
    """The command line, as a user runs it."""
    return subprocess.run([str(BINARY), *map(str, args)], capture_output=True, text=True, check=check)


@pytest.fixture(scope="session")
def small_sweep_file(tmp_path_factory):
    folder = tmp_path_factory.mktemp("sweep")
    config = folder / "small.json"
    config.write_text(json.dumps(SMALL_SWEEP))
    out = folder / "small.h5"
    hxtube_cli("sweep", config, "--out", out, "-q")
    return out
