#!/usr/bin/env bash
# Fuzzes the scenario loader (tests/fuzz/fuzz_scenario.c) with libFuzzer, ASan and
# UBSan for a bounded time.  Starts from the seed corpus and the
# regression cases; a crash is copied to tests/fuzz/regressions/crash-<sha1>.yaml
# and the script fails (commit that file with the fix: ctest fuzz_replay keeps
# it fixed).  Installs clang and libclang-rt-14-dev when missing.
# usage: scripts/fuzz.sh [SECONDS]   (default $FUZZ_SECONDS or 60)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
secs=${1:-${FUZZ_SECONDS:-60}}
bash "$root/scripts/deps.sh"
need=()
command -v clang > /dev/null || need+=(clang)
dpkg-query -W -f='${Status}' libclang-rt-14-dev 2>/dev/null | grep -q "install ok installed" || need+=(libclang-rt-14-dev)
if [ ${#need[@]} -gt 0 ]; then
  sudo=""; [ "$(id -u)" -ne 0 ] && sudo="sudo"
  echo "installing: ${need[*]}"
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${need[@]}"
fi
out=${FUZZ_BUILD_DIR:-$root/build-fuzz}
mkdir -p "$out/corpus" "$out/artifacts"
# The loader with every kind's block (exp_scenario_load: the kinds table brings the kinds' code,
# the simulation core, controllers, analysis and plugin), instrumented; libcyaml, libyaml, cJSON, GSL
# and MuJoCo are the system's.
clang -g -O1 -std=c11 -D_POSIX_C_SOURCE=200809L -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all \
  -I"$root/include" -I"$root/sim" -I"$root/exp" -I"$root/controllers" -I"$root/analysis" -I"$root/plugin" \
  -I"$root/render" -I"$root/params" -I"$root/util" $(pkg-config --cflags libcyaml yaml-0.1 libcjson gsl libpng osmesa) \
  "$root/tests/fuzz/fuzz_scenario.c" "$root"/exp/*.c "$root"/sim/*.c "$root"/render/*.c \
  "$root"/controllers/*.c "$root"/analysis/*.c "$root"/plugin/*.c "$root"/params/*.c "$root"/util/*.c \
  $(pkg-config --libs libcyaml yaml-0.1 libcjson gsl libpng osmesa) -lmujoco -lccd -ldl -lpthread -lm -o "$out/fuzz_scenario"
cp "$root"/tests/fuzz/corpus/* "$root"/tests/fuzz/regressions/* "$out/corpus/" 2>/dev/null || true
echo "fuzzing the scenario loader for ${secs} s ..."
set +e
"$out/fuzz_scenario" -max_total_time="$secs" -timeout=10 -rss_limit_mb=2048 -max_len=4096 \
  -dict="$root/tests/fuzz/scenario.dict" -artifact_prefix="$out/artifacts/" -print_final_stats=1 \
  "$out/corpus" > "$out/fuzz.log" 2>&1
rc=$?
set -e
tail -n 15 "$out/fuzz.log"
if [ $rc -ne 0 ]; then
  for a in "$out"/artifacts/*; do
    [ -f "$a" ] || continue
    sum=$(sha1sum "$a" | cut -c1-12)
    cp "$a" "$root/tests/fuzz/regressions/crash-$sum.yaml"
    echo "fuzz: new regression case tests/fuzz/regressions/crash-$sum.yaml (from $a)"
  done
  echo "fuzz: FAILED (exit $rc); the log is $out/fuzz.log"
  exit 1
fi
echo "fuzz: no crash in ${secs} s ($(grep -o 'stat::number_of_executed_units: *[0-9]*' "$out/fuzz.log" | grep -o '[0-9]*$') inputs)"
