// The page survives (docs/ROBUSTNESS.md): a 50 MB garbage file, a link whose payload inflates past
// the limit, a link with a <script> in a detail name, and a panic in the worker each leave
// the page usable, with a clear message, and the previous corner still shown.
import assert from 'node:assert/strict';
import { test } from 'node:test';
import { collectErrors, useApp } from './harness.mjs';
import { messages, openApp, probe, settled } from './app_helpers.mjs';

const app = useApp();

async function editT(page, value) {
  await page.fill('#param-T', String(value));
  await settled(page);
  await page.waitForFunction((v) => JSON.parse(window.cornerfold.config()).params.T === v, value);
}

/** A page on a corner that is not the default (T edited), with its config and mesh hash. */
async function editedPage() {
  const page = await app.browser.context.newPage();
  const errors = collectErrors(page);
  await openApp(page, app.server.url);
  await editT(page, 0.02);
  const before = {
    config: await probe.config(page),
    hash: await probe.hash(page),
    state: await page.locator('#solve-status').getAttribute('data-state'),
  };
  return { page, errors, before };
}

async function waitForMessage(page, pattern) {
  await page.waitForFunction(
    (src) => [...document.querySelectorAll('#messages .message')].some((m) => new RegExp(src, 'i').test(m.textContent ?? '')),
    pattern.source,
    { timeout: 30_000 },
  );
  return (await messages(page)).join('\n');
}

/** The corner on screen is still the one before, and an edit still re-solves. */
async function stillUsable(page, before, what) {
  await settled(page);
  assert.equal(await probe.config(page), before.config, `${what}: the configuration changed`);
  assert.equal(await probe.hash(page), before.hash, `${what}: the mesh on screen changed`);
  // usable: edits are taken and answered by the (restarted) core: away and back gives
  // the same corner again
  await editT(page, 0.01);
  await editT(page, 0.02);
  assert.equal(await page.locator('#solve-status').getAttribute('data-state'), before.state, `${what}: the edit was not answered as before`);
  assert.equal(await probe.hash(page), before.hash, `${what}: the same edit gave another mesh`);
}

/** deflate-raw + base64url, as the page's share codec packs a link. */
async function packLink(page, json) {
  return page.evaluate(async (text) => {
    const packed = await new Response(new Blob([text]).stream().pipeThrough(new CompressionStream('deflate-raw'))).arrayBuffer();
    const bytes = new Uint8Array(packed);
    let bin = '';
    for (let i = 0; i < bytes.length; i += 0x8000) bin += String.fromCharCode(...bytes.subarray(i, i + 0x8000));
    return btoa(bin).replace(/\+/g, '-').replace(/\//g, '_').replace(/=+$/, '');
  }, json);
}

test('a 50 MB garbage file dropped: a message, the corner stays', async () => {
  const { page, errors, before } = await editedPage();
  await page.evaluate(() => {
    // 50 MB of bytes that are no format at all (fixed-seed xorshift in the page)
    const bytes = new Uint8Array(50 * 1024 * 1024);
    let x = 0x9e3779b9;
    for (let i = 0; i < bytes.length; i++) {
      x ^= x << 13;
      x ^= x >>> 17;
      x ^= x << 5;
      bytes[i] = x & 0xff;
    }
    const dt = new DataTransfer();
    dt.items.add(new File([bytes], 'garbage.obj', { type: 'application/octet-stream' }));
    for (const type of ['dragenter', 'dragover', 'drop']) {
      document.body.dispatchEvent(new DragEvent(type, { bubbles: true, cancelable: true, dataTransfer: dt }));
    }
  });
  const shown = await waitForMessage(page, /garbage\.obj/);
  assert.match(shown, /garbage\.obj/, shown);
  await stillUsable(page, before, '50 MB garbage');
  assert.deepEqual(errors, []);
  await page.close();
});

test('a link whose payload inflates past the limit: refused, the corner stays', async () => {
  const { page, errors, before } = await editedPage();
  // 8 MiB of one repeated byte packs to a few kB: far below the link length limit,
  // far above the unpacked limit.
  const bomb = await packLink(page, '{"format":"cornerfold-corner/1","pad":"' + 'x'.repeat(8 * 1024 * 1024) + '"}');
  assert.ok(bomb.length < 64 * 1024, `the bomb link is short (${bomb.length} chars)`);
  await page.evaluate((h) => {
    location.hash = h;
  }, `#c=${bomb}`);
  const shown = await waitForMessage(page, /unpacked|larger/);
  assert.match(shown, /current corner is kept/, shown);
  await stillUsable(page, before, 'inflating link');
  assert.deepEqual(errors, []);
  await page.close();
});

test('a link with a <script> in a detail name: shown as text, never run', async () => {
  const page = await app.browser.context.newPage();
  const errors = collectErrors(page);
  await page.goto(app.server.url);
  const hostile = '<script>window.__pwned=1</script><img src=x onerror="window.__pwned=2">';
  const config = {
    format: 'cornerfold-corner/1',
    skeleton: { top: [0, 0, 0], edges: [[-1, 0, -1], [0, -1, -1], [1, 1, -1]] },
    details: ['library:parapet', { format: 'cornerfold-detail/1', name: hostile, contours: [] }],
    assign: [0, 0, 1],
  };
  const link = `${app.server.url}#c=${await packLink(page, JSON.stringify(config))}`;
  await page.close();

  const p = await app.browser.context.newPage();
  const pErrors = collectErrors(p);
  await openApp(p, link);
  assert.equal(await p.evaluate(() => window.__pwned), undefined, 'the script in the name ran');
  assert.equal(await p.locator('#messages script, #messages img').count(), 0, 'markup from the link became elements');
  // the page still answers: an edit re-solves or reports, and the probes work
  await p.fill('#param-T', '0.02');
  await settled(p);
  assert.equal(await p.evaluate(() => window.__pwned), undefined);
  assert.deepEqual(errors, []);
  assert.deepEqual(pErrors, []);
  await p.close();
});

test('a panic inside the worker: reported, worker restarted, the corner stays', async () => {
  const { page, errors, before } = await editedPage();
  await page.evaluate(() => window.cornerfold.crashCoreForTest('robust test'));
  const shown = await waitForMessage(page, /restarted/);
  assert.match(shown, /last corner stays on screen/, shown);
  await stillUsable(page, before, 'worker panic');
  // The panic hook logs the panic to the worker's console on purpose; nothing else may.
  assert.deepEqual(
    errors.filter((e) => !/panic requested by a test: robust test|panicked at/.test(e)),
    [],
  );
  await page.close();
});
