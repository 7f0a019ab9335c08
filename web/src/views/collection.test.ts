import { readFileSync } from "node:fs";
import { fileURLToPath } from "node:url";
import { beforeAll, describe, expect, it } from "vitest";
import { loadCoreNode } from "../core/load-node";
import {
  annotation,
  collectionAt,
  descriptorText,
  faceForStep,
  figure,
  fitTransform,
  halfBase,
  toScreen,
  toWorld,
  zoomAt,
} from "./collection";
import type { AnnotatedCollection, CornerSkeleton, Step, StepLog } from "../state/types";

// SPEC's first worked example: cube corner, edges −x, −y, −z, a uniform layer of thickness
// t on every edge. Face F0 at s = d: one horizontal feature at height t from joint to
// joint. By hand (docs/ALGORITHM.md "Frames"): the joint point (−d−t, t, t) has 2d
// coordinates (−(d+2t)/√2, t); the left joint runs through (−d/√2, 0) along (−√2, 1)/√3.
const d = 2;
const t = 0.3;
const r2 = Math.SQRT2;
const cube: CornerSkeleton = {
  top: [0, 0, 0],
  edges: [
    [-1, 0, 0],
    [0, -1, 0],
    [0, 0, -1],
  ],
};
// As the step log sends it: annotated (here: no contraction length, no reach).
const face0: AnnotatedCollection = {
  face: 0,
  s: d,
  left_joint: [-r2 / Math.sqrt(3), 1 / Math.sqrt(3)],
  right_joint: [r2 / Math.sqrt(3), 1 / Math.sqrt(3)],
  vertices: [
    [-(d + 2 * t) / r2, t],
    [(d + 2 * t) / r2, t],
  ],
  features: [
    {
      id: 0,
      owner_edge: 0,
      descriptor: { orientation: "=", joint_continuity: true, generated: false, active: false },
      preservation_score: null,
      contraction_length: null,
      reach: [],
    },
  ],
  potentials: [],
};

function step(index: number, face: number, after: AnnotatedCollection): Step {
  return {
    index,
    face,
    procedure: "full_horizontal",
    chosen: [0],
    reason: "lowest score",
    score: 1,
    contraction_length: 1,
    limit: null,
    delta_a: 1,
    delta_h: 0.5,
    s_before: d,
    s_after: 0,
    pieces: [],
    after,
  };
}

describe("collection geometry", () => {
  it("half base line from the skeleton equals s·sin(λ/2) = d/√2 for the cube", () => {
    expect(halfBase(face0, cube)).toBeCloseTo(d / r2, 12);
  });

  it("half base line from the joint line agrees with the skeleton's", () => {
    expect(halfBase(face0, null)).toBeCloseTo(d / r2, 12);
  });

  it("the feature's length is √2·(s + 2t) as in the SPEC", () => {
    const [a, b] = face0.vertices;
    expect(b![0] - a![0]).toBeCloseTo(r2 * (d + 2 * t), 12);
  });

  it("screen ↔ world round-trips and zoom keeps the point under the cursor", () => {
    const tr = fitTransform({ minX: -2, maxX: 2, minY: 0, maxY: 1 }, 400, 200, 0);
    expect(tr.scale).toBe(100);
    const w = toWorld(tr, toScreen(tr, [0.7, 0.2]));
    expect(w[0]).toBeCloseTo(0.7, 12);
    expect(w[1]).toBeCloseTo(0.2, 12);
    const q: [number, number] = [123, 45];
    const before = toWorld(tr, q);
    const after = toWorld(zoomAt(tr, q, 2.5), q);
    expect(after[0]).toBeCloseTo(before[0], 12);
    expect(after[1]).toBeCloseTo(before[1], 12);
  });
});

describe("step bookkeeping", () => {
  const f1: AnnotatedCollection = { ...face0, face: 1 };
  const after0: AnnotatedCollection = { ...face0, s: 0.5 };
  const after1: AnnotatedCollection = { ...f1, s: 0.25 };
  const log: StepLog = {
    initial: [face0, f1],
    steps: [step(0, 0, after0), step(1, 1, after1), step(2, 0, { ...face0, s: 0 })],
    last: [],
  };

  it("shows the initial collection before any step, and a face's latest after", () => {
    expect(collectionAt(log, 0, 0)).toBe(face0);
    expect(collectionAt(log, 1, 0)).toBe(after0);
    expect(collectionAt(log, 1, 1)).toBe(f1);
    expect(collectionAt(log, 2, 0)).toBe(after0);
    expect(collectionAt(log, 2, 1)).toBe(after1);
    expect(collectionAt(log, 3, 0)?.s).toBe(0);
  });

  it("follows the next step's face, the last one at the end", () => {
    expect(faceForStep(log, 0)).toBe(0);
    expect(faceForStep(log, 1)).toBe(1);
    expect(faceForStep(log, 3)).toBe(0);
  });
});

describe("annotation (Fig. 9.25)", () => {
  it("writes the descriptor in the thesis' notation", () => {
    const f = {
      id: 3,
      owner_edge: 1,
      descriptor: { orientation: "<" as const, joint_continuity: true, fixed_shape: 2, generated: true, active: true },
    };
    expect(descriptorText(f)).toBe("< jC f2 g a");
  });

  it("shows Inf for an infinite figure and — for what the core did not report", () => {
    expect(figure(null, true)).toBe("Inf");
    expect(figure(undefined)).toBe("—");
    expect(figure(13.46)).toBe("13.46");
    expect(figure(Infinity)).toBe("Inf");
    // a composition's collection carries no analysis: every figure is "—"
    const { preservation_score: _s, contraction_length: _c, reach: _r, ...plain } = face0.features[0]!;
    expect(annotation(plain)).toBe("= jC  —  cl —  reach —");
    // an annotated one with infinite figures and an empty reach
    expect(annotation(face0.features[0]!)).toBe("= jC  Inf  cl Inf  reach {}");
  });
});

// Fig. 9.25's label from what the real core sends (the WASM core loaded in Node): the
// annotated step log of the default corner.
describe("Fig. 9.25 label from the core", () => {
  let log: StepLog;
  beforeAll(async () => {
    const core = await loadCoreNode();
    const text = readFileSync(fileURLToPath(new URL("../../../public/default.corner.json", import.meta.url)), "utf8");
    log = core.solveCorner(text, "default.corner.json").log;
  });

  it("shows each feature's contraction length and reach as the core computed them", () => {
    const features = log.initial.flatMap((c) => c.features);
    expect(features.length).toBeGreaterThan(0);
    for (const f of features) {
      const [, score, cl, reach] = annotation(f).split(/  /);
      expect(score).toBe(figure(f.preservation_score, true));
      // null = infinite (§7.1.1), as Fig. 9.25 prints it
      expect(cl).toBe(`cl ${f.contraction_length === null ? "Inf" : figure(f.contraction_length)}`);
      expect(reach).toBe(`reach {${f.reach.join(",")}}`);
    }
    // the default corner has both: contractible features with a reach, and features that
    // no contraction reaches zero (the parapets' verticals)
    const finite = features.filter((f) => f.contraction_length !== null);
    expect(finite.length).toBeGreaterThan(0);
    expect(features.some((f) => f.contraction_length === null)).toBe(true);
    expect(finite.some((f) => f.reach.length > 0)).toBe(true);
    for (const f of finite) expect(f.contraction_length!).toBeGreaterThan(0);
  });
});
