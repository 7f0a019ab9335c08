// The corner corpus solved by the WASM core in Chromium (docs/corpus.md): the same
// `corpus::run_case` as `cornerfold corpus` and cargo test, through the `corpusCase`
// binding. Every case must give the very hash (or error kind) that the native run pinned
// in tests/cases/golden.json — bit-identical meshes natively and in WASM — and every case
// not listed in tests/cases/known-failures.txt must pass.
import assert from 'node:assert/strict';
import { existsSync, readdirSync, readFileSync, statSync } from 'node:fs';
import { join, relative } from 'node:path';
import { spawnSync } from 'node:child_process';
import { before, test } from 'node:test';

import { ROOT, collectErrors, useApp } from './harness.mjs';

const CASES = join(ROOT, 'tests', 'cases');

function findCases(dir, out = []) {
  for (const entry of readdirSync(dir).sort()) {
    const path = join(dir, entry);
    if (statSync(path).isDirectory()) findCases(path, out);
    else if (entry.endsWith('.corner.json')) out.push(path);
  }
  return out;
}

const golden = JSON.parse(readFileSync(join(CASES, 'golden.json'), 'utf8')).cases;
const knownPath = join(CASES, 'known-failures.txt');
const known = new Set(
  existsSync(knownPath)
    ? readFileSync(knownPath, 'utf8')
        .split('\n')
        .filter((l) => l.trim() && !l.startsWith('#'))
        .map((l) => l.split('\t')[0])
    : [],
);

before(() => {
  if (!existsSync(join(ROOT, 'web', 'pkg', 'cornerfold_wasm.js'))) throw new Error('web/pkg is missing: node scripts/build-wasm.mjs');
});
const app = useApp({ root: ROOT, build: false });

let outcomes = null;

/** Every case through `corpusCase` in the page, without golden entries (compared here). */
async function solveAllInWasm() {
  if (outcomes) return outcomes;
  const cases = findCases(CASES).map((path) => {
    const name = relative(CASES, path).replaceAll('\\', '/');
    const expectPath = path.replace(/\.corner\.json$/, '.expect.json');
    return { name, config: readFileSync(path, 'utf8'), expect: existsSync(expectPath) ? readFileSync(expectPath, 'utf8') : '' };
  });
  assert.ok(cases.length >= 170, `only ${cases.length} cases`);
  const page = await app.browser.context.newPage();
  const errors = collectErrors(page);
  await page.goto(`${app.server.url}bench/wasm.html`);
  await page.evaluate(() => window.__bench.ready);
  outcomes = await page.evaluate(async (cs) => {
    const core = await import('/web/pkg/cornerfold_wasm.js');
    return cs.map((c) => {
      try {
        return JSON.parse(core.corpusCase(c.name, c.config, c.expect, ''));
      } catch (e) {
        return { case: c.name, status: 'fail', reasons: [`corpusCase threw: ${e?.message ?? e}`] };
      }
    });
  }, cases);
  await page.close();
  assert.deepEqual(errors, []);
  return outcomes;
}

test('the corpus in WASM: every case passes (170 or more, none listed as a known failure)', async () => {
  const all = await solveAllInWasm();
  const passed = all.filter((o) => o.status === 'pass').length;
  console.log(`# corpus in WASM: ${passed} passed, ${all.length - passed} failed (${known.size} known failures)`);
  assert.ok(all.length >= 170, `the corpus has ${all.length} cases`);
  // 0 failed: the ratchet file must stay empty.
  assert.deepEqual([...known], [], 'tests/cases/known-failures.txt lists cases');
  const failed = all.filter((o) => o.status !== 'pass').map((o) => `${o.case}: ${o.status} ${JSON.stringify(o.reasons)}`);
  assert.deepEqual(failed, []);
});

// SPEC "Deterministic": bit-identical meshes natively and in WASM. The core's elementary
// functions go through geom::DetMath (the libm crate on both targets) for this.
test('the corpus in WASM: the same hashes (or error kinds) as the native golden.json', async () => {
  const all = await solveAllInWasm();
  const mismatched = [];
  for (const o of all) {
    const g = golden[o.case];
    const got = o.summary ? o.summary.hash : o.error ? o.error[0] : null;
    const want = g ? (g.hash ?? g.error) : null;
    if (!g) mismatched.push(`${o.case}: no golden entry (cornerfold corpus tests/cases --update-golden)`);
    else if (got !== want) mismatched.push(`${o.case}: WASM ${got}, native ${want}`);
  }
  console.log(`# corpus in WASM: ${all.length - mismatched.length} of ${all.length} hashes equal the native ones`);
  assert.deepEqual(mismatched, [], 'WASM and native disagree');
});

test('the committed corpus is exactly what scripts/gen-corpus.mjs generates (deterministic)', () => {
  const r = spawnSync(process.execPath, [join(ROOT, 'scripts', 'gen-corpus.mjs'), '--check'], { cwd: ROOT, encoding: 'utf8' });
  assert.equal(r.status, 0, `${r.stdout}${r.stderr}`);
});
