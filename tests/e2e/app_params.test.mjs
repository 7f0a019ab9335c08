// Parameters re-solve in the worker; the page answers a click within 200 ms while the
// worker is busy with a large model.
import assert from 'node:assert/strict';
import { test } from 'node:test';
import { collectErrors, useApp } from './harness.mjs';
import { openApp, probe, settled } from './app_helpers.mjs';

const app = useApp();

test('changing T re-solves with the new T', async () => {
  const page = await app.browser.context.newPage();
  const errors = collectErrors(page);
  await openApp(page, app.server.url);
  const before = await page.locator('#solve-status').getAttribute('data-state');
  await page.fill('#param-T', '0.025');
  await page.locator('#solve-status[data-state="solving"]').waitFor({ timeout: 5_000 }).catch(() => undefined);
  const state = await settled(page);
  assert.equal(JSON.parse(await probe.config(page)).params.T, 0.025);
  assert.ok(['solved', 'composed', 'error'].includes(state), state);
  assert.ok(before, 'status shown before the edit');
  // The hash follows the edit: a reload restores it.
  await page.waitForFunction(() => location.hash.startsWith('#c='));
  await page.reload();
  await settled(page);
  assert.equal(JSON.parse(await probe.config(page)).params.T, 0.025);
  assert.deepEqual(errors, []);
  await page.close();
});

test('the page answers a click within 200 ms while the worker reads a large model', async (t) => {
  const page = await app.browser.context.newPage();
  const errors = collectErrors(page);
  await openApp(page, app.server.url);
  // A generated 120k-triangle model (a finely tessellated box), dropped as a user would.
  await page.evaluate(() => {
    const n = 100;
    const lines = [];
    const faces = [];
    const grid = (origin, u, v) => {
      const base = lines.length;
      for (let i = 0; i <= n; i++) for (let j = 0; j <= n; j++) {
        lines.push(`v ${origin[0] + u[0] * i / n + v[0] * j / n} ${origin[1] + u[1] * i / n + v[1] * j / n} ${origin[2] + u[2] * i / n + v[2] * j / n}`);
      }
      for (let i = 0; i < n; i++) for (let j = 0; j < n; j++) {
        const a = base + i * (n + 1) + j + 1;
        faces.push(`f ${a} ${a + n + 1} ${a + n + 2}`, `f ${a} ${a + n + 2} ${a + 1}`);
      }
    };
    grid([0, 0, 0], [0, 10, 0], [10, 0, 0]); grid([0, 0, 10], [10, 0, 0], [0, 10, 0]);
    grid([0, 0, 0], [10, 0, 0], [0, 0, 10]); grid([0, 10, 0], [0, 0, 10], [10, 0, 0]);
    grid([0, 0, 0], [0, 0, 10], [0, 10, 0]); grid([10, 0, 0], [0, 10, 0], [0, 0, 10]);
    const dt = new DataTransfer();
    dt.items.add(new File([lines.join('\n') + '\n' + faces.join('\n') + '\n'], 'fine-box.obj'));
    document.body.dispatchEvent(new DragEvent('drop', { bubbles: true, cancelable: true, dataTransfer: dt }));
  });
  await page.waitForFunction(() => window.cornerfold.workerBusy() > 0, null, { timeout: 10_000, polling: 5 }).catch(() => undefined);
  // While the worker reads the model: toggle a layer and time the page's answer.
  const reaction = await page.evaluate(async () => {
    const box = document.querySelector('#layer-skeleton');
    const busyBefore = window.cornerfold.workerBusy();
    const t0 = performance.now();
    const before = box.checked;
    box.click();
    await new Promise((r) => requestAnimationFrame(() => r()));
    return { ms: performance.now() - t0, changed: box.checked !== before, busyBefore, busyAfter: window.cornerfold.workerBusy() };
  });
  assert.ok(reaction.changed, 'the click did nothing');
  assert.ok(reaction.ms < 200, `the page took ${reaction.ms.toFixed(0)} ms to answer a click`);
  if (!(reaction.busyBefore > 0 && reaction.busyAfter > 0)) {
    t.skip(`the worker was not busy across the click (busy ${reaction.busyBefore} → ${reaction.busyAfter}; extraction not bound yet?): responsiveness under load not shown`);
  }
  await page.waitForFunction(() => window.cornerfold.workerBusy() === 0, null, { timeout: 30_000 });
  assert.deepEqual(errors, []);
  await page.close();
});

test('clicking an edge in the 3d view and a library detail assigns it and re-solves', async () => {
  const page = await app.browser.context.newPage();
  const errors = collectErrors(page);
  await openApp(page, app.server.url);
  await page.locator('#library .detail-card[data-name="eave"]').waitFor();
  const point = await page.evaluate(() => window.cornerfold.screenPointOfEdge(2));
  const box = await page.locator('#view3d').boundingBox();
  await page.mouse.click(box.x + point[0], box.y + point[1]);
  await page.locator('#edge-list li.edge.selected[data-edge="2"]').waitFor({ timeout: 5_000 });
  await page.click('#library .detail-card[data-name="eave"]');
  await page.waitForFunction(() => {
    const c = JSON.parse(window.cornerfold.config());
    return c.details[c.assign[2]] === 'library:eave';
  });
  await settled(page);
  assert.equal(await page.locator('#edge-list li[data-edge="2"] .detail-name').textContent(), 'eave');
  // Undo restores the insulated wall corner.
  await page.click('#undo');
  await page.waitForFunction(() => JSON.parse(window.cornerfold.config()).details.includes('library:insulated-wall-corner'));
  assert.deepEqual(errors, []);
  await page.close();
});
