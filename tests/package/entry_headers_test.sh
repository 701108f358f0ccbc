#!/usr/bin/env bash
# The entry headers as a user's project uses them (ctest: Package.EntryHeaders):
# installs this build's CLI and development package into a temporary prefix, builds examples/library (one
# program per header, each including kinegen/kinematics.hpp, kinegen/ik.hpp or
# kinegen/calibration.hpp and no other kinegen header) against it, and checks
# what each program computes:
#   fk         the installed CLI's fk and Jacobian, to 1e-9 of the reach (a file
#              that is not compiled in: the numeric reference; the UR5's: generated code);
#   ik         every solution's residual within 1e-9 of the reach, one of them the
#              configuration the target came from, a far target unreachable by 2 reaches;
#   calibrate  exact simulated measurements: the residual RMS from millimetres (1e-3 of the reach) to
#              below 1e-5 of the reach, and the calibrated file it wrote within
#              1e-5 of the reach of the true arm at configurations it was not fitted on.
#              Not ~1e-12: the identifiable set leaves out parameters that are redundant to
#              first order only, so exact data of errors e leave a residual of order e^2. For
#              the pick arm (errors of 1e-3 of the reach and 1e-3 rad) that is about 1e-6 of
#              the reach, and it falls 100x when the errors fall 10x (`kinegen simulate
#              pick_arm.yaml --noise 0 --translation-error 0.1 --rotation-error 0.00573`, then
#              calibrate: 2.3e-6 mm; at 1 mm and 0.0573 degrees: 2.3e-4 mm).
# The installed tree holds no internal header (include/kinegen/*/internal/).
#   tests/package/entry_headers_test.sh BUILD_DIR SOURCE_DIR WORK_DIR
set -euo pipefail
build=$1 source=$2 work=$3
rm -rf "$work"
mkdir -p "$work"
# The CLI and the development package (headers, libraries, CMake files); the Python module is not needed.
for component in runtime dev; do
  cmake --install "$build" --prefix "$work/prefix" --component $component >> "$work/install.log"
done
prefix=$work/prefix
if find "$prefix/include" -path '*/internal/*' | grep -q .; then
  echo "installed internal headers:"; find "$prefix/include" -path '*/internal/*'; exit 1
fi
for header in kinematics ik calibration; do
  [ -f "$prefix/include/kinegen/$header.hpp" ] || { echo "kinegen/$header.hpp is not installed"; exit 1; }
done
cp -r "$source/examples/library" "$work/src"
# Each program includes one kinegen header.
for program in fk ik calibrate; do
  includes=$(grep -c '^#include "kinegen/' "$work/src/$program.cpp")
  [ "$includes" -eq 1 ] || { echo "$program.cpp includes $includes kinegen headers"; exit 1; }
done
generator=()
command -v ninja > /dev/null && generator=(-G Ninja)
cmake -S "$work/src" -B "$work/build" "${generator[@]}" -DCMAKE_PREFIX_PATH="$prefix" -DCMAKE_BUILD_TYPE=Release \
  > "$work/configure.log" || { cat "$work/configure.log"; exit 1; }
cmake --build "$work/build" > "$work/build.log" || { cat "$work/build.log"; exit 1; }
kinegen=$prefix/bin/kinegen
arm=$source/examples/consumer/arms/pick_arm.yaml
q=(0.3 -0.4 0.05 0.9 -0.6 0.7)

# fk: the program's numbers against the CLI's (x,y,z then R row by row; the Jacobian row by row).
check_fk() {
  local file=$1 dof=$2 reach=$3
  local header="q1" row="${q[0]}"
  for ((i = 2; i <= dof; ++i)); do header+=",q$i"; row+=",${q[i - 1]}"; done
  printf '%s\n%s\n' "$header" "$row" > "$work/q.csv"
  "$work/build/fk" "$file" "${q[@]:0:dof}" > "$work/fk.txt"
  local cli mine
  cli=$("$kinegen" fk "$file" --configurations "$work/q.csv" | tail -1 | awk -F, -v n="$dof" '{ for (r = 0; r < 3; ++r) { for (c = 0; c < 3; ++c) printf "%s ", $(n + 4 + 3 * r + c); printf "%s ", $(n + 1 + r) } }')
  cli+=" $("$kinegen" jacobian "$file" --configurations "$work/q.csv" | tail -1 | awk -F, -v n="$dof" '{ for (k = n + 1; k <= NF; ++k) printf "%s ", $k }')"
  mine="$(grep '^fk ' "$work/fk.txt" | cut -d' ' -f2-) $(grep '^jacobian ' "$work/fk.txt" | cut -d' ' -f2-)"
  awk -v a="$cli" -v b="$mine" -v reach="$reach" -v name="$(basename "$file") ($(grep '^backend' "$work/fk.txt" | cut -d' ' -f2))" 'BEGIN {
    na = split(a, x, " "); nb = split(b, y, " ");
    if (na != nb || na == 0) { printf "fk %s: %d numbers from the CLI, %d from the program\n", name, na, nb; exit 1 }
    worst = 0; for (i = 1; i <= na; ++i) { d = x[i] - y[i]; if (d < 0) d = -d; if (d > worst) worst = d }
    printf "fk %s: %d numbers, largest difference to the CLI %.3g (tolerance %.3g)\n", name, na, worst, 1e-9 * reach;
    exit (worst <= 1e-9 * reach) ? 0 : 1 }'
}
check_fk "$arm" 5 1200
check_fk "$prefix/share/kinegen/robots/ur5.yaml" 6 1.5

# ik: the UR5 (a closed form) and the pick arm (5 joints: the numeric search).
for file in "$prefix/share/kinegen/robots/ur5.yaml" "$arm"; do
  "$work/build/ik" "$file" "${q[@]}" > "$work/ik.txt"
  cat "$work/ik.txt"
  awk '/^solutions/ { n = $2; pos = $4; rot = $5 } /^nearest/ { near = $2; chosen = $4 } /^unreachable/ { un = $2; d = $3; reach = $4 }
    END { ok = n >= 1 && pos <= 1e-9 * reach && rot <= 1e-9 && near <= 1e-6 && chosen >= 0 && un == 1 && d >= 1.9 * reach && d <= 3 * reach;
          if (!ok) print "ik: wrong answer"; exit ok ? 0 : 1 }' "$work/ik.txt"
done

# calibrate: the pick arm (a YAML DH table) and the UR5e (a URDF: the calibrated file is a URDF).
for file in "$arm" "$source/robots/ur5e.urdf"; do
  mkdir -p "$work/cal"
  "$work/build/calibrate" "$file" "$work/cal" > "$work/calibrate.txt"
  cat "$work/calibrate.txt"
  awk '/^rms/ { before = $2; after = $3 } /^held_out/ { held = $2; reach = $3 }
    END { ok = before > 1e-4 * reach && after <= 1e-5 * reach && held <= 1e-5 * reach;
          if (!ok) print "calibrate: wrong answer"; exit ok ? 0 : 1 }' "$work/calibrate.txt"
  rm -rf "$work/cal"
done
echo "entry headers test: passed"
