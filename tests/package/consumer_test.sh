#!/usr/bin/env bash
# The installed package, used as another project would (ctest: Package.Consumer):
# installs this build into a temporary prefix, moves the prefix (relocatable),
# copies examples/consumer out of the source tree, configures and builds it
# against the moved prefix only, runs it, and compares its FK and Jacobians
# (generated code) with the installed `kinegen` CLI (numeric reference for
# these files, which are not compiled in) to 1e-9 of the arm's size, and the
# arms' C and standalone C++ code (kinegen_add_robot TARGET) with the Eigen header's.
#   tests/package/consumer_test.sh BUILD_DIR SOURCE_DIR WORK_DIR
set -euo pipefail
build=$1 source=$2 work=$3
rm -rf "$work"
mkdir -p "$work"
cmake --install "$build" --prefix "$work/prefix0" > "$work/install.log"
mv "$work/prefix0" "$work/prefix"
cp -r "$source/examples/consumer" "$work/src"
generator=()
command -v ninja > /dev/null && generator=(-G Ninja)
cmake -S "$work/src" -B "$work/build" "${generator[@]}" -DCMAKE_PREFIX_PATH="$work/prefix" -DCMAKE_BUILD_TYPE=Release \
  > "$work/configure.log" || { cat "$work/configure.log"; exit 1; }
cmake --build "$work/build" > "$work/build.log" || { cat "$work/build.log"; exit 1; }
kinegen=$work/prefix/bin/kinegen

q=(0.3 -0.4 0.05 0.9 -0.6 0.7)
"$work/build/consumer" "${q[@]}" > "$work/consumer.txt"
cat "$work/consumer.txt" | cut -c1-100

# compare NAME DOF REACH FILE [CHAIN...]: the consumer's numbers against the CLI's batch output.
compare() {
  local name=$1 dof=$2 reach=$3 file=$4
  shift 4
  local header="q1" row="${q[0]}"
  for ((i = 2; i <= dof; ++i)); do header+=",q$i"; row+=",${q[i - 1]}"; done
  printf '%s\n%s\n' "$header" "$row" > "$work/$name.csv"
  "$kinegen" fk "$file" "$@" --configurations "$work/$name.csv" > "$work/$name.fk.csv"
  "$kinegen" jacobian "$file" "$@" --configurations "$work/$name.csv" > "$work/$name.jac.csv"
  # fk: the consumer prints [R | p] row by row; the CLI x,y,z then R row by row.
  local cli_fk consumer_fk cli_jac consumer_jac
  cli_fk=$(tail -1 "$work/$name.fk.csv" | awk -F, -v n="$dof" '{ for (r = 0; r < 3; ++r) { for (c = 0; c < 3; ++c) printf "%s ", $(n + 4 + 3 * r + c); printf "%s ", $(n + 1 + r) } }')
  consumer_fk=$(grep "^$name fk " "$work/consumer.txt" | cut -d' ' -f3-)
  cli_jac=$(tail -1 "$work/$name.jac.csv" | awk -F, -v n="$dof" '{ for (k = n + 1; k <= NF; ++k) printf "%s ", $k }')
  consumer_jac=$(grep "^$name jacobian " "$work/consumer.txt" | cut -d' ' -f3-)
  awk -v a="$cli_fk $cli_jac" -v b="$consumer_fk $consumer_jac" -v reach="$reach" -v name="$name" 'BEGIN {
    na = split(a, x, " "); nb = split(b, y, " ");
    if (na != nb || na == 0) { printf "%s: %d numbers from the CLI, %d from the consumer\n", name, na, nb; exit 1 }
    worst = 0; for (i = 1; i <= na; ++i) { d = x[i] - y[i]; if (d < 0) d = -d; if (d > worst) worst = d }
    printf "%s: %d numbers, largest difference %.3g (tolerance %.3g)\n", name, na, worst, 1e-9 * reach;
    exit (worst <= 1e-9 * reach) ? 0 : 1 }'
  # The identification matrix against central differences of fk_errors (relative to the reach).
  grep "^$name identification " "$work/consumer.txt" | awk -v reach="$reach" -v name="$name" '{
    printf "%s: identification matrix %d x %d, difference to central differences %s\n", name, $3, $4, $5;
    exit ($3 == 3 && $4 > 0 && $5 <= 1e-6 * reach) ? 0 : 1 }'
}
compare pick_arm 5 1200 "$work/src/arms/pick_arm.yaml"
compare side_arm 6 1.5 "$work/src/arms/side_arm.urdf" --base mount --tip flange
# The C target (kinegen_add_robot ... TARGET c) and the standalone header agree with the Eigen header.
grep " other_target " "$work/consumer.txt" | awk '{ reach = $1 == "pick_arm" ? 1200 : 1.5;
  printf "%s: %s target, largest difference to the Eigen header %s\n", $1, $3, $4; if ($4 > 1e-12 * reach) bad = 1 }
  END { exit bad || NR != 2 }'

# The installed CLI runs its helpers from the moved prefix's libexec.
"$kinegen" plan-poses "$work/src/arms/pick_arm.yaml" --count 3 --out "$work/plan.csv" > /dev/null
# The Python module from the moved prefix, when it was built.
if [ -d "$work/prefix/lib/python3/dist-packages/kinegen" ]; then
  PYTHONPATH="$work/prefix/lib/python3/dist-packages" /usr/bin/python3 -c \
    "import kinegen; arm = kinegen.Robot('$work/src/arms/pick_arm.yaml'); print('python from the prefix:', arm, arm.fk([0.1] * 5)[:3, 3])"
fi
# ... and checks a robot file that is not compiled in against the installed package.
"$kinegen" check "$work/src/arms/pick_arm.yaml" --samples 50 | tail -1
echo "consumer test: passed"
