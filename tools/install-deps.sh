#!/usr/bin/env bash
# Installs the Debian packages kinegen needs, only when some are missing.
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config git
  libeigen3-dev libginac-dev libyaml-cpp-dev libsleef-dev
  libfmt-dev nlohmann-json3-dev libcli11-dev libkainjow-mustache-dev
  libgtest-dev libbenchmark-dev liborocos-kdl-dev libceres-dev
  libopencv-dev opencv-doc liburdfdom-dev liburdfdom-tools libkdl-parser-dev gnuplot-nox bc
  python3-dev pybind11-dev python3-pybind11 python3-numpy python3-pytest
  clang libclang-rt-14-dev libfuzzer-14-dev chromium
)

# Node.js and npm for the browser checks (tests/browser), from Debian unless the
# machine already has a node.
command -v node > /dev/null || packages+=(nodejs npm)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi
echo "kinegen: installing ${missing[*]}"
as_root=()
[ "$(id -u)" -eq 0 ] || as_root=(sudo)
"${as_root[@]}" apt-get update -qq
DEBIAN_FRONTEND=noninteractive "${as_root[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
