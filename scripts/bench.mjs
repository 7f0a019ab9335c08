#!/usr/bin/env node
// `npm run bench` (not part of `npm test`): native and WASM solve times over the corpus,
// the corpus total in the browser, skeleton extraction on a 100k-triangle model, first
// paint of the app, and the naive baseline (edge prisms unioned by manifold-3d) side by
// side in the same run. Writes docs/BENCHMARKS.md and target/bench/*.json.
//
//   npm run bench [-- --quick]     (--quick: fewer repeats, for trying the harness)
//   node scripts/bench.mjs --building   (only the 100-corner building, patched into the doc)
//   npm run bench -- --only-building   (rerun the 100-corner building in the browser only,
//                                       into the last run's target/bench/bench.json)
//   npm run bench -- --real   (only the real buildings of ../shared/realdata, natively and
//                              in WASM, patched into the doc; the full run measures them too)

import { existsSync, mkdirSync, readFileSync, writeFileSync } from 'node:fs';
import { cpus, totalmem } from 'node:os';
import { join } from 'node:path';
import { spawnSync } from 'node:child_process';

import { BUILDING_HOW, buildingRows, keptSections, patchSection, wasmBuildingRows, writeReport } from '../bench/report.mjs';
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

/** The 100-corner building, native: default details and with a ground layer. */
function nativeBuilding() {
  run('nice', ['cargo', 'build', '--release', '--quiet', '-p', 'cornerfold-cli']);
  const exe = join(ROOT, 'target', 'release', 'cornerfold');
  const model = join('public', 'models', 'street.obj');
  const solve = (extra) => {
    const r = spawnSync(exe, ['building', model, '--repeat', String(REPEAT), ...extra], { cwd: ROOT, encoding: 'utf8' });
    if (r.status !== 0) return { error: (r.stderr || r.stdout).trim().split('\n')[0] };
    return JSON.parse(r.stdout);
  };
  const config = join(OUT, 'street-config.json');
  const defaults = solve(['--config', config]);
  const ground = join(OUT, 'street-ground-layer.json');
  writeFileSync(ground, readFileSync(config, 'utf8').replaceAll('library:plinth', 'library:uniform-layer'));
  const groundLayer = solve(['--use', ground]);
  for (const [what, x] of [['defaults', defaults], ['ground layer', groundLayer]]) {
    log(`building, 100 corners, ${what}: ${x.error ?? `${x.corners_solved}/${x.corners} corners, median ${x.timing?.median_ms?.toFixed(1)} ms`}`);
  }
  return { defaults, groundLayer };
}

/** `--building`: measure the building only and patch its rows into docs/BENCHMARKS.md. */
function patchBuilding(building) {
  const path = join(ROOT, 'docs', 'BENCHMARKS.md');
  const lines = readFileSync(path, 'utf8').split('\n').filter((l) => !l.startsWith('| building natively, 100 corners') && !l.startsWith('- **Building natively, 100 corners**'));
  const at = lines.findIndex((l) => l.startsWith('| WASM / native per corner'));
  const rows = buildingRows(building).map((r) => r.replace(' | — | — |', ` (measured ${new Date().toISOString()} by \`node scripts/bench.mjs --building\`) | — | — |`));
  lines.splice(at >= 0 ? at + 1 : lines.length, 0, ...rows);
  const how = lines.findIndex((l) => l.startsWith('- **Baseline**'));
  lines.splice(how >= 0 ? how : lines.length, 0, BUILDING_HOW);
  writeFileSync(path, lines.join('\n'));
  log('patched the building rows into docs/BENCHMARKS.md');
}

