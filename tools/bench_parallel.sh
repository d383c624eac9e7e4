#!/usr/bin/env bash
# Throughput of the Fig. 7 sweep on 1 and 2 threads and on 1 and 2 single-threaded MPI ranks,
# measured side by side in one run. usage: tools/bench_parallel.sh [SWEEP.json]
set -euo pipefail
cd "$(dirname "$0")/.."
cfg=${1:-configs/fig7.json}
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
out=$(mktemp -d)
t() { local s e; s=$(date +%s.%N); "$@" > /dev/null 2>&1; e=$(date +%s.%N); awk -v a="$s" -v b="$e" 'BEGIN { print b - a }'; }
t1=$(t build/hxtube sweep "$cfg" --out "$out/a.h5" --force -q --threads 1)
t2=$(t build/hxtube sweep "$cfg" --out "$out/b.h5" --force -q --threads 2)
r1=$(OMP_NUM_THREADS=1 t mpirun -n 1 --oversubscribe build/hxtube sweep "$cfg" --out "$out/c.h5" --force -q)
r2=$(OMP_NUM_THREADS=1 t mpirun -n 2 --oversubscribe build/hxtube sweep "$cfg" --out "$out/d.h5" --force -q)
printf '1 thread   %8.2f s\n2 threads  %8.2f s   throughput x%.2f\n' "$t1" "$t2" "$(awk -v a="$t1" -v b="$t2" 'BEGIN { print a / b }')"
printf '1 rank     %8.2f s\n2 ranks    %8.2f s   throughput x%.2f\n' "$r1" "$r2" "$(awk -v a="$r1" -v b="$r2" 'BEGIN { print a / b }')"
rm -rf "$out"
