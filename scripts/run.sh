#!/usr/bin/env bash
# The main job: install what is missing, build (Release), run phplan on its embedded default.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DPHPLAN_BUILD_TESTS=OFF >/dev/null
cmake --build build -j"$(nproc)" --target phplan
./build/planner/phplan "$@"
