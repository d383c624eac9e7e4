#!/usr/bin/python3
"""A small design study from Python: peak impact force and wear work rate of the paper's 2-DOF
tube against the support's radial clearance and its contact stiffness, run through the
bindings, read back as xarray, plotted.

    PYTHONPATH=build/python /usr/bin/python3 python/examples/clearance_study.py [OUT_DIR]
"""

import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt

import hxtube

out = Path(sys.argv[1] if len(sys.argv) > 1 else ".")
study = {
    "description": "peak force and wear against clearance and contact stiffness (python/examples)",
    "base": {"initial": {"y_m": 0.17e-3, "vz_m_per_s": 0.34}, "integration": {"duration_s": 0.02}},
    "axes": [{"path": "/support/clearance_m", "start": 0.2e-3, "stop": 0.45e-3, "num": 6},
             {"path": "/support/K_N_per_m", "values": [1e6, 1e7, 1e8], "name": "K"}],
    "analyses": {"transient": {}},
}
df = hxtube.sweep(study, out=out / "clearance_study.h5", force=True)
print(f"{df.attrs['sweep']['points']} points in {df.attrs['sweep']['wall_time_s']:.2f} s, "
      f"{(df.status != 'ok').sum()} failed")
ds = hxtube.to_xarray(out / "clearance_study.h5")

fig, axes = plt.subplots(1, 2, figsize=(9, 3.6), constrained_layout=True)
for name, ax in zip(["max_normal_force_N", "wear_work_rate_W"], axes):
    for K in ds.K.values:
        line = ds[name].sel(K=K)
        ax.plot(ds.clearance_m * 1e3, line, marker="o", label=f"K = {K:.0e} N/m")
    ax.set_xlabel("radial clearance Cr (mm)")
    ax.set_ylabel(f"{name} ({ds[name].attrs['units']})")
    ax.grid(alpha=0.3)
axes[0].legend()
fig.savefig(out / "clearance_study.png", dpi=120)
print(f"wrote {out / 'clearance_study.png'}")
