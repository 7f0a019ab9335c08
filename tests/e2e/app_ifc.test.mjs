// The page's IFC exports: the corner view's button downloads the IFC4 file of the corner
// on screen, the building view's that of the building; each is the file the CLI writes
// for the same input (`solve --ifc`, `building --ifc`).
import assert from 'node:assert/strict';
import { spawnSync } from 'node:child_process';
import { existsSync, mkdtempSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { test } from 'node:test';
import { collectErrors, ROOT, useApp } from './harness.mjs';
import { openApp, probe } from './app_helpers.mjs';

const app = useApp();

/** The file without what names the configuration (FILE_NAME, the project and building). */
const unnamed = (text) => text.replace(/^FILE_NAME\(.*$/m, 'FILE_NAME').replace(/'cornerfold (corner|building) [^']*'/g, "'cornerfold $1'");

/** The CLI with `args`; the output file `out` in a temporary directory, read as text. */
function cliFile(args, out, inputs = {}) {
  const dir = mkdtempSync(join(tmpdir(), 'cornerfold-e2e-ifc-'));
  try {
    for (const [name, text] of Object.entries(inputs)) writeFileSync(join(dir, name), text);
    const full = args.map((a) => a.replace('{dir}', dir));
    const built = join(ROOT, 'target', 'debug', 'cornerfold');
    const r = existsSync(built)
      ? spawnSync(built, full, { encoding: 'utf8' })
      : spawnSync('cargo', ['run', '-q', '-p', 'cornerfold-cli', '--', ...full], { cwd: ROOT, encoding: 'utf8' });
    assert.equal(r.status, 0, r.stderr);
    return readFileSync(join(dir, out), 'utf8');
  } finally {
    rmSync(dir, { recursive: true, force: true });
  }
}

test('the IFC button downloads the corner as IFC4, the same file as the CLI writes', async () => {
  const page = await app.browser.context.newPage();
  const errors = collectErrors(page);
  assert.equal(await openApp(page, app.server.url), 'solved');
  const [download] = await Promise.all([page.waitForEvent('download'), page.click('#export-ifc')]);
  assert.match(download.suggestedFilename(), /\.ifc$/);
  const text = readFileSync(await download.path(), 'utf8');
  assert.ok(text.startsWith('ISO-10303-21;\nHEADER;\n'), text.slice(0, 80));
  assert.match(text, /FILE_SCHEMA\(\('IFC4'\)\);/);
  // the default corner: three edges with a detail each and the cap
  assert.equal(text.match(/=IFCBUILDINGELEMENTPROXY\(/g)?.length, 4);

  // the page's configuration as JSON text
  const native = cliFile(['solve', '{dir}/corner.json', '--ifc', '{dir}/corner.ifc'], 'corner.ifc', { 'corner.json': await probe.config(page) });
  assert.equal(unnamed(text), unnamed(native));
  assert.deepEqual(errors, []);
  await page.close();
});

test('the building view\'s IFC button downloads the box building, the same file as the CLI writes', async () => {
  const page = await app.browser.context.newPage();
  const errors = collectErrors(page);
  await openApp(page, app.server.url);
  await page.locator('#mode-building').click();
  await page.locator('#building-sample').selectOption('box');
  await page.waitForFunction(() => {
    const x = window.cornerfold?.building;
    return x && x.idle() && x.state() === 'solved';
  }, null, { timeout: 60_000 });
  const [download] = await Promise.all([page.waitForEvent('download'), page.click('#building-export-ifc')]);
  assert.match(download.suggestedFilename(), /box-building\.ifc$/);
  const text = readFileSync(await download.path(), 'utf8');
  assert.match(text, /FILE_SCHEMA\(\('IFC4'\)\);/);
  assert.ok((text.match(/=IFCBUILDINGELEMENTPROXY\(/g)?.length ?? 0) > 0);
  const native = cliFile(['building', join(ROOT, 'public', 'models', 'box.obj'), '--ifc', '{dir}/box.ifc'], 'box.ifc');
  assert.equal(unnamed(text), unnamed(native));
  assert.deepEqual(errors, []);
  await page.close();
});
