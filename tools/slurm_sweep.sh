#!/usr/bin/env bash
# Slurm batch script for an hxtube sweep across nodes. Submit with
#   sbatch tools/slurm_sweep.sh configs/fig7.json results/fig7.h5
# One rank per node with a thread per core is the usual best: fewer ranks keep rank 0's
# scheduling traffic low (docs/PERFORMANCE.md), threads share nothing but the queue.
#SBATCH --job-name=hxtube-sweep
#SBATCH --nodes=4
#SBATCH --ntasks-per-node=1
#SBATCH --cpus-per-task=32
#SBATCH --time=02:00:00
#SBATCH --output=hxtube-sweep-%j.log
# Requeue after a node failure or preemption: --resume then computes only the missing points.
#SBATCH --requeue
set -euo pipefail
config=${1:?usage: sbatch tools/slurm_sweep.sh SWEEP.json OUT.h5}
out=${2:?usage: sbatch tools/slurm_sweep.sh SWEEP.json OUT.h5}
export OMP_NUM_THREADS=${SLURM_CPUS_PER_TASK:-1}
export OMP_PROC_BIND=close OMP_PLACES=cores
resume=()
if [ -e "$out.journal" ]; then resume=(--resume); fi
srun --cpu-bind=none build/hxtube sweep "$config" --out "$out" "${resume[@]}"
