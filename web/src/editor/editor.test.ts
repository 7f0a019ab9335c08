// The detail editor on the real core (Node-loaded WASM): a class changed by an undoable
// command changes the θ-instance as §5.3 says (template.rs / docs/ALGORITHM.md "Detail
// templates"): set 1 stays, set 2 and `|` turn with axis 2, a free `<` crossing the bisector
// turns by Δ/2 about its crossing point, which keeps its distances to both axes; a fixed
// shape keeps its pose to its axis; a segment shorter than T is eliminated (Fig. 5.6).
// Expected values are worked out from those rules here, not read from the core.

import { beforeAll, describe, expect, it } from "vitest";
import { loadCoreNode } from "../core/load-node";
import type { Core, Detail } from "../core/core.js";
import type { Vec2 } from "../state/types.js";
import { SetClassesCommand, DeletePointCommand, InsertPointCommand } from "./commands";
import { deletePoint, insertPoint, segmentLabel, snapPoint, type EditorDoc } from "./doc";
import { EditorStore, type EditorApi } from "./store";

let core: Core;
beforeAll(async () => {
  core = await loadCoreNode();
});

function apiOf(c: Core): EditorApi {
  const p = <T>(f: () => T) =>
    new Promise<T>((resolve, reject) => {
      try {
        resolve(f());
      } catch (e) {
        reject(e);
      }
    });
  return {
    readDetailDrawing: (t, f) => p(() => c.readDetailDrawing(t, f)),
    parseDetail: (t, f) => p(() => c.parseDetail(t, f)),
    writeDetail: (d) => p(() => c.writeDetail(d)),
    detailAttributes: (d) => p(() => c.detailAttributes(d)),
    checkDetail: (d) => p(() => c.checkDetail(d)),
    detailInstance: (d, th, T, a) => p(() => c.detailInstance(d, th, T, a)),
  };
}

/** Roof at 0.2 (=), a 45° chamfer across the bisector (<), wall at 0.2 from axis 2 (|). */
function chamferDetail(): EditorDoc {
  return {
    name: "chamfer",
    theta_deg: 90,
    contours: [
      {
        name: "envelope",
        points: [
          [0.8, 0.2],
          [0, 0.2],
          [-0.2, 0],
          [-0.2, -0.8],
        ],
        segments: [
          { orientation: "=", significant: false },
          { orientation: "<", significant: false },
          { orientation: "|", significant: false },
        ],
      },
    ],
  };
}

const deg = Math.PI / 180;
const close = (a: number, b: number, eps = 1e-9) => expect(Math.abs(a - b)).toBeLessThan(eps);

/** Unit direction and the two points of the instance segment that comes from stored segment `k`. */
function segmentFrom(d: Detail, k: number): { p: Vec2; q: Vec2; dir: Vec2 } {
  const c = d.contours[0]!;
  const j = c.segments.findIndex((s) => s.origin === k);
  expect(j).toBeGreaterThanOrEqual(0);
  const p = c.points[j]!;
  const q = c.points[j + 1]!;
  const l = Math.hypot(q[0] - p[0], q[1] - p[1]);
  return { p, q, dir: [(q[0] - p[0]) / l, (q[1] - p[1]) / l] };
}

async function settled(store: EditorStore): Promise<void> {
  for (let i = 0; i < 100 && !store.idle(); i++) await new Promise((r) => setTimeout(r, 5));
  expect(store.idle()).toBe(true);
}

