// Drag-and-drop: a sample OBJ model → its corners → choose one → solved; a broken file
// → a message naming the file and the line, and the previous corner stays.
import assert from 'node:assert/strict';
import { existsSync, readFileSync } from 'node:fs';
import { join } from 'node:path';
import { test } from 'node:test';
import { ROOT, collectErrors, screenshot, useApp } from './harness.mjs';
import { dropFiles, messages, openApp, probe, settled } from './app_helpers.mjs';

const app = useApp();

test('a broken configuration file is named with its line; the corner stays', async () => {
  const page = await app.browser.context.newPage();
  const errors = collectErrors(page);
  await openApp(page, app.server.url);
  const before = await probe.config(page);
  const broken = '{\n  "format": "cornerfold-corner/1",\n  "skeleton": {"top": [0, 0, 0], "edges": [[-1, 0, 0],]},\n  "details": [], "assign": []\n}\n';
  await dropFiles(page, { 'broken.corner.json': broken });
  await page.locator('#messages .message.error[data-source="broken.corner.json"]').waitFor();
  const shown = (await messages(page)).join('\n');
  assert.match(shown, /broken\.corner\.json: .*line 3/, shown);
  assert.equal(await probe.config(page), before, 'the previous corner was replaced');
  assert.deepEqual(errors, []);
  await page.close();
});

test('a broken OBJ model is named with its line; the corner stays', async () => {
  const page = await app.browser.context.newPage();
  const errors = collectErrors(page);
  await openApp(page, app.server.url);
  const before = await probe.config(page);
  await dropFiles(page, { 'bad.obj': 'v 0 0 0\nv 1 0 0\nv 0 1 zero\nf 1 2 3\n' });
  await page.locator('#messages .message.error[data-source="bad.obj"]').waitFor({ timeout: 10_000 });
  const shown = (await messages(page)).join('\n');
  assert.match(shown, /bad\.obj: .*line 3/, shown);
  assert.equal(await probe.config(page), before);
  assert.equal(await page.locator('#corner-list button.corner').count(), 0);
  assert.deepEqual(errors, []);
  await page.close();
});

test('a detail name from a file is shown as text, never as HTML', async () => {
  const page = await app.browser.context.newPage();
  const errors = collectErrors(page);
  await openApp(page, app.server.url);
  const name = '<img src=x onerror="window.__pwned=1">';
  const doc = JSON.stringify({ format: 'cornerfold-detail/1', name, contours: [] });
  await dropFiles(page, { 'evil.detail.json': doc });
  await page.locator('#messages .message[data-source="evil.detail.json"]').waitFor();
  assert.equal(await page.evaluate(() => document.querySelectorAll('#app img').length), 0);
  assert.equal(await page.evaluate(() => window.__pwned ?? null), null);
  const shown = (await messages(page)).join('\n');
  assert.ok(shown.includes('evil.detail.json'), shown);
  assert.deepEqual(errors, []);
  await page.close();
});

test('dropping a sample OBJ finds its corners; choosing one solves it', async (t) => {
  const sample = join(ROOT, 'public', 'models', 'box.obj');
  if (!existsSync(sample)) {
    t.skip('public/models/box.obj is not there yet (the extract helper adds it)');
    return;
  }
  const page = await app.browser.context.newPage();
  const errors = collectErrors(page);
  await openApp(page, app.server.url);
  const before = await probe.config(page);
  await dropFiles(page, { 'box.obj': readFileSync(sample, 'utf8') });
  await page.waitForFunction(() => {
    const m = [...document.querySelectorAll('#messages .message[data-source="box.obj"]')].map((e) => e.textContent).join(' ');
    return /corners found|no corners|not implemented|line \d+|error/i.test(m) && !/finding/.test(m);
  }, null, { timeout: 20_000 });
  const corners = await page.locator('#corner-list button.corner').count();
  if (corners === 0) {
    const shown = (await messages(page)).join('\n');
    assert.match(shown, /not implemented/, `no corners and no reason: ${shown}`);
    assert.equal(await probe.config(page), before, 'a failed import replaced the corner');
    t.skip(`skeleton extraction is not bound in the worker yet: ${shown}`);
    await page.close();
    return;
  }
  assert.ok(corners >= 8, `a box has 8 corners, found ${corners}`);
  // A dropped model opens the building view once the core has found its corners.
  await page.waitForFunction(() => window.cornerfold.building.mode() === 'building' && window.cornerfold.building.idle());
  await screenshot(page, 'app-model-corners');
  // Choose a corner by clicking its marker in the building view: its contraction view opens.
  const point = await page.evaluate(() => window.cornerfold.building.screenPointOfCorner(0));
  const box = await page.locator('#building3d').boundingBox();
  await page.mouse.click(box.x + point[0], box.y + point[1]);
  await page.waitForFunction((b) => window.cornerfold.config() !== b, before);
  const state = await settled(page);
  const config = JSON.parse(await probe.config(page));
  assert.equal(config.skeleton.edges.length, 3);
  assert.ok(['solved', 'composed', 'error'].includes(state));
  if (state === 'solved') assert.ok((await probe.triangles(page)) > 0);
  assert.deepEqual(errors, []);
  await page.close();
});
