#!/usr/bin/python3
"""Fig. 9 and Fig. 10 from an `hxtube sweep` file with the model_ratio analysis over L/D.

Fig. 9: the short-length (eq. 1) and finite-length (eq. 23) normal film forces along the motion
and their ratio, at the L/D nearest --ld (needs model_ratio.history_every > 0).
Fig. 10: the mean ratio against L/D, the least-squares fit 1 + b x + c x^2 (as `hxtube fit-fmod`)
and the paper's 1 + 0.0037 x + 0.43 x^2.

usage: /usr/bin/python3 tools/plot_fig10.py RESULTS.h5 [--ld 1.0] [-o PREFIX]
writes PREFIX_fig9.png and PREFIX_fig10.png
"""
import argparse

import h5py
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("results")
    ap.add_argument("--ld", type=float, default=1.0)
    ap.add_argument("-o", "--out", default=None, help="output prefix")
    a = ap.parse_args()
    prefix = a.out or a.results.rsplit(".", 1)[0]
    with h5py.File(a.results, "r") as f:
        pts = f["points"][()]
        hist = f["model_ratio_history"][()] if "model_ratio_history" in f else None
    ok = (pts["status"] == b"ok") & np.isfinite(pts["model_ratio_mean"])
    pts = pts[ok]
    x, y = pts["length_over_diameter"], pts["model_ratio_mean"]

    if hist is not None:
        p = pts[np.argmin(np.abs(x - a.ld))]
        h = hist[hist["point_id"] == p["point_id"]]
        fig, ax = plt.subplots(figsize=(7, 4.6))
        ax.plot(h["t_s"] * 1e3, h["short_N"], "-", label="short model, eq. (1)")
        ax.plot(h["t_s"] * 1e3, h["finite_N"], "--", label="finite model, eq. (23)")
        ax.set_xlabel("t (ms)")
        ax.set_ylabel("normal film force (N)")
        ax2 = ax.twinx()
        big = np.abs(h["finite_N"]) >= 0.1 * np.abs(h["finite_N"]).max()
        ratio = np.where(big, h["short_N"] / np.where(h["finite_N"] != 0, h["finite_N"], 1), np.nan)
        ax2.plot(h["t_s"] * 1e3, ratio, ":", color="k", label="ratio (where |finite| >= 10 % of peak)")
        ax2.set_ylabel("ratio short / finite")
        ax2.set_ylim(0, 2 * np.nanmax(ratio))
        l1, l2 = ax.get_legend_handles_labels(), ax2.get_legend_handles_labels()
        ax.legend(l1[0] + l2[0], l1[1] + l2[1], fontsize=8, loc="upper right")
        ax.set_title(f"Fig. 9: L/D = {p['length_over_diameter']:g}, mean ratio {p['model_ratio_mean']:.3f} (paper 1.45 at L/D = 1)")
        fig.tight_layout()
        fig.savefig(prefix + "_fig9.png", dpi=130)
        print(prefix + "_fig9.png")

    A = np.column_stack([x, x * x])
    b, c = np.linalg.lstsq(A, y - 1, rcond=None)[0]
    xs = np.linspace(0, x.max(), 200)
    fig, ax = plt.subplots(figsize=(7, 4.6))
    ax.plot(x, y, "-o", ms=4, label="computed mean ratio")
    ax.plot(xs, 1 + b * xs + c * xs * xs, "-", lw=0.8, label=f"fit 1 {b:+.4f} x {c:+.4f} x$^2$")
    ax.plot(xs, 1 + 0.0037 * xs + 0.43 * xs * xs, ":", color="k", label="paper: 1 + 0.0037 x + 0.43 x$^2$")
    ax.set_xlabel("L/D")
    ax.set_ylabel("mean ratio short / finite = 1 / F$_{mod}$")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    ax.set_title("Fig. 10: modification factor for the short model")
    fig.tight_layout()
    fig.savefig(prefix + "_fig10.png", dpi=130)
    print(prefix + "_fig10.png")


if __name__ == "__main__":
    main()
