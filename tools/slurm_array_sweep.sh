#!/usr/bin/env bash
# Slurm array job for an hxtube sweep at sites without MPI: each task computes one slice of the
# points (`sweep --slice K/N`) into its own file, then `hxtube merge` joins them. Submit from any
# folder (relative paths are the submit folder's):
#   sbatch --array=0-7 [--cpus-per-task C] /path/to/hxtube/tools/slurm_array_sweep.sh SWEEP.json OUT
# writes OUT.slice-K-of-N.h5 per task; when all have finished:
#   hxtube merge OUT.h5 OUT.slice-*-of-N.h5
# (or submit the merge after them: sbatch --dependency=afterok:JOBID --wrap "hxtube merge ...").
# A requeued task resumes its slice from its journal. The binary: $HXTUBE_BIN, else the
# build/hxtube beside this script, else hxtube on PATH.
#SBATCH --job-name=hxtube-slice
#SBATCH --array=0-7
#SBATCH --ntasks=1
#SBATCH --cpus-per-task=8
#SBATCH --time=02:00:00
#SBATCH --output=hxtube-slice-%A_%a.log
#SBATCH --requeue
set -euo pipefail
usage="usage: sbatch --array=0-N tools/slurm_array_sweep.sh SWEEP.json OUT"
config=${1:?$usage}
out=${2:?$usage}
k=${SLURM_ARRAY_TASK_ID:?not an array job: submit with sbatch --array}
n=${SLURM_ARRAY_TASK_COUNT:?not an array job: submit with sbatch --array}
if [ "${SLURM_ARRAY_TASK_MIN:-0}" != 0 ] || [ $((SLURM_ARRAY_TASK_MAX + 1)) != "$n" ]; then
  echo "slurm_array_sweep.sh: the array must be 0-$((n - 1)) without gaps, so that task K is slice K of N" >&2
  exit 2
fi
# Slurm runs a copy of this script from its spool folder: where the original lies, Slurm says.
script=$0
if [ -n "${SLURM_JOB_ID:-}" ] && command -v scontrol > /dev/null; then
  original=$(scontrol show job "$SLURM_JOB_ID" | sed -n 's/^ *Command=\([^ ]*\).*/\1/p' | head -n 1)
  if [ -n "$original" ] && [ -f "$original" ]; then script=$original; fi
fi
bin=${HXTUBE_BIN:-$(cd "$(dirname "$script")/.." && pwd)/build/hxtube}
if [ ! -x "$bin" ]; then bin=$(command -v hxtube || true); fi
if [ -z "$bin" ]; then echo "slurm_array_sweep.sh: no hxtube binary (set HXTUBE_BIN)" >&2; exit 2; fi
cd "${SLURM_SUBMIT_DIR:-.}"

part="$out.slice-$k-of-$n.h5"
resume=
if [ -e "$part.journal" ]; then resume=--resume; fi
export OMP_NUM_THREADS=${SLURM_CPUS_PER_TASK:-1} OMP_PROC_BIND=close OMP_PLACES=cores
exec "$bin" sweep "$config" --out "$part" --slice "$k/$n" --threads "$OMP_NUM_THREADS" $resume
