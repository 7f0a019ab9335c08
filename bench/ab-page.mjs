// The A/B page (bench/ab.mjs): a baseline build of the core (target/bench/pkg-base) and
// this checkout's (web/pkg) in one page, each object built by both in turn, so that the
// load of a shared machine falls on both alike.
import initBase, * as base from "/target/bench/pkg-base/cornerfold_wasm.js";
import initHere, * as here from "/web/pkg/cornerfold_wasm.js";

const median = (xs) => [...xs].sort((a, b) => a - b)[Math.floor(xs.length / 2)];

/** One building as the page's building view makes it; its time and mesh hash. */
function build(core, bytes, model) {
  const t0 = performance.now();
  let hash = "error";
  try {
    const session = core.planBuilding(bytes, model, "");
    for (let i = 0; i < session.cornerCount; i++) JSON.parse(session.solveCorner(i));
    const built = session.finish();
    hash = built.hash;
    built.free();
    session.free();
  } catch {
    // an object that throws still costs its time; both builds must throw alike
  }
  return [performance.now() - t0, hash];
}

window.__ab = {
  ready: Promise.all([initBase(), initHere()]),
  /** Per object: the median of `repeat` builds by each (after 2 warm-ups), alternated. */
  run(text, file, repeat) {
    const bytes = new TextEncoder().encode(text);
    const info = JSON.parse(here.cityModel(bytes, file));
    const out = [];
    for (const o of info.objects) {
      if (o.corners == null) continue;
      for (let k = 0; k < 2; k++) (build(base, bytes, o.model), build(here, bytes, o.model));
      const t = { base: [], here: [] };
      const h = {};
      for (let k = 0; k < repeat; k++) {
        const order =
          k % 2
            ? [
                ["here", here],
                ["base", base],
              ]
            : [
                ["base", base],
                ["here", here],
              ];
        for (const [name, core] of order) {
          const [ms, hash] = build(core, bytes, o.model);
          t[name].push(ms);
          h[name] = hash;
        }
      }
      out.push({ id: o.id, base: median(t.base), here: median(t.here), same: h.base === h.here });
    }
    return out;
  },
};
document.getElementById("state").textContent = "ready";
