import { describe, expect, it, vi } from "vitest";
import { SolveScheduler, type CoreApi, type SolvedCorner } from "./solver";
import { Store } from "./store";
import { SetParamsCommand } from "./commands";
import type { CornerConfig } from "./types";

const config: CornerConfig = {
  format: "cornerfold-corner/1",
  skeleton: {
    top: [0, 0, 0],
    edges: [
      [-1, 0, 0],
      [0, -1, 0],
      [0, 0, -1],
    ],
  },
  details: ["library:uniform-layer"],
  assign: [0, 0, 0],
  params: { T: 0.01, alpha_deg: 20, score_field: "x+y2", cap: "extend" },
};

function fakeSolved(t: number): SolvedCorner {
  // One triangle per call whose x is T: tells results apart.
  return {
    positions: new Float64Array([t, 0, 0, 0, 1, 0, 0, 0, 1]),
    triangles: new Uint32Array([0, 1, 2]),
    trianglePiece: new Uint32Array([0]),
    pieces: [],
    log: { initial: [], steps: [], last: [] },
    composition: { skeleton: config.skeleton, d: 1, theta_deg: [90, 90, 90], edge_composition: [], collections: [] },
  };
}

function deferred<T>() {
  let resolve!: (v: T) => void;
  let reject!: (e: unknown) => void;
  const promise = new Promise<T>((a, b) => ((resolve = a), (reject = b)));
  return { promise, resolve, reject };
}

function api(overrides: Partial<CoreApi>): CoreApi {
  const missing = () => Promise.reject(new Error("not in this test"));
  return {
    solve: missing,
    compose: missing,
    parseConfig: missing,
    libraryNames: missing,
    library: missing,
    parseDetail: missing,
    extract: missing,
    exportMesh: missing,
    writeDetail: missing,
    ...overrides,
  };
}

describe("SolveScheduler", () => {
  it("drops a stale result that arrives after a newer one", async () => {
    const store = new Store(config);
    const calls: { t: number; d: ReturnType<typeof deferred<SolvedCorner>> }[] = [];
    const sched = new SolveScheduler(
      store,
      api({
        solve: (json) => {
          const d = deferred<SolvedCorner>();
          calls.push({ t: (JSON.parse(json) as CornerConfig).params.T, d });
          return d.promise;
        },
      }),
      0,
    );
    const first = sched.run();
    store.setConfig({ ...config, params: { ...config.params, T: 0.05 } }, "load");
    const second = sched.run();
    expect(calls.map((c) => c.t)).toEqual([0.01, 0.05]);
    calls[1]!.d.resolve(fakeSolved(0.05));
    await second;
    calls[0]!.d.resolve(fakeSolved(0.01)); // the old one arrives late
    await first;
    expect(store.solved?.mesh.positions[0]).toBe(0.05);
  });

  it("debounces a burst of edits into one solve", async () => {
    vi.useFakeTimers();
    const store = new Store(config);
    const solve = vi.fn(() => Promise.resolve(fakeSolved(0)));
    new SolveScheduler(store, api({ solve }), 100);
    for (const T of [0.02, 0.03, 0.04]) new SetParamsCommand(store, { T }).execute();
    await vi.advanceTimersByTimeAsync(250);
    expect(solve).toHaveBeenCalledTimes(1);
    expect((JSON.parse((solve.mock.calls[0] as unknown as [string])[0]) as CornerConfig).params.T).toBe(0.04);
    vi.useRealTimers();
  });

  it("shows the composition with the error when only contraction is missing", async () => {
    const store = new Store(config);
    const comp = fakeSolved(0).composition;
    const sched = new SolveScheduler(
      store,
      api({
        solve: () => Promise.reject({ kind: "not_implemented", message: "not implemented yet: contraction engine" }),
        compose: () => Promise.resolve(comp),
      }),
      0,
    );
    await sched.run();
    expect(store.solved).toBeNull();
    expect(store.composition).toEqual(comp);
    expect(store.solveError?.message).toContain("contraction engine");
  });

  it("does not solve again when only the step differs", async () => {
    const store = new Store(config);
    const solve = vi.fn(() => Promise.resolve(fakeSolved(0)));
    const sched = new SolveScheduler(store, api({ solve }), 0);
    await sched.run();
    store.setConfig({ ...config, step: 0 }, "history");
    await sched.run();
    expect(solve).toHaveBeenCalledTimes(1);
  });
});
