#!/bin/bash
#SBATCH --job-name=softgrainSweep
#SBATCH --array=1-12
#SBATCH --cpus-per-task=2
#SBATCH --output=slurm-%A_%a.out
# Written by caseSweep: one variant per array task, the variants in the folders beside this
# script, their names in ./variants (task k runs line k). Submit from this folder, with the
# project's etc/bashrc sourced:  cd <this folder> && sbatch sweep.slurm
set -euo pipefail
cd "${SLURM_SUBMIT_DIR:?sweep.slurm: run it through sbatch, from the folder it is in}"
[ -f variants ] || { echo "sweep.slurm: no file 'variants' in $PWD: submit from the sweep folder" >&2; exit 1; }
source "${SOFTGRAIN_PROJECT:?sweep.slurm: source etc/bashrc of the project before sbatch}/etc/bashrc"
name=$(sed -n "${SLURM_ARRAY_TASK_ID:?}p" variants)
[ -n "$name" ] && [ -d "$name" ] || { echo "sweep.slurm: task ${SLURM_ARRAY_TASK_ID} names no variant folder" >&2; exit 1; }
export OMP_NUM_THREADS=${SLURM_CPUS_PER_TASK:-1}
cd "$name" && env -u SOFTGRAIN_TEST "$SOFTGRAIN_PROJECT/tutorials/studies/collapseGuard" ./Allrun
