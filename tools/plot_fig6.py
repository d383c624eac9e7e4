#!/usr/bin/python3
"""Fig. 6-style frequency response curves from an `hxtube sweep` file with the
frequency_response analysis: amplitude against excitation frequency, one curve per point,
labelled by its tube and swept parameters, with the half-power damping ratio of eq. (22). A
curve from the shooting method is drawn along its branch, its unstable orbits (Floquet) dashed.

usage: /usr/bin/python3 tools/plot_fig6.py RESULTS.h5 [-o OUT.png]
"""
import argparse
import json
import pathlib
import sys

import h5py
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
from plot_labels import scale, words  # noqa: E402


def point_label(p, names, params) -> str:
    """A point by its tube (of several) and swept parameters: "clearance 190 µm, amplitude 0.4 N"."""
    parts = [names[p["tube_index"]]] if len(names) > 1 and names[p["tube_index"]] else []
    for c in params:
        factor, unit = scale(c["unit"], [p[c["column"]]])
        parts.append(f"{words(c['column'])} {p[c['column']] / factor:.4g}{' ' + unit if unit else ''}")
    return ", ".join(parts) or f"point {p['point_id']}"


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("results")
    ap.add_argument("-o", "--out", default=None)
    a = ap.parse_args()
    with h5py.File(a.results, "r") as f:
        if "frequency_response" not in f or "points" not in f:
            print(f"plot_fig6: {a.results} has no frequency_response table (a sweep with the frequency_response "
                  "analysis); tools/plot_sweep.py plots any column", file=sys.stderr)
            sys.exit(2)
        pts = f["points"][()]
        fr = f["frequency_response"][()]
        names = json.loads(f.attrs["tube_names"])
        params = json.loads(f.attrs["parameter_columns"])
    fig, ax = plt.subplots(figsize=(7, 4.8))
    colours = plt.cm.viridis(np.linspace(0, 0.9, max(len(pts), 1)))
    for i, p in enumerate(pts):
        rows = fr[fr["point_id"] == p["point_id"]]
        zeta = p["zeta"]
        label = f"{point_label(p, names, params)}: $\\zeta$ = {zeta:.4f}, $f_n$ = {p['resonant_frequency_Hz']:.2f} Hz"
        colour = colours[i]
        f_Hz, a_mm = rows["frequency_Hz"], rows["amplitude_m"] * 1e3
        # Runs of equal stability, each joined to the next point so the curve stays whole.
        unstable = rows["stable"] == 0 if "stable" in rows.dtype.names else np.zeros(len(rows), bool)
        start = 0
        for k in range(1, len(rows) + 1):
            if k == len(rows) or unstable[k] != unstable[start]:
                end = min(k + 1, len(rows))
                ax.plot(f_Hz[start:end], a_mm[start:end], "--" if unstable[start] else "-", color=colour,
                        marker=".", ms=3, label=label if start == 0 else None)
                start = k
    if any((fr["stable"] == 0) if "stable" in fr.dtype.names else []):
        ax.plot([], [], "k--", label="unstable orbits (Floquet)")
    ax.set_xlabel("excitation frequency (Hz)")
    ax.set_ylabel("steady amplitude (mm)")
    ax.set_title(f"Frequency response: {pathlib.Path(a.results).name}")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    out = a.out or a.results.rsplit(".", 1)[0] + ".png"
    fig.savefig(out, dpi=130)
    print(out)


if __name__ == "__main__":
    main()
