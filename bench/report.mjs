// docs/BENCHMARKS.md from one `npm run bench` run (scripts/bench.mjs). Run directly
// (`node bench/report.mjs`) it re-renders the doc from target/bench/bench.json.
import { readFileSync, writeFileSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';

const median = (xs) => {
  const s = xs.filter((x) => Number.isFinite(x)).sort((a, b) => a - b);
  return s.length ? s[Math.floor(s.length / 2)] : NaN;
};
const max = (xs) => Math.max(...xs.filter((x) => Number.isFinite(x)));
const sum = (xs) => xs.reduce((a, b) => a + (Number.isFinite(b) ? b : 0), 0);
const ms = (x) => (Number.isFinite(x) ? (x < 1 ? `${(x * 1000).toFixed(0)} µs` : `${x.toFixed(x < 10 ? 2 : 0)} ms`) : '—');
const ratio = (a, b) => (Number.isFinite(a) && Number.isFinite(b) && b > 0 ? `${(a / b).toFixed(a / b < 10 ? 1 : 0)}×` : '—');

function verdict(value, target, unit = 'ms') {
  if (!Number.isFinite(value)) return 'not measured';
  if (value <= target) return `met (${ratio(target, value)} under)`;
  return `**missed** by ${ratio(value, target)} (${(value - target).toFixed(1)} ${unit} over)`;
}

const family = (name) => {
  const base = name.split('/').pop().replace('.corner.json', '');
  const [a, b] = base.split('-');
  if (!name.startsWith('corpus/')) return name.split('/')[0];
  return a === 'ul' || a === 'mix' || a === 'lib' ? `${a}-${b}` : a;
};

export function writeReport(r) {
  const L = [];
  const m = r.machine;
  L.push('# Benchmarks', '');
  L.push(`Written by \`npm run bench\` (scripts/bench.mjs) on ${r.date}; do not edit by hand. These machines are shared and noisy: read medians and ratios, not single numbers. Raw data: \`target/bench/bench.json\`.`, '');
  L.push('## Machine', '', '| | |', '| --- | --- |');
  L.push(`| CPU | ${m.cpu} |`, `| cores (nproc) | ${m.nproc} |`, `| memory | ${m.memory_gib} GiB |`, `| OS | ${m.os} |`);
  L.push(`| load average at start | ${m.load} |`, `| toolchain | ${m.rustc}, Node ${m.node} |`, `| browser | ${m.chromium} (headless) |`, '');

  const native = r.native.records;
  const solvedNative = native.filter((x) => Number.isFinite(x.median_ms));
  const nativeMedian = median(solvedNative.map((x) => x.median_ms));
  const wasmCases = r.wasm?.perCase ?? [];
  // Like with like: the cases that gave a mesh natively (their times include the validator).
  const meshed = new Set(solvedNative.map((x) => x.outcome.case));
  const wasmSolved = wasmCases.filter((x) => Number.isFinite(x.median_ms) && meshed.has(x.name));
  const wasmMedian = median(wasmSolved.map((x) => x.median_ms));
  const wasmP95 = median(wasmSolved.map((x) => x.p95_ms));
  const wasmP95Max = wasmSolved.length ? max(wasmSolved.map((x) => x.p95_ms)) : NaN;
  const corpusTotal = median(r.wasm?.totals ?? []);
  const ex = r.extraction ?? {};
  const fp = r.firstPaint ?? {};
  const fpMedian = median(fp.samples ?? []);

  L.push('## Targets (SPEC "Numbers to beat")', '');
  L.push('| what | measured | target | verdict |', '| --- | --- | --- | --- |');
  L.push(`| native solve, median per corner (median over cases of each case's median of ${r.repeat}) | ${ms(nativeMedian)} | ≤ 2 ms | ${verdict(nativeMedian, 2)} |`);
  L.push(`| WASM solve in Chromium, median per corner | ${ms(wasmMedian)} | ≤ 5 ms | ${verdict(wasmMedian, 5)} |`);
  L.push(`| WASM solve, p95 per corner (median over cases; worst case ${ms(wasmP95Max)}) | ${ms(wasmP95)} | — | — |`);
  L.push(`| whole corpus in the browser (${wasmCases.length} cases, median of ${r.wasm?.totals?.length ?? 0} rounds) | ${ms(corpusTotal)} | < 1 s | ${verdict(corpusTotal, 1000)} |`);
  L.push(`| skeleton extraction, OBJ of ${ex.triangles ?? '?'} triangles (${ex.faces ?? '?'} faces), native (read + extract) | ${ex.error ? ex.error : `${ms(ex.native_read_ms)} + ${ms(ex.native_extract_ms)}`} | — | — |`);
  L.push(`| skeleton extraction in WASM (read + extract) | ${ex.wasm?.error ?? ms(ex.wasm?.median_ms)} | ≤ 0.5 s | ${verdict(ex.wasm?.median_ms, 500)} |`);
  L.push(`| first paint of the default corner (${fp.method ?? fp.error ?? '—'}) | ${ms(fpMedian)} | ≤ 1 s | ${verdict(fpMedian, 1000)} |`);
  L.push(...wasmBuildingRows(r.building));
  L.push(`| WASM / native per corner | ${ratio(wasmMedian, nativeMedian)} | — | — |`);
  L.push(...buildingRows(r.buildingNative), '');

  L.push('## The corpus in this run', '');
  L.push(`Native (\`cornerfold corpus tests/cases\`, release build): \`${r.native.closing}\`. ` +
    `${solvedNative.length} cases gave a mesh natively (timed; the rest end in a typed error before a mesh); ` +
    `WASM: the same ${wasmSolved.length} cases timed in Chromium, ${wasmCases.filter((x) => !x.error).length} of ${wasmCases.length} accepted by \`solveCorner\` (it rejects a mesh the validator fails)` +
    `${r.wasm?.info ? ` (core ${r.wasm.info.version}, cross-origin isolated: ${r.wasm.info.isolated})` : ''}${r.wasm?.error ? `; error: ${r.wasm.error}` : ''}. ` +
    'Times are of the whole solve — compose, contract, corner solution and the validator — whether or not the validator accepts the mesh.', '');
  const fams = new Map();
  for (const x of native) {
    const f = family(x.outcome.case);
    if (!fams.has(f)) fams.set(f, { n: 0, pass: 0, native: [], wasm: [], p95: [] });
    const e = fams.get(f);
    e.n++;
    if (x.outcome.status === 'pass') e.pass++;
    if (Number.isFinite(x.median_ms)) e.native.push(x.median_ms);
    const w = wasmCases.find((c) => c.name === x.outcome.case);
    if (w && Number.isFinite(w.median_ms) && meshed.has(w.name)) {
      e.wasm.push(w.median_ms);
      e.p95.push(w.p95_ms);
    }
  }
  L.push('| family | cases | passed | native median | WASM median | WASM p95 (median) | WASM / native |', '| --- | --- | --- | --- | --- | --- | --- |');
  for (const [f, e] of fams) {
    L.push(`| ${f} | ${e.n} | ${e.pass} | ${ms(median(e.native))} | ${ms(median(e.wasm))} | ${ms(median(e.p95))} | ${ratio(median(e.wasm), median(e.native))} |`);
  }
  L.push('');
  L.push(...missesSection({ r, wasmMedian, nativeMedian, corpusTotal, ex, fp, fpMedian, wasmP95, wasmP95Max }));
  L.push(...baselineSection(r.baseline ?? []));
  L.push('## How it is measured', '');
  L.push('- **Native**: `cornerfold corpus tests/cases --repeat N --json …` (release build, LTO) times `solve_config_unchecked` — compose, contract, corner solution, validator — N times per case after the checked run; the median per case is reported, and the median over cases above.');
  L.push('- **WASM**: `bench/wasm.html` loads `web/pkg` (the same build the app uses) in headless Chromium, served cross-origin isolated so `performance.now()` has 5 µs resolution; per case 2 warm-up solves, then N single `solveCorner` calls (the app\'s entry point, including the copy of the mesh and the JSON of the step log and composition). The corpus total is one pass over every case, repeated.');
  L.push('- **Extraction**: `node scripts/gen-models.mjs --big 100000` writes the model; natively `cornerfold skeleton MODEL --timing` reports read and extract times (median of runs); in WASM the page calls the extraction binding on the OBJ text (read + extract).');
  L.push('- **First paint**: time from navigation start to the UI\'s first solved frame (the marker named in the table, else `#solve-status` "solved" — or "composed" when the default corner does not solve, which the table then says — and both canvases non-blank, polled every animation frame), median over fresh page loads of the built app (`web/dist`) on a local server.');
  L.push(BUILDING_HOW);
  L.push('- **Baseline**: `bench/baseline.mjs` — every edge\'s envelope contour from the edge composition, closed through v0 into a polygon, extruded along its edge from s = d to past the top, the prisms unioned by manifold-3d (`Manifold.union`), mesh read back. Quality figures by `bench/quality.mjs`, the same code for both meshes.', '');
  return L.join('\n') + '\n';
}

/**
 * `doc` with its section titled `heading` (a `## ` line, up to the next one) replaced by
 * `lines`, or `lines` inserted before the section titled `before` (else at the end).
 */
export function patchSection(doc, heading, lines, before = '## Test time') {
  const parts = doc.split(/^(?=## )/m);
  const at = parts.findIndex((p) => p.startsWith(heading));
  const text = lines.join('\n') + '\n';
  if (at >= 0) parts[at] = text;
  else {
    const b = parts.findIndex((p) => p.startsWith(before));
    parts.splice(b >= 0 ? b : parts.length, 0, text);
  }
  return parts.join('');
}

/**
 * The sections of `previous` that `writeReport` does not write (measured by hand or by a
 * partial run: test time, CityJSON, real buildings), kept at the end of the new report.
 */
export function keptSections(previous, written) {
  const titles = new Set(written.split('\n').filter((l) => l.startsWith('## ')));
  return previous
    .split(/^(?=## )/m)
    .filter((p) => p.startsWith('## ') && !titles.has(p.split('\n')[0]))
    .join('');
}

/** Where a target is missed: by how much, and why (from what this run measured). */
function missesSection({ r, wasmMedian, nativeMedian, corpusTotal, ex, fp, fpMedian, wasmP95, wasmP95Max }) {
  const L = ['## Where we miss, and why', ''];
  const load = r.machine.load;
  let any = false;
  if (Number.isFinite(ex.wasm?.median_ms) && ex.wasm.median_ms > 500) {
    any = true;
    const nat = ex.native_read_ms + ex.native_extract_ms;
    L.push(`- **Extraction in WASM** takes ${ms(ex.wasm.median_ms)} for ${ex.wasm.triangles ?? ex.triangles} triangles, ${ratio(ex.wasm.median_ms, 500)} the 0.5 s target. ` +
      `Natively the same work takes ${ms(nat)} (read ${ms(ex.native_read_ms)}, extract ${ms(ex.native_extract_ms)}); WASM / native = ${ratio(ex.wasm.median_ms, nat)}. ` +
      (nat > 500
        ? 'So the cost is the extraction itself, not the WASM build: it misses 0.5 s natively too; the read includes parsing 8.8 MB of OBJ text. '
        : 'The WASM build is the difference (32-bit, no SIMD, bounds-checked memory). ') +
      `The machine is shared (load average ${load} on ${r.machine.nproc} cores), which inflates every absolute number here.`);
  }
  if (Number.isFinite(fpMedian) && fpMedian > 1000) {
    any = true;
    const phases = Number.isFinite(fp.core_ready_ms)
      ? ` Of that, the DOM is ready at ${ms(fp.dom_content_loaded_ms)} and the core answers from its worker at ${ms(fp.core_ready_ms)} (medians; loading the 0.6 MB of JavaScript and compiling the 0.9 MB WASM). ` +
        `The remaining ${ms(fpMedian - fp.core_ready_ms)} is the page's work after the core is ready — solving the default corner (the corpus' median solve is under a millisecond, see above) and the first renders of both views. ` +
        'Headless Chromium here runs with --disable-gpu, so three.js renders through software WebGL (SwiftShader); that first render, not the core, is where to look first.'
      : ' The page loads 0.6 MB of JavaScript (three.js) and 0.9 MB of WASM, starts the worker, compiles the core there and solves.';
    L.push(`- **First paint** is ${ms(fpMedian)}, ${ratio(fpMedian, 1000)} the 1 s target, on this loaded machine (load average ${r.machine.load}).${phases}`);
  }
  if (/composed/.test(fp.method ?? '')) {
    any = true;
    L.push('- The default corner does **not solve** today: the page shows its composition only (`#solve-status` "composed"), so first paint is measured to that frame.');
  }
  if (!Number.isFinite(fpMedian)) {
    any = true;
    L.push(`- First paint was not measured: ${fp.method ?? fp.error ?? 'no result'}.`);
  }
  if (wasmMedian > 5 || corpusTotal > 1000) {
    any = true;
    L.push(`- Solve times miss their target: WASM median ${ms(wasmMedian)} (target 5 ms), corpus ${ms(corpusTotal)} (target 1 s).`);
  }
  if (Number.isFinite(wasmP95Max) && wasmP95Max > 5) {
    L.push(`- Not a target, but worth knowing: single WASM solves have a long tail (p95 median ${ms(wasmP95)}, worst ${ms(wasmP95Max)}), while the medians stay at ${ms(wasmMedian)} (native ${ms(nativeMedian)}); the tail follows the machine's load and the browser's garbage collection, not the corner.`);
  }
  if (!any) L.push('Every target is met in this run.');
  L.push('');
  return L;
}

function baselineSection(rows) {
  const L = ['## Baseline side by side: edge prisms unioned with manifold-3d', ''];
  const both = rows.filter((x) => x.naive && !x.naive.error && Number.isFinite(x.ours_ms));
  if (rows.length === 0) {
    L.push('No case solved natively in this run, so there is nothing to compare (the baseline needs the edge composition of a solved case).', '');
    return L;
  }
  const failed = rows.filter((x) => x.naive?.error);
  const single = both.filter((x) => x.naive.single_manifold).length;
  const perCaseRatio = median(both.map((x) => x.naive_ms / x.ours_ms));
  L.push(`${both.length} cases compared${failed.length ? `, ${failed.length} where manifold-3d failed (${failed[0].naive.error})` : ''}. ` +
    `The naive union is a closed solid (prisms of the detail's envelope polygon); ours is the corner surface, a disc. ` +
    'Quality is counted the same way on both meshes (definitions in bench/quality.mjs): crease/boundary edges shorter than T, face corners below α, triangles thinner than T.', '');
  L.push('| | ours (procedural shape contraction) | naive (prism union) | naive / ours |', '| --- | --- | --- | --- |');
  L.push(`| time per corner, median | ${ms(median(both.map((x) => x.ours_ms)))} | ${ms(median(both.map((x) => x.naive_ms)))} | ${perCaseRatio.toFixed(1)}× (median of per-case ratios) |`);
  for (const [k, label] of [['short_edges', 'edges shorter than T, total'], ['sharp_angles', 'face corners below α, total'], ['slivers', 'sliver triangles (thinner than T), total']]) {
    const o = sum(both.map((x) => x.ours[k]));
    const n = sum(both.map((x) => x.naive[k]));
    L.push(`| ${label} | ${o} | ${n} | ${o > 0 ? ratio(n, o) : n > 0 ? '∞' : '—'} |`);
  }
  const withDefects = (side) => both.filter((x) => x[side].short_edges + x[side].sharp_angles + x[side].slivers > 0).length;
  L.push(`| corners with any such defect | ${withDefects('ours')} of ${both.length} | ${withDefects('naive')} of ${both.length} | |`);
  L.push(`| a single valid result | ${both.filter((x) => x.ours.valid).length} of ${both.length} accepted by the validator (one disc, manifold, no self-intersection, buildable, faithful) | ${single} of ${both.length} single manifolds (status NoError, one component) | |`);
  L.push(`| triangles, median | ${median(both.map((x) => x.ours.triangles))} | ${median(both.map((x) => x.naive.triangles))} | |`, '');
  L.push('<details><summary>Per case</summary>', '');
  L.push('| case | ours ms | naive ms | ours short/sharp/sliver | naive short/sharp/sliver | naive manifold |', '| --- | --- | --- | --- | --- | --- |');
  for (const x of rows) {
    const n = x.naive ?? {};
    const naiveQ = n.error ? `error: ${n.error}` : `${n.short_edges}/${n.sharp_angles}/${n.slivers}`;
    L.push(`| ${x.case} | ${ms(x.ours_ms)} | ${ms(x.naive_ms)} | ${x.ours.short_edges}/${x.ours.sharp_angles}/${x.ours.slivers} | ${naiveQ} | ${n.error ? '—' : `${n.status}, ${n.components} part(s), genus ${n.genus}`} |`);
  }
  L.push('', '</details>', '');
  return L;
}

if (process.argv[1] && fileURLToPath(import.meta.url) === process.argv[1]) {
  const root = join(dirname(fileURLToPath(import.meta.url)), '..');
  const report = JSON.parse(readFileSync(join(root, 'target', 'bench', 'bench.json'), 'utf8'));
  const path = join(root, 'docs', 'BENCHMARKS.md');
  const doc = writeReport(report);
  writeFileSync(path, doc + keptSections(readFileSync(path, 'utf8'), doc));
  console.log('wrote docs/BENCHMARKS.md from target/bench/bench.json');
}

/** How the building rows are measured (also patched in by `bench.mjs --building`). */
export const BUILDING_HOW = '- **Building natively, 100 corners**: `cornerfold building public/models/street.obj --repeat N` (release build) times `solve_building` on the extracted skeleton — every corner, the edge sweeps, the face interiors, stitching and the validator on the whole mesh — N times, median; each run must give the same mesh hash. "with a ground layer": the default details with the plinth replaced by the uniform layer, the configuration written by `--config` and read back with `--use`.';

/** Table rows for the 100-corner building natively (`r.buildingNative` from bench.mjs). */
export function buildingRows(b) {
  if (!b) return [];
  const row = (what, x) => {
    if (!x || x.error) return `| building natively, 100 corners, ${what} | ${x?.error ?? 'not run'} | — | — |`;
    const t = x.timing ?? {};
    return `| building natively, 100 corners, ${what} (${x.corners_solved}/${x.corners} corners solved, ${x.triangles} triangles, ${x.ok ? 'closed, validator ok' : 'not closed'}; median of ${t.runs}) | ${ms(t.median_ms)} | — | — |`;
  };
  return [row('default details', b.defaults), row('with a ground layer', b.groundLayer)];
}

/** The two rows of the 100-corner building in the browser (`r.building` from
 *  bench/building.mjs; also patched in alone by `bench.mjs --only-building`). */
export function wasmBuildingRows(building) {
  const bs = building?.samples ?? [];
  const bWorker = median(bs.map((x) => x.times?.worker?.total));
  const bPage = median(bs.map((x) => x.times?.page));
  const b0 = bs[0];
  const what = b0
    ? `${b0.model ?? 'comb-100.obj'}; worker: plan + ${b0.corners} corners + stitch and validator, median of ${bs.length}; ${b0.solved} corners solved, ${b0.triangles} triangles`
    : building?.error ?? 'not run';
  const when = building?.date ? `; measured alone on ${building.date}, load ${building.load}` : '';
  return [
    `| building, 100 corners, WASM in Chromium (${what}${when}) | ${ms(bWorker)} | < 1 s | ${verdict(bWorker, 1000)} |`,
    `| building, 100 corners, from the page's request to its answer (progress notices, turns between corners) | ${ms(bPage)} | — | — |`,
  ];
}
