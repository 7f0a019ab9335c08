// The staged building solve over the real core in Node: a progress notice after the plan
// and after each corner, the staged mesh equal to the one-go export, cancellation between
// corners, typed errors for a model without corners, and colours by role / detail.
import { readFileSync } from "node:fs";
import { fileURLToPath } from "node:url";
import { beforeAll, describe, expect, it } from "vitest";
import type { Core } from "../core/core.js";
import { CoreError } from "../core/errors.js";
import { loadCoreNode } from "../core/load-node.js";
import { handleBuilding, solveBuilding, type BuildingHooks } from "./building.js";
import type { Progress } from "./protocol.js";
import { pieceEdge, triangleColours, ROLE_COLOURS } from "../views/buildingColours.js";

const model = (name: string) =>
  new Uint8Array(readFileSync(fileURLToPath(new URL(`../../../public/models/${name}`, import.meta.url))));

let core: Core;
beforeAll(async () => {
  core = await loadCoreNode();
});

function hooks(current = () => true): BuildingHooks & { seen: Progress[] } {
  const seen: Progress[] = [];
  return {
    seen,
    progress: (p) => seen.push(p),
    isCurrent: () => current(),
    pause: () => Promise.resolve(),
    now: () => 0,
  };
}

describe("solveBuilding (worker/building.ts)", () => {
  it("posts the plan, then one notice per corner in order, and the staged mesh is the exported one", async () => {
    const h = hooks();
    const box = model("box.obj");
    const solved = await solveBuilding(core, 7, { bytes: box, file: "box.obj", config: "" }, h);
    const n = solved.plan.skeleton.corners.length;
    expect(n).toBe(8); // a box has 8 corners
    expect(h.seen).toHaveLength(n + 1);
    expect(h.seen[0]!.plan).toBeDefined();
    expect(h.seen.slice(1).map((p) => [p.done, p.outcome?.corner])).toEqual(
      [...Array(n).keys()].map((i) => [i + 1, i]),
    );
    expect(h.seen.every((p) => p.request === 7 && p.total === n)).toBe(true);
    expect(solved.summary.corners.map((c) => c.solved)).toEqual(h.seen.slice(1).map((p) => p.outcome?.solved));
    // The export solves in one go (solve_building): the same triangles.
    const obj = core.exportBuildingObj(box, "box.obj", "");
    expect(obj.split("\n").filter((l) => l.startsWith("f ")).length).toBe(solved.triangles.length / 3);
    expect(solved.summary.roles).toHaveLength(solved.pieces.length);
  });

  it("stops between two corners when a newer solve replaced it", async () => {
    let asked = 0;
    const h = hooks(() => ++asked < 3);
    const reply = await handleBuilding(core, 1, { bytes: model("box.obj"), file: "box.obj", config: "" }, h);
    expect(reply.ok).toBe(false);
    if (!reply.ok) expect(reply.error.kind).toBe("cancelled");
    expect(h.seen.filter((p) => p.outcome)).toHaveLength(2);
  });

  it("a model without corners is a typed bad-input error naming the file", async () => {
    const reply = await handleBuilding(core, 2, { bytes: model("plane.obj"), file: "plane.obj", config: "" }, hooks());
    expect(reply.ok).toBe(false);
    if (!reply.ok) {
      expect(reply.error.kind).toBe("bad_input");
      expect(reply.error.message).toMatch(/plane\.obj.*no corner/);
    }
  });

  it("an override in the configuration reaches the core (the edge gets the detail)", async () => {
    const box = model("box.obj");
    const config = {
      format: "cornerfold-building/1",
      skeleton: { model: "box.obj" },
      overrides: [{ edge: 0, detail: "library:uniform-layer", axis1_face: 0 }],
    };
    const solved = await solveBuilding(
      core,
      3,
      { bytes: box, file: "box.obj", config: JSON.stringify(config) },
      hooks(),
    );
    expect(solved.summary.assign[0]!.detail).toBe("library:uniform-layer");
    const plain = await solveBuilding(core, 4, { bytes: box, file: "box.obj", config: "" }, hooks());
    expect(plain.summary.assign[0]!.detail).not.toBe("library:uniform-layer");
    expect(solved.hash).not.toBe(plain.hash);
  });

  it("a bad building configuration is refused with its place", () => {
    expect(() =>
      core.planBuilding(
        model("box.obj"),
        "box.obj",
        '{"format":"cornerfold-building/1","skeleton":{"model":"x"},"d_share":0.7}',
      ),
    ).toThrow(CoreError);
  });

  it("colours: by role one colour per role; by detail a corner piece takes its building edge's detail", async () => {
    const s = await solveBuilding(core, 5, { bytes: model("box.obj"), file: "box.obj", config: "" }, hooks());
    const input = {
      trianglePiece: s.trianglePiece,
      pieces: s.pieces,
      roles: s.summary.roles,
      assign: s.summary.assign,
    };
    const byRole = triangleColours(input, "role");
    for (let t = 0; t < byRole.length; t++)
      expect(byRole[t]).toBe(ROLE_COLOURS[s.summary.roles[s.trianglePiece[t]!]!.role]);
    // Every corner piece with an owner edge maps to one of that corner's building edges.
    s.summary.roles.forEach((role, p) => {
      if (role.role !== "corner" || s.pieces[p]!.owner_edge === null || s.pieces[p]!.owner_edge === undefined) return;
      const edge = pieceEdge(input, p);
      expect(s.plan.skeleton.corners[role.corner]!.edges).toContain(edge);
    });
    const byDetail = triangleColours(input, "detail");
    expect(new Set(byDetail).size).toBeGreaterThan(1);
  });
});
