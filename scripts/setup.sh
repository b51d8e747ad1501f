#!/usr/bin/env bash
# Installs the Debian packages phplan builds with; does nothing when all are present.
set -euo pipefail
packages=(libcgal-dev libeigen3-dev libgmp-dev libmpfr-dev libboost-dev libosmesa6-dev
          libpng-dev libfreetype-dev fonts-dejavu-core nlohmann-json3-dev libcli11-dev
          libgtest-dev libbenchmark-dev cmake g++ pkg-config)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed' || missing+=("$p")
done
[ ${#missing[@]} -eq 0 ] && exit 0
echo "phplan setup: installing ${missing[*]}" >&2
sudo=""
[ "$(id -u)" -ne 0 ] && sudo="sudo"
$sudo apt-get update -qq
DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}" >&2
