#!/usr/bin/env bash
# The main job: installs what is missing, builds, flies scenarios/flight_steps.yaml
# headless (prints the step summary; out/flight_steps/log.csv), then writes the report
# (out/report/index.html: the paper's figures, paper-vs-ours tables, rendered frames).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/build.sh
build/mmcsim run scenarios/flight_steps.yaml --out out/flight_steps
build/mmcsim report --out out/report
echo "report: $(pwd)/out/report/index.html"
