#!/usr/bin/python3
"""Fig. 7-style force-response-damping plot from an `hxtube sweep` file whose first swept
parameter is the excitation amplitude: peak steady response and equivalent damping ratio
(eq. 22) against the force. Points whose damping is not measurable (a half-power point outside
the band) are drawn as open markers at the axis floor and listed, never given a made-up value.

usage: /usr/bin/python3 tools/plot_fig7.py RESULTS.h5 [-o OUT.png]
"""
import argparse
import json
import re
import sys

import h5py
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("results")
    ap.add_argument("-o", "--out", default=None)
    a = ap.parse_args()
    with h5py.File(a.results, "r") as f:
        if "points" not in f or "parameter_columns" not in f.attrs:
            sys.exit(f"plot_fig7: {a.results} is not a sweep results file")
        pts = f["points"][()]
        params = json.loads(f.attrs["parameter_columns"])
        clearance = json.loads(f.attrs["config_json"])["base"]["support"]["clearance_m"]
    # The figure is of a force sweep's frequency response: anything else is refused in one line.
    first = params[0]["path"] if params else "(none)"
    if not re.fullmatch(r"/excitation/\d+/amplitude_N", first) or "zeta" not in pts.dtype.names:
        print(f"plot_fig7: {a.results} is not a sweep of an excitation amplitude with the frequency_response analysis "
              f"(its first swept parameter is {first}); tools/plot_sweep.py plots any column", file=sys.stderr)
        sys.exit(2)
    x = params[0]["column"]
    order = np.argsort(pts[x])
    pts = pts[order]
    force = pts[x]
    fig, ax = plt.subplots(figsize=(7, 4.8))
    ax.plot(force, pts["peak_amplitude_m"] * 1e3, "-o", color="tab:blue", label="peak response")
    ax.axhline(clearance * 1e3, color="k", ls=":", lw=0.8, label="clearance $C_r$")
    ax.set_xlabel(f"excitation force amplitude, {first} (N)")
    ax.set_ylabel("peak response (mm)", color="tab:blue")
    ax2 = ax.twinx()
    ok = np.isfinite(pts["zeta"])
    ax2.plot(force[ok], pts["zeta"][ok] * 100, "--^", color="tab:red", label="damping ratio")
    if (~ok).any():
        ax2.plot(force[~ok], np.zeros((~ok).sum()), "^", mfc="none", color="tab:red", label="not measurable in band")
    ax2.axhspan(0.7, 6.0, color="tab:red", alpha=0.07, label="paper: 0.7-6 %")
    ax2.set_ylabel("equivalent damping ratio (%)", color="tab:red")
    ax2.set_ylim(bottom=0)
    lines = ax.get_legend_handles_labels()
    lines2 = ax2.get_legend_handles_labels()
    ax.legend(lines[0] + lines2[0], lines[1] + lines2[1], fontsize=8, loc="center right")
    ax.set_title("Force-response-damping relationship (Fig. 7)")
    fig.tight_layout()
    out = a.out or a.results.rsplit(".", 1)[0] + ".png"
    fig.savefig(out, dpi=130)
    print(out)


if __name__ == "__main__":
    main()
