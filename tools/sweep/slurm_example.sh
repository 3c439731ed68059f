#!/bin/bash
# tools/sweep/slurm_example.sh: a Slurm batch script for a sweep on MPI ranks
# (tools/sweep/README.md "On a cluster"). Submit from the top of the Helmsman tree:
#
#   sbatch tools/sweep/slurm_example.sh                                  # the 1,000-case Monte Carlo
#   SWEEP=configs/sweeps/ras_robustness_map.yaml sbatch tools/sweep/slurm_example.sh
#
# Every task is one rank running one case at a time; rank 0 holds the case counter and writes
# results.csv and summary.json at the end. OUT must be on a file system every node sees (the
# journal there is how a resubmitted job resumes). After a time-out or a node failure, submit
# the same script again: the finished cases are read from OUT/journal and only the others run.
#SBATCH --job-name=helmsman-sweep
#SBATCH --ntasks=64
#SBATCH --cpus-per-task=1
#SBATCH --time=02:00:00
#SBATCH --output=helmsman-sweep-%j.log
set -euo pipefail
cd "${SLURM_SUBMIT_DIR:-.}"
SWEEP=${SWEEP:-configs/sweeps/monte_carlo_waves.yaml}
OUT=${OUT:-${SCRATCH:-$PWD/out}/sweeps/$(basename "$SWEEP" .yaml)}
# --mpi=pmix: how Slurm starts OpenMPI ranks on most sites (`srun --mpi=list` shows yours);
# --kill-on-bad-exit: a rank that fails ends the job (it resumes from the journal).
srun --mpi=pmix --kill-on-bad-exit=1 build/bin/helmsman sweep "$SWEEP" --out "$OUT"
