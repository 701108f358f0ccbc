// The generated JavaScript frames of a robot against the C++ generated code:
// imports MODULE (generated/<name>/<name>.mjs) and compares its frames(q) with
// the C++ frames and fk written to DATA by test_generated_js.cpp.
//   node check_js_fk.mjs MODULE DATA.json
// Prints the largest difference (translations relative to the reach, rotation
// entries as they are) and exits 1 when it exceeds 1e-12.
import fs from "node:fs";
import { pathToFileURL } from "node:url";

const [modulePath, dataPath] = process.argv.slice(2);
const { robot, frames } = await import(pathToFileURL(modulePath).href);
const data = JSON.parse(fs.readFileSync(dataPath, "utf8"));
if (robot.dof !== data.dof) { console.error(`dof ${robot.dof} in ${modulePath}, ${data.dof} in C++`); process.exit(1); }
let worst = 0, where = "";
for (const [k, c] of data.configurations.entries()) {
  const f = frames(c.q);
  if (f.length !== c.frames.length) { console.error(`${f.length} frames, C++ has ${c.frames.length}`); process.exit(1); }
  for (let m = 0; m < f.length; ++m) {
    for (let i = 0; i < 16; ++i) {
      const scale = i >= 12 && i < 15 ? data.reach : 1;
      const d = Math.abs(f[m][i] - c.frames[m][i]) / scale;
      if (!(d <= worst)) { worst = d; where = `configuration ${k}, frame ${m}, entry ${i}`; }
    }
  }
}
console.log(`${robot.name}: ${data.configurations.length} configurations, largest difference ${worst.toExponential(2)} (${where})`);
process.exit(worst <= 1e-12 ? 0 : 1);
