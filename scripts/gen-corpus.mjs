#!/usr/bin/env node
// Generates the systematic corner corpus tests/cases/corpus/*.corner.json with one
// NAME.expect.json beside each (formats: docs/corpus.md). Deterministic: fixed seeds,
// values rounded to 12 decimals, expectations computed from the rounded values.
//
//   node scripts/gen-corpus.mjs           write the corpus (removes stale generated cases)
//   node scripts/gen-corpus.mjs --check   exit 1 when the files on disk differ
//
// Golden hashes are not made here: `cornerfold corpus tests/cases --update-golden`.

import { mkdirSync, readdirSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';

import { libraryFamilies, uniformLayerFamilies } from './corpus/families.mjs';
import { mixedFamilies, paramFamilies, reentrantFamilies } from './corpus/mixed.mjs';
import { stringify } from './corpus/json.mjs';

const root = join(dirname(fileURLToPath(import.meta.url)), '..');
const outDir = join(root, 'tests', 'cases', 'corpus');
const check = process.argv.includes('--check');

const files = new Map();
const names = new Set();
for (const family of [uniformLayerFamilies, libraryFamilies, mixedFamilies, paramFamilies, reentrantFamilies]) {
  for (const c of family()) {
    if (names.has(c.name)) throw new Error(`duplicate case name ${c.name}`);
    names.add(c.name);
    files.set(`${c.name}.corner.json`, stringify(c.config) + '\n');
    files.set(`${c.name}.expect.json`, stringify({ format: 'cornerfold-expect/1', ...c.expect }) + '\n');
  }
}

mkdirSync(outDir, { recursive: true });
const onDisk = readdirSync(outDir).filter((f) => f.endsWith('.corner.json') || f.endsWith('.expect.json'));
let differ = 0;
for (const f of onDisk) {
  if (!files.has(f)) {
    differ++;
    if (check) console.log(`stale: ${f}`);
    else rmSync(join(outDir, f));
  }
}
for (const [f, text] of files) {
  let old = null;
  try {
    old = readFileSync(join(outDir, f), 'utf8');
  } catch {
    old = null;
  }
  if (old === text) continue;
  differ++;
  if (check) console.log(`${old === null ? 'missing' : 'differs'}: ${f}`);
  else writeFileSync(join(outDir, f), text);
}
console.log(`${names.size} cases${check ? (differ ? `, ${differ} files differ` : ', up to date') : `, ${differ} files written or removed`} in tests/cases/corpus`);
if (check && differ) process.exit(1);
