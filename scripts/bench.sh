#!/usr/bin/env bash
# The cluttered-airspace benchmarks (docs/architecture.md, "Experiments"): phplan against OMPL's
# BIT* and RRT* per UAV (bench_vs_ompl), whole cluttered fleets against their known solutions
# (bench_cluttered) and the city (bench_city). OMPL is for this benchmark only: libompl-dev is
# installed here when missing, never by setup.sh (the build and the tests do not need it).
#
#   bash scripts/bench.sh [ompl|fleets|city|all]     (default all; outputs in build/bench/)
set -euo pipefail
cd "$(dirname "$0")/.."
which="${1:-all}"
bash scripts/setup.sh
if ! dpkg-query -W -f='${Status}' libompl-dev 2>/dev/null | grep -q 'install ok installed'; then
  sudo=""
  [ "$(id -u)" -ne 0 ] && sudo="sudo"
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends libompl-dev >&2
fi
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DPHPLAN_BUILD_EXPERIMENTS=ON >/dev/null
cmake --build build -j"$(nproc)" --target bench_vs_ompl bench_cluttered bench_city
mkdir -p build/bench
run() {  # name, command...: prints and keeps the output
  local name=$1; shift
  echo "== $name: $*" >&2
  "$@" | tee "build/bench/$name.txt"
}
case "$which" in
  ompl|all) run vs_ompl ./build/experiments/bench_vs_ompl 25 1 2 ;;&
  fleets|all) run cluttered ./build/experiments/bench_cluttered 100 1 ;;&
  city|all) run city ./build/experiments/bench_city ;;
  ompl|fleets) ;;
  *) echo "usage: bash scripts/bench.sh [ompl|fleets|city|all]" >&2; exit 2 ;;
esac
