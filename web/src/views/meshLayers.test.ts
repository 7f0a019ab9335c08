import { describe, expect, it } from "vitest";
import { meshHash, meshLayers, trianglePhases } from "./meshLayers";
import type { Mesh, MeshPiece, StepLog } from "../state/types";
import { stepCaption } from "../ui/caption";

const piece = (step: number, owner: number | null): MeshPiece => ({
  kind: "feature_sweep",
  owner_edge: owner,
  face: 0,
  step,
  feature: 0,
  normal: [0, 0, 1],
  offset: 0,
});

// Three triangles swept in steps 0, 1, 2 (the last the cap).
const mesh: Mesh = {
  positions: new Float64Array([0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0]),
  triangles: new Uint32Array([0, 1, 2, 1, 3, 2, 0, 3, 1]),
  trianglePiece: new Uint32Array([0, 1, 2]),
  pieces: [piece(0, 0), piece(1, 1), { ...piece(2, null), kind: "cap" }],
};
const after = {
  face: 0,
  s: 0,
  left_joint: [0, 1] as [number, number],
  right_joint: [0, 1] as [number, number],
  vertices: [],
  features: [],
  potentials: [],
};
const log: StepLog = {
  initial: [],
  steps: [0, 1, 2].map((index) => ({
    index,
    face: 0,
    procedure: index === 2 ? ("cap" as const) : ("full_horizontal" as const),
    chosen: [index],
    reason: index === 2 ? "corner closed" : "lowest score",
    score: 0,
    contraction_length: 1,
    limit: null,
    delta_a: 1,
    delta_h: 1,
    s_before: 1,
    s_after: 0,
    pieces: [],
    after,
  })),
  last: [],
};

describe("mesh layers by step", () => {
  it("splits triangles into done / current / to come", () => {
    expect(trianglePhases(mesh, log, 0)).toEqual([2, 2, 2]);
    expect(trianglePhases(mesh, log, 2)).toEqual([0, 1, 2]);
    expect(trianglePhases(mesh, log, 3)).toEqual([0, 0, 1]);
  });

  it("keeps every triangle and groups them by phase", () => {
    const l = meshLayers(mesh, log, 2);
    expect(l.positions.length).toBe(27);
    expect(l.counts).toEqual([1, 1, 1]);
    expect(l.groups).toEqual([
      { start: 0, count: 3, material: 0 },
      { start: 3, count: 3, material: 1 },
      { start: 6, count: 3, material: 2 },
    ]);
    // The current (second) triangle is the one swept by step 1: vertices 1, 3, 2.
    expect([...l.positions.slice(9, 18)]).toEqual([1, 0, 0, 1, 1, 0, 0, 1, 0]);
  });

  it("hash changes when a coordinate changes", () => {
    const other = { ...mesh, positions: mesh.positions.slice() };
    other.positions[4] = 1e-9;
    expect(meshHash(other)).not.toBe(meshHash(mesh));
    expect(meshHash({ ...mesh })).toBe(meshHash(mesh));
  });

  it("the caption says what the step did and why; the last says the cap", () => {
    expect(stepCaption(log, 1)).toContain(
      "Step 1/3, face F0: full contraction of a horizontal feature of feature #0 — lowest score",
    );
    expect(stepCaption(log, 3)).toContain("the cap closes the corner");
    expect(stepCaption(log, 0)).toMatch(/^Start/);
  });
});
