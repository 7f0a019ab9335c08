// Share links: the link restores the same configuration and step (and the same mesh);
// a tampered, foreign or oversized link shows a clear message and the default corner;
// back/forward walks between configurations.
import assert from 'node:assert/strict';
import { test } from 'node:test';
import { collectErrors, useApp } from './harness.mjs';
import { cubeWith, hashFor, messages, openApp, probe, settled } from './app_helpers.mjs';

const app = useApp();

/** Edit the default so the link carries something that is not the default. */
async function editT(page, value) {
  await page.fill('#param-T', String(value));
  await settled(page);
  await page.waitForFunction((v) => JSON.parse(window.cornerfold.config()).params.T === v, value);
}

test('a shared link restores the configuration, the step and the mesh', async (t) => {
  const page = await app.browser.context.newPage();
  const errors = collectErrors(page);
  if ((await openApp(page, app.server.url)) !== 'solved') {
    // Share a corner the core solves, so the mesh is compared too.
    t.diagnostic('the default corner does not solve yet: sharing the parapet cube instead');
    await openApp(page, app.server.url + (await hashFor(page, cubeWith('parapet'))));
  }
  await editT(page, 0.02);
  const n = Number((await page.locator('#step-slider').getAttribute('max')) ?? 0);
  if (n > 1) await page.locator('#step-slider').fill(String(Math.floor(n / 2)));
  await page.click('#share');
  const link = await page.locator('#share[data-link]').getAttribute('data-link');
  assert.match(link, /#c=[A-Za-z0-9_-]+$/);
  const config = await probe.config(page);
  const step = await probe.step(page);
  const hash = await probe.hash(page);
  if (hash === null) t.diagnostic('no mesh to compare: the shared corner did not solve');

  const other = await app.browser.context.newPage();
  const otherErrors = collectErrors(other);
  await openApp(other, link);
  assert.equal(await probe.config(other), config);
  assert.equal(await probe.step(other), step);
  assert.equal(await probe.hash(other), hash);
  assert.equal(await other.locator('#param-T').inputValue(), '0.02');
  assert.deepEqual(errors, []);
  assert.deepEqual(otherErrors, []);
  await page.close();
  await other.close();
});

test('a tampered, foreign or oversized link shows a message and the default corner', async () => {
  const page = await app.browser.context.newPage();
  await openApp(page, app.server.url);
  const defaultConfig = await probe.config(page);
  await editT(page, 0.03);
  await page.click('#share');
  const link = await page.locator('#share[data-link]').getAttribute('data-link');
  await page.close();

  const foreign = await (async () => {
    // A well-formed link from a future format version, packed the same way.
    const p = await app.browser.context.newPage();
    await p.goto(app.server.url);
    const h = await p.evaluate(async () => {
      const json = JSON.stringify({ format: 'cornerfold-corner/9', skeleton: {}, details: [], assign: [] });
      const packed = await new Response(new Blob([json]).stream().pipeThrough(new CompressionStream('deflate-raw'))).arrayBuffer();
      return btoa(String.fromCharCode(...new Uint8Array(packed))).replace(/\+/g, '-').replace(/\//g, '_').replace(/=+$/, '');
    });
    await p.close();
    return `${app.server.url}#c=${h}`;
  })();
  const cases = [
    ['cut off', link.slice(0, link.length - 12), /damaged/],
    ['garbage', `${app.server.url}#c=@@not-a-link@@`, /damaged/],
    ['foreign version', foreign, /another version/],
    ['oversized', `${app.server.url}#c=${'A'.repeat(70_000)}`, /too long/],
  ];
  for (const [what, url, pattern] of cases) {
    const p = await app.browser.context.newPage();
    const errors = collectErrors(p);
    await openApp(p, url);
    const shown = (await messages(p)).join('\n');
    assert.match(shown, pattern, `${what}: ${shown}`);
    assert.match(shown, /default corner/, `${what}: ${shown}`);
    assert.equal(await probe.config(p), defaultConfig, `${what}: not the default`);
    // Still usable: an edit re-solves.
    await editT(p, 0.04);
    assert.deepEqual(errors, [], what);
    await p.close();
  }
});

test('back and forward walk between configurations', async () => {
  const page = await app.browser.context.newPage();
  const errors = collectErrors(page);
  await openApp(page, app.server.url);
  await editT(page, 0.02);
  await page.waitForFunction(() => location.hash.startsWith('#c='));
  const h1 = await page.evaluate(() => location.hash);
  await editT(page, 0.05);
  await page.waitForFunction((h) => location.hash !== h, h1);
  await page.goBack();
  await page.waitForFunction(() => JSON.parse(window.cornerfold.config()).params.T === 0.02);
  assert.equal(await page.locator('#param-T').inputValue(), '0.02');
  await page.goForward();
  await page.waitForFunction(() => JSON.parse(window.cornerfold.config()).params.T === 0.05);
  assert.deepEqual(errors, []);
  await page.close();
});
