#!/usr/bin/env bash
# The main job: install what is missing, build (Release), plan the embedded `paper` scenario
# (or the scenario and options given) into ./out: report.json, scenario.json, one CSV per UAV,
# and the figures plan.png and profiles.png.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DPHPLAN_BUILD_TESTS=OFF >/dev/null
cmake --build build -j"$(nproc)" --target phplan
./build/app/phplan plan "$@"
