// CityJSON in the building view: each real city model dropped lists its buildings (as many
// as `cornerfold building FILE` reports), builds the first, a click builds another, "Build
// all" builds every object; every figure the page shows per object (built, closed, corners
// solved of corners) is compared with the CLI's report of the same file. A broken file is
// named with its object and place; a building link restores the object. Screenshots in
// tests/e2e/artifacts/.
import assert from "node:assert/strict";
import { spawnSync } from "node:child_process";
import { existsSync, readFileSync } from "node:fs";
import { join } from "node:path";
import { test } from "node:test";
import { ROOT, collectErrors, screenshot, useApp } from "./harness.mjs";
import { dropFiles, messages, openApp } from "./app_helpers.mjs";

const app = useApp();
const REALDATA = join(ROOT, "..", "shared", "realdata");
/** The files and how many Building/BuildingPart objects each has (the files' own count). */
const FILES = [
  ["den-haag.city.json", 12],
  ["rotterdam.city.json", 16],
];

/** `cornerfold building FILE`'s report, through `cargo run` so the CLI is the page's core. */
function cli(path) {
  const r = spawnSync("nice", ["cargo", "run", "-q", "-p", "cornerfold-cli", "--", "building", path], {
    cwd: ROOT,
    encoding: "utf8",
    maxBuffer: 64 << 20,
  });
  assert.equal(r.status, 0, `cornerfold building ${path}: ${r.stderr}`);
  return JSON.parse(r.stdout);
}

/** The outcome the CLI reports for one object, in the page's terms. */
function expected(entry) {
  return {
    built: entry.built === true,
    closed: entry.built === true && entry.closed_manifold === true,
    cornersSolved: entry.corners_solved ?? 0,
    corners: entry.corners ?? 0,
  };
}

const city = (page) => page.evaluate(() => window.cornerfold.building.city());

/** Wait until object `id` is in the view and its build has answered. */
async function objectBuilt(page, id, timeout = 120_000) {
  await page.waitForFunction(
    (want) => {
      const b = window.cornerfold?.building;
      const c = b?.city();
      return c && c.current === want && b.idle() && want in c.outcomes;
    },
    id,
    { timeout },
  );
}

/** The page's figures for object `id`: its probe outcome and what its row shows. */
async function shown(page, id) {
  const row = page.locator(`#city-objects button[data-object="${id.replace(/"/g, '\\"')}"]`);
  const outcome = (await city(page)).outcomes[id];
  const attrs = await row.evaluate((e) => ({ ...e.dataset }));
  return { outcome, attrs, text: await row.textContent() };
}

function assertSame(got, entry, file) {
  const want = expected(entry);
  const where = `${file} object ${entry.id}`;
  assert.equal(got.outcome.built, want.built, `${where}: built (${JSON.stringify(got.outcome)})`);
  assert.equal(got.outcome.closed, want.closed, `${where}: closed`);
  assert.equal(got.outcome.cornersSolved, want.cornersSolved, `${where}: corners solved`);
  assert.equal(got.outcome.corners, want.corners, `${where}: corners`);
  // what the row says is what the probe says
  assert.equal(got.attrs.built, String(want.built), `${where}: row built`);
  assert.equal(got.attrs.cornersSolved, String(want.cornersSolved), `${where}: row corners solved`);
  if (want.built) assert.ok(got.text.includes(`${want.cornersSolved} of ${want.corners} corners solved`), got.text);
  else assert.match(got.text, /not built/, `${where}: a row of what was not built must say so: ${got.text}`);
}

