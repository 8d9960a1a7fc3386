#!/usr/bin/env bash
# Submits an mmcsim sweep to Slurm as a job array of N shards and a merge job that runs once every
# shard succeeded (--dependency=afterok; --kill-on-invalid-dep: a failed shard cancels the merge
# instead of leaving it pending).  See README.md, "Running a sweep on a Slurm cluster".
#
#   scripts/slurm/submit.sh SWEEP.yaml OUT N [sbatch options for both jobs...]
#
# Slurm's logs go to OUT/slurm/shard-JOB_TASK.log and OUT/slurm/merge-JOB.log.  Prints
# "array JOB merge JOB".  MMCSIM (exported to the jobs): the mmcsim executable.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
sweep=${1:?usage: submit.sh SWEEP.yaml OUT N [sbatch options...]}
out=${2:?usage: submit.sh SWEEP.yaml OUT N [sbatch options...]}
n=${3:?usage: submit.sh SWEEP.yaml OUT N [sbatch options...]}
shift 3
[[ "$n" =~ ^[1-9][0-9]*$ ]] || { echo "submit: N must be a positive integer, got '$n'" >&2; exit 2; }
mkdir -p "$out/slurm"
array=$(sbatch --parsable --array="0-$((n - 1))" --output="$out/slurm/shard-%A_%a.log" \
  --export="ALL,MMC_SHARDS=$n" "$@" "$here/sweep_shard.sbatch" "$sweep" "$out")
array=${array%%;*} # "JOB;CLUSTER" on a multi-cluster site
merge=$(sbatch --parsable --dependency="afterok:$array" --kill-on-invalid-dep=yes \
  --output="$out/slurm/merge-%j.log" --export="ALL,MMC_SHARDS=$n" "$@" "$here/sweep_merge.sbatch" "$sweep" "$out")
echo "array ${array} merge ${merge%%;*}"
