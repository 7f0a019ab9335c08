// `npm start` serves the app: run scripts/start.mjs (set-up, wasm build, vite dev server)
// on a free port and check in chromium that the page's core answered.
import assert from 'node:assert/strict';
import { spawn } from 'node:child_process';
import { createServer } from 'node:net';
import { after, before, test } from 'node:test';
import { ROOT, cargoVersion, collectErrors, launchBrowser } from './harness.mjs';

let browser;
let child;

function freePort() {
  return new Promise((resolve, reject) => {
    const s = createServer();
    s.once('error', reject);
    s.listen(0, '127.0.0.1', () => {
      const { port } = s.address();
      s.close(() => resolve(port));
    });
  });
}

/** Start `npm start`'s script; resolves with its URL once vite says it is listening. */
async function start() {
  const port = await freePort();
  child = spawn(process.execPath, ['scripts/start.mjs', '--port', String(port), '--strictPort'], {
    cwd: ROOT,
    detached: true, // its own process group, so vite goes down with it
    stdio: ['ignore', 'pipe', 'pipe'],
    env: { ...process.env, NO_COLOR: '1' },
  });
  let output = '';
  const url = `http://127.0.0.1:${port}/`;
  return new Promise((resolve, reject) => {
    const timer = setTimeout(() => reject(new Error(`npm start did not serve within 120 s:\n${output}`)), 120_000);
    const onData = (chunk) => {
      // eslint-disable-next-line no-control-regex
      output += String(chunk).replace(/\x1b\[[0-9;]*m/g, ''); // CI=true turns colours on
      if (output.includes(`127.0.0.1:${port}`)) {
        clearTimeout(timer);
        resolve(url);
      }
    };
    child.stdout.on('data', onData);
    child.stderr.on('data', onData);
    child.once('exit', (code) => reject(new Error(`npm start exited with ${code}:\n${output}`)));
  });
}

before(async () => {
  browser = await launchBrowser();
});

after(async () => {
  if (child?.exitCode === null) {
    try {
      process.kill(-child.pid, 'SIGTERM');
    } catch {
      // already gone
    }
  }
  await browser?.close();
});

test('npm start serves the page and its core answers', { timeout: 180_000 }, async () => {
  const url = await start();
  const page = await browser.context.newPage();
  const errors = collectErrors(page);
  await page.goto(url);
  const label = page.locator('#core-version');
  await label.and(page.locator('[data-state="ready"], [data-state="error"]')).waitFor({ timeout: 30_000 });
  assert.equal(await label.getAttribute('data-state'), 'ready', await label.textContent());
  assert.ok((await label.textContent()).includes(cargoVersion()));
  assert.deepEqual(errors, []);
  await page.close();
});
