// The real core worker in a real browser, spoken to directly with the protocol of
// web/src/worker/protocol.ts: it says ready, answers by id with typed errors, and after
// a panic in the core reports it and closes, while a new worker answers again.
import assert from 'node:assert/strict';
import { readdirSync } from 'node:fs';
import { join } from 'node:path';
import { before, test } from 'node:test';
import { DIST, cargoVersion, collectErrors, useApp } from './harness.mjs';

const app = useApp();
let workerPath;

before(() => {
  workerPath = readdirSync(join(DIST, 'assets')).find((f) => /^core\.worker-.*\.js$/.test(f));
  assert.ok(workerPath, 'vite build emitted no core.worker-*.js');
});

test('the worker answers by id, reports a panic with its message, and a new worker answers', async () => {
  const page = await app.browser.context.newPage();
  const errors = collectErrors(page);
  await page.goto(app.server.url);
  const result = await page.evaluate(async (url) => {
    const talk = (worker, requests, until) =>
      new Promise((resolve, reject) => {
        const seen = [];
        const timer = setTimeout(() => reject(new Error(`timeout; seen ${JSON.stringify(seen)}`)), 10_000);
        worker.addEventListener('message', (e) => {
          seen.push(e.data);
          if (until(seen)) {
            clearTimeout(timer);
            resolve(seen);
          }
        });
        worker.addEventListener('error', (e) => reject(new Error(`worker error: ${e.message}`)));
        for (const r of requests) worker.postMessage(r);
      });
    const first = new Worker(url, { type: 'module' });
    const answers = await talk(
      first,
      [
        { id: 7, type: 'parseConfig', config: '{"format": 1', file: 'shared.json' },
        { id: 8, type: 'version' },
        { id: 9, type: 'panicForTest', message: 'boom in a browser' },
      ],
      (seen) => seen.some((m) => m.type === 'crashed'),
    );
    const second = new Worker(url, { type: 'module' });
    const again = await talk(second, [{ id: 1, type: 'version' }], (seen) => seen.some((m) => m.id === 1));
    second.terminate();
    return { answers, again };
  }, `${app.server.url}assets/${workerPath}`);

  const version = cargoVersion();
  const [ready, ...rest] = result.answers;
  assert.deepEqual(ready, { type: 'ready', version });
  const byId = new Map(rest.filter((m) => 'id' in m).map((m) => [m.id, m]));
  assert.equal(byId.get(7).ok, false);
  assert.equal(byId.get(7).error.kind, 'bad_input');
  assert.match(byId.get(7).error.message, /^shared\.json: line 1, column \d+: /);
  assert.deepEqual(byId.get(8), { id: 8, type: 'version', ok: true, result: version });
  assert.equal(byId.get(9).error.kind, 'panic');
  assert.match(byId.get(9).error.message, /panic requested by a test: boom in a browser/);
  const crashed = rest.find((m) => m.type === 'crashed');
  assert.equal(crashed.error.kind, 'panic');
  assert.ok(result.again.some((m) => m.id === 1 && m.ok && m.result === version), JSON.stringify(result.again));

  // The panic hook logs the panic to the worker's console on purpose; nothing else may.
  const unexpected = errors.filter((e) => !e.includes('boom in a browser'));
  assert.deepEqual(unexpected, []);
  await page.close();
});
