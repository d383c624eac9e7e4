"""The plot scripts on files the command line wrote: labels from the declared units, the figure
scripts refusing a table they do not fit with one line."""

import subprocess
import sys

from conftest import ROOT

sys.path.insert(0, str(ROOT / "tools"))
from plot_labels import label  # noqa: E402


def plot(script, *args):
    return subprocess.run([sys.executable, str(ROOT / "tools" / script), *map(str, args)], capture_output=True, text=True)


def test_labels_come_from_units_and_descriptions():
    assert label("max_displacement_m", "m", "peak distance e of the tube centre from the hole's centre", [2e-4]) == (
        "peak distance e of the tube centre from the hole's centre (µm)", 1e-6)
    assert label("max_normal_force_N", "N", "peak compressive normal force (film or contact): the largest -Fn",
                 [277.0]) == ("peak compressive normal force (N)", 1.0)
    assert label("clearance_m", "m", "swept parameter /support/clearance_m", [2.5e-4])[0] == "clearance (µm)"
    assert label("contact_time_fraction", "1", "fraction of the metrics window in contact", [0.1])[0] == (
        "fraction of the metrics window in contact")


def test_plot_sweep_draws_any_column_and_its_joined_tables(small_sweep_file, tmp_path):
    out = tmp_path / "wear.png"
    r = plot("plot_sweep.py", small_sweep_file, "wear_work_rate_W", "--by", "mu0", "--where", "tube_index == 0", "-o", out)
    assert r.returncode == 0, r.stderr
    assert out.stat().st_size > 10000
    r = plot("plot_sweep.py", small_sweep_file, "peak_force_N", "--table", "impacts", "--x", "K", "-o", tmp_path / "i.png")
    assert r.returncode == 0, r.stderr
    r = plot("plot_sweep.py", small_sweep_file, "no_such_column")
    assert r.returncode == 2 and r.stderr.count("\n") == 1 and "no column" in r.stderr


def test_figure_scripts_refuse_a_table_they_do_not_fit(small_sweep_file):
    for script in ("plot_fig7.py", "plot_fig6.py"):
        r = plot(script, small_sweep_file)
        assert r.returncode == 2, script
        assert r.stderr.count("\n") == 1 and "plot_sweep.py" in r.stderr, r.stderr
