#!/usr/bin/env bash
# Runs `mmcsim bench` (pipeline vs bare mj_step on flight_steps, the sweep --jobs N vs --jobs 1,
# per-case overhead, analyze and report --quick wall times) and the pipeline part on hover, and
# appends the numbers (JSON, one object per line) with the date and the machine to
# bench/results.jsonl; the tables go to the terminal.  Run it on an otherwise idle machine: every
# figure is a best of N, but two busy cores halve them (the JSON records the load average).
# usage: bench/run.sh [BUILD_DIR]   (default build)
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
exe="$build/mmcsim"
[ -x "$exe" ] || { echo "bench/run.sh: $exe not built (scripts/build.sh)" >&2; exit 2; }
cpu=$(sed -n 's/^model name[[:space:]]*: *//p' /proc/cpuinfo | head -1)
for args in "scenarios/flight_steps.yaml" "scenarios/hover.yaml --no-sweep --no-commands"; do
  # shellcheck disable=SC2086
  json=$("$exe" bench $args --json | tr -d '\n\t')
  printf '{"date":"%s","cpu":"%s","nproc":%s,"result":%s}\n' "$(date -u +%FT%TZ)" "$cpu" "$(nproc)" "$json" \
    >> bench/results.jsonl
done
echo "appended to bench/results.jsonl"