describe("the θ-instance follows the classes (§5.3)", () => {
  it("turns, keeps or eliminates the chamfer as its class says, undoably", async () => {
    const store = new EditorStore(apiOf(core));
    store.theta = 120;
    store.load(chamferDetail(), { kind: "new" });
    await settled(store);
    expect(store.analysis.failures).toEqual([]);
    const theta = 120 * deg;
    const n2: Vec2 = [-Math.sin(theta), -Math.cos(theta)];

    // Free `<` across the bisector: turned by Δ/2 = 15° clockwise, from 225° to 210°; its
    // crossing point (−0.1, 0.1) keeps d1 = 0.1 and d2 = 0.1: y = 0.1 and
    // x·(−sin θ) + y·(−cos θ) = 0.1.
    let inst = store.analysis.instance!.instance;
    let m = segmentFrom(inst, 1);
    close(m.dir[0], Math.cos(210 * deg));
    close(m.dir[1], Math.sin(210 * deg));
    const cross: Vec2 = [(0.1 + 0.1 * Math.cos(theta)) / -Math.sin(theta), 0.1];
    const side = (m.p[0] - cross[0]) * m.dir[1] - (m.p[1] - cross[1]) * m.dir[0];
    close(side, 0);
    // The wall (`|`) keeps its distance 0.2 to axis 2; the roof (`=`) its 0.2 to axis 1.
    const wall = segmentFrom(inst, 2);
    close(wall.p[0] * n2[0] + wall.p[1] * n2[1], 0.2);
    close(wall.q[0] * n2[0] + wall.q[1] * n2[1], 0.2);
    close(segmentFrom(inst, 0).p[1], 0.2);

    // Fixed shape to axis 1: the chamfer keeps its pose (225°, through (0, 0.2)).
    store.history.execute(new SetClassesCommand(store, 0, 1, { fixed_shape: 1, fixed_axis: 1 }));
    await settled(store);
    inst = store.analysis.instance!.instance;
    m = segmentFrom(inst, 1);
    close(m.dir[0], Math.cos(225 * deg));
    close(m.dir[1], Math.sin(225 * deg));
    close(m.p[0], 0);
    close(m.p[1], 0.2);

    // Fixed to axis 2: it turns with axis 2 about v0 by Δ = 30°: 195°, through (0, 0.2)
    // turned clockwise by 30° = (0.2 sin 30°, 0.2 cos 30°).
    store.history.execute(new SetClassesCommand(store, 0, 1, { fixed_axis: 2 }));
    await settled(store);
    m = segmentFrom(store.analysis.instance!.instance, 1);
    close(m.dir[0], Math.cos(195 * deg));
    close(m.dir[1], Math.sin(195 * deg));
    const pivot: Vec2 = [0.2 * Math.sin(30 * deg), 0.2 * Math.cos(30 * deg)];
    close((m.p[0] - pivot[0]) * m.dir[1] - (m.p[1] - pivot[1]) * m.dir[0], 0);

    // Undo twice: the free chamfer again, the same instance as at first.
    store.history.undo();
    store.history.undo();
    await settled(store);
    m = segmentFrom(store.analysis.instance!.instance, 1);
    close(m.dir[0], Math.cos(210 * deg));
    expect(store.doc.contours[0]!.segments[1]).toEqual({ orientation: "<", significant: false });
  });

  it("marks the chamfer eliminated once it is shorter than T (Fig. 5.6 left)", async () => {
    const store = new EditorStore(apiOf(core));
    store.theta = 120;
    store.T = 0.5;
    store.load(chamferDetail(), { kind: "new" });
    await settled(store);
    const marked = store.analysis.instance!;
    expect(marked.repairs.map((r) => [r.kind, r.segment])).toEqual([["eliminated", 1]]);
    // Its neighbours intersected: the roof's line y = 0.2 meets the wall's p · n2 = 0.2.
    const theta = 120 * deg;
    const x = (0.2 + 0.2 * Math.cos(theta)) / -Math.sin(theta);
    const c = marked.instance.contours[0]!;
    expect(c.segments.some((s) => s.origin === 1)).toBe(false);
    close(c.points[1]![0], x);
    close(c.points[1]![1], 0.2);
    // The chamfer class changed to `=` cannot be made exact: a §5.1/5.2 failure at its place.
    store.history.execute(new SetClassesCommand(store, 0, 1, { orientation: "=" }));
    await settled(store);
    expect(store.analysis.instance).toBeNull();
    const f = store.analysis.failures[0]!;
    expect(f.contour).toBe(0);
    expect(f.rule).toBe("classes");
    expect(f.segment).toBe(1);
    expect(f.point).toEqual([0, 0.2]);
  });
});

