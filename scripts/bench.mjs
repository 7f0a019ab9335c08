#!/usr/bin/env node
// `npm run bench` (not part of `npm test`): native and WASM solve times over the corpus,
// the corpus total in the browser, skeleton extraction on a 100k-triangle model, first
// paint of the app, and the naive baseline (edge prisms unioned by manifold-3d) side by
// side in the same run. Writes docs/BENCHMARKS.md and target/bench/*.json.
//
//   npm run bench [-- --quick]     (--quick: fewer repeats, for trying the harness)
//   npm run bench -- --only-building   (rerun the 100-corner building in the browser only,
//                                       into the last run's target/bench/bench.json)

import { existsSync, mkdirSync, readFileSync, writeFileSync } from 'node:fs';
import { cpus, totalmem } from 'node:os';
import { join } from 'node:path';
import { spawnSync } from 'node:child_process';

import { firstPaint, wasmCorpus, distDir } from '../bench/browser.mjs';
import { naiveCorner } from '../bench/baseline.mjs';
import { quality } from '../bench/quality.mjs';
import { extraction } from '../bench/extract.mjs';
import { building100 } from '../bench/building.mjs';
import { writeReport } from '../bench/report.mjs';
import { buildWasm } from './build-wasm.mjs';
import { ROOT, bin, log, probe, run } from './lib.mjs';

const quick = process.argv.includes('--quick');
const REPEAT = quick ? 5 : 21;
const OUT = join(ROOT, 'target', 'bench');
mkdirSync(OUT, { recursive: true });

function machine() {
  const cpuinfo = existsSync('/proc/cpuinfo') ? readFileSync('/proc/cpuinfo', 'utf8') : '';
  return {
    nproc: probe('nproc', []) ?? String(cpus().length),
    cpu: /model name\s*:\s*(.*)/.exec(cpuinfo)?.[1] ?? cpus()[0]?.model ?? 'unknown',
    memory_gib: (totalmem() / 2 ** 30).toFixed(1),
    os: probe('uname', ['-sr']) ?? process.platform,
    node: process.version,
    rustc: probe('rustc', ['--version']) ?? 'unknown',
    chromium: probe('/usr/bin/chromium', ['--version']) ?? 'unknown',
    load: probe('cat', ['/proc/loadavg'])?.split(' ').slice(0, 3).join(' ') ?? 'unknown',
  };
}

function nativeCorpus() {
  run('nice', ['cargo', 'build', '--release', '--quiet', '-p', 'cornerfold-cli']);
  const json = join(OUT, 'native.json');
  const exe = join(ROOT, 'target', 'release', 'cornerfold');
  const r = spawnSync(exe, ['corpus', 'tests/cases', '--repeat', String(REPEAT), '--json', json], { cwd: ROOT, encoding: 'utf8' });
  const closing = r.stdout.trim().split('\n').pop();
  log(`native corpus: ${closing}`);
  return { closing, records: JSON.parse(readFileSync(json, 'utf8')).cases };
}

async function baseline(records) {
  const rows = [];
  for (const rec of records) {
    const b = rec.bench;
    if (!b) continue;
    const runs = [];
    let last = null;
    for (let k = 0; k < (quick ? 1 : 3); k++) {
      last = await naiveCorner(b);
      if (last.error) break;
      runs.push(last.ms);
    }
    const ours = quality(b.positions.flat(), b.triangles.flat(), b.T, b.alpha_deg);
    // Accepted by the validator (whatever the case's other expectations say).
    ours.valid = !(rec.outcome.reasons ?? []).some((x) => String(x).startsWith('validator:'));
    rows.push({ case: rec.outcome.case, ours_ms: rec.median_ms, ours, naive: last, naive_ms: runs.sort((x, y) => x - y)[Math.floor(runs.length / 2)] });
  }
  return rows;
}

/** The building row alone, on top of the last full run (its machine and date stay; the
 *  building's own date is recorded beside it). */
async function onlyBuilding() {
  const file = join(OUT, 'bench.json');
  if (!existsSync(file)) throw new Error('no target/bench/bench.json: run the whole bench first');
  const report = JSON.parse(readFileSync(file, 'utf8'));
  buildWasm();
  run(bin('vite'), ['build', '--config', 'web/vite.config.ts']);
  report.building = await building100(distDir(ROOT), quick ? 3 : 5);
  report.building.date = new Date().toISOString();
  report.building.load = probe('cat', ['/proc/loadavg'])?.split(' ').slice(0, 3).join(' ') ?? 'unknown';
  writeFileSync(file, JSON.stringify(report, null, 2));
  writeFileSync(join(ROOT, 'docs', 'BENCHMARKS.md'), writeReport(report));
  log('wrote the building row into docs/BENCHMARKS.md and target/bench/bench.json');
}

async function main() {
  if (process.argv.includes('--only-building')) return onlyBuilding();
  const started = Date.now();
  const report = { machine: machine(), date: new Date().toISOString(), repeat: REPEAT };
  log(`machine: ${JSON.stringify(report.machine)}`);

  report.native = nativeCorpus();

  buildWasm();
  const cases = report.native.records.map((r) => ({ name: r.outcome.case, path: join(ROOT, 'tests', 'cases', r.outcome.case) }));
  try {
    report.wasm = await wasmCorpus(ROOT, cases, { repeat: REPEAT, warmup: 2, rounds: quick ? 3 : 7 });
  } catch (e) {
    report.wasm = { error: e.message };
  }

  try {
    report.extraction = await extraction(ROOT, { quick });
  } catch (e) {
    report.extraction = { error: e.message };
  }

  try {
    // Always rebuilt (2–3 s): web/dist embeds the wasm of the moment it was built.
    run(bin('vite'), ['build', '--config', 'web/vite.config.ts']);
    report.firstPaint = await firstPaint(distDir(ROOT), quick ? 3 : 7);
  } catch (e) {
    report.firstPaint = { error: e.message };
  }

  try {
    report.building = await building100(distDir(ROOT), quick ? 3 : 5);
  } catch (e) {
    report.building = { error: e.message };
  }

  report.baseline = await baseline(report.native.records);
  report.seconds = (Date.now() - started) / 1000;
  writeFileSync(join(OUT, 'bench.json'), JSON.stringify(report, null, 2));
  const doc = writeReport(report);
  writeFileSync(join(ROOT, 'docs', 'BENCHMARKS.md'), doc);
  log(`wrote docs/BENCHMARKS.md and target/bench/bench.json in ${report.seconds.toFixed(0)} s`);
}

main().catch((e) => {
  console.error(`[cornerfold] bench failed: ${e.stack ?? e}`);
  process.exit(1);
});
