#!/usr/bin/env bash
# Slurm batch script for an hxtube sweep across nodes. Submit from any folder:
#   sbatch [--nodes N --cpus-per-task C] /path/to/hxtube/tools/slurm_sweep.sh SWEEP.json OUT.h5 [--mpi M]
# Relative paths are the submit folder's. One rank per node with a thread per core is the
# usual best: fewer ranks keep rank 0's scheduling traffic low (docs/PARALLEL.md).
#   --mpi pmix|pmi2|...  how srun starts the ranks (srun --mpi; `srun --mpi=list` shows the
#                        site's); default pmix, what Debian's Open MPI speaks
#   --mpi mpirun         Open MPI's own launcher inside the allocation, for sites whose srun is
#                        not wired to Open MPI (there every process would be a rank 0 of its own)
# The binary: $HXTUBE_BIN, else the build/hxtube beside this script, else hxtube on PATH.
#SBATCH --job-name=hxtube-sweep
#SBATCH --nodes=4
#SBATCH --ntasks-per-node=1
#SBATCH --cpus-per-task=32
#SBATCH --time=02:00:00
#SBATCH --output=hxtube-sweep-%j.log
# Requeue after a node failure or preemption: --resume then computes only the missing points.
#SBATCH --requeue
# Portable to bash 3.2 (macOS) and 4.x under set -u: no empty-array expansions.
set -euo pipefail
usage="usage: sbatch tools/slurm_sweep.sh SWEEP.json OUT.h5 [--mpi pmix|pmi2|mpirun]"
config=${1:?$usage}
out=${2:?$usage}
mpi=pmix
if [ $# -ge 4 ] && [ "$3" = "--mpi" ]; then mpi=$4
elif [ $# -ne 2 ]; then echo "$usage" >&2; exit 2; fi

# Slurm runs a copy of this script from its spool folder: where the original lies, Slurm says.
script=$0
if [ -n "${SLURM_JOB_ID:-}" ] && command -v scontrol > /dev/null; then
  original=$(scontrol show job "$SLURM_JOB_ID" | sed -n 's/^ *Command=\([^ ]*\).*/\1/p')
  if [ -n "$original" ] && [ -f "$original" ]; then script=$original; fi
fi
bin=${HXTUBE_BIN:-$(cd "$(dirname "$script")/.." && pwd)/build/hxtube}
if [ ! -x "$bin" ]; then bin=$(command -v hxtube || true); fi
if [ -z "$bin" ]; then echo "slurm_sweep.sh: no hxtube binary (set HXTUBE_BIN)" >&2; exit 2; fi
cd "${SLURM_SUBMIT_DIR:-.}"

threads=${SLURM_CPUS_PER_TASK:-1}
export OMP_NUM_THREADS=$threads OMP_PROC_BIND=close OMP_PLACES=cores
# Since Slurm 22.05 srun does not inherit --cpus-per-task from the allocation.
export SRUN_CPUS_PER_TASK=$threads
resume=
if [ -e "$out.journal" ]; then resume=--resume; fi
case $mpi in
  mpirun)
    exec mpirun -n "${SLURM_NTASKS:-1}" --map-by "ppr:${SLURM_NTASKS_PER_NODE:-1}:node:PE=$threads" \
      -x OMP_NUM_THREADS -x OMP_PROC_BIND -x OMP_PLACES "$bin" sweep "$config" --out "$out" $resume ;;
  *)
    exec srun --mpi="$mpi" --cpus-per-task="$threads" --cpu-bind=none "$bin" sweep "$config" --out "$out" $resume ;;
esac
