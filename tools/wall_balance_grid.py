#!/usr/bin/python3
"""Random transient grid over clearance, K, beta, friction, force and viscosity: counts the
failures by reason and, for each, the state where it failed (docs/STABILITY.md, "A wall left
behind"). Usage: tools/wall_balance_grid.py [--n 300] [--seed 1] [--scheme dopri5_events]"""
import argparse
import collections
import json
import math
import pathlib
import random
import subprocess
import tempfile

import h5py

ROOT = pathlib.Path(__file__).resolve().parent.parent


def draw(rng):
    return {
        "clearance_m": rng.uniform(0.05e-3, 0.5e-3),
        "K_N_per_m": 10 ** rng.uniform(5, 8),
        "beta_s_per_m": rng.uniform(0, 2),
        "mu0": rng.uniform(0, 1),
        "force_N": rng.uniform(0, 1000),
        "frequency_Hz": rng.uniform(20, 300),
        "viscosity_Pa_s": 10 ** rng.uniform(-4, -1),
    }


def config(p, scheme):
    integration = {"duration_s": 0.02, "scheme": scheme}
    if scheme.startswith("rk4"):  # the step the config validation asks for, at most 1 us
        integration["dt_s"] = min(1e-6, 0.4 / math.sqrt((69000 + p["K_N_per_m"]) / 0.24))
    return {
        "support": {"clearance_m": p["clearance_m"], "K_N_per_m": p["K_N_per_m"],
                    "beta_s_per_m": p["beta_s_per_m"], "friction": {"mu0": p["mu0"]}},
        "fluid": {"viscosity_Pa_s": p["viscosity_Pa_s"]},
        "excitation": [{"direction": "z", "amplitude_N": p["force_N"], "frequency_Hz": p["frequency_Hz"]}],
        "integration": integration,
        "output": {"history_every": 1},
    }


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--n", type=int, default=300)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--scheme", default="dopri5_events")
    ap.add_argument("--hxtube", default=str(ROOT / "build" / "hxtube"))
    a = ap.parse_args()
    rng = random.Random(a.seed)
    reasons = collections.Counter()
    with tempfile.TemporaryDirectory() as tmp:
        cfg, out = pathlib.Path(tmp, "point.json"), pathlib.Path(tmp, "point.h5")
        for i in range(a.n):
            p = draw(rng)
            cfg.write_text(json.dumps(config(p, a.scheme)))
            run = subprocess.run([a.hxtube, "run", str(cfg), "--json", "--force", "-o", str(out)], capture_output=True, text=True)
            s = json.loads(run.stdout)
            if s["status"] == "ok":
                continue
            reasons[s["failure"]] += 1
            with h5py.File(out) as f:
                h = {k: f["history"][k][-1] for k in ("y", "z", "vy", "vz", "Xw", "hx")}
            e = math.hypot(h["y"], h["z"])
            vn = (h["y"] * h["vy"] + h["z"] * h["vz"]) / e
            Cr, beta = p["clearance_m"], p["beta_s_per_m"]
            recovery = -vn * 1.5 * beta if beta > 0 else math.inf
            print(f"point {i}: K {p['K_N_per_m']:.3g} N/m, force {p['force_N']:.0f} N, beta {beta:.2f}: "
                  f"hx/(2 Cr) {h['hx'] / (2 * Cr):.4f}, Xw/Cr {h['Xw'] / Cr:.1f}, "
                  f"leaving speed x 1.5 beta {recovery:.2f} ({s['failure'].split(':')[0].split('(')[0].strip()})")
    print(f"{sum(reasons.values())} of {a.n} failed ({a.scheme})")
    for why, count in reasons.most_common():
        print(f"  {count} x {why}")


if __name__ == "__main__":
    main()
