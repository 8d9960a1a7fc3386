#!/usr/bin/env bash
# A sweep on one machine against the same sweep as a Slurm job array (scripts/slurm/submit.sh) on a
# one-node cluster started here (scripts/slurm/local_cluster.sh; root, slurm-wlm and munge):
# --jobs 1 and --jobs 2 locally, then N array tasks of 1 CPU each plus the merge, from sbatch to the
# merged cases.csv.  Prints the walls, the per-case cost of the local runs
# and whether every cases.csv is byte for byte the --jobs 1 one.  Run it on an idle machine.
# usage: bench/slurm.sh [BUILD_DIR] [SWEEP.yaml] [N]   (default build, scenarios/sweep_stability_map.yaml, 4)
set -euo pipefail
cd "$(dirname "$0")/.."
root=$PWD
exe=$(realpath "${1:-build}/mmcsim")
sweep=$(realpath "${2:-scenarios/sweep_stability_map.yaml}")
n=${3:-4}
tmp=$(mktemp -d /tmp/mmc_slurm_bench_XXXXXX)
cleanup() {
  [ -n "${SLURM_CONF:-}" ] && scancel --quiet --user=root 2>/dev/null || true
  "$root/scripts/slurm/local_cluster.sh" stop "$tmp/cluster" || true
  rm -rf "$tmp"
}
trap cleanup EXIT
# wall seconds of a command
timed() {
  local t0=$EPOCHREALTIME
  "$@"
  awk -v a="$t0" -v b="$EPOCHREALTIME" 'BEGIN { printf "%.2f\n", b - a }'
}
# per case: its cost, the overhead beyond the loop, and how many threads were in a case on average
per_case() {
  python3 -c 'import json,sys; d=json.load(open(sys.argv[1])); p=d["performance"]
print("%.1f ms/case, overhead %.2f %% of the loop, %.2f threads busy (case wall / wall)" % (1e3*p["case_s_per_case"], 100*p["overhead_total"], p["case_s_per_case"]*d["rows"]/p["wall_s"]))' "$1"
}
echo "bench/slurm.sh: $(basename "$sweep"), load average $(cut -d' ' -f1-3 /proc/loadavg)"
w1=$(timed "$exe" sweep "$sweep" --jobs 1 --quiet --no-progress --out "$tmp/j1")
w2=$(timed "$exe" sweep "$sweep" --jobs 2 --quiet --no-progress --out "$tmp/j2")
echo "local --jobs 1: wall $w1 s; $(per_case "$tmp/j1/summary.json")"
echo "local --jobs 2: wall $w2 s; $(per_case "$tmp/j2/summary.json"); speed-up $(awk -v a="$w1" -v b="$w2" 'BEGIN{printf "%.2f", a/b}')x"
SLURM_CONF=$("$root/scripts/slurm/local_cluster.sh" start "$tmp/cluster")
export SLURM_CONF MMCSIM=$exe
t0=$EPOCHREALTIME
read -r _ array _ merge < <("$root/scripts/slurm/submit.sh" "$sweep" "$tmp/slurm" "$n" --cpus-per-task=1)
while [ -n "$(squeue -h -j "$array,$merge" -o %i)" ]; do sleep 0.05; done
ws=$(awk -v a="$t0" -v b="$EPOCHREALTIME" 'BEGIN { printf "%.2f", b - a }')
echo "Slurm, $n tasks x 1 CPU + merge: sbatch to merged cases.csv $ws s ($(awk -v a="$ws" -v b="$w2" 'BEGIN{printf "%.2f", a/b}')x the --jobs 2 wall)"
for i in $(seq 0 $((n - 1))); do
  python3 -c 'import json,sys; p=json.load(open(sys.argv[1]))["performance"]; print("  shard %s: wall %.2f s" % (sys.argv[2], p["wall_s"]))' \
    "$tmp/slurm/summary.shard-$i-of-$n.json" "$i"
done
for d in j2 slurm; do
  cmp -s "$tmp/j1/cases.csv" "$tmp/$d/cases.csv" && echo "cases.csv of $d = --jobs 1, byte for byte" || echo "cases.csv of $d DIFFERS"
done
