// Five corners as a person looks at them: what the §8 rules closed (the step before the
// cap) and the corner closed (the cap's step, its triangles highlighted), with the cap's
// share of the area in the caption, the CLI's own figure. The screenshots are for an
// architect's eye: the parapet and the eave turning the corner, and how much the cap
// (Fig. 9.28) still invents where no rule closed the corner.
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { test } from 'node:test';
import { ROOT, collectErrors, screenshot, useApp } from './harness.mjs';
import { cliSolve, frames, hashFor, openApp, probe } from './app_helpers.mjs';

const app = useApp();

/** The caption of the cap's own step (a caption's "Next:" may name the cap too). */
const CAP_STEP = /^Step \d+\/\d+, face F\d+: the cap closes the corner/;

const CORNERS = [
  { name: 'default', config: null },
  { name: 'lib-parapet-pyr6' },
  { name: 'lib-eave-pyr6' },
  { name: 'lib-parapet-cube' },
  { name: 'lib-eave-tri-th120' },
];

for (const corner of CORNERS) {
  test(`${corner.name}: the rules' result, then the cap with its share`, async () => {
    const page = await app.browser.context.newPage();
    const errors = collectErrors(page);
    let state = await openApp(page, app.server.url);
    if (corner.name !== 'default') {
      const config = JSON.parse(readFileSync(join(ROOT, 'tests', 'cases', 'corpus', `${corner.name}.corner.json`), 'utf8'));
      state = await openApp(page, app.server.url + (await hashFor(page, config)));
    }
    assert.equal(state, 'solved', `${corner.name} does not solve in the page`);
    const cli = cliSolve(await probe.config(page));
    assert.ok(cli.ok, cli.output);
    const share = JSON.parse(cli.output.trim().split('\n')[0]).cap_area_share;
    assert.equal(typeof share, 'number', cli.output);

    const n = Number((await page.locator('#step-slider').getAttribute('max')) ?? 0);
    assert.ok(n >= 2, `${corner.name}: a rule step and the cap at least (${n} steps)`);
    await page.locator('#step-slider').fill(String(n - 1));
    await frames(page, 3);
    const rules = await page.locator('#step-caption').textContent();
    assert.doesNotMatch(rules, CAP_STEP, rules);
    await screenshot(page, `corner-${corner.name}-rules`);

    await page.click('#step-last');
    await frames(page, 3);
    const last = await page.locator('#step-caption').textContent();
    assert.match(last, CAP_STEP, last);
    // The share the page shows is the one the CLI reports for the same configuration.
    const shown = /the cap closes ([\d.]+) % of the corner's area/.exec(last);
    assert.ok(shown, `the cap's caption gives no share: ${last}`);
    assert.ok(Math.abs(Number(shown[1]) - 100 * share) < 0.006, `page ${shown[1]} % vs CLI ${(100 * share).toFixed(3)} %`);
    await screenshot(page, `corner-${corner.name}-cap`);
    assert.deepEqual(errors, []);
    await page.close();
  });
}
