// The real buildings of ../shared/realdata (`node scripts/bench.mjs --real`): each city
// object built natively (`cornerfold building FILE --repeat N --threads 1`: extraction and
// `solve_building` on the object's soup, median of N) and in WASM in Chromium (the building
// view's session per object: read from the file, extract, every corner, stitch and validate;
// bench/wasm.mjs `buildCity`), one row per file with the median over its objects.
import { existsSync, readFileSync } from 'node:fs';
import { join } from 'node:path';
import { spawnSync } from 'node:child_process';

import { launchBrowser } from '../tests/e2e/harness.mjs';
import { serve } from './server.mjs';

export const REAL_FILES = ['den-haag.city.json', 'rotterdam.city.json'];

export const realDir = (root) => process.env.CORNERFOLD_REALDATA ?? join(root, '..', 'shared', 'realdata');

const median = (xs) => {
  const s = xs.filter(Number.isFinite).sort((a, b) => a - b);
  return s.length ? s[Math.floor(s.length / 2)] : NaN;
};

/** Native: one entry per object with a skeleton (its median time and what it gave). */
export function realNative(root, file, repeat) {
  const exe = join(root, 'target', 'release', 'cornerfold');
  const path = join(realDir(root), file);
  const r = spawnSync(exe, ['building', path, '--threads', '1', '--repeat', String(repeat)], { cwd: root, encoding: 'utf8', maxBuffer: 1 << 28 });
  if (r.status !== 0) return { error: (r.stderr || r.stdout).trim().split('\n')[0] };
  const objects = JSON.parse(r.stdout).objects.filter((o) => o.timing);
  return {
    objects: objects.map((o) => ({ id: o.id, corners: o.corners, solved: o.corners_solved, closed: o.built && o.closed_manifold, median_ms: o.timing.median_ms, deterministic: o.timing.deterministic })),
  };
}

/** WASM: the same objects built in the page (bench/wasm.html over web/pkg). */
export async function realWasm(root, files, repeat) {
  const server = await serve(root);
  const browser = await launchBrowser();
  try {
    const page = await browser.context.newPage();
    await page.goto(`${server.url}bench/wasm.html`);
    await page.evaluate(() => window.__bench.ready);
    const out = {};
    for (const file of files) {
      const text = readFileSync(join(realDir(root), file), 'utf8');
      out[file] = await page.evaluate(([t, f, n]) => window.__bench.buildCity(t, f, n, 2), [text, file, repeat]);
    }
    await page.close();
    return out;
  } finally {
    await browser.close();
    await server.close();
  }
}

/** The section of docs/BENCHMARKS.md (a list of lines). */
export function realSection(native, wasm, { date, load, repeat }) {
  const L = ['## Real buildings, per building (`node scripts/bench.mjs --real`)', ''];
  L.push(`Measured ${date}, load average ${load} at the start, median of ${repeat} builds per object (after 2 warm-up builds in WASM). Natively the time is extraction + \`solve_building\` on the object's soup (the reading of the file excluded); in WASM it is what the page's building view does for one object: the session of \`FILE#ID\` (which reads the object from the file), every corner, stitching and the validator. Each object's median, then the median and the largest over the file's objects. Corners that fail early cost less than solved ones: read the time with the corners solved beside it.`, '');
  L.push('| file | objects | corners solved | closed | native, median (largest) per building | WASM, median (largest) per building | target (WASM) |', '| --- | ---: | ---: | ---: | ---: | ---: | --- |');
  for (const file of REAL_FILES) {
    const n = native[file] ?? {};
    const w = wasm?.[file] ?? [];
    if (n.error) {
      L.push(`| ${file} | — | — | — | ${n.error} | — | ≤ 50 ms |`);
      continue;
    }
    const objs = n.objects ?? [];
    const corners = objs.reduce((a, o) => a + o.corners, 0);
    const solved = objs.reduce((a, o) => a + o.solved, 0);
    const closed = objs.filter((o) => o.closed).length;
    const nm = median(objs.map((o) => o.median_ms));
    const nMax = Math.max(...objs.map((o) => o.median_ms));
    const wm = median(w.map((o) => o.median_ms));
    const wMax = Math.max(...w.map((o) => o.median_ms));
    const wErr = w.find((o) => o.error)?.error;
    const verdict = Number.isFinite(wm) ? (wm <= 50 ? 'met' : 'missed') : '—';
    const fmt = (x) => (Number.isFinite(x) ? `${x.toFixed(1)} ms` : '—');
    L.push(`| ${file} | ${objs.length} | ${solved} / ${corners} | ${closed} | ${fmt(nm)} (${fmt(nMax)}) | ${wasm?.error ? wasm.error : `${fmt(wm)} (${fmt(wMax)})${wErr ? `; an object threw: ${wErr}` : ''}`} | ≤ 50 ms: ${verdict} |`);
  }
  L.push('');
  return L;
}

export const haveRealData = (root) => REAL_FILES.every((f) => existsSync(join(realDir(root), f)));
