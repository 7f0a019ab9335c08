// The detail editor (§5.1–5.3) in the built page: the parapet's Table 5.1 by the core; a
// detail drawn from scratch, classified, seen at 120°, saved in "my details", assigned to an
// edge of the default corner and solved; kept across a reload; its corner's share link opens
// in a fresh browser profile with the same mesh; a dropped DXF opens with inferred classes;
// bad input and impossible edits get a message at their place. Screenshots in artifacts/.
import assert from 'node:assert/strict';
import { test } from 'node:test';
import { collectErrors, launchBrowser, screenshot, useApp } from './harness.mjs';
import { dropFiles, openApp, probe, settled } from './app_helpers.mjs';

const app = useApp();

const editor = {
  idle: (page) => page.waitForFunction(() => window.cornerfold?.editor?.open() && window.cornerfold.editor.idle(), null, { timeout: 20_000 }),
  rows: (page) => page.evaluate(() => window.cornerfold.editor.rows()),
  failures: (page) => page.evaluate(() => window.cornerfold.editor.failures()),
  instance: (page) => page.evaluate(() => window.cornerfold.editor.instance()),
  doc: (page) => page.evaluate(() => JSON.parse(window.cornerfold.editor.doc())),
  status: (page) => page.locator('#editor-status').textContent(),
};

async function openEditor(page, hash) {
  await openApp(page, app.server.url + hash);
  await editor.idle(page);
}

/**
 * Page coordinates of drawing point (x, y) once the drawing's view has settled: the same
 * over three animation frames. Entering draw mode changes the panel's layout, and the
 * canvas refits its view when its size changes; a point read before that lands a grid
 * step off where a person, who looks before clicking, would click.
 */
async function settledPoint(page, x, y) {
  return page.evaluate(
    ([a, b]) =>
      new Promise((resolve) => {
        let last = null;
        let same = 0;
        let frames = 0;
        const step = () => {
          const p = window.cornerfold.editor.screenPoint(a, b);
          same = last && p[0] === last[0] && p[1] === last[1] ? same + 1 : 0;
          last = p;
          if (same >= 3 || ++frames > 120) resolve(p);
          else requestAnimationFrame(step);
        };
        step();
      }),
    [x, y],
  );
}

/** Set a table input and fire its change event as a user leaving the field does. */
async function setCell(page, label, selector, value) {
  const input = page.locator(`#editor-table tr[data-label="${label}"] ${selector}`);
  await input.fill(value);
  await input.dispatchEvent('change');
  await editor.idle(page);
}

test('#editor=library:parapet shows the parapet and ten rows of Table 5.1 with their classes', async () => {
  const page = await app.browser.context.newPage();
  const errors = collectErrors(page);
  await openEditor(page, '#editor=library:parapet');
  await page.locator('#editor-table tbody tr').nth(9).waitFor();
  const rows = await editor.rows(page);
  assert.deepEqual(rows.map((r) => r.label), ['F01', 'F02', 'F03', 'F04', 'F05', 'F06', 'F07', 'F08', 'F09', 'F10']);
  assert.equal(await page.locator('#editor-table tbody tr').count(), 10);
  // F05: the coping's 45° underside, 70.71 units of 5 mm (Table 5.1).
  const f05 = page.locator('#editor-table tr[data-label="F05"]');
  assert.match(await f05.locator('td.a1').textContent(), /^45\.00°/);
  assert.match(await f05.locator('td.length').textContent(), /^0\.354/);
  // F03 as drawn: 1.78° off axis 1, classed '=' (intentional A1) and in fixed shape 1.
  const f03 = page.locator('#editor-table tr[data-label="F03"]');
  assert.match(await f03.locator('td.a1').textContent(), /^1\.78°I$/);
  assert.equal(await f03.locator('select.orientation').inputValue(), '=');
  assert.equal(await f03.locator('input.fixed-shape').inputValue(), '1');
  assert.equal(await page.locator('#editor-table tr[data-label="F06"] td.a1 .ic').textContent(), 'i');
  assert.deepEqual(await editor.failures(page), []);
  assert.ok(await editor.instance(page), 'the 120° instance of the parapet');
  assert.equal(page.url().split('#')[1], 'editor=library:parapet');
  await screenshot(page, 'editor-parapet');
  // Every built-in detail opens, passes the rules and has an instance at 120°.
  for (const name of ['eave', 'insulated-wall-corner', 'plinth', 'ridge', 'uniform-layer', 'inner-wall-corner']) {
    await page.evaluate((n) => { location.hash = `#editor=library:${n}`; }, name);
    await page.waitForFunction((n) => window.cornerfold.editor.source().name === n && window.cornerfold.editor.idle(), name);
    assert.ok((await editor.rows(page)).length >= 2, name);
    assert.deepEqual(await editor.failures(page), [], name);
    assert.ok(await editor.instance(page), `${name}: ${await page.evaluate(() => window.cornerfold.editor.instanceError())}`);
  }
  await screenshot(page, 'editor-inner-wall-corner');
  assert.deepEqual(errors, []);
  await page.close();
});

