#!/usr/bin/env bash
# kinegen view's pages in a real browser (check_view.mjs): the TA-40 with an IK
# target, a URDF arm with meshes (one drawn, one through package://, one broken,
# one missing), a calibrated TA-40 with its measurements, a 32-joint snake and a
# tree's loop in its calibration report (the tree around the loop's way).
# Each page: no console error, no request outside its folder, a slider per joint,
# a drawn canvas, the tool pose of `kinegen fk` at 10 configurations, and as many
# IK solutions as `kinegen ik`. Screenshots go to BUILD/view_test/*.png.
# Skipped (exit 77) with the reason when Chromium, Node.js or puppeteer-core is missing.
#   tests/browser/view_test.sh BUILD_DIR
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
source_dir="$(cd "$here/../.." && pwd)"
build="$1"
. "$here/preflight.sh"
k="$build/apps/kinegen/kinegen"
out="$build/view_test"
preflight "$out"
solutions() { python3 -c 'import json, sys; print(len(json.load(sys.stdin)["solutions"]))'; }

# The TA-40 and every IK solution of a target.
target=(--xyz 1500,200,800 --rpy 0,1.5708,0)
"$k" view ta40 --target 1500,200,800,0,1.5708,0 --out "$out/ta40" > "$out/ta40.log"
n=$("$k" ik ta40 "${target[@]}" --json | solutions)
node "$here/check_view.mjs" "$out/ta40/index.html" --fk "$k fk ta40" --ik-count "$n" --arms nominal --solve 1200,300,900,0,1.5,0.3 \
  --screenshot "$out/ta40.png"

# A URDF arm with meshes: two drawn, four left out and said.
files="$source_dir/tests/view/files"
"$k" view "$files/meshes.urdf" --out "$out/urdf" > "$out/urdf.log"
node "$here/check_view.mjs" "$out/urdf/index.html" --fk "$k fk $files/meshes.urdf" --meshes 2 \
  --note "meshes/broken.stl (link link2): not an STL file" --note "meshes/missing.stl (link link3): file not found" \
  --note "meshes/truncated.dae could not be read" --note "(link link3): leaves its package" \
  --note "3 of the 6 URDF visual meshes embedded" --note "2 of the 3 embedded meshes drawn" \
  --screenshot "$out/urdf.png"

# A calibrated TA-40 over the nominal one, with the measurements it was calibrated on.
"$k" simulate ta40 --noise 0.05 --poses 40 --out "$out/fit.csv" --truth-out "$out/truth.yaml" > /dev/null
"$k" calibrate ta40 --measurements "$out/fit.csv" --out "$out/calibrated.yaml" > /dev/null
"$k" view ta40 --calibration "$out/calibrated.yaml" --measurements "$out/fit.csv" --target 1500,200,800,0,1.5708,0 \
  --out "$out/calibrated" > "$out/calibrated.log"
n=$("$k" ik ta40 --calibration "$out/calibrated.yaml" "${target[@]}" --json | solutions)
node "$here/check_view.mjs" "$out/calibrated/index.html" --fk "$k fk $out/calibrated.yaml" \
  --ik-count "$n" --arms nominal,calibrated --note "40 measured points" --screenshot "$out/calibrated.png"

# 32 joints, the most a chain may have.
"$k" view "$files/snake32.yaml" --out "$out/snake32" > "$out/snake32.log"
node "$here/check_view.mjs" "$out/snake32/index.html" --fk "$k fk $files/snake32.yaml" --screenshot "$out/snake32.png"

# Text that must stay text: line ends and U+2028 in the description, script tags and quotes in joint names.
"$k" view "$files/hostile_text.yaml" --out "$out/hostile" > "$out/hostile.log"
node "$here/check_view.mjs" "$out/hostile/index.html" --fk "$k fk $files/hostile_text.yaml"

# A tree's loop (calibrate --loop --report): the whole tree around the loop's way, drawn at link A (the camera);
# the page's calibrated loop is the calibrated URDF read along the loop.
tree="$source_dir/tests/robots/trees/mobile_manipulator.urdf"
loop=(--loop camera_optical_frame:right_board)
"$k" simulate "$tree" "${loop[@]}" --target-normal 0,0,-1 --measure pose --noise 0.0005 --rotation-noise 0.1 --poses 30 --seed 5 \
  --out "$out/loop_fit.csv" > /dev/null
"$k" calibrate "$tree" "${loop[@]}" --target-poses "$out/loop_fit.csv" --out "$out/loop.urdf" --report "$out/loop" > "$out/loop.log"
node "$here/check_view.mjs" "$out/loop/view.html" --fk "$k fk $out/loop.urdf ${loop[*]}" --arms nominal,calibrated \
  --note "target positions in the camera's frame" --screenshot "$out/loop.png"
