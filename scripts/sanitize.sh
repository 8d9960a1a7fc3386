#!/usr/bin/env bash
# ASan + UBSan build (-DMMC_SANITIZE=ON) running every unit test and a short
# scenario through mmcsim run and analyze.  Any sanitizer report fails:
# UBSan is built with -fno-sanitize-recover=all, LeakSanitizer is on (Mesa's
# known internal leak is suppressed by tests/render/lsan.supp).
# usage: scripts/sanitize.sh [BUILD_DIR]   (default build-rel-asan; -j from $JOBS or nproc)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$root/build-rel-asan}
jobs=${JOBS:-$(nproc)}
bash "$root/scripts/deps.sh"
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=0:strict_string_checks=1:detect_stack_use_after_return=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
export LSAN_OPTIONS=${LSAN_OPTIONS:-suppressions=$root/tests/render/lsan.supp:print_suppressions=0}
mkdir -p "$build"
cmake -S "$root" -B "$build" -DMMC_SANITIZE=ON -DCMAKE_BUILD_TYPE=RelWithDebInfo > "$build/configure.log" 2>&1 ||
  { cat "$build/configure.log"; exit 1; }
cmake --build "$build" -j"$jobs"
(cd "$build" && ctest -j"$jobs" --output-on-failure --timeout 600)
# a short scenario, end to end, and the analysis
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
"$build/mmcsim" run "$root/tests/data/short_step.yaml" --out "$tmp/run" --json > "$tmp/run.json"
"$build/mmcsim" analyze --json > "$tmp/analyze.json"
grep -q '"status":[[:space:]]*"ok"' "$tmp/run.json"
echo "sanitize: unit tests, mmcsim run (short_step) and mmcsim analyze clean under ASan + UBSan"
