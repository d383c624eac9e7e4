#!/usr/bin/python3
"""Fig. 11/12-style pictures of one `hxtube run` file.

(a) trajectory with the clearance, incline and roughness circles (Cr, Cr - hs, Cr - hs - hr),
    the tube centre and the tube wall (centre minus wall deflection along the normal);
(b) normal and tangential force against time (Fn > 0 is suction);
(c) normal force against radial displacement.

For a finite-element tube (Fig. 13), --support picks the loose support (default 0).

usage: /usr/bin/python3 tools/plot_run.py RUN.h5 [-o OUT.png] [--t-end SECONDS] [--title T] [--support N]
"""
import argparse
import json
import math

import h5py
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("run")
    ap.add_argument("-o", "--out", default=None)
    ap.add_argument("--t-end", type=float, default=None, help="plot only t <= T (s)")
    ap.add_argument("--title", default=None)
    ap.add_argument("--support", type=int, default=0)
    a = ap.parse_args()

    with h5py.File(a.run, "r") as f:
        cfg = json.loads(f.attrs["config_json"])
        fe = "supports" in f
        group = f"supports/{a.support}/history" if fe else "history"
        h = {k: f[group][k][()] for k in f[group]}
    # A support of a list takes the keys it does not set from `support` (docs/CONFIG.md).
    s = {**cfg["support"], **cfg["supports"][a.support]} if fe else cfg["support"]
    Cr = s["clearance_m"]
    hs = 0.5 * s["length_over_diameter"] * s["hole_diameter_m"] * math.tan(math.radians(s["inclination_deg"]))
    hr = s["roughness_m"]
    keep = h["t"] <= a.t_end if a.t_end else np.ones_like(h["t"], dtype=bool)
    h = {k: v[keep] for k, v in h.items()}
    bars = s.get("type") == "flat_bar"
    mm = 1e3
    # n: from the support centre toward the nearer wall; e: the distance along it.
    if bars:
        m = np.array([math.cos(math.radians(s["bar_normal_deg"])), math.sin(math.radians(s["bar_normal_deg"]))])
        d = h["y"] * m[0] + h["z"] * m[1]
        e = np.abs(d)
        ny, nz = np.sign(d) * m[0], np.sign(d) * m[1]
    else:
        e = np.hypot(h["y"], h["z"])
        safe = np.where(e > 0, e, 1.0)
        ny, nz = h["y"] / safe, h["z"] / safe
    wall_y, wall_z = h["y"] - h["Xw"] * ny, h["z"] - h["Xw"] * nz

    fig, ax = plt.subplots(1, 3, figsize=(16, 5.2))
    th = np.linspace(0, 2 * np.pi, 400)
    reach = 1.1 * max(Cr, np.abs(h["y"]).max(), np.abs(h["z"]).max())
    for r, style, label in ((Cr, "-", "clearance $C_r$"), (Cr - hs, "--", "incline $C_r-h_s$"),
                            (Cr - hs - hr, ":", "roughness $C_r-h_s-h_r$")):
        if bars:  # the two bars' faces, normal m, at +-r
            for side in (1, -1):
                c = side * r * m
                ax[0].plot((c[0] - reach * m[1] * np.array([-1, 1])) * mm, (c[1] + reach * m[0] * np.array([-1, 1])) * mm,
                           "k" + style, lw=0.8, label=label if side == 1 else None)
        else:
            ax[0].plot(r * mm * np.cos(th), r * mm * np.sin(th), "k" + style, lw=0.8, label=label)
    ax[0].plot(h["y"] * mm, h["z"] * mm, "-.", color="tab:blue", lw=0.8, label="tube centre")
    ax[0].plot(wall_y * mm, wall_z * mm, "-", color="tab:red", lw=0.8, label="tube wall")
    ax[0].set_xlim(-reach * mm, reach * mm)
    ax[0].set_ylim(-reach * mm, reach * mm)
    ax[0].set_aspect("equal")
    ax[0].set_xlabel("Y (mm)")
    ax[0].set_ylabel("Z (mm)")
    ax[0].legend(fontsize=7, loc="lower left")
    ax[0].set_title("(a) trajectory")

    ax[1].plot(h["t"] * 1e3, h["Fn"], "-", lw=0.9, label="normal force $F_n$")
    ax[1].plot(h["t"] * 1e3, h["Ft"], "-.", lw=0.9, label="tangential force $F_t$")
    if "Fa" in h and np.abs(h["Fa"]).max() > 0:
        ax[1].plot(h["t"] * 1e3, h["Fa"], ":", lw=0.9, label="axial friction $F_a$")
    ax[1].set_xlabel("t (ms)")
    ax[1].set_ylabel("force (N)")
    ax[1].legend(fontsize=8)
    ax[1].set_title("(b) force history ($F_n>0$: suction)")

    ax[2].plot(e * mm, h["Fn"], "-", lw=0.8)
    for r, style in ((Cr, "-"), (Cr - hs, "--"), (Cr - hs - hr, ":")):
        ax[2].axvline(r * mm, color="k", ls=style, lw=0.6)
    # From the roughness band's inside to the data's reach: a deep excursion stays in the frame.
    lo = min(Cr - 6 * (hs + hr), np.quantile(e, 0.5))
    hi = max(Cr + hr, e.max())
    ax[2].set_xlim(lo * mm, (hi + 0.03 * (hi - lo)) * mm)
    ax[2].set_xlabel("distance toward the wall e (mm)" if bars else "radial displacement e (mm)")
    ax[2].set_ylabel("normal force (N)")
    ax[2].set_title("(c) normal force against displacement")
    if a.title:
        fig.suptitle(a.title)
    fig.tight_layout()
    out = a.out or a.run.rsplit(".", 1)[0] + ".png"
    fig.savefig(out, dpi=130)
    print(out)


if __name__ == "__main__":
    main()
