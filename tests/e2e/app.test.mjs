// The built app in headless chromium: it loads, the WASM core answers from its worker,
// both canvases show something, and nothing is logged as an error.
import assert from 'node:assert/strict';
import { test } from 'node:test';
import { canvasStats, cargoVersion, collectErrors, screenshot, useApp } from './harness.mjs';

const app = useApp();

test('the page loads, the core answers its version, both canvases are drawn', async () => {
  const page = await app.browser.context.newPage();
  const errors = collectErrors(page);
  await page.goto(app.server.url);
  const label = page.locator('#core-version');
  await label.and(page.locator('[data-state="ready"], [data-state="error"]')).waitFor({ timeout: 15_000 });
  assert.equal(await label.getAttribute('data-state'), 'ready', await label.textContent());
  assert.match(await label.textContent(), new RegExp(`\\b${cargoVersion().replaceAll('.', '\\.')}\\b`));

  // The views draw when the first solve arrives from the worker, a moment after the core is
  // ready: poll (a fresh CI clone once read the 3d canvas before its first frame).
  for (const canvas of ['#view3d', '#view2d']) {
    let stats = await canvasStats(page, canvas);
    for (let i = 0; i < 100 && !(stats.differing > 100 && stats.colours > 2); i++) {
      await page.waitForTimeout(100);
      stats = await canvasStats(page, canvas);
    }
    assert.ok(stats.width > 0 && stats.height > 0, `${canvas} has no size`);
    assert.ok(stats.differing > 100 && stats.colours > 2, `${canvas} looks blank after 10 s: ${JSON.stringify(stats)}`);
  }
  await screenshot(page, 'first-load');
  assert.deepEqual(errors, []);
  await page.close();
});
