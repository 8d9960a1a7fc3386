#!/usr/bin/env bash
# Installs mmcsim's build and run dependencies from Debian's packages (needs root
# or sudo), slurm-wlm and munge for the test that runs scripts/slurm/ on a one-node Slurm cluster
# (tests/slurm), and chromium for the test that loads the report's page in a real browser
# (tests/report/browser_check.sh), libglfw3-dev for `mmcsim view`'s window, xvfb for its tests
# under a virtual X server and xdotool for the one that drags the mouse in it with real X events
# (XTest; tests/view). Does nothing when they are already there.
set -euo pipefail
pkgs=(build-essential cmake pkg-config libmujoco-dev libqhull-dev libosmesa6-dev libccd-dev
      libgsl-dev libcyaml-dev libyaml-dev libcjson-dev libpng-dev gnuplot-nox ffmpeg python3 python3-numpy python3-pytest python3-jsonschema
      libglfw3-dev xvfb xauth xdotool slurm-wlm munge chromium)
missing=()
for p in "${pkgs[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
[ ${#missing[@]} -eq 0 ] && exit 0
sudo=""
[ "$(id -u)" -ne 0 ] && sudo="sudo"
echo "installing: ${missing[*]}"
$sudo apt-get update -qq
DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
