#!/usr/bin/env bash
# Runs every case of cases.tsv against an mmcsim executable and checks, for each:
# the exit code, that every message fragment appears in its output (stderr and
# stdout), and that it left no file behind (each case runs in a fresh empty
# directory, the default out/ included, and with @O@ pointing inside it; the
# directory must hold nothing afterwards but the @F@ blocker file).
# Placeholders: see cases.tsv.
# usage: run_bad_inputs.sh MMCSIM [CASES.tsv]   (paths must not contain spaces)
set -u
exe=$(readlink -f "${1:?usage: run_bad_inputs.sh MMCSIM [CASES.tsv]}")
here=$(cd "$(dirname "$0")" && pwd)
cases=${2:-$here/cases.tsv}
src=$(cd "$here/../.." && pwd)
# Broken models made from the live ones, so that a new canonical parameter or a
# changed body never makes them fail for the wrong reason:
#   no_freejoint.xml  models/mmc_quad.xml without its free joint
#   no_mass3.xml      every <numeric> of models/ around models/no_mass3_body.xml.in
#   loop_a, loop_b    symbolic links to each other (and loop_a.yaml, loop_b.yaml)
gen=$(mktemp -d /tmp/mmc_bad_models_XXXXXX)
trap 'rm -rf "$gen"' EXIT
rel=$(realpath --relative-to="$gen" "$src/models") # MuJoCo 2.2.2 takes includes relative to the model's dir
sed -e "s#file=\"vehicle_#file=\"$rel/vehicle_#" -e '/<freejoint/d' "$src/models/mmc_quad.xml" > "$gen/no_freejoint.xml"
{
  echo '<mujoco model="mmc_no_mass3">'
  echo '  <custom>'
  sed -n '/<custom>/,/<\/custom>/p' "$src/models/vehicle_params.xml" "$src/models/mmc_quad.xml" | grep '<numeric'
  echo '  </custom>'
  cat "$here/models/no_mass3_body.xml.in"
} > "$gen/no_mass3.xml"
cp "$here"/models/model_no_mass3.yaml "$here"/models/model_no_freejoint.yaml "$gen/" # their scenarios
ln -s loop_b "$gen/loop_a" && ln -s loop_a "$gen/loop_b" # a loop of symbolic links, as a scenario and a model
ln -s loop_b.yaml "$gen/loop_a.yaml" && ln -s loop_a.yaml "$gen/loop_b.yaml" # and as a sweep file
# every case line of the file must run: the count of the file's case lines (neither blank nor a
# comment) is what the loop below must reach, else a malformed line was skipped silently
expected=$(grep -cv -e '^[[:space:]]*$' -e '^#' "$cases")
pass=0
fail=0
failed=()
while IFS=$'\t' read -r name code frags args; do
  [[ -z "$name" || "$name" == \#* ]] && continue
  if [[ -z "$code" || -z "$frags" || -z "$args" ]]; then
    fail=$((fail + 1))
    failed+=("$name")
    printf 'FAIL %s: malformed line (want NAME<TAB>EXIT<TAB>FRAGMENTS<TAB>ARGS)\n' "$name"
    continue
  fi
  tmp=$(mktemp -d /tmp/mmc_bad_XXXXXX)
  : > "$tmp/blocker"
  sub() {
    local s=$1
    s=${s//@S@/$here/scenarios}
    s=${s//@M@/$here/models}
    s=${s//@O@/$tmp/out_$name}
    s=${s//@F@/$tmp/blocker}
    s=${s//@R@/$src}
    s=${s//@G@/$gen}
    printf '%s' "$s"
  }
  read -r -a argv <<< "$(sub "$args")"
  out=$(cd "$tmp" && timeout 120 "$exe" "${argv[@]}" 2>&1 < /dev/null)
  rc=$?
  why=""
  [[ "$rc" == "$code" ]] || why+=" exit $rc (want $code);"
  rest=$(sub "$frags")
  while [[ -n "$rest" ]]; do
    frag=${rest%% && *}
    if [[ "$rest" == *" && "* ]]; then rest=${rest#* && }; else rest=""; fi
    [[ "$out" == *"$frag"* ]] || why+=" no '$frag';"
  done
  left=$(cd "$tmp" && find . -mindepth 1 ! -name blocker | head -5 | tr '\n' ' ')
  [[ -z "$left" ]] || why+=" left behind: $left;"
  [[ -n "$out" ]] || why+=" no message;"
  if [[ -z "$why" ]]; then
    pass=$((pass + 1))
  else
    fail=$((fail + 1))
    failed+=("$name")
    printf 'FAIL %s:%s\n  output: %s\n' "$name" "$why" "$(printf '%s' "$out" | head -c 600)"
  fi
  rm -rf "$tmp"
done < "$cases"
[[ $fail -eq 0 ]] || echo "failed cases: ${failed[*]}"
echo "bad inputs: $pass passed, $fail failed, of $expected case lines"
[[ $fail -eq 0 && $pass -eq $expected && $expected -gt 0 ]]
