#!/usr/bin/env bash
# Regenerates the figures the README shows (docs/figures/): the seed paper's Figs. 5-8 from the
# embedded `paper` scenario in paper mode, and the optimal-mode plan with its profiles.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DPHPLAN_BUILD_EXPERIMENTS=ON >/dev/null
cmake --build build -j"$(nproc)" --target paper_figures
./build/experiments/paper_figures --output docs/figures
