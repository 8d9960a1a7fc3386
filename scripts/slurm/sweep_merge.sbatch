#!/usr/bin/env bash
# The merge of an mmcsim sweep's shards (see README.md, "Running a sweep on a Slurm cluster"), after
# its array job:
#
#   sbatch --dependency=afterok:ARRAY_JOB --export=ALL,MMC_SHARDS=N sweep_merge.sbatch SWEEP.yaml OUT
#
# joins OUT/cases.shard-I-of-N.csv (I = 0..N-1) into OUT/cases.csv and OUT/summary.json, checked
# against the sweep: a shard missing or incomplete fails (exit 2) naming the shard, its missing cases
# and the command that reruns it alone.  MMCSIM: the mmcsim executable (default: mmcsim on PATH).
#SBATCH --job-name=mmcsim-merge
set -euo pipefail
sweep=${1:?usage: sbatch sweep_merge.sbatch SWEEP.yaml OUT}
out=${2:?usage: sbatch sweep_merge.sbatch SWEEP.yaml OUT}
n=${MMC_SHARDS:?the number of shards (--export=ALL,MMC_SHARDS=N)}
files=()
for ((i = 0; i < n; i++)); do
  f=$out/cases.shard-$i-of-$n.csv
  if [ -f "$f" ]; then files+=("$f"); else echo "sweep_merge: $f missing" >&2; fi
done
[ ${#files[@]} -gt 0 ] || { echo "sweep_merge: no shard of $n in $out" >&2; exit 2; }
exec "${MMCSIM:-mmcsim}" sweep --merge "$sweep" --out "$out" "${files[@]}"
