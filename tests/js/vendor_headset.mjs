// Copies roslib and the ES modules it imports into web_assets/headset/vendor/ and writes an
// import map for them, so the headset page works offline from a clean clone after
// `npm install` here (roslib 2.x ships no browser bundle; its own importmap.js points at a CDN).
import { cpSync, mkdirSync, rmSync, writeFileSync } from "node:fs";
import { dirname, join } from "node:path";
import { fileURLToPath } from "node:url";

const here = dirname(fileURLToPath(import.meta.url));
const vendor = join(here, "..", "..", "web_assets", "headset", "vendor");

// Bare specifier -> browser entry inside the package (the files roslib's importmap.js names).
const ENTRIES = {
  roslib: "dist/RosLib.js",
  eventemitter3: "dist/eventemitter3.esm.js", // index.mjs wraps the CommonJS file
  uuid: "dist/index.js",
  bson: "lib/bson.mjs",
  cbor2: "lib/index.js",
  "@cto.af/wtf8": "lib/index.js",
  "fast-png": "lib/index.js",
  fflate: "esm/browser.js",
  iobuffer: "lib/iobuffer.js",
};

rmSync(vendor, { recursive: true, force: true });
mkdirSync(vendor, { recursive: true });
const imports = {};
for (const [name, entry] of Object.entries(ENTRIES)) {
  cpSync(join(here, "node_modules", name), join(vendor, name), { recursive: true });
  imports[name] = `./${name}/${entry}`;
}
// A classic script that inserts the import map before any module loads (as roslib's own
// importmap.js does), resolving entries relative to this file.
const script = `(map => {
  const base = document.currentScript.src;
  const abs = Object.fromEntries(Object.entries(map).map(([k, v]) => [k, new URL(v, base).href]));
  document.head.appendChild(Object.assign(document.createElement("script"),
    { type: "importmap", textContent: JSON.stringify({ imports: abs }) }));
})(${JSON.stringify(imports, null, 2)});
`;
writeFileSync(join(vendor, "importmap.js"), script);
writeFileSync(join(vendor, ".gitignore"), "# written by tests/js/vendor_headset.mjs at npm install\n*\n");
console.log(`vendored ${Object.keys(ENTRIES).length} packages into ${vendor}`);
