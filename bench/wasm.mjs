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
