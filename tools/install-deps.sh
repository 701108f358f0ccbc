#!/usr/bin/env bash
# Installs the Debian packages kinegen needs, only when some are missing.
#   tools/install-deps.sh [main|all]    main: the build only (tools/main.sh); all (default): the tests too
set -euo pipefail

# What the build needs (tools/main.sh: tools/install-deps.sh main), then what
# only the tests, the sanitizers, the fuzzers and the browser checks need.
packages=(
  build-essential cmake ninja-build pkg-config git
  libeigen3-dev libginac-dev libyaml-cpp-dev libsleef-dev
  libfmt-dev nlohmann-json3-dev libcli11-dev libkainjow-mustache-dev
  libgtest-dev libbenchmark-dev liborocos-kdl-dev libceres-dev
  libopencv-dev liburdfdom-dev liburdfdom-tools libkdl-parser-dev gnuplot-nox bc
  python3-dev pybind11-dev python3-pybind11 python3-numpy
)
if [ "${1:-all}" != main ]; then
  packages+=(opencv-doc python3-pytest universal-ctags clang libclang-rt-14-dev libfuzzer-14-dev chromium)
  # Every calibrate --json against docs/schema/calibration-result.schema.json (CalibrationSchema.*).
  packages+=(python3-jsonschema)
  # The C target on a Cortex-M4F (CTarget.CortexM4FloatRunsUnderQemu): the cross compiler, newlib, QEMU's mps2 boards.
  packages+=(gcc-arm-none-eabi libnewlib-arm-none-eabi qemu-system-arm)
  # Node.js and npm for the browser checks (tests/browser), from Debian unless the
  # machine already has a node.
  command -v node > /dev/null || packages+=(nodejs npm)
fi

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi
as_root=()
[ "$(id -u)" -eq 0 ] || as_root=(sudo)
echo "kinegen: installing ${#missing[@]} Debian packages and their dependencies (apt-get): ${missing[*]}"
"${as_root[@]}" apt-get update -qq
# Progress: the number of packages unpacked and set up, against apt's own count
# (mawk, Debian's awk, reads a pipe line by line only with -W interactive).
awk_cmd=(awk)
awk -W version 2>&1 | grep -q mawk && awk_cmd=(awk -W interactive)
total=$(apt-get install -s --no-install-recommends "${missing[@]}" 2>/dev/null | grep -c '^Inst ' || true)
DEBIAN_FRONTEND=noninteractive "${as_root[@]}" apt-get install -y -q --no-install-recommends "${missing[@]}" 2>&1 |
  "${awk_cmd[@]}" -v total="$total" '/^Get:/ { got++; if (got % 25 == 0) { printf "kinegen: apt: %d of %d packages downloaded\n", got, total; fflush() } }
    /^Setting up / { done++; if (done % 25 == 0 || done == total) { printf "kinegen: apt: %d of %d packages set up\n", done, total; fflush() } }
    /^E: / { print; fflush() }'
for p in "${missing[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || { echo "kinegen: apt-get could not install $p"; exit 1; }
done
echo "kinegen: Debian packages installed"
