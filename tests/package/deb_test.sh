#!/usr/bin/env bash
# The Debian package (ctest: Package.Deb): `cpack -G DEB` from this build, then
# its contents and control fields checked with dpkg-deb.
#   tests/package/deb_test.sh BUILD_DIR WORK_DIR
set -euo pipefail
build=$1 work=$2
rm -rf "$work"
mkdir -p "$work"
cpack -G DEB --config "$build/CPackConfig.cmake" -B "$work" > "$work/cpack.log" || { cat "$work/cpack.log"; exit 1; }
deb=$(ls "$work"/kinegen_*.deb)
dpkg-deb -c "$deb" | awk '{print $6}' > "$work/contents.txt"
status=0
for pattern in '^\./usr/bin/kinegen$' '^\./usr/bin/kinegen-gen$' '^\./usr/libexec/kinegen/kinegen-vision$' \
               '^\./usr/lib/[^/]+/cmake/kinegen/kinegenConfig\.cmake$' '^\./usr/lib/[^/]+/cmake/kinegen/kinegenRobot\.cmake$' \
               '^\./usr/lib/[^/]+/libkinegen_core\.a$' '^\./usr/include/kinegen/codegen/pose\.hpp$' \
               '^\./usr/share/doc/kinegen/architecture\.md$' '^\./usr/lib/python3/dist-packages/kinegen/__init__\.py$'; do
  if grep -Eq "$pattern" "$work/contents.txt"; then echo "has $pattern"; else echo "MISSING $pattern"; status=1; fi
done
depends=$(dpkg-deb -f "$deb" Depends)
for package in libeigen3-dev libyaml-cpp-dev libceres-dev libopencv-dev libginac-dev 'libc6 '; do
  if [[ "$depends" == *"$package"* ]]; then echo "depends on $package"; else echo "MISSING dependency $package"; status=1; fi
done
echo "$(basename "$deb"): $(wc -l < "$work/contents.txt") entries, $(du -h "$deb" | cut -f1)"
exit $status