for (const [name, count] of FILES) {
  test(`${name}: its buildings listed, one built, then all, as the CLI reports`, async (t) => {
    const path = join(REALDATA, name);
    if (!existsSync(path)) {
      t.skip(`${path} is not there (CI has ../shared beside the clone)`);
      return;
    }
    const report = cli(path);
    assert.equal(report.objects.length, count, `the CLI's report of ${name}`);
    const page = await app.browser.context.newPage();
    const errors = collectErrors(page);
    await openApp(page, app.server.url);
    await dropFiles(page, { [name]: readFileSync(path, "utf8") });
    await page.waitForFunction(() => window.cornerfold?.building?.city() != null, null, { timeout: 30_000 });

    // the list: one row per object of the CLI's report, in its order, with its corners and LOD
    const listed = await city(page);
    assert.equal(listed.objects.length, count);
    assert.equal(await page.locator("#city-objects button[data-object]").count(), count);
    assert.deepEqual(
      listed.objects.map((o) => o.id),
      report.objects.map((o) => o.id),
    );
    for (const [o, e] of listed.objects.map((o, i) => [o, report.objects[i]])) {
      assert.equal(o.lod, e.lod, `${o.id}: LOD`);
      if (e.error === undefined && e.skipped === undefined) assert.equal(o.corners, e.corners, `${o.id}: corners`);
    }

    // the first object with corners is built on the drop
    const first = report.objects.find((e) => e.corners > 0);
    await objectBuilt(page, first.id);
    assertSame(await shown(page, first.id), first, name);
    await screenshot(page, `cityjson-${name}-first`);

    // picking another builds it (one the CLI built, if any other did)
    const other =
      report.objects.find((e) => e.id !== first.id && e.built) ?? report.objects.find((e) => e.id !== first.id);
    await page.locator(`#city-objects button[data-object="${other.id}"]`).click();
    await objectBuilt(page, other.id);
    assertSame(await shown(page, other.id), other, name);
    await screenshot(page, `cityjson-${name}-picked`);

    // build all: every object in turn; the list says what each gave, the summary the totals
    await page.locator("#city-build-all").click();
    await page.waitForFunction(() => document.querySelector("#building-main")?.dataset.buildAll === "done", null, {
      timeout: 600_000,
    });
    for (const e of report.objects) assertSame(await shown(page, e.id), e, name);
    const summary = await page.locator("#city-summary").evaluate((e) => ({ ...e.dataset }));
    assert.equal(summary.done, String(report.summary.objects));
    assert.equal(summary.built, String(report.summary.built));
    assert.equal(summary.closed, String(report.summary.closed));
    assert.equal(summary.corners, String(report.summary.corners));
    assert.equal(summary.cornersSolved, String(report.summary.corners_solved));
    // an object with nothing of its own to build names why
    for (const e of report.objects.filter((e) => e.skipped)) {
      const { text } = await shown(page, e.id);
      assert.match(text, /not built: .*no surface to build/, text);
    }
    await screenshot(page, `cityjson-${name}-all`);

    // an object whose edges the default gave the plain layer for a narrow part: its rows
    // say so, with the reason the CLI reports
    const narrow = report.objects.find((e) => e.built && (e.narrow_parts ?? []).length > 0);
    if (narrow) {
      await page.locator(`#city-objects button[data-object="${narrow.id}"]`).click();
      await objectBuilt(page, narrow.id);
      for (const n of narrow.narrow_parts) {
        const kind = page.locator(`li.bedge[data-edge="${n.edge}"] .edge-kind`);
        assert.match(await kind.textContent(), /narrow part/, `${narrow.id} edge ${n.edge}`);
        assert.equal(await kind.getAttribute("title"), n.reason);
      }
      await screenshot(page, `cityjson-${name}-narrow`);
    }

    // an object with an edge too short even for the plain layer: it is built, and its row
    // names the thinned layer the default gave it
    const thinned = report.objects.find(
      (e) => e.built && (e.narrow_parts ?? []).some((n) => / thinned to /.test(n.reason)),
    );
    if (thinned) {
      await page.locator(`#city-objects button[data-object="${thinned.id}"]`).click();
      await objectBuilt(page, thinned.id);
      for (const n of thinned.narrow_parts.filter((n) => / thinned to /.test(n.reason))) {
        const row = page.locator(`li.bedge[data-edge="${n.edge}"]`);
        assert.match(
          await row.locator(".detail-name").textContent(),
          /^uniform-layer-0\.\d\dm$/,
          `${thinned.id} edge ${n.edge}`,
        );
      }
      await screenshot(page, `cityjson-${name}-thinned`);
    }

    // an object with a face built as the model warps it: the verdict line names its faces
    const warped = report.objects.find((e) => e.built && (e.faceted_faces ?? []).length > 0);
    if (warped) {
      await page.locator(`#city-objects button[data-object="${warped.id}"]`).click();
      await objectBuilt(page, warped.id);
      const said = await page.locator("#building-verdict").textContent();
      const faces = warped.faceted_faces.map((f) => f.face).join(", ");
      assert.match(said, new RegExp(`faces? ${faces} built faceted, as the model warps`), said);
    }
    assert.deepEqual(errors, []);
    await page.close();
  });
}

test("a broken CityJSON file is named with its object and place; the page stays", async () => {
  const page = await app.browser.context.newPage();
  const errors = collectErrors(page);
  await openApp(page, app.server.url);
  const broken = JSON.stringify({
    type: "CityJSON",
    version: "2.0",
    transform: { scale: [0.001, 0.001, 0.001], translate: [0, 0, 0] },
    CityObjects: {
      b1: { type: "Building", geometry: [{ type: "MultiSurface", lod: "2", boundaries: [[[0, 1, 99]]] }] },
    },
    vertices: [
      [0, 0, 0],
      [1000, 0, 0],
      [0, 1000, 0],
    ],
  });
  await dropFiles(page, { "bad.city.json": broken });
  await page.locator("#messages .message.error").first().waitFor({ timeout: 20_000 });
  const text = (await messages(page)).join("\n");
  assert.match(
    text,
    /bad\.city\.json: bad input: (line 1: )?object "b1", geometry 0, boundary \[0\]\[0\]: vertex index 99/,
    text,
  );
  assert.equal(await page.evaluate(() => window.cornerfold.building.city()), null);
  await screenshot(page, "cityjson-broken");
  assert.deepEqual(errors, []);
  await page.close();
});

test("a building link of a city object restores the file and the object", async (t) => {
  const path = join(REALDATA, "den-haag.city.json");
  if (!existsSync(path)) {
    t.skip(`${path} is not there`);
    return;
  }
  const report = cli(path);
  const page = await app.browser.context.newPage();
  const errors = collectErrors(page);
  await openApp(page, app.server.url);
  await dropFiles(page, { "den-haag.city.json": readFileSync(path, "utf8") });
  await page.waitForFunction(() => window.cornerfold?.building?.city() != null, null, { timeout: 30_000 });
  const pick = report.objects.filter((e) => e.corners > 0)[1];
  await objectBuilt(page, report.objects.find((e) => e.corners > 0).id);
  await page.locator(`#city-objects button[data-object="${pick.id}"]`).click();
  await objectBuilt(page, pick.id);
  const link = await page.evaluate(() => window.cornerfold.building.link());
  await page.close();

  const opened = await app.browser.context.newPage();
  const errors2 = collectErrors(opened);
  await opened.goto(link);
  await opened.waitForFunction(() => window.cornerfold?.building?.city() != null, null, { timeout: 30_000 });
  await objectBuilt(opened, pick.id);
  const c = await city(opened);
  assert.equal(c.file, "den-haag.city.json");
  assert.equal(c.objects.length, report.objects.length);
  assertSame(await shown(opened, pick.id), pick, "den-haag.city.json (from the link)");
  await screenshot(opened, "cityjson-link");
  assert.deepEqual([...errors, ...errors2], []);
  await opened.close();
});
