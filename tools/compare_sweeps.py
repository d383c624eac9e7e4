#!/usr/bin/python3
"""Compare an upward and a downward stepped sine of one sweep, point by point: the largest
amplitude difference at the frequencies both ran (relative to the peak), the frequencies where
they differ by more than 10 % (the hysteresis range between a branch's folds, or none), and
zeta from each (docs/RESULTS.md, "Does the response fold?")."""
import argparse

import h5py
import numpy as np


def curves(path):
    with h5py.File(path, "r") as f:
        points = f["points"][()]
        table = f["frequency_response"][()]
    return points, {pid: table[table["point_id"] == pid] for pid in points["point_id"]}


def main():
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("upward")
    ap.add_argument("downward")
    args = ap.parse_args()
    up_points, up = curves(args.upward)
    down_points, down = curves(args.downward)
    names = list(up_points.dtype.names)
    swept = names[names.index("tube_index") + 1:names.index("resonant_frequency_Hz")]
    print("point " + " ".join(swept) + " | max |a_up - a_down| / peak | differ by > 10 % | zeta up, down")
    for pu, pd in zip(up_points, down_points):
        cu, cd = up[pu["point_id"]], down[pd["point_id"]]
        f, iu, idown = np.intersect1d(cu["frequency_Hz"], cd["frequency_Hz"], return_indices=True)
        au, ad = cu["amplitude_m"][iu], cd["amplitude_m"][idown]
        diff = np.max(np.abs(au - ad)) / max(au.max(), ad.max())
        apart = f[np.abs(au - ad) > 0.1 * np.maximum(au, ad)]
        where = f"{apart.min():.2f} to {apart.max():.2f} Hz" if apart.size else "nowhere"
        print(f"{pu['point_id']:5d} " + " ".join(f"{pu[n]:.4g}" for n in swept)
              + f" | {diff:.1e} ({f.size} frequencies) | {where} | {pu['zeta']:.4f}, {pd['zeta']:.4f}")


if __name__ == "__main__":
    main()
