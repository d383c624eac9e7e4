#!/usr/bin/env bash
# Scheduler overhead against the number of ranks: a sweep of 10000 very short points (about
# 0.15 ms each) on 1, 2, 4 and 8 single-threaded ranks, oversubscribed beyond the 2 cores.
# Launch time (a one-point sweep on as many ranks) is measured and subtracted.
# usage: tools/bench_scheduler.sh [SWEEP.json]
set -euo pipefail
cd "$(dirname "$0")/.."
cfg=${1:-configs/bench/tiny_points.json}
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMP_NUM_THREADS=1
out=$(mktemp -d)
one="$out/one.json"
/usr/bin/python3 -c "import json,sys; c=json.load(open(sys.argv[1])); c['axes'][0]['num']=1; json.dump(c, open(sys.argv[2],'w'))" "$cfg" "$one"
now() { date +%s.%N; }
cores=$(nproc --all)  # plain nproc honours OMP_NUM_THREADS
printf '%-7s %8s %9s %10s %15s\n' ranks wall_s launch_s ideal_s overhead_us/pt
work=""
for n in 1 2 4 8; do
  s=$(now); mpirun -n "$n" --oversubscribe build/hxtube sweep "$one" --out "$out/o$n.h5" --force -q; e=$(now)
  launch=$(awk -v a="$s" -v b="$e" 'BEGIN { print b - a }')
  s=$(now); mpirun -n "$n" --oversubscribe build/hxtube sweep "$cfg" --out "$out/r$n.h5" --force -q; e=$(now)
  # The work itself: the points' compute time on one rank (oversubscribed ranks' point times
  # include time sliced away, so they are not used).
  if [ -z "$work" ]; then
    work=$(build/hxtube query "$out/r$n.h5" --select wall_time_s --format csv | awk 'NR > 1 { c += $1 } END { print c }')
  fi
  points=$(build/hxtube query "$out/r$n.h5" --select point_id --format csv | awk 'NR > 1 { k++ } END { print k }')
  awk -v a="$s" -v b="$e" -v n="$n" -v L="$launch" -v cores="$cores" -v W="$work" -v k="$points" 'BEGIN {
      p = (n < cores) ? n : cores; ideal = W / p;
      printf "%-7s %8.3f %9.3f %10.3f %15.1f\n", n, b - a, L, ideal, ((b - a) - L - ideal) / k * 1e6 }'
done
rm -rf "$out"
