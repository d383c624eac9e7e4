#!/usr/bin/env bash
# tools/slurm_sweep.sh as Slurm runs it: a copy in a spool folder, started in another folder than
# the submit folder, under stand-ins for srun and scontrol that record how they were called.
# Checks: the binary and the relative paths are found, srun gets --cpus-per-task and --mpi (and
# SRUN_CPUS_PER_TASK is exported, which Slurm >= 22.05 needs), --resume follows the journal,
# --mpi mpirun uses mpirun, and the script runs under set -u with no resume argument. Then the
# array-job script and `hxtube merge`.
set -euo pipefail
bin=$(cd "$(dirname "$1")" && pwd)/$(basename "$1")
repo=$(cd "$(dirname "$0")/.." && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
mkdir -p "$work/spool" "$work/submit" "$work/fake" "$work/elsewhere"
cp "$repo/tools/slurm_sweep.sh" "$work/spool/slurm_script"
cat > "$work/submit/s.json" <<'JSON'
{"base": {"initial": {"y_m": 0.1e-3, "vz_m_per_s": 0.1}, "integration": {"duration_s": 2e-4}},
 "axes": [{"path": "/support/K_N_per_m", "values": [1e6, 1e7]}], "analyses": {"transient": {}}}
JSON
cat > "$work/fake/srun" <<'SH'
#!/usr/bin/env bash
echo "srun $* SRUN_CPUS_PER_TASK=${SRUN_CPUS_PER_TASK:-unset} OMP_NUM_THREADS=$OMP_NUM_THREADS" >> "$CALLS"
while [ "${1#-}" != "$1" ]; do shift; done  # drop srun's options; run the command as one task
exec "$@"
SH
cat > "$work/fake/mpirun" <<'SH'
#!/usr/bin/env bash
echo "mpirun $*" >> "$CALLS"
while [ "${1#-}" != "$1" ]; do case $1 in -n|--map-by|-x) shift 2 ;; *) shift ;; esac; done
exec "$@"
SH
cat > "$work/fake/scontrol" <<SH
#!/usr/bin/env bash
echo "   Command=$repo/tools/slurm_sweep.sh $work/submit/s.json out.h5"
SH
chmod +x "$work/fake/"*
export PATH="$work/fake:$PATH" CALLS="$work/calls" SLURM_JOB_ID=7 SLURM_SUBMIT_DIR="$work/submit" SLURM_CPUS_PER_TASK=2
export SLURM_NTASKS=1 SLURM_NTASKS_PER_NODE=1 HXTUBE_BIN="$bin"
fail() { echo "FAIL: $*" >&2; cat "$CALLS" >&2 || true; exit 1; }

cd "$work/elsewhere"
bash "$work/spool/slurm_script" s.json out.h5 > /dev/null 2>&1 || fail "the script failed"
[ -f "$work/submit/out.h5" ] || fail "no results in the submit folder"
grep -q -- "--mpi=pmix --cpus-per-task=2" "$CALLS" || fail "srun without --mpi and --cpus-per-task"
grep -q "SRUN_CPUS_PER_TASK=2 OMP_NUM_THREADS=2" "$CALLS" || fail "SRUN_CPUS_PER_TASK or OMP_NUM_THREADS not exported"
grep -q -- "--resume" "$CALLS" && fail "--resume without a journal"

# The binary found beside the original script when HXTUBE_BIN is not set (a built checkout).
if [ -x "$repo/build/hxtube" ]; then
  rm -f "$CALLS" "$work/submit/out.h5"
  (unset HXTUBE_BIN; bash "$work/spool/slurm_script" s.json out.h5 > /dev/null 2>&1) || fail "no binary beside the script"
  grep -q "$repo/build/hxtube sweep" "$CALLS" || fail "the binary is not the one beside the script"
fi

