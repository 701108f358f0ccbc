#!/usr/bin/env bash
# The Debian packages (ctest: Package.Deb): `cpack -G DEB` from this build, then
# each package's contents and control fields checked with dpkg-deb:
#   kinegen (the CLI: no -dev package, no compiler), libkinegen-dev (headers,
#   static libraries, CMake package, generator), python3-kinegen (the module).
# tools/deb-check.sh installs them into a clean Debian 12 root.
#   tests/package/deb_test.sh BUILD_DIR WORK_DIR
set -euo pipefail
build=$1 work=$2
rm -rf "$work"
mkdir -p "$work"
cpack -G DEB --config "$build/CPackConfig.cmake" -B "$work" > "$work/cpack.log" || { cat "$work/cpack.log"; exit 1; }
status=0
# check PACKAGE 'content patterns' 'dependencies it must have' 'dependencies it must not have'
check() {
  local name=$1 patterns=$2 needs=$3 refuses=$4 deb
  deb=$(ls "$work"/${name}_*.deb 2>/dev/null | head -1)
  if [ -z "$deb" ]; then echo "MISSING package $name"; status=1; return; fi
  dpkg-deb -c "$deb" | awk '{print $6}' > "$work/$name.contents"
  for pattern in $patterns; do
    if grep -Eq "$pattern" "$work/$name.contents"; then echo "$name has $pattern"; else echo "$name MISSING $pattern"; status=1; fi
  done
  local depends
  depends="$(dpkg-deb -f "$deb" Depends), "
  for package in $needs; do
    if [[ "$depends" == *"$package"[\ ,]* ]]; then echo "$name depends on $package"; else echo "$name MISSING dependency $package"; status=1; fi
  done
  for package in $refuses; do
    if [[ "$depends" == *"$package"[\ ,]* ]]; then echo "$name must not depend on $package"; status=1; fi
  done
  echo "$(basename "$deb"): $(wc -l < "$work/$name.contents") entries, $(du -h "$deb" | cut -f1)"
}
check kinegen '^\./usr/bin/kinegen$ ^\./usr/libexec/kinegen/kinegen-vision$ ^\./usr/share/kinegen/templates/ ^\./usr/share/doc/kinegen/architecture\.md$' \
  'libc6 gnuplot-nox' 'libeigen3-dev libceres-dev libopencv-dev libginac-dev g++ cmake'
check libkinegen-dev '^\./usr/bin/kinegen-gen$ ^\./usr/lib/[^/]+/cmake/kinegen/kinegenConfig\.cmake$ ^\./usr/lib/[^/]+/cmake/kinegen/kinegenRobot\.cmake$ ^\./usr/lib/[^/]+/libkinegen_core\.a$ ^\./usr/lib/[^/]+/libkinegen_codegen\.a$ ^\./usr/include/kinegen/codegen/pose\.hpp$' \
  'kinegen libeigen3-dev cmake make' 'libceres-dev libopencv-dev libginac-dev'
# The Python package when the module was built (KINEGEN_BUILD_PYTHON).
if grep -q '^KINEGEN_BUILD_PYTHON:BOOL=ON' "$build/CMakeCache.txt"; then
  check python3-kinegen '^\./usr/lib/python3/dist-packages/kinegen/__init__\.py$' 'python3-numpy libc6' 'libeigen3-dev'
fi
# No file in two packages.
if [ "$(cat "$work"/*.contents | grep -v '/$' | sort | uniq -d | wc -l)" -ne 0 ]; then
  echo "files in more than one package:"; cat "$work"/*.contents | grep -v '/$' | sort | uniq -d | head; status=1
fi
exit $status
