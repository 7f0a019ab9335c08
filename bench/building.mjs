// The 100-corner building in the browser (issue 10): the page's building view solves the
// generated comb (tests/e2e/building_models.mjs) in the worker, corner by corner. Measured
// in the worker: plan (read + extract + assign) + every corner + finish (edge sweeps, face
// interiors, validator) — the core's time, without the turns given to the event loop
// between corners; also from the page's request to its answer.
import { launchBrowser } from '../tests/e2e/harness.mjs';
import { dropFiles } from '../tests/e2e/app_helpers.mjs';
import { combObj } from '../tests/e2e/building_models.mjs';
import { serve } from './server.mjs';

export async function building100(dist, runs) {
  const server = await serve(dist, { isolated: true });
  const browser = await launchBrowser();
  const samples = [];
  try {
    for (let r = 0; r < runs; r++) {
      const page = await browser.context.newPage();
      await page.goto(server.url);
      await page.locator('#core-version[data-state="ready"]').waitFor({ timeout: 30_000 });
      await page.locator('#mode-building').click();
      const settled = () => page.waitForFunction(() => {
        const b = window.cornerfold.building;
        return b.idle() && (b.state() === 'solved' || b.state() === 'error');
      }, null, { timeout: 120_000 });
      // A first small building warms the worker and the view (as a user would have).
      await page.locator('#building-sample').selectOption('box');
      await page.waitForFunction(() => document.querySelector('#building-model')?.textContent?.includes('box.obj'));
      await settled();
      await dropFiles(page, { 'comb-100.obj': combObj(12) });
      await page.waitForFunction(() => document.querySelector('#building-model')?.textContent?.includes('comb-100.obj'));
      await page.waitForFunction(() => window.cornerfold.building.state() === 'solving');
      await settled();
      const s = await page.evaluate(() => ({
        times: window.cornerfold.building.times(),
        corners: window.cornerfold.building.corners().length,
        solved: window.cornerfold.building.corners().filter((c) => c.solved).length,
        triangles: window.cornerfold.building.triangles(),
        isolated: window.crossOriginIsolated,
      }));
      samples.push(s);
      await page.close();
    }
  } finally {
    await browser.close();
    await server.close();
  }
  return { samples };
}
