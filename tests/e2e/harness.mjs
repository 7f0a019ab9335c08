// Browser test harness: serve web/dist on 127.0.0.1, drive Debian's chromium with
// playwright-core (never a downloaded browser), collect console errors, save screenshots
// to tests/e2e/artifacts/ (gitignored) for a person to look at.
import { spawnSync } from 'node:child_process';
import { existsSync, mkdirSync, mkdtempSync, readFileSync, rmSync, statSync } from 'node:fs';
import { createServer } from 'node:http';
import { tmpdir } from 'node:os';
import { dirname, extname, join, normalize, resolve, sep } from 'node:path';
import { fileURLToPath } from 'node:url';
import { after, before } from 'node:test';
import { chromium } from 'playwright-core';

export const ROOT = resolve(dirname(fileURLToPath(import.meta.url)), '..', '..');
export const DIST = join(ROOT, 'web', 'dist');
export const ARTIFACTS = join(ROOT, 'tests', 'e2e', 'artifacts');
export const CHROMIUM = process.env.CORNERFOLD_CHROMIUM ?? '/usr/bin/chromium';

export const CHROMIUM_ARGS = [
  '--headless',
  '--no-sandbox',
  '--disable-gpu',
  '--disable-quic',
  '--no-first-run',
  '--disable-background-networking',
  '--disable-component-update',
  '--disable-sync',
];

const MIME = {
  '.html': 'text/html; charset=utf-8',
  '.js': 'text/javascript; charset=utf-8',
  '.mjs': 'text/javascript; charset=utf-8',
  '.css': 'text/css; charset=utf-8',
  '.wasm': 'application/wasm',
  '.json': 'application/json; charset=utf-8',
  '.svg': 'image/svg+xml',
  '.png': 'image/png',
  '.obj': 'text/plain; charset=utf-8',
  '.txt': 'text/plain; charset=utf-8',
};

/** The policy the app must live with: no inline scripts, no eval (but wasm), same origin. */
export const CSP = [
  "default-src 'self'",
  "script-src 'self' 'wasm-unsafe-eval'",
  "worker-src 'self' blob:",
  "style-src 'self' 'unsafe-inline'",
  "img-src 'self' data: blob:",
  "connect-src 'self'",
  "object-src 'none'",
  "base-uri 'self'",
].join('; ');

/** Build web/dist when it is missing (npm test builds it before running these tests). */
export function ensureBuilt() {
  if (existsSync(join(DIST, 'index.html'))) return;
  const r = spawnSync(join(ROOT, 'node_modules', '.bin', 'vite'), ['build', '--config', 'web/vite.config.ts'], {
    cwd: ROOT,
    stdio: 'inherit',
  });
  if (r.status !== 0) throw new Error('vite build failed');
}

/** A static server for `root` on 127.0.0.1 at a free port. Resolves to { url, close }. */
export function serveStatic(root = DIST) {
  const server = createServer((req, res) => {
    const path = decodeURIComponent(new URL(req.url ?? '/', 'http://x').pathname);
    let file = normalize(join(root, path));
    if (file !== root && !file.startsWith(root + sep)) {
      res.writeHead(403).end('forbidden');
      return;
    }
    if (existsSync(file) && statSync(file).isDirectory()) file = join(file, 'index.html');
    if (!existsSync(file)) {
      res.writeHead(404, { 'content-type': 'text/plain' }).end(`not found: ${path}`);
      return;
    }
    res.writeHead(200, {
      'content-type': MIME[extname(file)] ?? 'application/octet-stream',
      'content-security-policy': CSP,
      'x-content-type-options': 'nosniff',
      'cache-control': 'no-store',
    });
    res.end(readFileSync(file));
  });
  return new Promise((resolvePromise, reject) => {
    server.once('error', reject);
    server.listen(0, '127.0.0.1', () => {
      const { port } = server.address();
      resolvePromise({ url: `http://127.0.0.1:${port}/`, close: () => new Promise((r) => server.close(r)) });
    });
  });
}

