#!/usr/bin/env bash
# cmake --install into a temporary prefix; examples/hold_pitch.c built against it through pkg-config
# and through find_package(mmcsim); both run on the installed scenario; the installed mmcsim command
# finds the installed libmmcsim (its RUNPATH) and runs the same scenario.
# usage: install_test.sh BUILD_DIR SOURCE_DIR
set -euo pipefail
build=$1 src=$2
tmp=$(mktemp -d /tmp/mmc_install_XXXXXX)
trap 'rm -rf "$tmp"' EXIT
cmake --install "$build" --prefix "$tmp/prefix" >/dev/null
pc=$(dirname "$(find "$tmp/prefix" -name mmcsim.pc)")
lib=$(dirname "$(find "$tmp/prefix" -name 'libmmcsim.so')")
scen="$tmp/prefix/share/mmcsim/scenarios/flight_steps.yaml"
# the soname and its links
test -L "$lib/libmmcsim.so" && test -L "$lib/libmmcsim.so.0"
readelf -d "$lib/libmmcsim.so" | grep -q 'SONAME.*\[libmmcsim\.so\.0\]'
# pkg-config
flags=$(PKG_CONFIG_PATH="$pc" pkg-config --cflags --libs mmcsim)
cc -std=c11 -Wall -Wextra -Werror "$src/examples/hold_pitch.c" $flags -lm -o "$tmp/hold_pitch"
LD_LIBRARY_PATH="$lib" "$tmp/hold_pitch" "$scen"
# find_package(mmcsim)
cmake -S "$src/examples" -B "$tmp/ex" -DCMAKE_PREFIX_PATH="$tmp/prefix" >/dev/null
cmake --build "$tmp/ex" >/dev/null
LD_LIBRARY_PATH="$lib" "$tmp/ex/hold_pitch" "$scen"
# the installed command, without LD_LIBRARY_PATH: the installed library, not the build tree's
found=$(ldd "$tmp/prefix/bin/mmcsim" | awk '/libmmcsim\.so\.0/ {print $3}')
[ "$(realpath "$found")" = "$(realpath "$lib/libmmcsim.so.0")" ]
"$tmp/prefix/bin/mmcsim" run "$scen" --out "$tmp/out" >/dev/null
test -s "$tmp/out/log.csv" && test -s "$tmp/out/summary.json"
echo "install: ok ($tmp/prefix)"
