#!/usr/bin/env bash
# One shard of an mmcsim sweep per task of a Slurm job array (see README.md, "Running a sweep on a
# Slurm cluster"):
#
#   sbatch --array=0-3 [--cpus-per-task=C] sweep_shard.sbatch SWEEP.yaml OUT
#
# Task I of N (I = SLURM_ARRAY_TASK_ID, N = SLURM_ARRAY_TASK_COUNT, or MMC_SHARDS when set: a rerun
# of one shard, `sbatch --array=2 --export=ALL,MMC_SHARDS=4 ...`) runs cases I, I+N, ... of the
# sweep in C threads (SLURM_CPUS_PER_TASK) into OUT/cases.shard-I-of-N.csv and
# OUT/summary.shard-I-of-N.json.  Always with --resume: a task requeued after a lost node, or rerun
# after a kill, runs only the cases its earlier attempt did not finish (OUT/.cases.shard-I-of-N.journal);
# a sweep file or base scenario changed since is refused (exit 2): use a fresh OUT.
# MMCSIM: the mmcsim executable (default: mmcsim on PATH).
#SBATCH --job-name=mmcsim-sweep
#SBATCH --requeue
set -euo pipefail
sweep=${1:?usage: sbatch --array=0-N-1 sweep_shard.sbatch SWEEP.yaml OUT}
out=${2:?usage: sbatch --array=0-N-1 sweep_shard.sbatch SWEEP.yaml OUT}
i=${SLURM_ARRAY_TASK_ID:?not a task of a job array (sbatch --array=0-N-1)}
n=${MMC_SHARDS:-${SLURM_ARRAY_TASK_COUNT:?}}
if ! [ "$i" -ge 0 ] 2>/dev/null || ! [ "$i" -lt "$n" ]; then
  echo "sweep_shard: array task $i is not a shard of $n (use --array=0-$((n - 1)), or MMC_SHARDS)" >&2
  exit 2
fi
echo "sweep_shard: $sweep shard $i/$n on $(hostname) with ${SLURM_CPUS_PER_TASK:-1} threads, job ${SLURM_JOB_ID:-?}"
exec "${MMCSIM:-mmcsim}" sweep "$sweep" --shard "$i/$n" --jobs "${SLURM_CPUS_PER_TASK:-1}" --out "$out" --resume
