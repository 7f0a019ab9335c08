// The page's IFC export: the button downloads the IFC4 file of the corner on screen,
// and it is the file the CLI writes for the same configuration (`solve --ifc`).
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
const unnamed = (text) => text.replace(/^FILE_NAME\(.*$/m, 'FILE_NAME').replace(/'cornerfold corner [^']*'/g, "'cornerfold corner'");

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

  const dir = mkdtempSync(join(tmpdir(), 'cornerfold-e2e-ifc-'));
  try {
    const config = join(dir, 'corner.json');
    writeFileSync(config, await probe.config(page)); // the page's configuration as JSON text
    const built = join(ROOT, 'target', 'debug', 'cornerfold');
    const args = ['solve', config, '--ifc', join(dir, 'corner.ifc')];
    const r = existsSync(built)
      ? spawnSync(built, args, { encoding: 'utf8' })
      : spawnSync('cargo', ['run', '-q', '-p', 'cornerfold-cli', '--', ...args], { cwd: ROOT, encoding: 'utf8' });
    assert.equal(r.status, 0, r.stderr);
    assert.equal(unnamed(text), unnamed(readFileSync(join(dir, 'corner.ifc'), 'utf8')));
  } finally {
    rmSync(dir, { recursive: true, force: true });
  }
  assert.deepEqual(errors, []);
  await page.close();
});
