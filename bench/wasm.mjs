// The WASM side of `npm run bench` (driven by scripts/bench.mjs in headless Chromium):
// the generated package of web/pkg, the same `solveCorner` the app's worker calls.
// performance.now() is only 5 µs fine when the page is cross-origin isolated (the bench
// server sends COOP/COEP), so single solves are timed individually and also in batches.

import init, * as core from '/web/pkg/cornerfold_wasm.js';

const quantile = (sorted, q) => sorted[Math.min(sorted.length - 1, Math.floor(q * sorted.length))];

window.__bench = {
  ready: init().then(() => ({ version: core.version(), isolated: self.crossOriginIsolated })),

  /**
   * Per case: median and p95 of `repeat` single solves after `warmup` solves. A solve
   * that throws (a corner the validator rejects, or one that does not solve) is timed
   * all the same and its message kept: the report compares like with like by name.
   */
  solveEach(cases, repeat, warmup) {
    const out = [];
    for (const { name, text } of cases) {
      let error = null;
      const once = () => {
        const t0 = performance.now();
        try {
          core.solveCorner(text, name).free();
        } catch (e) {
          error = String(e?.message ?? e).slice(0, 200);
        }
        return performance.now() - t0;
      };
      for (let k = 0; k < warmup; k++) once();
      const samples = [];
      for (let k = 0; k < repeat; k++) samples.push(once());
      samples.sort((a, b) => a - b);
      out.push({ name, median_ms: quantile(samples, 0.5), p95_ms: quantile(samples, 0.95), error, samples });
    }
    return out;
  },

  /**
   * Every city object of a CityJSON file built as the page's building view builds it: the
   * session of `FILE#ID` (read the object from the file, extract its skeleton, assign the
   * details), every corner, then stitching and the validator. Per object: median and p95
   * of `repeat` builds after `warmup`, corners solved and whether it closed.
   */
  buildCity(text, file, repeat, warmup) {
    const bytes = new TextEncoder().encode(text);
    const info = JSON.parse(core.cityModel(bytes, file));
    const out = [];
    for (const o of info.objects) {
      if (o.corners == null) continue;
      let error = null;
      let result = null;
      const once = () => {
        const t0 = performance.now();
        try {
          const session = core.planBuilding(bytes, o.model, '');
          let solved = 0;
          for (let i = 0; i < session.cornerCount; i++) solved += JSON.parse(session.solveCorner(i)).solved ? 1 : 0;
          const built = session.finish();
          const summary = JSON.parse(built.summary);
          result = { solved, closed: summary.verdict.closed_manifold && built.triangles.length > 0, hash: built.hash };
          built.free();
          session.free();
        } catch (e) {
          error = String(e?.message ?? e).slice(0, 200);
        }
        return performance.now() - t0;
      };
      for (let k = 0; k < warmup; k++) once();
      const samples = [];
      for (let k = 0; k < repeat; k++) samples.push(once());
      samples.sort((a, b) => a - b);
      out.push({ id: o.id, corners: o.corners, ...result, error, median_ms: quantile(samples, 0.5), p95_ms: quantile(samples, 0.95) });
    }
    return out;
  },

  /** The whole corpus solved once, `rounds` times: total milliseconds per round. */
  corpusTotal(cases, rounds) {
    const totals = [];
    for (let r = 0; r < rounds; r++) {
      const t0 = performance.now();
      for (const { name, text } of cases) {
        try {
          core.solveCorner(text, name).free();
        } catch {
          // a case that does not solve still costs its time; counted as it is
        }
      }
      totals.push(performance.now() - t0);
    }
    return totals;
  },
};