async function baseline(records) {
  const { naiveCorner } = await import('../bench/baseline.mjs');
  const { quality } = await import('../bench/quality.mjs');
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

/** `--only-building`: the 100-corner building in the browser alone, its two rows patched
 *  into docs/BENCHMARKS.md (the other rows and their machine stay; the rows say when and at
 *  which load they were measured). */
async function onlyBuilding() {
  const { distDir } = await import('../bench/browser.mjs');
  const { buildWasm } = await import('./build-wasm.mjs');
  const { building100 } = await import('../bench/building.mjs');
  buildWasm();
  run(bin('vite'), ['build', '--config', 'web/vite.config.ts']);
  const load = probe('cat', ['/proc/loadavg'])?.split(' ').slice(0, 3).join(' ') ?? 'unknown';
  const building = await building100(distDir(ROOT), quick ? 3 : 5);
  building.date = new Date().toISOString();
  building.load = load;
  writeFileSync(join(OUT, 'building-wasm.json'), JSON.stringify(building, null, 2));
  const path = join(ROOT, 'docs', 'BENCHMARKS.md');
  const mine = (l) => l.startsWith('| building, 100 corners, WASM in Chromium') || l.startsWith("| building, 100 corners, from the page's request");
  const lines = readFileSync(path, 'utf8').split('\n').filter((l) => !mine(l));
  let at = lines.findIndex((l) => l.startsWith('| WASM / native per corner'));
  if (at < 0) at = lines.findIndex((l) => l.startsWith('| first paint')) + 1;
  lines.splice(at, 0, ...wasmBuildingRows(building));
  writeFileSync(path, lines.join('\n'));
  log('patched the WASM building rows into docs/BENCHMARKS.md');
}

/** The real buildings natively and in WASM (web/pkg must be built), patched into `doc`. */
async function realBuildings(doc) {
  const { REAL_FILES, haveRealData, realNative, realSection, realWasm } = await import('../bench/real.mjs');
  if (!haveRealData(ROOT)) {
    log('real buildings: ../shared/realdata not found (set CORNERFOLD_REALDATA); not measured');
    return doc;
  }
  run('nice', ['cargo', 'build', '--release', '--quiet', '-p', 'cornerfold-cli']);
  const load = probe('cat', ['/proc/loadavg'])?.split(' ').slice(0, 3).join(' ') ?? 'unknown';
  const native = Object.fromEntries(REAL_FILES.map((f) => [f, realNative(ROOT, f, REPEAT)]));
  let wasm;
  try {
    wasm = await realWasm(ROOT, REAL_FILES, REPEAT);
  } catch (e) {
    wasm = { error: e.message };
  }
  writeFileSync(join(OUT, 'real.json'), JSON.stringify({ native, wasm }, null, 2));
  const lines = realSection(native, wasm, { date: new Date().toISOString(), load, repeat: REPEAT });
  for (const l of lines.filter((x) => x.startsWith('| ') && x.includes('.city.json'))) log(l);
  return patchSection(doc, '## Real buildings, per building', lines);
}

async function main() {
  if (process.argv.includes('--only-building')) return onlyBuilding();
  if (process.argv.includes('--real')) {
    const { buildWasm } = await import('./build-wasm.mjs');
    buildWasm();
    const path = join(ROOT, 'docs', 'BENCHMARKS.md');
    writeFileSync(path, await realBuildings(readFileSync(path, 'utf8')));
    log('patched the real buildings into docs/BENCHMARKS.md');
    return;
  }
  const started = Date.now();
  const report = { machine: machine(), date: new Date().toISOString(), repeat: REPEAT };
  log(`machine: ${JSON.stringify(report.machine)}`);

  if (process.argv.includes('--building')) {
    patchBuilding(nativeBuilding());
    return;
  }
  // Loaded here: `--building` needs neither the browser nor manifold-3d.
  const { firstPaint, wasmCorpus, distDir } = await import('../bench/browser.mjs');
  const { extraction } = await import('../bench/extract.mjs');
  const { buildWasm } = await import('./build-wasm.mjs');
  report.native = nativeCorpus();
  report.buildingNative = nativeBuilding();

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
    const { building100 } = await import('../bench/building.mjs');
    report.building = await building100(distDir(ROOT), quick ? 3 : 5);
  } catch (e) {
    report.building = { error: e.message };
  }

  report.baseline = await baseline(report.native.records);
  report.seconds = (Date.now() - started) / 1000;
  writeFileSync(join(OUT, 'bench.json'), JSON.stringify(report, null, 2));
  const path = join(ROOT, 'docs', 'BENCHMARKS.md');
  const written = writeReport(report);
  // the sections this run does not write (test time, CityJSON) stay; the real buildings are
  // measured now
  const doc = await realBuildings(written + keptSections(readFileSync(path, 'utf8'), written));
  writeFileSync(path, doc);
  log(`wrote docs/BENCHMARKS.md and target/bench/bench.json in ${report.seconds.toFixed(0)} s`);
}

main().catch((e) => {
  console.error(`[cornerfold] bench failed: ${e.stack ?? e}`);
  process.exit(1);
});
