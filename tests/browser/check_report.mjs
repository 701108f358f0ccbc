// Opens an HTML report in headless Chromium as a person would and checks it:
// every image loads (complete, non-zero size), no console error or page error
// is logged, no request fails, and each expected figure is in the page text.
//   node check_report.mjs REPORT.html [--json report.json --figure a.b.c:DECIMALS ...] [--text TEXT ...]
//                         [--screenshot OUT.png]
// --figure formats a number of the JSON report with DECIMALS decimals (or Ng:
// N significant digits) and expects exactly that text in the page. Exit 0 when every check passes.
import fs from "node:fs";
import path from "node:path";
import puppeteer from "puppeteer-core";

const args = process.argv.slice(2);
const report = path.resolve(args.shift());
const texts = [], figures = [];
let json = null, screenshot = null;
while (args.length) {
  const flag = args.shift(), value = args.shift();
  if (flag === "--text") texts.push(value);
  else if (flag === "--figure") figures.push(value);
  else if (flag === "--json") json = JSON.parse(fs.readFileSync(value, "utf8"));
  else if (flag === "--screenshot") screenshot = value;
  else { console.error(`unknown option ${flag}`); process.exit(2); }
}
for (const f of figures) {
  const [key, decimals] = f.split(":");
  const value = key.split(".").reduce((o, k) => (o === undefined ? undefined : o[k]), json);
  if (typeof value !== "number") { console.error(`report JSON has no number at ${key}`); process.exit(1); }
  // DECIMALS as "4" is toFixed(4); "4g" is 4 significant digits without trailing zeros (C's %.4g).
  texts.push(decimals.endsWith("g") ? String(Number(value.toPrecision(Number(decimals.slice(0, -1))))) : value.toFixed(Number(decimals)));
}

const browser = await puppeteer.launch({
  executablePath: process.env.CHROMIUM || "/usr/bin/chromium",
  headless: true,
  // Generous bounds: a loaded CI machine (2 cores, the suite running beside it) is slow, never wrong.
  timeout: 180000,
  protocolTimeout: 180000,
  // WebGL (the embedded 3D view) without a GPU: SwiftShader, Chromium's software renderer.
  args: ["--no-sandbox", "--allow-file-access-from-files", "--use-angle=swiftshader", "--enable-unsafe-swiftshader"],
});
const problems = [], views = [];
try {
  const page = await browser.newPage();
  await page.setViewport({ width: 1200, height: 900 });
  page.on("console", (m) => { if (m.type() === "error") problems.push(`console error: ${m.text()}`); });
  page.on("pageerror", (e) => problems.push(`page error: ${e.message}`));
  page.on("requestfailed", (r) => problems.push(`request failed: ${r.url()} (${r.failure()?.errorText})`));
  await page.goto("file://" + report, { waitUntil: "load", timeout: 180000 });
  const images = await page.evaluate(() =>
    Array.from(document.images).map((i) => ({ src: i.getAttribute("src"), ok: i.complete && i.naturalWidth > 0, w: i.naturalWidth, h: i.naturalHeight })));
  if (images.length === 0) problems.push("the page has no image");
  for (const i of images) if (!i.ok) problems.push(`image did not load: ${i.src}`);
  // An embedded 3D view (kinegen view's page in an iframe) must start: its test hook appears.
  for (const frame of page.frames().filter((f) => f.url().endsWith("view.html"))) {
    try {
      await frame.waitForFunction(() => window.kinegenView !== undefined, { timeout: 180000 });
      views.push(await frame.evaluate(() => `${window.kinegenView.arms().join("+")} arm(s), ${window.kinegenView.solutions().length} IK solutions`));
    } catch (e) {
      problems.push(`the embedded view ${frame.url()} did not start: ${e.message}`);
    }
  }
  const text = await page.evaluate(() => document.body.innerText);
  for (const t of texts) if (!text.includes(t)) problems.push(`not in the page text: '${t}'`);
  if (screenshot) await page.screenshot({ path: screenshot, fullPage: true });
  console.log(`${report}: ${images.length} images loaded (${images.map((i) => `${i.src} ${i.w}x${i.h}`).join(", ")}); ` +
              `${texts.length} figures found${views.length ? "; embedded view: " + views.join(", ") : ""}`);
} finally {
  await browser.close();
}
if (problems.length) {
  for (const p of problems) console.error(`${report}: ${p}`);
  process.exit(1);
}
