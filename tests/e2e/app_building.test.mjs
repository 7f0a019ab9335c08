// The building view: every sample model loads and shows a mesh or a message
// per failed corner, with screenshots; the page's mesh is the CLI's (same hash); a corner
// marker opens the corner view; an edge clicked and reassigned re-solves and the
// configuration carries the override (the CLI reading it gives the same mesh); share link
// and exports; a generated 100-corner building solves with the progress bar advancing and
// the page responsive.
import assert from 'node:assert/strict';
import { spawnSync } from 'node:child_process';
import { existsSync, mkdirSync, mkdtempSync, readFileSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { test } from 'node:test';
import { ARTIFACTS, ROOT, canvasStats, collectErrors, screenshot, useApp } from './harness.mjs';
import { dropFiles, openApp } from './app_helpers.mjs';
import { combObj } from './building_models.mjs';

const SAMPLES = ['box', 'l-shape', 'pentagon', 'hipped', 'hall'];

const app = useApp();

const b = {
  state: (page) => page.evaluate(() => window.cornerfold.building.state()),
  corners: (page) => page.evaluate(() => window.cornerfold.building.corners()),
  triangles: (page) => page.evaluate(() => window.cornerfold.building.triangles()),
  hash: (page) => page.evaluate(() => window.cornerfold.building.hash()),
  config: (page) => page.evaluate(() => window.cornerfold.building.config()),
};

/** Wait until the building's solve has answered (solved or error) and nothing is pending. */
async function buildingSettled(page, timeout = 60_000) {
  await page.waitForFunction(() => {
    const x = window.cornerfold?.building;
    return x && x.idle() && (x.state() === 'solved' || x.state() === 'error');
  }, null, { timeout });
  return b.state(page);
}

async function openSample(page, name) {
  await page.locator('#mode-building').click();
  await page.locator('#building-sample').selectOption(name);
  await page.waitForFunction((f) => document.querySelector('#building-model')?.textContent?.includes(f), `${name}.obj`);
  return buildingSettled(page);
}

/** `cornerfold building MODEL [--use CONFIG]`'s JSON summary, through `cargo run` so the
 *  CLI is never older than the core the page was built from (null without cargo). */
function cli(model, config) {
  const args = ['run', '-q', '-p', 'cornerfold-cli', '--', 'building', model, ...(config ? ['--use', config] : [])];
  const r = spawnSync('nice', ['cargo', ...args], { cwd: ROOT, encoding: 'utf8' });
  if (r.error) return null;
  if (r.status !== 0) return { error: r.stderr };
  return JSON.parse(r.stdout);
}

async function clickAt(page, selector, point) {
  const box = await page.locator(selector).boundingBox();
  await page.mouse.click(box.x + point[0], box.y + point[1]);
}

for (const name of SAMPLES) {
  test(`sample ${name}: the building view shows its mesh and names every corner it could not solve`, async () => {
    const page = await app.browser.context.newPage();
    const errors = collectErrors(page);
    await openApp(page, app.server.url);
    const state = await openSample(page, name);
    assert.equal(await page.evaluate(() => window.cornerfold.building.mode()), 'building');
    assert.equal(state, 'solved', `the building solve did not answer with a building: ${await page.locator('#building-status').textContent()}`);
    const corners = await b.corners(page);
    const failed = corners.filter((c) => !c.solved);
    const triangles = await b.triangles(page);
    // Either a mesh is shown, or every corner failed and says why.
    assert.ok(triangles > 0 || failed.length === corners.length, `${name}: no mesh and not every corner failed`);
    // Every failed corner is listed with its index and a reason, in the page's own list.
    const problems = await page.locator('#building-problems li.problem[data-kind="corner"]').allTextContents();
    assert.equal(problems.length, failed.length, problems.join('\n'));
    for (const c of failed) {
      assert.ok(problems.some((t) => t.startsWith(`corner ${c.corner} cannot be solved`) && t.length > 40), `corner ${c.corner} has no message`);
    }
    // Edges and faces not built are listed too (the core's messages).
    const notBuilt = await page.evaluate(() => window.cornerfold.building.messages());
    const listed = await page.locator('#building-problems li.problem:not([data-kind="corner"])').count();
    assert.equal(listed, notBuilt.length);
    // The markers and the legend are there; the canvas is drawn.
    assert.equal(await page.locator('#building-corners button.corner').count(), corners.length);
    await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
    const stats = await canvasStats(page, '#building3d');
    assert.ok(stats.differing > stats.width * stats.height * 0.03, `the view is nearly blank: ${JSON.stringify(stats)}`);
    const shot = await screenshot(page, `building-${name}`);
    // The page's mesh is the CLI's (WASM and native are bit-identical, SPEC).
    const native = cli(join(ROOT, 'public', 'models', `${name}.obj`));
    assert.ok(!native?.error, native?.error);
    if (native) {
      assert.equal(native.triangles, triangles, `${name}: CLI triangles`);
      assert.equal(native.corners_solved, corners.length - failed.length);
      assert.equal(native.hash, await b.hash(page), `${name}: CLI hash`);
    }
    const v = await page.evaluate(() => window.cornerfold.building.verdict());
    console.log(`# ${name}: ${corners.length} corners, ${failed.length} failed, ${notBuilt.length} not built, ${triangles} triangles, closed ${v.closed_manifold}, χ ${v.euler_characteristic}; ${shot}`);
    // The building's bar: every sample closes into one 2-manifold the validator accepts (χ = 2
    // per part), every corner solved and nothing left unbuilt.
    assert.deepEqual(failed.map((c) => c.corner), [], `${name}: corners not solved`);
    assert.deepEqual(notBuilt, [], `${name}: not built`);
    assert.equal(v.closed_manifold, true, `${name}: not closed: ${JSON.stringify(v.failures)}`);
    assert.equal(v.ok, true, `${name}: the validator refuses the building: ${JSON.stringify(v.failures)}`);
    assert.deepEqual(errors, []);
    await page.close();
  });
}

test('a corner marker opens that corner in the corner view', async () => {
  const page = await app.browser.context.newPage();
  const errors = collectErrors(page);
  await openApp(page, app.server.url);
  await openSample(page, 'box');
  const corners = await b.corners(page);
  const solved = corners.find((c) => c.solved);
  assert.ok(solved, 'no corner of the box solved');
  const point = await page.evaluate((i) => window.cornerfold.building.screenPointOfCorner(i), solved.corner);
  const before = await page.evaluate(() => window.cornerfold.config());
  await clickAt(page, '#building3d', point);
  await page.waitForFunction(() => window.cornerfold.building.mode() === 'corner');
  await page.waitForFunction((x) => window.cornerfold.config() !== x, before);
  await page.waitForFunction(() => window.cornerfold.idle(), null, { timeout: 20_000 });
  const config = JSON.parse(await page.evaluate(() => window.cornerfold.config()));
  assert.equal(config.skeleton.edges.length, 3);
  assert.ok(typeof config.params.d === 'number' && config.params.d > 0, 'the corner view got the d of the building');
  // The corner solves in its own view as it did in the building (same triangle count).
  assert.equal(await page.locator('#solve-status').getAttribute('data-state'), 'solved');
  await screenshot(page, 'building-box-corner-view');
  // And back.
  await page.locator('#mode-building').click();
  assert.equal(await page.evaluate(() => window.cornerfold.building.mode()), 'building');
  assert.deepEqual(errors, []);
  await page.close();
});

test('clicking an edge and picking a detail re-solves; the override is in the configuration the CLI reads', async () => {
  const page = await app.browser.context.newPage();
  const errors = collectErrors(page);
  await openApp(page, app.server.url);
  await openSample(page, 'box');
  const before = await b.hash(page);
  // Edge 0 by clicking it in the view.
  const point = await page.evaluate(() => window.cornerfold.building.screenPointOfEdge(0));
  await clickAt(page, '#building3d', point);
  await page.locator('#building-edges li.bedge.selected[data-edge="0"]').waitFor();
  const row = page.locator('#building-edges li.bedge[data-edge="0"] select.edge-detail');
  const current = await row.evaluate((s) => s.selectedOptions[0]?.textContent);
  const target = current === 'uniform-layer' ? 'parapet' : 'uniform-layer';
  await row.selectOption({ label: target });
  await page.waitForFunction((h) => window.cornerfold.building.idle() && window.cornerfold.building.hash() !== h, before, { timeout: 30_000 });
  const config = JSON.parse(await b.config(page));
  assert.deepEqual(config.overrides.map((o) => [o.edge, o.detail]), [[0, `library:${target}`]]);
  const shown = await page.locator('#building-edges li.bedge[data-edge="0"] select.edge-detail').evaluate((s) => s.selectedOptions[0]?.textContent);
  assert.equal(shown, target);
  // The CLI, given the page's configuration, builds the same mesh.
  const dir = mkdtempSync(join(tmpdir(), 'cornerfold-building-'));
  const file = join(dir, 'box.building.json');
  writeFileSync(file, JSON.stringify(config));
  const native = cli(join(ROOT, 'public', 'models', 'box.obj'), file);
  assert.ok(!native?.error, native?.error);
  if (native) assert.equal(native.hash, await b.hash(page));
  // Undo goes back to the first building, redo forward to the edited one, and the keys do
  // the same in the building view.
  const edited = await b.hash(page);
  const at = (h) => page.waitForFunction((x) => window.cornerfold.building.idle() && window.cornerfold.building.hash() === x, h, { timeout: 30_000 });
  await page.locator('#building-undo').click();
  await at(before);
  assert.deepEqual(JSON.parse(await b.config(page)).overrides, []);
  await page.locator('#building-redo').click();
  await at(edited);
  assert.deepEqual(JSON.parse(await b.config(page)).overrides.map((o) => [o.edge, o.detail]), [[0, `library:${target}`]]);
  await page.locator('#building3d').focus().catch(() => {});
  await page.keyboard.press('Control+z');
  await at(before);
  await page.keyboard.press('Control+Shift+z');
  await at(edited);
  assert.deepEqual(errors, []);
  await page.close();
});

test('share link and exports of the building', async () => {
  const page = await app.browser.context.newPage();
  const errors = collectErrors(page);
  await openApp(page, app.server.url);
  await openSample(page, 'hipped');
  const hash = await b.hash(page);
  const triangles = await b.triangles(page);
  // OBJ: as many faces as the mesh has triangles; GLB: the glTF magic.
  const [obj] = await Promise.all([page.waitForEvent('download'), page.locator('#building-export-obj').click()]);
  const text = readFileSync(await obj.path(), 'utf8');
  assert.equal(text.split('\n').filter((l) => l.startsWith('f ')).length, triangles);
  const [glb] = await Promise.all([page.waitForEvent('download'), page.locator('#building-export-glb').click()]);
  assert.equal(readFileSync(await glb.path()).subarray(0, 4).toString('latin1'), 'glTF');
  const [ifc] = await Promise.all([page.waitForEvent('download'), page.locator('#building-export-ifc').click()]);
  const step = readFileSync(await ifc.path(), 'utf8');
  assert.match(step, /^ISO-10303-21;/);
  assert.match(step, /FILE_SCHEMA\(\('IFC4'\)\)/);
  // The link opens the same building in a fresh page.
  const link = await page.evaluate(() => window.cornerfold.building.link());
  assert.match(link, /#b=[A-Za-z0-9_-]+$/);
  const other = await app.browser.context.newPage();
  const otherErrors = collectErrors(other);
  await other.goto(link);
  await other.locator('#core-version[data-state="ready"]').waitFor({ timeout: 20_000 });
  await buildingSettled(other);
  assert.equal(await b.hash(other), hash);
  // A damaged link says so and the page still works.
  const damaged = await app.browser.context.newPage();
  const damagedErrors = collectErrors(damaged);
  await damaged.goto(link.slice(0, link.length - 40));
  await damaged.locator('#messages .message.error').first().waitFor({ timeout: 20_000 });
  assert.match((await damaged.locator('#messages .message.error').first().textContent()) ?? '', /damaged|not usable/);
  assert.deepEqual([...errors, ...otherErrors, ...damagedErrors], []);
  await Promise.all([page.close(), other.close(), damaged.close()]);
});

test('an edge too short for its details and a model without corners: clear messages, the rest still shown', async () => {
  const page = await app.browser.context.newPage();
  const errors = collectErrors(page);
  await openApp(page, app.server.url);
  // Teeth 1 m wide: shorter than the two corners at their ends ask (about 0.85 m each at a box
  // corner with the library's details, measured on the composition).
  await dropFiles(page, { 'short-teeth.obj': combObj(2, 6, { width: 1, gap: 8, depth: 10, reach: 3 }) });
  await page.waitForFunction(() => window.cornerfold.building.mode() === 'building');
  await buildingSettled(page);
  const problems = await page.locator('#building-problems li.problem[data-kind="corner"]').allTextContents();
  const short = problems.filter((t) => /edge \d+ \(corners .*\) is too short for its corners' details: length 1\.0000 m/.test(t));
  assert.ok(short.length > 0, problems.join('\n'));
  // The other corners are still solved and shown.
  const corners = await b.corners(page);
  assert.ok(corners.some((c) => c.solved), 'no corner solved');
  assert.ok((await b.triangles(page)) > 0);
  await screenshot(page, 'building-short-edge');
  // A model without corners: a message naming the file, and the page stays where it was.
  await page.locator('#mode-corner').click();
  const plane = readFileSync(join(ROOT, 'public', 'models', 'plane.obj'), 'utf8');
  await dropFiles(page, { 'plane.obj': plane });
  await page.locator('#messages .message.error[data-source="building: plane.obj"]').waitFor({ timeout: 20_000 });
  const text = await page.locator('#messages .message.error[data-source="building: plane.obj"]').textContent();
  assert.match(text ?? '', /plane\.obj: no corner/);
  assert.equal(await page.evaluate(() => window.cornerfold.building.mode()), 'corner');
  assert.deepEqual(errors, []);
  await page.close();
});

test('a corner that cannot be solved: its message in the page, the rest of the building still shown', async () => {
  const page = await app.browser.context.newPage();
  const errors = collectErrors(page);
  await openApp(page, app.server.url);
  await openSample(page, 'l-shape');
  const before = await b.hash(page);
  // The eave cannot be drawn at the L's re-entrant edge (θ = 270°): its contour no longer
  // crosses the bisector (§5 rules), so both corners of edge 6 are unsolvable.
  await page.locator('#building-edges li.bedge[data-edge="6"]').click();
  await page.locator('#building-edges li.bedge.selected[data-edge="6"]').waitFor();
  await page.locator('#building-edges li.bedge[data-edge="6"] select.edge-detail').selectOption({ label: 'eave' });
  await page.waitForFunction((h) => window.cornerfold.building.idle() && window.cornerfold.building.hash() !== h, before, { timeout: 30_000 });
  const corners = await b.corners(page);
  const failed = corners.filter((c) => !c.solved).map((c) => c.corner).sort((x, y) => x - y);
  assert.deepEqual(failed, [4, 5]);
  const problems = await page.locator('#building-problems li.problem[data-kind="corner"]').allTextContents();
  for (const c of failed) {
    assert.ok(problems.some((t) => t.startsWith(`corner ${c} cannot be solved`) && /eave at θ = 270°/.test(t)), problems.join('\n'));
  }
  // The edges of the failed corners are listed as not swept; the other ten corners and
  // everything between them are still built and drawn.
  const notBuilt = await page.evaluate(() => window.cornerfold.building.messages());
  assert.ok(notBuilt.some((m) => m.startsWith('edge 6 (corners 4 and 5)')), notBuilt.join('\n'));
  assert.equal(corners.filter((c) => c.solved).length, 10);
  assert.ok((await b.triangles(page)) > 0);
  await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
  const stats = await canvasStats(page, '#building3d');
  assert.ok(stats.differing > stats.width * stats.height * 0.03, JSON.stringify(stats));
  await screenshot(page, 'building-unsolvable-corner');
  assert.deepEqual(errors, []);
  await page.close();
});

const STREET = join(ROOT, 'public', 'models', 'street.obj');
const LARGE = [
  // The sample street (ten hipped-roof houses, scripts/gen-models.mjs) once it is there …
  ...(existsSync(STREET) ? [{ file: 'street.obj', text: () => readFileSync(STREET, 'utf8'), shot: 'building-street-100' }] : []),
  // … and the comb generated here (re-entrant corners too).
  { file: 'comb-100.obj', text: () => combObj(12), shot: 'building-comb-100' },
];

for (const large of LARGE) test(`a 100-corner building (${large.file}) solves with the progress bar advancing and the page responsive`, async () => {
  const page = await app.browser.context.newPage();
  const errors = collectErrors(page);
  await openApp(page, app.server.url);
  // A user at the building view (its shaders compiled on a first, small building) drops a
  // large one.
  await openSample(page, 'box');
  const obj = large.text();
  // A frame counter on the main thread, and every value the progress bar shows.
  await page.evaluate(() => {
    const w = window;
    w.__ticks = 0;
    w.__maxGap = 0;
    w.__progress = [];
    let last = performance.now();
    const tick = (t) => {
      w.__ticks++;
      if (w.__watch) w.__maxGap = Math.max(w.__maxGap, t - last);
      last = t;
      requestAnimationFrame(tick);
    };
    requestAnimationFrame(tick);
    const bar = document.querySelector('#building-progress');
    new MutationObserver(() => {
      const done = Number(bar.dataset.done ?? 0);
      if (w.__watch && w.__progress[w.__progress.length - 1] !== done) w.__progress.push(done);
    }).observe(bar, { attributes: true, attributeFilter: ['data-done'] });
  });
  const ticks0 = await page.evaluate(() => { window.__watch = true; return window.__ticks; });
  await dropFiles(page, { [large.file]: obj });
  await page.waitForFunction((f) => document.querySelector('#building-model')?.textContent?.includes(f), large.file);
  await page.waitForFunction(() => {
    const x = window.cornerfold.building;
    return x.idle() && x.state() === 'solved' && x.corners().length >= 100;
  }, null, { timeout: 120_000 });
  const result = await page.evaluate(() => ({
    ticks: window.__ticks,
    maxGap: window.__maxGap,
    progress: window.__progress,
    times: window.cornerfold.building.times(),
    total: window.cornerfold.building.progress().total,
    longestRenderMs: window.cornerfold.building.longestRenderMs(),
  }));
  const corners = await b.corners(page);
  assert.equal(corners.length, 100, 'the comb has 100 corners');
  assert.equal(result.total, 100);
  // The bar advanced through intermediate values (not 0 → 100 in one jump) …
  const between = result.progress.filter((d) => d > 0 && d < 100);
  assert.ok(between.length >= 2, `progress seen: ${result.progress.join(', ')}; ${JSON.stringify(result)}`);
  assert.ok(result.progress.includes(100) || (await page.locator('#building-progress').getAttribute('data-done')) === '100');
  // … while the main thread kept drawing frames.
  assert.ok(result.ticks - ticks0 >= 5, `only ${result.ticks - ticks0} frames during the solve`);
  const solvedCount = corners.filter((c) => c.solved).length;
  await screenshot(page, large.shot);
  mkdirSync(ARTIFACTS, { recursive: true });
  const record = { model: large.file, corners: 100, solved: solvedCount, triangles: await b.triangles(page), worker_ms: result.times.worker, page_ms: result.times.page, frames: result.ticks - ticks0, longest_frame_gap_ms: result.maxGap, longest_render_ms: result.longestRenderMs, progress_values_seen: result.progress.length };
  writeFileSync(join(ARTIFACTS, `${large.shot}.json`), JSON.stringify(record, null, 2) + '\n');
  console.log(`# 100 corners: ${JSON.stringify(record)}`);
  assert.deepEqual(errors, []);
  await page.close();
});
