// Opens a `kinegen view` page in headless Chromium as a person would and checks it:
// no console or page error, no request outside the page's folder, one slider per
// joint, a canvas that is not blank, the page's tool pose equal to `kinegen fk` at
// each given configuration, and as many IK solutions as `kinegen ik`.
//   node check_view.mjs DIR/index.html --fk "KINEGEN fk ROBOT [--calibration CAL]" [--ik-count N]
//                       [--arms nominal,calibrated] [--note TEXT]... [--meshes N] [--solve x,y,z,r,p,y]
//                       [--screenshot OUT.png]
// --fk is the command whose --json output (rotation, translation) the page must
// equal at 10 random configurations within the limits. Prints the page's size, its
// load time and the largest difference. --solve types a target into the IK panel and
// presses "solve" (the page's own numeric IK): at least one solution must appear, and a
// click on each must put the tool on the target. Exit 0 when every check passes.
import fs from "node:fs";
import path from "node:path";
import { execFileSync } from "node:child_process";
import puppeteer from "puppeteer-core";

const args = process.argv.slice(2);
const page_file = path.resolve(args.shift());
let fk = null, ikCount = null, arms = null, meshes = null, screenshot = null, solve = null;
const notes = [];
while (args.length) {
  const flag = args.shift(), value = args.shift();
  if (flag === "--fk") fk = value.split(" ");
  else if (flag === "--ik-count") ikCount = Number(value);
  else if (flag === "--arms") arms = value.split(",");
  else if (flag === "--note") notes.push(value);
  else if (flag === "--meshes") meshes = Number(value);
  else if (flag === "--solve") solve = value;
  else if (flag === "--screenshot") screenshot = value;
  else { console.error(`unknown option ${flag}`); process.exit(2); }
}
const folder = path.dirname(page_file);
const problems = [];
const browser = await puppeteer.launch({
  executablePath: process.env.CHROMIUM || "/usr/bin/chromium",
  headless: true,
  // Generous bounds: a loaded CI machine (2 cores, the suite running beside it) is slow, never wrong.
  timeout: 180000,
  protocolTimeout: 180000,
  // WebGL without a GPU: SwiftShader, Chromium's software renderer.
  args: ["--no-sandbox", "--use-angle=swiftshader", "--enable-unsafe-swiftshader", "--ignore-gpu-blocklist"],
});
try {
  const page = await browser.newPage();
  await page.setViewport({ width: 1400, height: 900 });
  page.on("console", (m) => { if (m.type() === "error") problems.push(`console error: ${m.text()}`); });
  page.on("pageerror", (e) => problems.push(`page error: ${e.message}`));
  page.on("dialog", async (d) => { problems.push(`the page opened a dialog: ${d.message()}`); await d.dismiss(); });
  page.on("requestfailed", (r) => problems.push(`request failed: ${r.url()}`));
  page.on("request", (r) => {
    const url = r.url();
    const inside = url.startsWith("data:") || url.startsWith("blob:") ||
                   (url.startsWith("file://") && path.resolve(decodeURIComponent(url.slice(7))).startsWith(folder + path.sep));
    if (!inside && url !== "file://" + page_file) problems.push(`request outside the page's folder: ${url}`);
  });
  const started = Date.now();
  await page.goto("file://" + page_file, { waitUntil: "load", timeout: 180000 });
  try {
    await page.waitForFunction(() => window.kinegenView !== undefined, { timeout: 180000 });
  } catch (e) {
    for (const p of problems) console.error(`${page_file}: ${p}`);
    throw new Error(`window.kinegenView was not set within 180 s: ${e.message}`);
  }
  const loaded = Date.now() - started;
  const view = await page.evaluate(() => ({ dof: window.kinegenView.dof, arms: window.kinegenView.arms(),
                                            sliders: document.querySelectorAll("input.joint").length,
                                            notes: window.kinegenView.notes() }));
  if (view.sliders !== view.dof) problems.push(`${view.sliders} sliders for ${view.dof} joints`);
  if (arms && JSON.stringify(view.arms) !== JSON.stringify(arms)) problems.push(`arms ${view.arms} (expected ${arms})`);
  for (const n of notes) if (!view.notes.some((x) => x.includes(n))) problems.push(`no note contains '${n}': ${JSON.stringify(view.notes)}`);
  const shownMeshes = await page.evaluate(() => window.kinegenView.meshes());
  if (meshes !== null && shownMeshes !== meshes) problems.push(`${shownMeshes} meshes shown, expected ${meshes}`);
  // Not blank: the share of canvas pixels that differ from the background.
  const drawn = await page.evaluate(() => {
    window.kinegenView.render();
    const c = document.querySelector("#scene canvas");
    const copy = document.createElement("canvas");
    copy.width = c.width; copy.height = c.height;
    const g = copy.getContext("2d");
    g.drawImage(c, 0, 0);
    const d = g.getImageData(0, 0, c.width, c.height).data;
    let other = 0;
    for (let i = 0; i < d.length; i += 4) if (Math.abs(d[i] - 0xf4) + Math.abs(d[i + 1] - 0xf5) + Math.abs(d[i + 2] - 0xf7) > 24) ++other;
    return other / (d.length / 4);
  });
  if (!(drawn > 0.01)) problems.push(`the canvas is blank (${(100 * drawn).toFixed(2)} % of its pixels drawn)`);
  if (screenshot) await page.screenshot({ path: screenshot });  // at the page's first configuration
  const robot = await page.evaluate(() => ({ ...window.kinegenArms[0].robot }));
  let worst = 0, seed = 7;
  const random = () => { seed = (seed * 16807) % 2147483647; return seed / 2147483647; };
  const configurations = fk ? 10 : 0;
  for (let k = 0; k < configurations; ++k) {
    const q = robot.lower.map((lo, i) => {
      const a = Number.isFinite(lo) ? lo : -Math.PI, b = Number.isFinite(robot.upper[i]) ? robot.upper[i] : Math.PI;
      return a + (b - a) * random();
    });
    const expected = JSON.parse(execFileSync(fk[0], [...fk.slice(1), "--q=" + q.join(","), "--json"], { encoding: "utf8" }));
    const pose = await page.evaluate((q) => { window.kinegenView.setJoints(q); return window.kinegenView.toolPose(); }, q);
    for (let i = 0; i < 3; ++i) {
      worst = Math.max(worst, Math.abs(pose.position[i] - expected.translation[i]) / robot.reach);
      for (let j = 0; j < 3; ++j) worst = Math.max(worst, Math.abs(pose.rotation[i][j] - expected.rotation[i][j]));
    }
  }
  if (!(worst <= 1e-9)) problems.push(`tool pose differs from kinegen fk by ${worst} (relative to the reach)`);
  const solutions = await page.evaluate(() => window.kinegenView.solutions().length);
  if (ikCount !== null && solutions !== ikCount) problems.push(`${solutions} IK solutions in the page, kinegen ik has ${ikCount}`);
  if (solve) {
    await page.$eval("#target-box", (box, v) => { box.value = v; }, solve);
    await page.click("#ik-panel-solve");
    const found = await page.$$eval("#solutions li", (items) => items.length);
    if (found === 0) problems.push(`the page's IK found no solution of ${solve}`);
    const [x, y, z] = solve.split(",").map(Number);
    const r = await page.evaluate(() => window.kinegenArms[0].robot.reach);
    let farthest = 0;
    for (let i = 0; i < found; ++i) {
      await page.click(`#solutions li:nth-child(${i + 1})`);
      const p = await page.evaluate(() => window.kinegenView.toolPose().position);
      farthest = Math.max(farthest, Math.hypot(p[0] - x, p[1] - y, p[2] - z) / r);
    }
    if (!(farthest <= 1e-9)) problems.push(`a page IK solution puts the tool ${farthest} of the reach from the target`);
    console.log(`page IK of ${solve}: ${found} solutions, the farthest tool ${farthest.toExponential(2)} of the reach from the target`);
    const back = await page.evaluate((n) => window.kinegenView.solutions().length, 0);
    if (back !== found) problems.push(`solutions() has ${back}, the list ${found}`);
  }
  const size = fs.statSync(page_file).size;
  console.log(`${page_file}: ${(size / 1024).toFixed(0)} KB, loaded in ${loaded} ms; ${view.dof} sliders; ` +
              `${(100 * drawn).toFixed(1)} % of the canvas drawn; ${shownMeshes} meshes; ${configurations} configurations, largest difference ` +
              `${worst.toExponential(2)} of the reach; ${solutions} IK solutions; arms ${view.arms}`);
} finally {
  await browser.close();
}
if (problems.length) {
  for (const p of problems) console.error(`${page_file}: ${p}`);
  process.exit(1);
}
