#!/usr/bin/env bash
# `hxtube modes` time and memory against the number of elements, dense and sparse solvers, on
# Case 3's tube (14 modes): docs/PERFORMANCE.md. The dense solver stops at 600 elements (its
# O(n^3) would take minutes beyond).
set -euo pipefail
cd "$(dirname "$0")/.."
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
printf "%9s %7s %10s %10s %14s\n" elements solver "time (s)" "RSS (MB)" "f14 (Hz)"
for n in 100 300 600 1000 2000; do
  /usr/bin/python3 -c "import json,sys; d=json.load(open('configs/case3.json')); d['tube']['elements']=$n; json.dump(d, sys.stdout)" > "$work/c.json"
  for solver in dense sparse; do
    if [ "$solver" = dense ] && [ "$n" -gt 600 ]; then continue; fi
    /usr/bin/time -f "%e %M" -o "$work/t" build/hxtube modes "$work/c.json" --json --solver "$solver" > "$work/m.json"
    read -r secs kb < "$work/t"
    f=$(/usr/bin/python3 -c "import json; print('%.6f' % json.load(open('$work/m.json'))['modes'][-1]['frequency_Hz'])")
    printf "%9d %7s %10.2f %10.0f %14s\n" "$n" "$solver" "$secs" "$((kb / 1024))" "$f"
  done
done
