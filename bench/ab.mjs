#!/usr/bin/env node
// A/B of the real buildings in WASM on a shared machine: a baseline build of the core
// (its web/pkg, e.g. main's) and this checkout's web/pkg in one Chromium page, each
// object built by both in turn (bench/ab-page.mjs). Wall times swing with the machine's
// load; the ratio of the two, object by object, does not. Prints per file the medians
// over objects, the median ratio (this / baseline) and whether every mesh hash agrees.
//
//   node bench/ab.mjs BASELINE_PKG_DIR [repeat]     (this checkout's web/pkg must be built)
import { cpSync, readFileSync, rmSync } from "node:fs";
import { join } from "node:path";

import { launchBrowser } from "../tests/e2e/harness.mjs";
import { REAL_FILES, realDir } from "./real.mjs";
import { serve } from "./server.mjs";
import { ROOT } from "../scripts/lib.mjs";

const [baseline, repeatArg] = process.argv.slice(2);
if (!baseline) {
  console.error("usage: node bench/ab.mjs BASELINE_PKG_DIR [repeat]");
  process.exit(2);
}
const repeat = Number(repeatArg ?? 21);
const copy = join(ROOT, "target", "bench", "pkg-base");
rmSync(copy, { recursive: true, force: true });
cpSync(baseline, copy, { recursive: true });
const median = (xs) => [...xs].sort((a, b) => a - b)[Math.floor(xs.length / 2)];

const server = await serve(ROOT);
const browser = await launchBrowser();
try {
  const page = await browser.context.newPage();
  await page.goto(`${server.url}bench/ab.html`);
  await page.evaluate(() => window.__ab.ready);
  for (const file of REAL_FILES) {
    const text = readFileSync(join(realDir(ROOT), file), "utf8");
    const load = readFileSync("/proc/loadavg", "utf8").split(" ").slice(0, 3).join(" ");
    const objs = await page.evaluate(([t, f, n]) => window.__ab.run(t, f, n), [text, file, repeat]);
    const ms = (x) => `${x.toFixed(1)} ms`;
    console.log(
      `${file}: baseline ${ms(median(objs.map((o) => o.base)))}, this ${ms(median(objs.map((o) => o.here)))} median per building; ` +
        `ratio ${median(objs.map((o) => o.here / o.base)).toFixed(3)}; hashes ${objs.every((o) => o.same) ? "identical" : "DIFFER"}; load ${load}`,
    );
  }
} finally {
  await browser.close();
  await server.close();
}