test('draw, classify, see 120°, save, assign, solve; reload; share to a fresh profile', async () => {
  const page = await app.browser.context.newPage();
  const errors = collectErrors(page);
  await openEditor(page, '#editor');
  assert.equal((await editor.doc(page)).contours.length, 0);
  await page.click('#editor-draw');
  // Roof at 0.2, a chamfer across the bisector, wall at 0.2 from axis 2 (snapped to the
  // axes, their parallels and the 5 cm grid).
  for (const [x, y] of [[0.8, 0.2], [0.0, 0.2], [-0.2, 0.0], [-0.2, -0.8]]) {
    const [u, v] = await settledPoint(page, x + 0.004, y - 0.003);
    await page.mouse.click(u, v);
  }
  await page.click('#editor-finish');
  // The finished contour is in the document before its analysis is awaited (on a loaded
  // machine the click's command can land after the first idle check).
  await page.waitForFunction(() => JSON.parse(window.cornerfold.editor.doc()).contours.length === 1, null, { timeout: 20_000 });
  await editor.idle(page);
  let rows = await editor.rows(page);
  assert.deepEqual(rows.map((r) => r.classes.orientation), ['=', '<', '|'], 'the classes the core inferred');
  const drawn = (await editor.doc(page)).contours[0].points;
  assert.deepEqual(drawn.map((p) => p.map((c) => Math.round(c * 1000) / 1000)), [[0.8, 0.2], [0, 0.2], [-0.2, 0], [-0.2, -0.8]]);
  assert.deepEqual(await editor.failures(page), []);

  // Intentional / incidental per attribute: F03's angle to axis 2 made incidental and back.
  await page.click('#editor-table tr[data-label="F03"] td.a2 button.ic');
  await editor.idle(page);
  assert.equal((await editor.rows(page))[2].classes.orientation, '<');
  await page.click('#editor-table tr[data-label="F03"] td.a2 button.ic');
  await editor.idle(page);
  assert.equal((await editor.rows(page))[2].classes.orientation, '|');
  // Classify: the chamfer is a fixed shape on axis 1 and significant.
  await setCell(page, 'F02', 'input.fixed-shape', '1');
  await page.locator('#editor-table tr[data-label="F02"] input.significant').check();
  await editor.idle(page);
  rows = await editor.rows(page);
  assert.equal(rows[1].classes.fixed_shape, 1);
  assert.equal(rows[1].classes.significant, true);
  // Undo and redo are commands too.
  await page.click('#editor-undo');
  await editor.idle(page);
  assert.equal((await editor.rows(page))[1].classes.significant, false);
  await page.click('#editor-redo');
  await editor.idle(page);

  // The 120° instance: the fixed chamfer keeps its pose (225°, from (0, 0.2)).
  await page.fill('#editor-theta-value', '120');
  await page.locator('#editor-theta-value').dispatchEvent('change');
  await editor.idle(page);
  const inst = (await editor.instance(page)).instance;
  assert.equal(inst.theta_deg, 120);
  const c = inst.contours[0];
  const j = c.segments.findIndex((s) => s.origin === 1);
  const [p, q] = [c.points[j], c.points[j + 1]];
  assert.ok(Math.abs(p[0]) < 1e-9 && Math.abs(p[1] - 0.2) < 1e-9, `chamfer start ${p}`);
  assert.ok(Math.abs(Math.atan2(q[1] - p[1], q[0] - p[0]) * 180 / Math.PI + 135) < 1e-6, 'chamfer still at 225°');
  // With T = 0.4 m the chamfer is shorter than T: Fig. 5.6's elimination, marked where it acts.
  await page.fill('#editor-T', '0.4');
  await page.locator('#editor-T').dispatchEvent('change');
  await editor.idle(page);
  assert.deepEqual((await editor.instance(page)).repairs.map((r) => [r.kind, r.segment]), [['eliminated', 1]]);
  await screenshot(page, 'editor-repair-T');
  await page.fill('#editor-T', '0.01');
  await page.locator('#editor-T').dispatchEvent('change');
  await editor.idle(page);
  assert.deepEqual((await editor.instance(page)).repairs, []);
  await page.fill('#editor-name', 'my-chamfer');
  await page.locator('#editor-name').dispatchEvent('change');
  await editor.idle(page);
  await screenshot(page, 'editor-drawn-120');
  // The URL keeps the drawing: opened elsewhere it shows the same detail.
  const hash = await page.evaluate(() => window.cornerfold.editor.hash());
  assert.match(hash, /^#editor=doc:[A-Za-z0-9_-]+$/);

  await page.click('#editor-save');
  await page.waitForFunction(() => /saved "my-chamfer"/.test(document.querySelector('#editor-status')?.textContent ?? ''));
  // Exported as the core writes it: a cornerfold-detail/1 document with the classes.
  await page.click('#editor-export');
  const exported = JSON.parse(await page.locator('#editor-export[data-text]').getAttribute('data-text'));
  assert.equal(exported.format, 'cornerfold-detail/1');
  assert.equal(exported.name, 'my-chamfer');
  assert.deepEqual(exported.contours[0].segments.map((s) => s.orientation), ['=', '<', '|']);
  assert.equal(exported.contours[0].segments[1].fixed_shape, 1);

  // An impossible edit and a failed save: a message at its place, the saved version kept.
  await page.locator('#editor-table tr[data-label="F03"] select.orientation').selectOption('<');
  await editor.idle(page);
  const failures = await editor.failures(page);
  assert.equal(failures[0].rule, 'free_end');
  assert.equal(failures[0].segment, 2);
  assert.equal(await page.locator('#editor-table tr.failing[data-label="F03"]').count(), 1);
  assert.match(await page.locator('#editor-failures').textContent(), /contour 0, segment 2 \(F03\)/);
  await page.click('#editor-save');
  assert.match(await editor.status(page), /not saved/);
  await screenshot(page, 'editor-rule-failure');
  await page.click('#editor-undo');
  await editor.idle(page);

  // Back to the corner: the saved detail is in the library; assign it to edge 0 and solve.
  await page.click('#editor-close');
  await page.locator('#library .detail-card[data-name="my-chamfer"] .badge.mine').waitFor();
  await page.click('#edge-list li[data-edge="0"]');
  await page.locator('#edge-list li.edge.selected[data-edge="0"]').waitFor();
  await page.click('#library .detail-card[data-name="my-chamfer"]');
  assert.equal(await settled(page), 'solved');
  assert.equal(await page.locator('#edge-list li[data-edge="0"] .detail-name').textContent(), 'my-chamfer');
  const config = JSON.parse(await probe.config(page));
  assert.ok(config.details.some((d) => typeof d === 'object' && d.name === 'my-chamfer'), 'the detail is embedded in the configuration');
  const meshHash = await probe.hash(page);
  assert.ok(meshHash);
  await screenshot(page, 'editor-assigned-solved');

  // Reload: still in my details, and its saved version is the classified one.
  await page.reload();
  await page.locator('#core-version[data-state="ready"]').waitFor();
  await settled(page);
  await page.locator('#library .detail-card[data-name="my-chamfer"] .badge.mine').waitFor();
  await page.click('#library .detail-cell:has(.detail-card[data-name="my-chamfer"]) a.edit-detail');
  await editor.idle(page);
  await page.waitForFunction(() => window.cornerfold.editor.doc().includes('my-chamfer'));
  const saved = await editor.doc(page);
  assert.deepEqual(saved.contours[0].segments.map((s) => [s.orientation, s.fixed_shape ?? null, s.significant]), [['=', null, false], ['<', 1, true], ['|', null, false]]);
  assert.equal(page.url().split('#')[1], 'editor=mine:my-chamfer');
  await page.click('#editor-close');
  await settled(page);

  // The corner's share link in a fresh browser profile (no "my details" there).
  await page.click('#share');
  const link = await page.locator('#share[data-link]').getAttribute('data-link');
  const fresh = await launchBrowser();
  try {
    const other = await fresh.context.newPage();
    const otherErrors = collectErrors(other);
    assert.equal(await openApp(other, link), 'solved');
    assert.equal(await probe.hash(other), meshHash);
    assert.equal(await other.locator('#library .detail-card[data-name="my-chamfer"]').count(), 0);
    await screenshot(other, 'editor-shared-fresh-profile');
    assert.deepEqual(otherErrors, []);
  } finally {
    await fresh.close();
  }
  assert.deepEqual(errors, []);
  await page.close();
});

const DXF = [
  '0', 'SECTION', '2', 'ENTITIES',
  '0', 'LWPOLYLINE', '8', 'envelope', '90', '4', '70', '0',
  '10', '0.9', '20', '0.25', '10', '0.05', '20', '0.25', '10', '-0.25', '20', '-0.05', '10', '-0.25', '20', '-0.9',
  '0', 'ENDSEC', '0', 'EOF', '',
].join('\n');

test('a dropped DXF opens in the editor with its inferred classes; bad input is refused at its place', async () => {
  const page = await app.browser.context.newPage();
  const errors = collectErrors(page);
  // A link to a detail that does not exist: said where the editor's messages are.
  await openEditor(page, '#editor=library:nope');
  assert.match(await editor.status(page), /no built-in detail "nope"/);
  assert.equal((await editor.doc(page)).contours.length, 0, 'a new detail instead');
  await dropFiles(page, { 'chamfer.dxf': DXF });
  await page.waitForFunction(() => window.cornerfold.editor.doc().includes('envelope'));
  await editor.idle(page);
  const rows = await editor.rows(page);
  assert.deepEqual(rows.map((r) => [r.label, r.classes.orientation]), [['F01', '='], ['F02', '<'], ['F03', '|']]);
  assert.match(await editor.status(page), /chamfer\.dxf: opened/);
  await screenshot(page, 'editor-dxf');

  // A malformed detail file: the core's message with its line and column, the detail kept.
  await dropFiles(page, { 'broken.detail.json': '{"format": "cornerfold-detail/1", "contours": [ {"points": [[0, 1], [2 }' });
  await page.waitForFunction(() => document.querySelector('#editor-status')?.dataset.state === 'error');
  assert.match(await editor.status(page), /broken\.detail\.json: line 1, column \d+/);
  assert.equal((await editor.rows(page)).length, 3);

  // Move a point by dragging it (snapped to the parallel of axis 1 through its neighbour and
  // to the grid), insert one by double-clicking a segment; both undo.
  const opened = await editor.doc(page);
  const at = (x, y) => settledPoint(page, x, y);
  let [u0, v0] = await at(0.05, 0.25);
  const [u1, v1] = await at(0.2, 0.253);
  await page.mouse.move(u0, v0);
  await page.mouse.down();
  await page.mouse.move((u0 + u1) / 2, v1, { steps: 3 });
  await page.mouse.move(u1, v1, { steps: 3 });
  await page.mouse.up();
  await editor.idle(page);
  const moved = (await editor.doc(page)).contours[0].points[1];
  assert.ok(Math.abs(moved[0] - 0.2) < 1e-9 && Math.abs(moved[1] - 0.25) < 1e-9, `moved to ${moved}`);
  [u0, v0] = await at(-0.25, -0.5);
  await page.mouse.dblclick(u0, v0);
  await editor.idle(page);
  assert.equal((await editor.doc(page)).contours[0].points.length, 5);
  assert.deepEqual((await editor.rows(page)).map((r) => r.classes.orientation), ['=', '<', '|', '|']);
  await page.click('#editor-undo');
  await page.click('#editor-undo');
  await editor.idle(page);
  assert.deepEqual(await editor.doc(page), opened);

  // An impossible edit: a contour of two points cannot lose one.
  for (const [x, y] of [[-0.25, -0.05], [0.05, 0.25]]) {
    const [u, v] = await settledPoint(page, x, y);
    await page.mouse.click(u, v);
    await page.click('#editor-delete-point');
    await editor.idle(page);
  }
  assert.equal((await editor.doc(page)).contours[0].points.length, 2);
  const [u, v] = await settledPoint(page, -0.25, -0.9);
  await page.mouse.click(u, v);
  await page.click('#editor-delete-point');
  assert.match(await editor.status(page), /fewer than 2 points/);
  assert.equal((await editor.doc(page)).contours[0].points.length, 2);
  assert.deepEqual(errors, []);
  await page.close();
});

test('a saved detail is assigned to a building edge and travels in the building configuration', async () => {
  const page = await app.browser.context.newPage();
  const errors = collectErrors(page);
  await openApp(page, app.server.url);
  // Saved by the test above in this browser profile.
  await page.locator('#library .detail-card[data-name="my-chamfer"] .badge.mine').waitFor();
  await page.locator('#mode-building').click();
  await page.locator('#building-sample').selectOption('box');
  const solved = () => page.waitForFunction(() => {
    const x = window.cornerfold.building;
    return x.idle() && (x.state() === 'solved' || x.state() === 'error');
  }, null, { timeout: 60_000 });
  await page.waitForFunction(() => document.querySelector('#building-model')?.textContent?.includes('box.obj'));
  await solved();
  const before = await page.evaluate(() => window.cornerfold.building.hash());
  await page.locator('#building-edges li.bedge[data-edge="0"]').click();
  await page.locator('#building-edges li.bedge.selected[data-edge="0"]').waitFor();
  await page.locator('#building-edges li.bedge[data-edge="0"] select.edge-detail').selectOption({ label: 'my-chamfer' });
  await page.waitForFunction((h) => window.cornerfold.building.idle() && window.cornerfold.building.hash() !== h, before, { timeout: 60_000 });
  assert.equal(await page.evaluate(() => window.cornerfold.building.state()), 'solved');
  const config = JSON.parse(await page.evaluate(() => window.cornerfold.building.config()));
  assert.deepEqual(config.overrides.map((o) => [o.edge, o.detail?.name]), [[0, 'my-chamfer']]);
  await screenshot(page, 'editor-building-edge');
  assert.deepEqual(errors, []);
  await page.close();
});
