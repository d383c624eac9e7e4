"""The kernel through the bindings: the command line's results and errors, without the GIL."""

import json
import os
import signal
import subprocess
import sys
import threading
import time

import numpy as np
import pytest

import hxtube
from conftest import ROOT, SMALL_SWEEP, hxtube_cli


def without_wall_time(summary):
    return {k: v for k, v in summary.items() if k != "wall_time_s"}


def test_run_gives_the_command_lines_summary(tmp_path):
    cli = json.loads(hxtube_cli("run", ROOT / "configs/case1.json", "--json", "--force", "--out", tmp_path / "cli.h5").stdout)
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


def test_progress_reports_every_point_and_its_exception_stops_the_sweep(tmp_path):
    config = json.loads(json.dumps(SMALL_SWEEP))
    config["base"]["integration"]["duration_s"] = 0.3  # points of some tens of ms
    seen = []
    hxtube.sweep(config, out=tmp_path / "p.h5", threads=1, progress=lambda *a: seen.append(a))
    assert seen[-1] == (12, 0, 12)
    assert [d for d, _, _ in seen] == sorted(d for d, _, _ in seen)

    class Enough(Exception):
        pass

    def stop_after_two(done, failed, total):
        if done >= 2:
            raise Enough

    with pytest.raises(Enough):
        hxtube.sweep(config, out=tmp_path / "q.h5", threads=1, progress=stop_after_two)
    partial = hxtube.read_points(tmp_path / "q.h5")
    assert 2 <= len(partial) < 12
    assert (tmp_path / "q.h5.journal").exists() and not (tmp_path / "q.h5.lock").exists()
    done = hxtube.sweep(config, out=tmp_path / "q.h5", resume=True)
    whole = hxtube.read_points(tmp_path / "p.h5")
    assert (done.drop(columns="wall_time_s").to_numpy() == whole.drop(columns="wall_time_s").to_numpy()).all()


def test_ctrl_c_stops_a_sweep_within_a_second(tmp_path):
    """SIGINT to a Python process inside hxtube.sweep: KeyboardInterrupt soon after, with the
    points done so far in the file."""
    config = json.loads(json.dumps(SMALL_SWEEP))
    config["base"]["integration"]["duration_s"] = 3.0  # points of about 0.5 s: 3 s on one thread
    script = tmp_path / "interrupt.py"
    script.write_text(f"""
import json, sys, time, hxtube
start = time.perf_counter()
try:
    hxtube.sweep(json.loads({json.dumps(json.dumps(config))}), out=sys.argv[1], threads=1)
    print("finished")
except KeyboardInterrupt:
    print("interrupted", time.perf_counter() - start)
""")
    process = subprocess.Popen([sys.executable, str(script), str(tmp_path / "i.h5")], stdout=subprocess.PIPE, text=True,
                               env={**os.environ})
    time.sleep(1.5)
    process.send_signal(signal.SIGINT)
    sent = time.perf_counter()
    output, _ = process.communicate(timeout=30)
    assert output.startswith("interrupted"), output
    assert time.perf_counter() - sent < 1.5  # the interpreter's start is not in it
    assert not (tmp_path / "i.h5.lock").exists()
    journal = (tmp_path / "i.h5.journal").read_text().count("\n") - 1
    assert len(hxtube.read_points(tmp_path / "i.h5")) == journal < 12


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