/** Debian's chromium in a fresh profile. Resolves to { context, close }. */
export async function launchBrowser() {
  if (!existsSync(CHROMIUM)) throw new Error(`${CHROMIUM} is missing: run node scripts/setup.mjs --browser`);
  const profile = mkdtempSync(join(tmpdir(), 'cornerfold-chromium-'));
  const context = await chromium.launchPersistentContext(profile, {
    executablePath: CHROMIUM,
    headless: true,
    args: CHROMIUM_ARGS,
    viewport: { width: 1280, height: 720 },
  });
  return {
    context,
    close: async () => {
      await context.close();
      rmSync(profile, { recursive: true, force: true });
    },
  };
}

/**
 * The fixture every page test shares: registers `before`/`after` hooks that build web/dist
 * when missing, serve `root` and launch chromium. The returned object's `server` and
 * `browser` are set once `before` has run (use them inside tests only).
 */
export function useApp({ root = DIST, build = true } = {}) {
  const app = { server: undefined, browser: undefined };
  before(async () => {
    if (build) ensureBuilt();
    app.server = await serveStatic(root);
    app.browser = await launchBrowser();
  });
  after(async () => {
    await app.browser?.close();
    await app.server?.close();
  });
  return app;
}

/** Messages that are not the app's errors. */
const IGNORED = [/GL Driver Message.*GPU stall due to ReadPixels/s];

/**
 * Collect the page's console errors, uncaught exceptions (page and workers) and failed
 * requests. Returns the live array; assert it is empty at the end of a test.
 */
export function collectErrors(page) {
  const errors = [];
  const keep = (text) => {
    if (!IGNORED.some((re) => re.test(text))) errors.push(text);
  };
  page.on('console', (m) => {
    if (m.type() === 'error') keep(`console: ${m.text()}`);
  });
  page.on('pageerror', (e) => keep(`page error: ${e.message}`));
  page.on('worker', (w) => {
    w.on('console', (m) => {
      if (m.type() === 'error') keep(`worker console: ${m.text()}`);
    });
  });
  page.on('requestfailed', (r) => keep(`request failed: ${r.url()} ${r.failure()?.errorText ?? ''}`));
  page.on('response', (r) => {
    if (r.status() >= 400) keep(`HTTP ${r.status()}: ${r.url()}`);
  });
  return errors;
}

/** Save a screenshot under tests/e2e/artifacts/NAME.png and return its path. */
export async function screenshot(page, name) {
  mkdirSync(ARTIFACTS, { recursive: true });
  const path = join(ARTIFACTS, `${name}.png`);
  await page.screenshot({ path, fullPage: false });
  return path;
}

/**
 * Pixel statistics of a canvas, read in the page: how many pixels differ from the
 * top-left one, and how many distinct colours (quantised) there are. A blank canvas has
 * 0 differing pixels. WebGL canvases are read through a 2d copy, so they need
 * `preserveDrawingBuffer` (or to be read right after a render).
 */
export function canvasStats(page, selector) {
  return page.evaluate((sel) => {
    const source = document.querySelector(sel);
    if (!(source instanceof HTMLCanvasElement)) throw new Error(`no canvas ${sel}`);
    const copy = document.createElement('canvas');
    copy.width = source.width;
    copy.height = source.height;
    const g = copy.getContext('2d');
    g.drawImage(source, 0, 0);
    const { data } = g.getImageData(0, 0, copy.width, copy.height);
    const colours = new Set();
    let differing = 0;
    for (let i = 0; i < data.length; i += 4) {
      if (data[i] !== data[0] || data[i + 1] !== data[1] || data[i + 2] !== data[2] || data[i + 3] !== data[3]) differing++;
      colours.add(((data[i] >> 4) << 12) | ((data[i + 1] >> 4) << 8) | ((data[i + 2] >> 4) << 4) | (data[i + 3] >> 4));
    }
    return { width: copy.width, height: copy.height, differing, colours: colours.size };
  }, selector);
}

/** The workspace version from Cargo.toml: what the core must report. */
export function cargoVersion() {
  const toml = readFileSync(join(ROOT, 'Cargo.toml'), 'utf8');
  const m = /\[workspace\.package\][^[]*?\nversion\s*=\s*"([^"]+)"/.exec(toml);
  if (!m) throw new Error('no [workspace.package] version in Cargo.toml');
  return m[1];
}
