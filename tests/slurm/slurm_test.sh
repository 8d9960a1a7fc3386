#!/usr/bin/env bash
# scripts/slurm/ on a real Slurm: a one-node cluster on this machine (scripts/slurm/local_cluster.sh:
# munged, slurmctld, slurmd from Debian's slurm-wlm and munge, configured for 127.0.0.1 in a
# temporary directory), a 4-task job array of an example sweep and its merge job
# (scripts/slurm/submit.sh: --dependency=afterok).  Checks that every task and the merge completed,
# that the merged cases.csv is byte for byte the same sweep run locally with --jobs 2, and that a
# shard lost afterwards is named by the merge and, rerun alone as a one-task array, restores the same
# file.  Everything it started is stopped and its directory removed, on failure too.
# argv: MMCSIM SOURCE_DIR.  Exit 77 (skipped) without root or the packages, except under CI.
set -euo pipefail
exe=$(realpath "$1")
src=$(realpath "$2")
skip() {
  echo "slurm_test: $*"
  if [ -n "${CI:-}" ]; then exit 1; fi # CI installs them (scripts/deps.sh): missing there is a failure
  exit 77
}
[ "$(id -u)" -eq 0 ] || skip "needs root (slurmd starts the jobs): skipped"
for b in munged slurmctld slurmd sbatch scontrol squeue; do
  command -v "$b" >/dev/null || skip "$b missing (scripts/deps.sh installs slurm-wlm and munge): skipped"
done

tmp=$(mktemp -d /tmp/mmc_slurm_XXXXXX)
cluster=$tmp/cluster
cleanup() {
  local rc=$?
  if [ -n "${SLURM_CONF:-}" ]; then scancel --quiet --user=root 2>/dev/null || true; fi
  "$src/scripts/slurm/local_cluster.sh" stop "$cluster" || true
  if [ $rc -ne 0 ]; then # what the daemons and jobs said, for the failure's log
    for f in "$cluster"/log/*.log "$tmp"/slurm/slurm/*.log; do [ -f "$f" ] && { echo "== $f"; tail -n 20 "$f"; }; done
  fi
  rm -rf "$tmp"
  exit $rc
}
trap cleanup EXIT
trap 'exit 1' INT TERM

fails=0
check() { # check DESCRIPTION COMMAND...: one assertion
  if "${@:2}"; then echo "ok: $1"; else echo "FAILED: $1"; fails=$((fails + 1)); fi
}

# The example: 16 cases of scenarios/sweep_stability_map.yaml's grid (Kp_in 0.4..2 x Kp_out 1..16
# is 80), the same base and metrics: Kp_in at its two ends, Kp_out 1..16 in steps of 2.
sweep=$tmp/sweep.yaml
sed -e 's/^name: stability_map$/name: stability_map_slurm/' \
    -e "s|^base: |base: $src/scenarios/|" \
    -e 's/{param: Kp_in, linspace: \[0.4, 2.0, 5\]}/{param: Kp_in, values: [0.4, 2.0]}/' \
    -e 's/{param: Kp_out, linspace: \[1, 16, 16\]}/{param: Kp_out, linspace: [1, 15, 8]}/' \
    "$src/scenarios/sweep_stability_map.yaml" > "$sweep"
grep -q "values: \[0.4, 2.0\]" "$sweep" && grep -q "linspace: \[1, 15, 8\]" "$sweep" ||
  { echo "slurm_test: scenarios/sweep_stability_map.yaml's grid is not the one expected: update this test"; exit 1; }

t0=$EPOCHREALTIME
"$exe" sweep "$sweep" --jobs 2 --quiet --no-progress --out "$tmp/local"
t_local=$(awk -v a="$t0" -v b="$EPOCHREALTIME" 'BEGIN { print b - a }')

SLURM_CONF=$("$src/scripts/slurm/local_cluster.sh" start "$cluster")
export SLURM_CONF
export MMCSIM=$exe

# Wait (at most 120 s) until none of the jobs $@ is pending or running.
wait_jobs() {
  local i
  for ((i = 0; i < 1200; i++)); do
    [ -z "$(squeue -h -j "$(IFS=,; echo "$*")" -o %i 2>/dev/null)" ] && return 0
    sleep 0.1
  done
  echo "slurm_test: jobs $* still queued after 120 s"
  squeue
  return 1
}
# The states of job $1's tasks (or the job), one per line.
states() { scontrol -o show job "$1" | sed -n 's/.*JobState=\([A-Z_]*\).*/\1/p'; }

t0=$EPOCHREALTIME
read -r _ array _ merge < <("$src/scripts/slurm/submit.sh" "$sweep" "$tmp/slurm" 4 --cpus-per-task=1)
wait_jobs "$array" "$merge"
t_slurm=$(awk -v a="$t0" -v b="$EPOCHREALTIME" 'BEGIN { print b - a }')
check "4 array tasks, each COMPLETED" [ "$(states "$array" | grep -c '^COMPLETED$')" -eq 4 ]
check "the merge job COMPLETED" [ "$(states "$merge")" = COMPLETED ]
for i in 0 1 2 3; do # cases i, i+4, ...: 16 / 4 = 4 rows after the header
  check "shard $i of 4: 4 rows" [ "$(grep -c '^[0-9]' "$tmp/slurm/cases.shard-$i-of-4.csv")" -eq 4 ]
done
check "merged cases.csv = the local --jobs 2 run, byte for byte" cmp "$tmp/local/cases.csv" "$tmp/slurm/cases.csv"

# A lost shard: the merge names it and its cases; rerun alone (a one-task array), then merged again.
rm "$tmp/slurm/cases.shard-2-of-4.csv"
set +e
MMC_SHARDS=4 "$src/scripts/slurm/sweep_merge.sbatch" "$sweep" "$tmp/slurm" > "$tmp/merge.out" 2>&1
code=$?
set -e
check "merge without shard 2: exit 2" [ $code -eq 2 ]
check "it names shard 2 and its cases 2, 6, 10, 14" \
  grep -q "shard 2 of 4 (not given): 4 cases missing (2, 6, 10, 14): rerun it alone with --shard 2/4" "$tmp/merge.out"
rerun=$(sbatch --parsable --array=2 --cpus-per-task=1 --export=ALL,MMC_SHARDS=4 \
  --output="$tmp/slurm/slurm/rerun-%A_%a.log" "$src/scripts/slurm/sweep_shard.sbatch" "$sweep" "$tmp/slurm")
merge2=$(sbatch --parsable --dependency="afterok:$rerun" --kill-on-invalid-dep=yes --export=ALL,MMC_SHARDS=4 \
  --output="$tmp/slurm/slurm/merge2-%j.log" "$src/scripts/slurm/sweep_merge.sbatch" "$sweep" "$tmp/slurm")
wait_jobs "$rerun" "$merge2"
check "the rerun of shard 2 and its merge COMPLETED" [ "$(states "$rerun")/$(states "$merge2")" = COMPLETED/COMPLETED ]
check "merged again = the local run, byte for byte" cmp "$tmp/local/cases.csv" "$tmp/slurm/cases.csv"

printf 'slurm_test: 16 cases: local --jobs 2 %.1f s; Slurm 4 tasks + merge, submit to done %.1f s\n' "$t_local" "$t_slurm"
[ $fails -eq 0 ] || { echo "slurm_test: $fails checks failed"; exit 1; }
echo "slurm_test: all checks passed"
