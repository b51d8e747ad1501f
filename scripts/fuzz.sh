#!/usr/bin/env bash
# Fuzzes the scenario reader (tests/fuzz/scenario_fuzzer.cpp) with libFuzzer under ASan and UBSan
# for SECONDS (default 600), then merges the new inputs that reach new code, minimised, into the
# committed corpus tests/fuzz/corpus/scenario/ (which every build replays as a CTest test). Name
# a hand-written corpus entry seed-*.json to keep it through the minimisation.
# A finding stops the script with the crashing input left in build-fuzz/fuzz-artifacts/.
# Usage: bash scripts/fuzz.sh [SECONDS]
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-600}
build=build-fuzz
corpus=tests/fuzz/corpus/scenario
found=$build/fuzz-found        # this run's new inputs, before merging
artifacts=$build/fuzz-artifacts/
# Scenarios are a few hundred bytes; 4 KiB leaves room for large polygons and deep nesting.
options=(-max_len=4096 -timeout=10 -rss_limit_mb=2048 -dict=tests/fuzz/scenario.dict)

bash scripts/setup.sh
missing=()
for p in clang libclang-rt-dev; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed' || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  sudo=""
  [ "$(id -u)" -ne 0 ] && sudo="sudo"
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}" >&2
fi

CC=clang CXX=clang++ cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DPHPLAN_FUZZ=ON \
  -DPHPLAN_BUILD_EXPERIMENTS=OFF >/dev/null
cmake --build "$build" -j2 --target scenario_fuzzer
fuzzer=$build/tests/fuzz/scenario_fuzzer

mkdir -p "$found" "$artifacts"
if ! "$fuzzer" "${options[@]}" -max_total_time="$seconds" -print_final_stats=1 \
     -artifact_prefix="$artifacts" "$found" "$corpus"; then
  echo "fuzz.sh: finding; reproduce with: $fuzzer $artifacts<file>" >&2
  exit 1
fi
# Minimise the corpus afresh: the hand-written seeds (seed-*) are kept as they are, and of the
# other inputs, old and new, only those reaching edges the rest miss (hit counts ignored, so
# that the committed corpus stays small).
merged=$build/fuzz-merged
rm -rf "$merged"
mkdir -p "$merged"
cp "$corpus"/seed-* "$merged"/
"$fuzzer" "${options[@]}" -merge=1 -use_counters=0 "$merged" "$corpus" "$found"
rm -f "$corpus"/*
cp "$merged"/* "$corpus"/
rm -rf "$found" "$merged"
echo "fuzz.sh: corpus $(ls "$corpus" | wc -l) files, $(cat "$corpus"/* | wc -c) bytes"
