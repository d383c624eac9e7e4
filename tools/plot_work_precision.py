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
        freq = case["name"].startswith("frequency")
        keys = [("zeta", "-o")] if freq else [("peak_normal", "-o"), ("wear", "--s")]
        for i, scheme in enumerate(sorted({p["scheme"] for p in case["points"]})):
            for key, style in keys:
                pts = [p for p in case["points"] if p["scheme"] == scheme and p[key]]
                ax.loglog([p["cpu_s"] for p in pts], [p[key] for p in pts], style, ms=3.5, color=f"C{i}",
                          label=f"{scheme}, {key.replace('_', ' ')}")
        ax.axhline(1e-4, color="k", ls=":", lw=0.8)
        ax.set_xlabel("CPU time (s), min of repeats")
        ax.set_ylabel("relative error")
        ax.set_title(case["name"])
        ax.grid(alpha=0.3, which="both")
        ax.legend(fontsize=8)
    def speedup(key):
        if data.get(key) is not None:
            return f"{data[key]:.3g}x"
        lb = data.get(key + "_lower_bound")
        return f"> {lb:.3g}x (paper's scheme does not reach 1e-4)" if lb is not None else "not reached"
    fig.suptitle(f"work-precision; paper's scheme / best at 1e-4 in Case 1: peak Fn {speedup('speedup_at_1e-4')}, "
                 f"wear {speedup('speedup_at_1e-4_wear')}", fontsize=10)
    fig.tight_layout()
    fig.savefig(a.out, dpi=130)
    print(a.out)


if __name__ == "__main__":
    main()
