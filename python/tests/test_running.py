"""The kernel through the bindings: the command line's results and errors, without the GIL."""

import json
import threading
import time

import numpy as np
import pytest

import hxtube
from conftest import ROOT, SMALL_SWEEP, hxtube_cli


def without_wall_time(summary):
    return {k: v for k, v in summary.items() if k != "wall_time_s"}


def test_run_gives_the_command_lines_summary(tmp_path):
    cli = json.loads(hxtube_cli("run", ROOT / "configs/case1.json", "--json", "--out", tmp_path / "cli.h5").stdout)
    run = hxtube.run(ROOT / "configs/case1.json")
    assert without_wall_time(run.summary) == without_wall_time(cli)
    assert run.summary["max_normal_force_N"] > 0
    cli_history = hxtube.read_run(tmp_path / "cli.h5").history
    np.testing.assert_array_equal(run.history.to_numpy(), cli_history.to_numpy())


def test_run_takes_a_dict_and_overrides(tmp_path):
    config = json.loads((ROOT / "configs/case1.json").read_text())
    out = tmp_path / "r.h5"
    a = hxtube.run(config, out=out, overrides={"/support/K_N_per_m": 2e7})
    b = hxtube.run(ROOT / "configs/case1.json", overrides={"/support/K_N_per_m": 2e7})
    assert out.exists() and a.config["support"]["K_N_per_m"] == 2e7
    assert without_wall_time(a.summary) == without_wall_time(b.summary)


def test_sweep_gives_the_command_lines_table(tmp_path, small_sweep_file):
    df = hxtube.sweep(SMALL_SWEEP, out=tmp_path / "py.h5", threads=2)
    cli = hxtube.read_points(small_sweep_file)
    assert df.attrs["sweep"]["points"] == 12 and df.attrs["sweep"]["failed"] == 0
    assert (df.drop(columns="wall_time_s").to_numpy() == cli.drop(columns="wall_time_s").to_numpy()).all()
    again = hxtube.sweep(SMALL_SWEEP, out=tmp_path / "py.h5", resume=True)
    assert again.attrs["sweep"]["was_complete"] and again.attrs["sweep"]["computed"] == 0
    with pytest.raises(hxtube.ConfigError, match="exists; use --force"):
        hxtube.sweep(SMALL_SWEEP, out=tmp_path / "py.h5")


def test_a_bad_config_raises_config_error_naming_the_key(tmp_path):
    config = json.loads((ROOT / "configs/case1.json").read_text())
    config.setdefault("support", {})["clearance_m"] = -1.0
    with pytest.raises(hxtube.ConfigError, match="/support/clearance_m"):
        hxtube.run(config, out=tmp_path / "bad.h5")
    assert not (tmp_path / "bad.h5").exists()
    with pytest.raises(ValueError, match="/axes"):
        hxtube.sweep({**SMALL_SWEEP, "axes": [{"path": "/support/no_such_key", "values": [1.0]}]}, out=tmp_path / "s.h5")


def test_the_kernel_releases_the_interpreter(tmp_path):
    """The main thread keeps running while another thread is inside the kernel: with the GIL
    held it would stop for the whole call, not just for the interpreter's switch interval."""
    config = json.loads(json.dumps(SMALL_SWEEP))
    config["base"]["integration"]["duration_s"] = 0.02
    inside = {}

    def work():
        start = time.perf_counter()
        hxtube._core.sweep(json.dumps(config), False, ".", [], str(tmp_path / "t.h5"), 1, False, False, 1e12)
        inside["s"] = time.perf_counter() - start

    worker = threading.Thread(target=work)
    worker.start()
    last, longest = time.perf_counter(), 0.0
    while worker.is_alive():
        now = time.perf_counter()
        longest, last = max(longest, now - last), now
    worker.join()
    assert inside["s"] > 0.1  # long enough to tell the two apart
    assert longest < 0.5 * inside["s"]  # held, it would be the whole call


def test_the_example_study_runs_and_plots(tmp_path):
    import subprocess
    import sys
    done = subprocess.run([sys.executable, str(ROOT / "python/examples/clearance_study.py"), str(tmp_path)],
                          capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    assert (tmp_path / "clearance_study.png").stat().st_size > 10_000
    ds = hxtube.to_xarray(tmp_path / "clearance_study.h5")
    assert dict(ds.sizes) == {"clearance_m": 6, "K": 3}
    # Stiffer contact, higher impact force, at every clearance.
    peaks = ds.max_normal_force_N.transpose("clearance_m", "K").values
    assert (np.diff(peaks, axis=1) > 0).all()
