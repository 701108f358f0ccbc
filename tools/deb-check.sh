#!/usr/bin/env bash
# The .deb packages on a clean system: builds them from build/ (cpack), makes a
# minimal Debian 12 root with mmdebstrap from Debian's packages, installs them
# there with apt (which brings only what they declare: no build tree, no
# -dev package kinegen does not ask for), and runs, inside that root:
#   kinegen --version, kinegen fk, kinegen check FILE (libkinegen-dev, g++,
#   cmake and the -dev packages of the components check asks for), python3 -c 'import kinegen',
#   and kinegen.Robot(FILE, compile=True) with the same packages.
#   tools/deb-check.sh [BUILD_DIR]       (root: it runs mmdebstrap and chroot)
# Exit 3 (not 1) when this machine cannot make the root at all (mmdebstrap not
# installable, Debian's mirrors not reachable, no right to mount): .ci/run
# then says so and goes on. Anything that fails with the root made fails.
set -euo pipefail
cd "$(dirname "$0")/.."
build=$(realpath "${1:-build}")
start=$SECONDS
command -v mmdebstrap > /dev/null || {
  echo "kinegen: installing mmdebstrap"
  apt-get update -qq
  DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends mmdebstrap > /dev/null ||
    { echo "deb check: cannot install mmdebstrap here"; exit 3; }
}
work=$(mktemp -d /tmp/kinegen-deb.XXXXXX)
cleanup() {
  for m in proc sys dev; do umount -l "$work/root/$m" 2> /dev/null || true; done
  rm -rf "$work"
}
trap cleanup EXIT
cpack -G DEB --config "$build/CPackConfig.cmake" -B "$work/debs" > "$work/cpack.log" || { cat "$work/cpack.log"; exit 1; }
ls "$work"/debs/*.deb | xargs -n1 basename
# The Debian release and the package sources this machine's apt uses.
suite=$(. /etc/os-release && echo "$VERSION_CODENAME")
sources=/etc/apt/sources.list.d/debian.sources
[ -f "$sources" ] || sources=/etc/apt/sources.list
echo "kinegen: a clean Debian root ($suite, the sources of $sources)"
mmdebstrap --variant=apt --quiet "$suite" "$work/root" "$sources" > "$work/mmdebstrap.log" 2>&1 ||
  { tail -20 "$work/mmdebstrap.log"; echo "deb check: this machine cannot make a Debian root"; exit 3; }
mkdir -p "$work/root/debs"
cp "$work"/debs/*.deb "$work/root/debs/"
for m in proc sys dev; do
  mount --bind "/$m" "$work/root/$m" || { echo "deb check: no right to mount /$m into the root here"; exit 3; }
done
inside() { chroot "$work/root" /usr/bin/env -i PATH=/usr/sbin:/usr/bin:/sbin:/bin HOME=/root "$@"; }
echo "kinegen: apt-get install ./kinegen_*.deb ./python3-kinegen_*.deb (with what they depend on)"
inside sh -c 'apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends /debs/kinegen_*.deb /debs/python3-kinegen_*.deb' > "$work/apt1.log" 2>&1 ||
  { tail -20 "$work/apt1.log"; exit 1; }
echo "== kinegen --version"
inside kinegen --version
echo "== kinegen fk ta40 --q 0.1,0.2,0.3,0.4,0.5,0.6"
inside kinegen fk ta40 --q 0.1,0.2,0.3,0.4,0.5,0.6
echo "== python3 -c 'import kinegen'"
inside python3 -c 'import kinegen; r = kinegen.Robot("ta40"); print("python:", r, r.fk([0.1, 0.2, 0.3, 0.4, 0.5, 0.6])[:3, 3])'
echo "kinegen: apt-get install ./libkinegen-dev_*.deb and what kinegen check builds with (no recommends)"
inside sh -c 'DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends /debs/libkinegen-dev_*.deb libyaml-cpp-dev libfmt-dev liburdfdom-dev libtinyxml2-dev libsleef-dev' > "$work/apt2.log" 2>&1 ||
  { tail -20 "$work/apt2.log"; exit 1; }
cp tests/robots/skew6.yaml "$work/root/tmp/skew6.yaml"
echo "== kinegen check /tmp/skew6.yaml --samples 1000 (a general 6R arm, not compiled in)"
check_start=$SECONDS
inside kinegen check /tmp/skew6.yaml --samples 1000 | tail -4
echo "(kinegen check took $((SECONDS - check_start)) s)"
echo "== python3: kinegen.Robot('/tmp/skew6.yaml', compile=True) (its generated code, built with the system compiler)"
inside python3 -c 'import kinegen; r = kinegen.Robot("/tmp/skew6.yaml", compile=True); n = kinegen.Robot("/tmp/skew6.yaml"); import numpy as np; q = np.full(6, 0.3); print("python:", r, "max |fk - numeric fk| =", abs(r.fk(q) - n.fk(q)).max())'
inside dpkg-query -W -f='${Package} ${Installed-Size} KiB\n' kinegen libkinegen-dev python3-kinegen
echo "deb check: passed in $((SECONDS - start)) s"
