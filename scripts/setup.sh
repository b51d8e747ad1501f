#!/usr/bin/env bash
# Installs the Debian packages phplan builds and tests with; does nothing when all are present.
# Libraries are checked as packages, tools as the commands the build and the tests run.
set -euo pipefail
packages=(libcgal-dev libeigen3-dev libgmp-dev libmpfr-dev libboost-dev libosmesa6-dev
          libpng-dev libfreetype-dev fonts-dejavu-core nlohmann-json3-dev libcli11-dev
          libproj-dev libgtest-dev libbenchmark-dev cmake make g++ pkg-config
          pybind11-dev python3-dev python3-numpy python3-pytest python3-matplotlib parallel)
# command -> the package that provides it
declare -A tools=([cmake]=cmake [ctest]=cmake [make]=make [g++]=g++ [pkg-config]=pkg-config
                  [parallel]=parallel)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed' || missing+=("$p")
done
for t in "${!tools[@]}"; do
  command -v "$t" >/dev/null 2>&1 || missing+=("${tools[$t]}")
done
if [ ${#missing[@]} -gt 0 ]; then
  mapfile -t missing < <(printf '%s\n' "${missing[@]}" | sort -u)
  echo "phplan setup: installing ${missing[*]}" >&2
  sudo=""
  [ "$(id -u)" -ne 0 ] && sudo="sudo"
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}" >&2
fi
for t in "${!tools[@]}"; do
  command -v "$t" >/dev/null 2>&1 || { echo "phplan setup: '$t' is still missing after installing ${tools[$t]}" >&2; exit 1; }
done
