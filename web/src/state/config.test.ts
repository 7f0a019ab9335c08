import { describe, expect, it } from "vitest";
import { assignDetail, canonicalJson, resolveAssign, setMirror, shapeProblem, solveKey } from "./config";
import { AssignDetailCommand, History, SetParamsCommand } from "./commands";
import { Store } from "./store";
import type { CornerConfig } from "./types";

const base: CornerConfig = {
  format: "cornerfold-corner/1",
  skeleton: {
    top: [0, 0, 0],
    edges: [
      [-1, 0, 0],
      [0, -1, 0],
      [0, 0, -1],
    ],
  },
  details: ["library:parapet", "library:insulated-wall-corner"],
  assign: [0, { detail: 0, mirror: true }, 1],
  params: { T: 0.01, alpha_deg: 20, score_field: "x+y2", cap: "extend" },
};

describe("configuration helpers", () => {
  it("resolves indices, names and library names", () => {
    expect(resolveAssign(base, 1)).toBe(1);
    expect(resolveAssign(base, "parapet")).toBe(0);
    expect(resolveAssign(base, "library:insulated-wall-corner")).toBe(1);
    expect(resolveAssign(base, { detail: "parapet", mirror: true })).toBe(0);
    expect(resolveAssign(base, 7)).toBe(-1);
  });

  it("assigning drops details no edge uses and keeps mirror flags", () => {
    const c = assignDetail(base, 2, "library:eave");
    expect(c.details).toEqual(["library:parapet", "library:eave"]);
    expect(c.assign).toEqual([0, { detail: 0, mirror: true }, 1]);
    const d = assignDetail(c, 0, "library:eave");
    expect(d.details).toEqual(["library:parapet", "library:eave"]);
    expect(d.assign).toEqual([1, { detail: 0, mirror: true }, 1]);
    const e = assignDetail(d, 1, "library:eave");
    expect(e.details).toEqual(["library:eave"]);
    expect(e.assign).toEqual([0, { detail: 0, mirror: true }, 0]);
  });

  it("embedded details are matched by content", () => {
    const doc = { format: "cornerfold-detail/1", name: "mine", contours: [] };
    const c = assignDetail(base, 2, doc);
    const again = assignDetail(c, 0, JSON.parse(JSON.stringify(doc)) as typeof doc);
    expect(again.details.filter((x) => typeof x === "object")).toHaveLength(1);
  });

  it("mirror flag toggles", () => {
    expect(setMirror(base, 1, false).assign[1]).toBe(0);
    expect(setMirror(base, 2, true).assign[2]).toEqual({ detail: 1, mirror: true });
  });

  it("canonical JSON ignores key order; the solve key ignores the step", () => {
    expect(canonicalJson({ b: 1, a: [{ d: 2, c: 3 }] })).toBe('{"a":[{"c":3,"d":2}],"b":1}');
    expect(solveKey({ ...base, step: 4 })).toBe(solveKey(base));
  });

  it("names what is wrong with a configuration's shape", () => {
    expect(shapeProblem({ ...base, format: "cornerfold-corner/2" })).toMatch(/^format/);
    expect(shapeProblem([])).toBe("not a JSON object");
    expect(shapeProblem({ ...base, step: -1 })).toMatch(/^step/);
    expect(shapeProblem(base)).toBeNull();
  });
});

describe("commands", () => {
  it("execute, undo and redo restore exactly; toJSON says what was done", () => {
    const store = new Store(base);
    const h = new History();
    h.execute(new SetParamsCommand(store, { T: 0.05 }));
    h.execute(new AssignDetailCommand(store, 2, "library:plinth"));
    expect(store.config.params.T).toBe(0.05);
    expect(store.config.details).toContain("library:plinth");
    expect(h.toJSON()).toEqual({
      done: [
        { type: "SetParams", params: { T: 0.05 } },
        { type: "AssignDetail", edge: 2, detail: "library:plinth" },
      ],
      undone: [],
    });
    h.undo();
    h.undo();
    expect(store.config).toEqual(base);
    h.redo();
    expect(store.config.params.T).toBe(0.05);
  });

  it("removing d returns to the automatic d", () => {
    const store = new Store({ ...base, params: { ...base.params, d: 2 } });
    new SetParamsCommand(store, { d: undefined }).execute();
    expect("d" in store.config.params).toBe(false);
  });
});
