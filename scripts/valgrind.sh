#!/usr/bin/env bash
# valgrind memcheck on a short scenario (mmcsim run), a bad input, a diverging
# run, mmcsim analyze, check-model (libccd) and a two-thread sweep: no
# invalid read or write, no use of uninitialised values, no definite, indirect
# or possible leak (memory still reachable at exit from
# system libraries' one-time allocations is not a leak and is not counted).
# Builds a plain (unsanitized) tree when none is given; installs valgrind when
# missing.
# usage: scripts/valgrind.sh [BUILD_DIR]   (default build-rel)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$root/build-rel}
bash "$root/scripts/deps.sh"
if ! command -v valgrind > /dev/null; then
  sudo=""; [ "$(id -u)" -ne 0 ] && sudo="sudo"
  echo "installing: valgrind"
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends valgrind
fi
if [ ! -x "$build/mmcsim" ]; then
  cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo > /dev/null
  cmake --build "$build" -j"${JOBS:-$(nproc)}" --target mmcsim
fi
exe="$build/mmcsim"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
vg=(valgrind --tool=memcheck --leak-check=full --show-leak-kinds=definite,indirect,possible
    --errors-for-leak-kinds=definite,indirect,possible --track-origins=yes --error-exitcode=99 --quiet)
fail=0
# check NAME EXPECTED_EXIT COMMAND...: memcheck errors exit 99 (--error-exitcode)
check() {
  local name=$1 want=$2; shift 2
  local t0=$SECONDS rc=0
  "${vg[@]}" --log-file="$tmp/$name.vg" "$@" > "$tmp/$name.out" 2>&1 || rc=$?
  if [ "$rc" -eq "$want" ] && [ ! -s "$tmp/$name.vg" ]; then
    echo "valgrind $name: clean, exit $rc ($((SECONDS - t0)) s)"
  else
    echo "valgrind $name: FAILED (exit $rc, want $want)"
    cat "$tmp/$name.vg"
    tail -n 20 "$tmp/$name.out"
    fail=1
  fi
}
check run 0 "$exe" run "$root/tests/data/short_step.yaml" --out "$tmp/out" --json
check run_bad_input 2 "$exe" run "$root/tests/bad_inputs/scenarios/typo_param_key.yaml" --out "$tmp/bad"
check run_diverged 1 "$exe" run "$root/tests/data/diverge.yaml" --out "$tmp/div"
check analyze 0 "$exe" analyze --json
check check_model 0 "$exe" check-model "$root/models/mmc_quad.xml"
# two threads stepping one model each (a one-case sweep over a 0.5 s base, two values)
check sweep 0 "$exe" sweep "$root/tests/data/valgrind_sweep.yaml" --jobs 2 --out "$tmp/sweep" --quiet
[ $fail -eq 0 ] && echo "valgrind: every run clean (no invalid access, no leak)"
exit $fail
