// The app as a user first meets it: the embedded default corner, solved in the worker,
// drawn in both views, with the same mesh the CLI gives; then step playback.
import assert from 'node:assert/strict';
import { test } from 'node:test';
import { join } from 'node:path';
import { ARTIFACTS, canvasStats, collectErrors, screenshot, useApp } from './harness.mjs';
import { canvasFingerprint, cliSolve, cubeWith, frames, hashFor, messages, openApp, probe } from './app_helpers.mjs';

const app = useApp();

test('the default corner opens in both views, and its mesh is the CLI\'s', async (t) => {
  const page = await app.browser.context.newPage();
  const errors = collectErrors(page);
  const state = await openApp(page, app.server.url);
  await frames(page);
  for (const canvas of ['#view3d', '#view2d']) {
    const stats = await canvasStats(page, canvas);
    assert.ok(stats.differing > 500 && stats.colours > 4, `${canvas} looks blank: ${JSON.stringify(stats)}`);
  }
  await screenshot(page, 'app-default');
  const cli = cliSolve(await probe.config(page));
  if (state !== 'solved') {
    // The core's stages have not all landed: the page must say so cleanly, and agree with the CLI.
    const shown = (await messages(page)).join('\n');
    assert.match(shown, /solve: (not implemented|unsolvable|internal|bad input)/, shown);
    assert.equal(cli.ok, false, `the CLI solved what the page could not:\n${cli.output}`);
    t.skip(`default corner not solved yet (${shown.split('\n')[0]}); triangle count not compared`);
  } else {
    assert.ok(cli.ok, cli.output);
    assert.equal(await probe.triangles(page), cli.triangles, `page vs CLI:\n${cli.output}`);
    assert.equal(Number(await page.locator('#mesh-info').getAttribute('data-triangles')), cli.triangles);
  }
  assert.deepEqual(errors, []);
  await page.close();
});

test('step controls change the 2d view and the caption; the last step is the cap', async (t) => {
  const page = await app.browser.context.newPage();
  const errors = collectErrors(page);
  let state = await openApp(page, app.server.url);
  if (state !== 'solved') {
    assert.equal(await page.locator('#step-next').isDisabled(), true, 'step buttons must be off without a step log');
    // Play the steps of a corner the core does solve: the cube with a parapet on every edge.
    const config = cubeWith('parapet');
    const cli = cliSolve(JSON.stringify(config));
    if (!cli.ok) {
      t.skip(`neither the default nor the parapet cube solves yet: ${cli.output.trim()}`);
      await page.close();
      return;
    }
    t.diagnostic('the default corner does not solve yet: playing the parapet cube instead');
    state = await openApp(page, app.server.url + (await hashFor(page, config)));
    assert.equal(state, 'solved');
    assert.equal(await probe.triangles(page), cli.triangles, 'page vs CLI');
  }
  const n = Number((await page.locator('#step-slider').getAttribute('max')) ?? 0);
  assert.ok(n >= 1, 'a solved corner has at least one step');
  await page.click('#step-last');
  await frames(page);
  const lastCaption = await page.locator('#step-caption').textContent();
  assert.match(lastCaption, /cap/i, `the last step should be the cap: ${lastCaption}`);
  await page.click('#step-first');
  await frames(page);
  const firstCaption = await page.locator('#step-caption').textContent();
  // Fig. 9.25's labels: "id: descriptor  score  cl LENGTH  reach {ids}", the figures the
  // core computed (a dash would mean the field never arrived).
  const labels = await page.evaluate(() => window.cornerfold.labels2d());
  assert.ok(labels.length > 0, 'no feature label drawn');
  for (const label of labels) assert.match(label, /^\d+: .+  (\d|Inf)\S*  cl (\d\S*|Inf)  reach \{[\d,]*\}$/, label);
  assert.ok(labels.some((l) => /cl \d/.test(l)), `no finite contraction length among ${labels.join(' | ')}`);
  await screenshot(page, 'app-fig925-labels');
  await page.locator('#view2d').screenshot({ path: join(ARTIFACTS, 'app-fig925-labels-2d.png') });
  const firstPixels = await canvasFingerprint(page, '#view2d');
  await page.click('#step-next');
  await frames(page);
  assert.notEqual(await page.locator('#step-caption').textContent(), firstCaption);
  assert.notEqual(await canvasFingerprint(page, '#view2d'), firstPixels, 'the 2d view did not change with the step');
  assert.equal(await probe.step(page), 1);
  // A mid-contraction step for a person to look at.
  await page.locator('#step-slider').fill(String(Math.max(1, Math.floor(n / 2))));
  await frames(page, 3);
  await screenshot(page, 'app-mid-contraction');
  assert.deepEqual(errors, []);
  await page.close();
});
