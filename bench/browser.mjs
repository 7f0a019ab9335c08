// The browser half of `npm run bench`: WASM solve times in headless Chromium (the bench
// page bench/wasm.html over web/pkg) and the first paint of the app (web/dist).
import { readFileSync } from 'node:fs';
import { join } from 'node:path';

import { launchBrowser } from '../tests/e2e/harness.mjs';
import { serve } from './server.mjs';

/** Solve every case in the page: per case median/p95, and the corpus total. */
export async function wasmCorpus(root, cases, { repeat, warmup, rounds }) {
  const server = await serve(root);
  const browser = await launchBrowser();
  try {
    const page = await browser.context.newPage();
    const errors = [];
    page.on('pageerror', (e) => errors.push(e.message));
    await page.goto(`${server.url}bench/wasm.html`);
    const info = await page.evaluate(() => window.__bench.ready);
    const payload = cases.map((c) => ({ name: c.name, text: readFileSync(c.path, 'utf8') }));
    const perCase = await page.evaluate(([cs, r, w]) => window.__bench.solveEach(cs, r, w), [payload, repeat, warmup]);
    const totals = await page.evaluate(([cs, n]) => window.__bench.corpusTotal(cs, n), [payload, rounds]);
    const userAgent = await page.evaluate(() => navigator.userAgent);
    await page.close();
    return { info, userAgent, perCase, totals, errors };
  } finally {
    await browser.close();
    await server.close();
  }
}

/**
 * First paint of the default corner: from navigation start to the UI's marker
 * (`performance.mark('cornerfold:first-solved-frame')` or `window.__cornerfoldFirstPaint`,
 * whichever the UI sets), else until #solve-status says "solved" and both canvases are
 * non-blank (polled every animation frame).
 */
export async function firstPaint(dist, runs) {
  const server = await serve(dist, { isolated: false });
  const browser = await launchBrowser();
  const samples = [];
  const phasesSeen = [];
  let method = null;
  try {
    for (let r = 0; r < runs; r++) {
      const page = await browser.context.newPage();
      await page.goto(server.url, { waitUntil: 'commit' });
      const result = await page.evaluate(
        () =>
          new Promise((resolve) => {
            const started = performance.now();
            const blank = (sel) => {
              const c = document.querySelector(sel);
              if (!(c instanceof HTMLCanvasElement) || c.width === 0 || c.height === 0) return true;
              try {
                const copy = document.createElement('canvas');
                copy.width = c.width;
                copy.height = c.height;
                const g = copy.getContext('2d');
                g.drawImage(c, 0, 0);
                const { data } = g.getImageData(0, 0, copy.width, copy.height);
                for (let i = 4; i < data.length; i += 4 * 97) {
                  if (data[i] !== data[0] || data[i + 1] !== data[1] || data[i + 2] !== data[2]) return false;
                }
              } catch {
                return true;
              }
              return true;
            };
            let coreReady = null;
            const phases = (ms) => {
              const nav = performance.getEntriesByType('navigation')[0];
              return { dom_content_loaded_ms: nav?.domContentLoadedEventEnd ?? null, core_ready_ms: coreReady, ms };
            };
            const tick = () => {
              if (coreReady === null && document.querySelector('#core-version')?.getAttribute('data-state') === 'ready') coreReady = performance.now();
              const mark = performance.getEntriesByName('cornerfold:first-solved-frame')[0];
              if (mark) return resolve({ ms: mark.startTime, method: 'performance.mark cornerfold:first-solved-frame' });
              if (typeof window.__cornerfoldFirstPaint === 'number') {
                return resolve({ ms: window.__cornerfoldFirstPaint, method: 'window.__cornerfoldFirstPaint' });
              }
              const state = document.querySelector('#solve-status')?.getAttribute('data-state');
              if (state === 'error') return resolve({ ms: null, method: `#solve-status error: ${document.querySelector('#solve-status')?.textContent}` });
              // "composed": the page shows the composition because the solve failed; that is
              // still the first painted frame of the default corner, and the report says so.
              if ((state === 'solved' || state === 'composed') && !blank('#view3d') && !blank('#view2d')) {
                return resolve({ ...phases(performance.now()), method: `#solve-status "${state}" and both canvases non-blank (polled each frame)` });
              }
              if (performance.now() - started > 20000) return resolve({ ms: null, method: 'timeout after 20 s' });
              requestAnimationFrame(tick);
            };
            tick();
          }),
      );
      samples.push(result.ms);
      phasesSeen.push(result);
      method = result.method;
      await page.close();
    }
  } finally {
    await browser.close();
    await server.close();
  }
  const med = (k) => {
    const xs = phasesSeen.map((p) => p[k]).filter((x) => Number.isFinite(x)).sort((a, b) => a - b);
    return xs.length ? xs[Math.floor(xs.length / 2)] : null;
  };
  return { samples, method, dom_content_loaded_ms: med('dom_content_loaded_ms'), core_ready_ms: med('core_ready_ms') };
}

export const distDir = (root) => join(root, 'web', 'dist');
