// Shared steps of the app's browser tests (tests/e2e/app_*.test.mjs) on the web helper's
// harness: open the page and wait until the first solve has answered, drop files through a
// synthetic DataTransfer, read the page's probes, ask the CLI for the same configuration.
import { spawnSync } from 'node:child_process';
import { mkdtempSync, writeFileSync, existsSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { ROOT } from './harness.mjs';

/** Wait until the solve of the current configuration has answered (solved, composed or error). */
export async function settled(page, timeout = 20_000) {
  await page.waitForFunction(() => window.cornerfold?.idle(), null, { timeout });
  return page.locator('#solve-status').getAttribute('data-state');
}

export async function openApp(page, url) {
  await page.goto(url);
  await page.locator('#core-version[data-state="ready"]').waitFor({ timeout: 20_000 });
  return settled(page);
}

/** Drop files (name → text) on the page as a user would. */
export async function dropFiles(page, files) {
  await page.evaluate((entries) => {
    const dt = new DataTransfer();
    for (const [name, text] of entries) dt.items.add(new File([text], name, { type: 'text/plain' }));
    for (const type of ['dragenter', 'dragover', 'drop']) {
      document.body.dispatchEvent(new DragEvent(type, { bubbles: true, cancelable: true, dataTransfer: dt }));
    }
  }, Object.entries(files));
}

export const probe = {
  config: (page) => page.evaluate(() => window.cornerfold.config()),
  step: (page) => page.evaluate(() => window.cornerfold.step()),
  triangles: (page) => page.evaluate(() => window.cornerfold.triangleCount()),
  hash: (page) => page.evaluate(() => window.cornerfold.meshHash()),
};

/** The messages shown in the page, as text. */
export function messages(page) {
  return page.locator('#messages .message').allTextContents();
}

/** A PNG-free fingerprint of a canvas: its pixels hashed in the page. */
export function canvasFingerprint(page, selector) {
  return page.evaluate((sel) => {
    const c = document.querySelector(sel);
    const copy = document.createElement('canvas');
    copy.width = c.width;
    copy.height = c.height;
    const g = copy.getContext('2d');
    g.drawImage(c, 0, 0);
    const d = g.getImageData(0, 0, copy.width, copy.height).data;
    let h = 0x811c9dc5;
    for (let i = 0; i < d.length; i += 4) h = Math.imul(h ^ (d[i] | (d[i + 1] << 8) | (d[i + 2] << 16)), 0x01000193) >>> 0;
    return h.toString(16);
  }, selector);
}

/** Wait for the 2d view to have redrawn (it renders on the next animation frame). */
export function frames(page, n = 2) {
  return page.evaluate((k) => new Promise((r) => {
    const step = () => (k-- <= 0 ? r() : requestAnimationFrame(step));
    step();
  }), n);
}

/**
 * `cornerfold solve` on the same configuration: { ok, triangles, output }. The triangle
 * count is read from the CLI's own output (a JSON "triangles" field or "N triangles").
 */
export function cliSolve(configJson) {
  const dir = mkdtempSync(join(tmpdir(), 'cornerfold-e2e-'));
  const file = join(dir, 'corner.json');
  writeFileSync(file, configJson);
  const built = join(ROOT, 'target', 'debug', 'cornerfold');
  const r = existsSync(built)
    ? spawnSync(built, ['solve', file], { encoding: 'utf8' })
    : spawnSync('cargo', ['run', '-q', '-p', 'cornerfold-cli', '--', 'solve', file], { cwd: ROOT, encoding: 'utf8' });
  const output = `${r.stdout}\n${r.stderr}`;
  let triangles = null;
  try {
    const v = JSON.parse(r.stdout);
    triangles = v.triangles ?? v.mesh?.triangles ?? v.report?.triangles ?? null;
    if (Array.isArray(triangles)) triangles = triangles.length;
  } catch {
    const m = /(\d+)\s+triangles/.exec(output);
    if (m) triangles = Number(m[1]);
  }
  return { ok: r.status === 0, triangles, output };
}

/** The `#c=` hash of a configuration, packed in the page as a share link is. */
export function hashFor(page, config) {
  return page.evaluate(async (json) => {
    const packed = await new Response(new Blob([json]).stream().pipeThrough(new CompressionStream('deflate-raw'))).arrayBuffer();
    let bin = '';
    for (const b of new Uint8Array(packed)) bin += String.fromCharCode(b);
    return '#c=' + btoa(bin).replace(/\+/g, '-').replace(/\//g, '_').replace(/=+$/, '');
  }, JSON.stringify(config));
}

/** A cube corner with one library detail on every edge. */
export function cubeWith(detail) {
  return {
    format: 'cornerfold-corner/1',
    skeleton: { top: [0, 0, 0], edges: [[-1, 0, 0], [0, -1, 0], [0, 0, -1]] },
    details: [`library:${detail}`],
    assign: [0, 0, 0],
    params: { T: 0.01, alpha_deg: 20, score_field: 'x+y2', cap: 'extend' },
  };
}