describe("the parapet's table (Table 5.1, drawn)", () => {
  it("has ten rows F01–F10 and F05 at 45°, 70.71 units of 5 mm", async () => {
    const { readFile } = await import("node:fs/promises");
    const text = await readFile(new URL("../../../public/library/parapet.detail.json", import.meta.url), "utf8");
    const doc = core.readDetailDrawing(text, "library:parapet");
    const rows = core.detailAttributes(doc);
    expect(rows.map((r) => segmentLabel(doc, r.contour, r.segment))).toEqual([
      "F01",
      "F02",
      "F03",
      "F04",
      "F05",
      "F06",
      "F07",
      "F08",
      "F09",
      "F10",
    ]);
    const f05 = rows[4]!.drawn;
    close(f05.length, 70.71 * 0.005, 1e-4);
    close(f05.angle_axis1_deg, 45, 1e-9);
    // F03 as drawn rises 3.11 units in 100 (A1 = 1.78°); once exact its set is at 75 units.
    close(rows[2]!.drawn.angle_axis1_deg, 1.78, 0.01);
    close(rows[2]!.regular_distance!, 75 * 0.005, 1e-9);
    expect(core.checkDetail(doc)).toEqual([]);
  });
});

describe("editing the drawing", () => {
  it("inserts and deletes points with their classes, undoably", async () => {
    const store = new EditorStore(apiOf(core));
    store.load(chamferDetail(), { kind: "new" });
    store.history.execute(new InsertPointCommand(store, 0, 0, [0.4, 0.2]));
    expect(store.doc.contours[0]!.points.length).toBe(5);
    expect(store.doc.contours[0]!.segments.map((s) => s.orientation)).toEqual(["=", "=", "<", "|"]);
    store.history.execute(new DeletePointCommand(store, 0, 2));
    expect(store.doc.contours[0]!.segments.map((s) => s.orientation)).toEqual(["=", "=", "|"]);
    store.history.undo();
    store.history.undo();
    expect(store.doc).toEqual(chamferDetail());
    expect(() => deletePoint(deletePoint(chamferDetail(), 0, 0), 0, 0)).not.toThrow();
    expect(() => deletePoint(deletePoint(deletePoint(chamferDetail(), 0, 0), 0, 0), 0, 0)).toThrow(
      /fewer than 2 points/,
    );
    expect(() => insertPoint(chamferDetail(), 0, 7, [0, 0])).toThrow(/no segment 7/);
  });

  it("snaps to the axes, to parallels through the previous point and to the grid", () => {
    const o = { thetaDeg: 90, tolerance: 0.02, grid: 0.05 };
    const a1 = snapPoint([0.31, 0.006], o);
    expect(a1.to).toEqual(["axis 1"]);
    expect(a1.point[0]).toBeCloseTo(0.3, 12);
    expect(a1.point[1]).toBe(0);
    const par = snapPoint([-0.49, 0.212], { ...o, previous: [0.8, 0.2] });
    expect(par.to).toEqual(["∥ axis 1"]);
    expect(par.point[1]).toBeCloseTo(0.2, 12);
    const g = snapPoint([0.152, 0.448], o);
    expect(g.to).toEqual(["grid"]);
    expect(g.point[0]).toBeCloseTo(0.15, 12);
    expect(g.point[1]).toBeCloseTo(0.45, 12);
    // At θ = 120° axis 2 runs along (cos 120°, −sin 120°).
    const a2 = snapPoint([-0.25, -0.44], { ...o, thetaDeg: 120 });
    expect(a2.to).toEqual(["axis 2"]);
    expect(a2.point[0] * Math.sin(120 * deg) + a2.point[1] * Math.cos(120 * deg)).toBeCloseTo(0, 12);
  });
});
