#!/usr/bin/python3
"""Any column of a sweep results file against any swept parameter, one curve per value of
another: the quick look at a sweep that has no figure script of its own. Labels come from the
columns' declared units and descriptions; extra tables (``--table``) are joined with /points by
point_id, so their rows plot against the swept parameters too.

examples:
  /usr/bin/python3 tools/plot_sweep.py tw.h5 wear_work_rate_W --x scale --by clearance_m --logy
  /usr/bin/python3 tools/plot_sweep.py ms.h5 wear_work_rate_W --table supports --x clearance_m --by support_index
  /usr/bin/python3 tools/plot_sweep.py tw.h5 psd_z_m2_per_Hz --table random_spectra --x frequency_Hz --where "point_id == 11" --logy

usage: /usr/bin/python3 tools/plot_sweep.py RESULTS.h5 COLUMN [--x X] [--by BY] [--table T] [--where EXPR]
       [--logx] [--logy] [-o OUT.png]
"""
import argparse
import pathlib
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parents[1] / "python"))
sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
import hxtube  # noqa: E402
from plot_labels import label  # noqa: E402


def fail(message: str):
    print(f"plot_sweep: {message}", file=sys.stderr)
    sys.exit(2)


def joined_table(path: str, table: str):
    """The table with the /points columns it lacks (by point_id), and their units and descriptions."""
    points = hxtube.read_points(path)
    if table == "points":
        return points, points.attrs["units"], points.attrs["descriptions"]
    try:
        t = hxtube.read_table(path, table)
    except KeyError as e:
        fail(str(e).strip("'\""))
    units, descriptions = dict(t.attrs["units"]), dict(t.attrs["descriptions"])
    extra = [c for c in points.columns if c not in t.columns]
    t = t.merge(points[["point_id"] + extra], on="point_id", how="left")
    for c in extra:
        units[c], descriptions[c] = points.attrs["units"][c], points.attrs["descriptions"][c]
    return t, units, descriptions


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("results")
    ap.add_argument("column", help="the column to plot")
    ap.add_argument("--x", help="the column along the axis (default: the first swept parameter)")
    ap.add_argument("--by", help="one curve per value of this column (default: the next swept parameter, if any)")
    ap.add_argument("--table", default="points")
    ap.add_argument("--where", help="a pandas query on the rows, e.g. \"status == 'ok' and support_index == 1\"")
    ap.add_argument("--logx", action="store_true")
    ap.add_argument("--logy", action="store_true")
    ap.add_argument("-o", "--out")
    a = ap.parse_args()

    params = hxtube.parameter_columns(a.results)
    t, units, descriptions = joined_table(a.results, a.table)
    x = a.x or (params[0] if params else "point_id")
    by = a.by if a.by is not None else next((p for p in params if p != x), None)
    for name, what in ((a.column, "COLUMN"), (x, "--x"), (by, "--by")):
        if name is not None and name not in t.columns:
            fail(f"{what}: no column \"{name}\" in /{a.table}; columns are: {', '.join(t.columns)}")
        if name is not None and t[name].dtype == object:
            fail(f"{what}: \"{name}\" is a text column; plot a numeric one")
    if a.where:
        t = t.query(a.where)
    if t.empty:
        fail("no rows to plot")

    ylabel, yf = label(a.column, units[a.column], descriptions[a.column], t[a.column])
    xlabel, xf = label(x, units[x], descriptions[x], t[x])
    fig, ax = plt.subplots(figsize=(7, 4.8))
    groups = [(None, t)] if by is None else list(t.groupby(by, sort=True))
    colours = plt.cm.viridis(np.linspace(0, 0.9, max(len(groups), 1)))
    if by is not None:
        bylabel, byf = label(by, units[by], descriptions[by], t[by])
    for (value, g), colour in zip(groups, colours):
        g = g.sort_values(x)
        text = None if by is None else f"{value / byf:.4g}"
        ax.plot(g[x] / xf, g[a.column] / yf, "-o", ms=3, color=colour, label=text)
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)
    if a.logx:
        ax.set_xscale("log")
    if a.logy:
        ax.set_yscale("log")
    ax.grid(alpha=0.3)
    if by is not None:
        ax.legend(title=bylabel, fontsize=8, title_fontsize=8)
    ax.set_title(pathlib.Path(a.results).name + ("" if a.table == "points" else f": /{a.table}"))
    fig.tight_layout()
    out = a.out or a.results.rsplit(".", 1)[0] + f"_{a.column}.png"
    fig.savefig(out, dpi=130)
    print(out)


if __name__ == "__main__":
    main()