# A requeued job finds its journal and resumes; --mpi mpirun uses mpirun.
rm -f "$CALLS"
touch "$work/submit/out.h5.journal"
bash "$work/spool/slurm_script" s.json out.h5 --mpi mpirun > /dev/null 2>&1 || true
grep -q "^mpirun -n 1 --map-by ppr:1:node:PE=2" "$CALLS" || fail "--mpi mpirun did not use mpirun"
grep -q -- "--resume" "$CALLS" || fail "no --resume with a journal"
bash "$work/spool/slurm_script" s.json > /dev/null 2>&1 && fail "a missing argument was accepted"
echo "slurm_sweep.sh: ok"

# The array job: three tasks, each its slice into its own file, merged into the table the whole
# sweep gives (wall times aside); a merge of two slices of three, or of a slice twice, is refused.
cd "$work/elsewhere"
cp "$repo/tools/slurm_array_sweep.sh" "$work/spool/array_script"
for k in 0 1 2; do
  SLURM_ARRAY_TASK_ID=$k SLURM_ARRAY_TASK_COUNT=3 SLURM_ARRAY_TASK_MIN=0 SLURM_ARRAY_TASK_MAX=2 \
    bash "$work/spool/array_script" s.json whole > /dev/null 2>&1 || fail "array task $k failed"
  [ -f "$work/submit/whole.slice-$k-of-3.h5" ] || fail "array task $k wrote no slice in the submit folder"
done
(SLURM_ARRAY_TASK_ID=1 SLURM_ARRAY_TASK_COUNT=2 SLURM_ARRAY_TASK_MIN=1 SLURM_ARRAY_TASK_MAX=2   bash "$work/spool/array_script" s.json whole > /dev/null 2>&1) && fail "an array that does not start at 0 was accepted"
cat > "$work/submit/s3.json" <<'JSON'
{"base": {"initial": {"y_m": 0.1e-3, "vz_m_per_s": 0.1}, "integration": {"duration_s": 2e-4}},
 "axes": [{"path": "/support/K_N_per_m", "values": [1e6, 1e7, 3e7, 1e8]}], "analyses": {"transient": {}}}
JSON
cd "$work/submit"
rm -f whole.slice-*
for k in 0 1 2; do
  "$bin" sweep s3.json --out "whole.slice-$k-of-3.h5" --slice "$k/3" -q || fail "slice $k failed"
done
"$bin" merge merged.h5 whole.slice-*-of-3.h5 > /dev/null || fail "merge failed"
"$bin" sweep s3.json --out direct.h5 -q || fail "the whole sweep failed"
table() { "$bin" query "$1" --format csv --select K_N_per_m,max_normal_force_N,contact_count,status; }
[ "$(table merged.h5)" = "$(table direct.h5)" ] || fail "the merged table is not the whole sweep's"
[ "$("$bin" query merged.h5 --table impacts --format csv | wc -l)" = "$("$bin" query direct.h5 --table impacts --format csv | wc -l)" ] \
  || fail "the merged impacts are not the whole sweep's"
rc=0; "$bin" merge two.h5 whole.slice-0-of-3.h5 whole.slice-1-of-3.h5 > /dev/null 2>&1 || rc=$?
[ $rc = 2 ] || fail "a missing slice was not refused (exit $rc)"
rc=0; "$bin" merge twice.h5 whole.slice-0-of-3.h5 whole.slice-0-of-3.h5 whole.slice-2-of-3.h5 > /dev/null 2>&1 || rc=$?
[ $rc = 2 ] || fail "a slice twice was not refused (exit $rc)"
"$bin" sweep s.json --out other.h5 --slice 1/3 -q || fail "a slice of another sweep failed"
rc=0; "$bin" merge mixed.h5 whole.slice-0-of-3.h5 other.h5 whole.slice-2-of-3.h5 > /dev/null 2>&1 || rc=$?
[ $rc = 2 ] || fail "a slice of another sweep was not refused (exit $rc)"
rc=0; "$bin" sweep s3.json --out whole.slice-1-of-3.h5 --slice 2/3 --resume -q > /dev/null 2>&1 || rc=$?
[ $rc = 2 ] || fail "resuming a slice's file as another slice was not refused (exit $rc)"
[ ! -e two.h5 ] && [ ! -e twice.h5 ] && [ ! -e mixed.h5 ] || fail "a refused merge wrote a file"
echo "slurm_array_sweep.sh and merge: ok"
