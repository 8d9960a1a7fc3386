#!/usr/bin/env bash
# cmake --install into a temporary prefix; examples/hold_pitch.c built against it through pkg-config
# and through find_package(mmcsim); both run on the installed scenario; the installed mmcsim command
# finds the installed libmmcsim (its RUNPATH) and runs the same scenario; the installed Python package
# finds it too.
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
# a sanitizer build's library (scripts/sanitize.sh) needs programs built with the same runtime
san=""
readelf -d "$lib/libmmcsim.so" | grep -q 'libasan' && san="-fsanitize=address,undefined"
# pkg-config
flags=$(PKG_CONFIG_PATH="$pc" pkg-config --cflags --libs mmcsim)
cc -std=c11 -Wall -Wextra -Werror $san "$src/examples/hold_pitch.c" $flags -lm -o "$tmp/hold_pitch"
LD_LIBRARY_PATH="$lib" "$tmp/hold_pitch" "$scen"
# find_package(mmcsim)
cmake -S "$src/examples" -B "$tmp/ex" -DCMAKE_PREFIX_PATH="$tmp/prefix" -DCMAKE_C_FLAGS="$san" >/dev/null
cmake --build "$tmp/ex" >/dev/null
LD_LIBRARY_PATH="$lib" "$tmp/ex/hold_pitch" "$scen"
# the installed command, without LD_LIBRARY_PATH: the installed library, not the build tree's
found=$(ldd "$tmp/prefix/bin/mmcsim" | awk '/libmmcsim\.so\.0/ {print $3}')
[ "$(realpath "$found")" = "$(realpath "$lib/libmmcsim.so.0")" ]
"$tmp/prefix/bin/mmcsim" run "$scen" --out "$tmp/out" >/dev/null
test -s "$tmp/out/log.csv" && test -s "$tmp/out/summary.json"
# the installed Python package finds the installed library next to it (not in a sanitizer build: the
# interpreter lacks their runtime)
if [ -z "$san" ] && /usr/bin/python3 -c 'import numpy' 2>/dev/null; then
  pkg=$(dirname "$(find "$tmp/prefix" -path '*dist-packages/mmcsim/__init__.py')")
  PYTHONPATH=$(dirname "$pkg") MMCSIM_LIB= /usr/bin/python3 - "$scen" "$lib" <<'PY'
import os, sys
import mmcsim
assert os.path.realpath(mmcsim.library_path) == os.path.realpath(os.path.join(sys.argv[2], "libmmcsim.so.0")), mmcsim.library_path
with mmcsim.Sim(sys.argv[1]) as s:
    s.step(100)
    assert abs(s.time - 1.0) < 1e-9
PY
fi
echo "install: ok ($tmp/prefix)"
