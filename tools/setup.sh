#!/usr/bin/env bash
# Installs what vesselsim needs from Debian's packages (only what is missing), then configures and
# builds it in ./build. Idempotent: a second run installs nothing and rebuilds only what changed.
# Usage: tools/setup.sh [extra cmake -D options]
set -euo pipefail
cd "$(dirname "$0")/.."

packages=(build-essential cmake pkg-config
          libbullet-dev libeigen3-dev libyaml-cpp-dev libassimp-dev
          libcli11-dev nlohmann-json3-dev libgtest-dev libbenchmark-dev libsleef-dev
          libgeographiclib-dev libosmesa6-dev libpng-dev libfreetype-dev fonts-dejavu-core
          libplplot-dev plplot-driver-cairo gpsd-clients libnetcdf-dev libcsv-dev
          pybind11-dev python3-dev python3-numpy python3-pandas
          simavr libsimavr-dev gcc-avr avr-libc arduino-core-avr arduino-mk libssl-dev)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "setup: installing ${missing[*]}"
  sudo_cmd=()
  [ "$(id -u)" -eq 0 ] || sudo_cmd=(sudo)
  "${sudo_cmd[@]}" apt-get update -qq
  DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi

cmake -S . -B build -DCMAKE_BUILD_TYPE=Release "$@" >/dev/null
cmake --build build -j"$(nproc)"
echo "setup: built build/app/vesselsim and build/python/vesselsim (PYTHONPATH=build/python)"
