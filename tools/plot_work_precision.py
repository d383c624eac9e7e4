#!/usr/bin/python3
"""Log-log work-precision plot from `hxtube bench work-precision --json`: error against CPU time,
one curve per scheme, one panel per case (peak normal force for the transient cases, zeta for the
frequency-response one).

usage: build/hxtube bench work-precision --json > wp.json
       /usr/bin/python3 tools/plot_work_precision.py wp.json [-o OUT.png]
"""
import argparse
import json

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("bench_json")
    ap.add_argument("-o", "--out", default="work_precision.png")
    a = ap.parse_args()
    data = json.load(open(a.bench_json))
    cases = data["cases"]
    fig, axes = plt.subplots(1, len(cases), figsize=(5.2 * len(cases), 4.4))
    for ax, case in zip(axes, cases):
        key = "zeta" if case["name"].startswith("frequency") else "peak_normal"
        for scheme in sorted({p["scheme"] for p in case["points"]}):
            pts = [p for p in case["points"] if p["scheme"] == scheme and p[key]]
            ax.loglog([p["cpu_s"] for p in pts], [p[key] for p in pts], "-o", ms=4, label=scheme)
        ax.axhline(1e-4, color="k", ls=":", lw=0.8)
        ax.set_xlabel("CPU time (s), min of repeats")
        ax.set_ylabel(f"relative error, {key.replace('_', ' ')}")
        ax.set_title(case["name"])
        ax.grid(alpha=0.3, which="both")
        ax.legend(fontsize=8)
    sp = data["speedup_at_1e-4"]
    sp = "not reached by both schemes" if sp is None else f"{sp:.3g}"
    fig.suptitle(f"work-precision; speedup at 1e-4 (Case 1 peak Fn): {sp}")
    fig.tight_layout()
    fig.savefig(a.out, dpi=130)
    print(a.out)


if __name__ == "__main__":
    main()
