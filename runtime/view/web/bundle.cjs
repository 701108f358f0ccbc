// Bundles the page's script (src/viewer.js) and three.js into one minified
// script with esbuild's API (it finds its own binary whether or not npm ran its
// install script).
//   node bundle.cjs NODE_MODULES_DIR OUTPUT.js
const path = require("node:path");
const [modules, output] = process.argv.slice(2);
const esbuild = require(path.join(modules, "esbuild"));
esbuild.buildSync({
  entryPoints: [path.join(__dirname, "src", "viewer.js")],
  bundle: true,
  format: "iife",
  minify: true,
  legalComments: "eof",
  logLevel: "warning",
  nodePaths: [modules],
  outfile: output,
});
