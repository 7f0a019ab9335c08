// Skeleton extraction (§9.1) on a 100k-triangle polygon soup: natively through
// `cornerfold skeleton MODEL.obj --timing` (read and extract times it prints, median over
// runs) and in WASM inside Chromium through the binding the page finds in web/pkg.
import { existsSync, readFileSync } from 'node:fs';
import { join } from 'node:path';
import { spawnSync } from 'node:child_process';

import { launchBrowser } from '../tests/e2e/harness.mjs';
import { serve } from './server.mjs';

const median = (xs) => {
  const s = [...xs].sort((a, b) => a - b);
  return s[Math.floor(s.length / 2)];
};

/** The WASM binding (crates/wasm/src/model.rs): (bytes, file, scale, options JSON) → JSON. */
export const EXTRACT_BINDINGS = ['extractSkeleton'];

export async function extraction(root, { quick }) {
  const model = join(root, 'target', 'bench', 'big-100k.obj');
  const gen = join(root, 'scripts', 'gen-models.mjs');
  if (!existsSync(gen)) return { error: 'scripts/gen-models.mjs is missing (extraction not landed)' };
  if (!existsSync(model)) {
    const r = spawnSync(process.execPath, [gen, '--big', '100000', '--out', model], { cwd: root, encoding: 'utf8' });
    if (r.status !== 0) return { error: `gen-models --big failed: ${r.stderr.trim()}` };
  }
  const text = readFileSync(model, 'utf8');
  const triangles = (text.match(/^f /gm) ?? []).length;
  const exe = join(root, 'target', 'release', 'cornerfold');
  const native = { read: [], extract: [] };
  for (let k = 0; k < (quick ? 2 : 5); k++) {
    const r = spawnSync(exe, ['skeleton', model, '--timing'], { cwd: root, encoding: 'utf8', maxBuffer: 1 << 28 });
    const m = /(\d+) triangles; read ([\d.]+) ms, extract ([\d.]+) ms/.exec(r.stderr);
    if (r.status !== 0 || !m) return { error: `cornerfold skeleton --timing: ${r.stderr.trim().slice(0, 300)}` };
    native.triangles = Number(m[1]);
    native.read.push(Number(m[2]));
    native.extract.push(Number(m[3]));
  }
  const out = {
    model: 'target/bench/big-100k.obj (node scripts/gen-models.mjs --big 100000)',
    faces: triangles,
    triangles: native.triangles,
    native_read_ms: median(native.read),
    native_extract_ms: median(native.extract),
  };
  const server = await serve(root);
  const browser = await launchBrowser();
  try {
    const page = await browser.context.newPage();
    await page.goto(`${server.url}bench/wasm.html`);
    await page.evaluate(() => window.__bench.ready);
    out.wasm = await page.evaluate(
      async ([names, runs]) => {
        const core = await import('/web/pkg/cornerfold_wasm.js');
        const name = names.find((n) => typeof core[n] === 'function');
        if (!name) return { error: `no extraction binding in web/pkg (looked for ${names.join(', ')})` };
        // The bytes as a dropped file gives them: read + extract inside the call.
        const bytes = new Uint8Array(await (await fetch('/target/bench/big-100k.obj')).arrayBuffer());
        const samples = [];
        let triangles = null;
        for (let k = 0; k < runs; k++) {
          const t0 = performance.now();
          const result = core[name](bytes, 'big-100k.obj', 'm', '');
          samples.push(performance.now() - t0);
          triangles = JSON.parse(result).triangles ?? triangles;
        }
        samples.sort((a, b) => a - b);
        return { binding: name, triangles, median_ms: samples[Math.floor(samples.length / 2)], samples };
      },
      [EXTRACT_BINDINGS, quick ? 2 : 5],
    );
    await page.close();
  } finally {
    await browser.close();
    await server.close();
  }
  return out;
}
