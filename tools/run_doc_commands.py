#!/usr/bin/python3
"""Runs every shell and Python block of README.md and the pages under docs/ as written, on
cut-down configs, and fails on any non-zero exit: the documented commands are the ones that work.

Each ```sh block runs as one bash script (`set -eo pipefail`), each ```python block as one
Python script (/usr/bin/python3, the package from build/python), a page's blocks in their order
in a fresh folder of the page's own (as a reader follows one page), which holds build/, tools/
and python/ of this tree (linked) and configs/ cut down (every run short, every axis to its two
ends and middle (a fit needs three), random responses to a second of batches; the keys and
their meaning unchanged). A block that cannot run here says so in the docs, on the line
before it: `<!-- docs: not run (REASON) -->` (a cluster's sbatch, the CI's own test command,
timing benchmarks); the runner lists those with their reasons.

usage: /usr/bin/python3 tools/run_doc_commands.py [--keep DIR] [--only FILE ...]
"""
import argparse
import json
import os
import pathlib
import re
import shutil
import subprocess
import sys
import tempfile
import time

ROOT = pathlib.Path(__file__).resolve().parents[1]
BLOCK = re.compile(r"(?:<!-- docs: not run \((?P<reason>[^)]*)\) -->\n)?```(?P<lang>sh|python)\n(?P<body>.*?)```", re.S)
RUN_S = 0.02            # a run's duration at most
RANDOM_BATCHES = 4      # a random response's batches
RANDOM_BATCH_S = 0.25


def cut_run(run: dict) -> None:
    """A run config shortened: duration at most RUN_S, the metrics window inside it."""
    integ = run.setdefault("integration", {})
    duration = min(integ.get("duration_s", 0.1), RUN_S)
    integ["duration_s"] = duration
    metrics = run.get("metrics", {})
    if metrics.get("window_start_s", 0) >= duration:
        metrics["window_start_s"] = duration / 2


def cut_sweep(doc: dict) -> None:
    """A sweep config cut to its axes' ends and middle, short runs and the least of each analysis."""
    if "base" in doc:
        cut_run(doc["base"])
    for axis in doc.get("axes", []):
        if "values" in axis and len(axis["values"]) > 3:
            v = axis["values"]
            axis["values"] = [v[0], v[len(v) // 2], v[-1]]
        if "num" in axis:
            axis["num"] = min(axis["num"], 3)
    if "samples" in doc:
        doc["samples"] = min(doc["samples"], 4)
    analyses = doc.get("analyses", {})
    rr = analyses.get("random_response")
    if rr is not None:
        rr["min_batches"] = RANDOM_BATCHES
        rr["batch_s"] = min(rr.get("batch_s", 1.0), RANDOM_BATCH_S)
        rr["transient_s"] = min(rr.get("transient_s", 1.0), 0.1)
        rr["max_duration_s"] = rr["transient_s"] + RANDOM_BATCHES * rr["batch_s"]
    fr = analyses.get("frequency_response")
    if fr is not None:
        fr["num"] = min(fr.get("num", 5), 5)
        if fr.get("method", "shooting") == "stepped_sine":
            fr["refine_levels"] = 0


def scratch_tree(where: pathlib.Path) -> None:
    for name in ("build", "tools", "python", "tests"):
        (where / name).symlink_to(ROOT / name)
    (where / "docs" / "figures").mkdir(parents=True)
    shutil.copytree(ROOT / "configs", where / "configs")
    for path in (where / "configs").rglob("*.json"):
        doc = json.loads(path.read_text())
        sweep = any(k in doc for k in ("base", "base_config", "axes", "tubes", "analyses"))
        cut_sweep(doc) if sweep else cut_run(doc)
        path.write_text(json.dumps(doc, indent=1))


def blocks(files):
    for f in files:
        text = f.read_text()
        for m in BLOCK.finditer(text):
            line = text.count("\n", 0, m.start("body"))
            yield f.relative_to(ROOT), line, m.group("reason"), m.group("lang"), m.group("body")


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--keep", help="run in this (new) folder and keep it")
    ap.add_argument("--only", nargs="*", help="these files (default: README.md and every page under docs/)")
    a = ap.parse_args()
    files = [ROOT / f for f in a.only] if a.only else [ROOT / "README.md", *sorted((ROOT / "docs").rglob("*.md"))]
    top = pathlib.Path(a.keep) if a.keep else pathlib.Path(tempfile.mkdtemp(prefix="hxtube_docs_"))
    top.mkdir(parents=True, exist_ok=True)
    env = {**os.environ, "OMPI_ALLOW_RUN_AS_ROOT": "1", "OMPI_ALLOW_RUN_AS_ROOT_CONFIRM": "1",
           "OMPI_MCA_rmaps_base_oversubscribe": "1", "PYTHONPATH": str(ROOT / "build" / "python")}
    failed, skipped, ran = [], [], 0
    for f, line, reason, lang, body in blocks(files):
        where_text = f"{f}:{line}"
        where = top / str(f).replace("/", "_")
        if not where.exists():
            where.mkdir()
            scratch_tree(where)
        if reason:
            skipped.append(f"{where_text}: {reason}")
            continue
        start = time.perf_counter()
        command = ["bash", "-eo", "pipefail", "-c", body] if lang == "sh" else ["/usr/bin/python3", "-c", body]
        r = subprocess.run(command, cwd=where, env=env, capture_output=True, text=True, timeout=600)
        ran += 1
        took = time.perf_counter() - start
        print(f"{'ok  ' if r.returncode == 0 else 'FAIL'} {where_text} ({took:.1f} s)", flush=True)
        if r.returncode != 0:
            failed.append(where_text)
            print("  " + "\n  ".join((body.strip() + "\n--- exit " + str(r.returncode) + "\n" +
                                      (r.stdout + r.stderr)[-3000:]).splitlines()), flush=True)
    for s in skipped:
        print(f"not run {s}")
    print(f"{ran} blocks run, {len(failed)} failed, {len(skipped)} not run (their reasons above); in {top}")
    if not a.keep:
        shutil.rmtree(top, ignore_errors=True)
    sys.exit(1 if failed else 0)


if __name__ == "__main__":
    main()
