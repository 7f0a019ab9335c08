// The core's IFC4 export (docs/formats.md "IFC4 export") read back by an independent
// reader, web-ifc (npm): the file opens, has one element per detail group of the mesh,
// as many points as the groups' vertices, faces whose triangulation gives back every
// triangle of the mesh (web-ifc's own triangulation: per element and in total, same
// area, vertices on the mesh's), and every reference resolves.
import { spawnSync } from "node:child_process";
import { mkdtempSync, readFileSync, rmSync } from "node:fs";
import { tmpdir } from "node:os";
import { join } from "node:path";
import { fileURLToPath } from "node:url";
import { beforeAll, describe, expect, it } from "vitest";
import * as WebIFC from "web-ifc";
import type { Core, MeshPiece } from "../core/core.js";
import { loadCoreNode } from "../core/load-node.js";

const ROOT = fileURLToPath(new URL("../../..", import.meta.url));
const WEB_IFC_DIR = join(ROOT, "node_modules", "web-ifc") + "/";

type Vec = [number, number, number];

/** What web-ifc reads: per element its name, type, points, faces and triangles. */
interface ReadElement {
  name: string;
  objectType: string;
  points: Vec[];
  /** Per face: outer loop and holes as 1-based indices into `points`. */
  faces: { outer: number[]; inner: number[][] }[];
  /** web-ifc's triangulation (vertices in the element's own coordinates). */
  triangles: [Vec, Vec, Vec][];
}

let api: WebIFC.IfcAPI;

const value = <T>(x: { value: T } | T): T => (x !== null && typeof x === "object" && "value" in x ? x.value : x);

function readIfc(text: string): { schema: string; elements: ReadElement[]; faceEntities: number; contained: number } {
  const model = api.OpenModel(new TextEncoder().encode(text));
  try {
    const schema = api.GetModelSchema(model);
    const ids = api.GetLineIDsWithType(model, WebIFC.IFCBUILDINGELEMENTPROXY);
    const elements: ReadElement[] = [];
    const meshes = new Map<number, [Vec, Vec, Vec][]>();
    api.StreamAllMeshes(model, (mesh) => {
      const tris: [Vec, Vec, Vec][] = [];
      for (let g = 0; g < mesh.geometries.size(); g++) {
        const placed = mesh.geometries.get(g);
        const geometry = api.GetGeometry(model, placed.geometryExpressID);
        const v = api.GetVertexArray(geometry.GetVertexData(), geometry.GetVertexDataSize());
        const idx = api.GetIndexArray(geometry.GetIndexData(), geometry.GetIndexDataSize());
        // web-ifc recentres each geometry and turns the model y-up: its flatTransformation
        // (column-major) places it, then (x, y, z) ↦ (x, −z, y) is IFC's z-up frame again
        const m = placed.flatTransformation;
        const at = (i: number): Vec => {
          const [x, y, z] = [v[6 * i] as number, v[6 * i + 1] as number, v[6 * i + 2] as number];
          const w = [0, 1, 2].map(
            (r) => (m[r] as number) * x + (m[4 + r] as number) * y + (m[8 + r] as number) * z + (m[12 + r] as number),
          );
          return [w[0] as number, -(w[2] as number), w[1] as number];
        };
        for (let k = 0; k + 2 < idx.length; k += 3)
          tris.push([at(idx[k] as number), at(idx[k + 1] as number), at(idx[k + 2] as number)]);
        geometry.delete();
      }
      meshes.set(mesh.expressID, tris);
    });
    for (let k = 0; k < ids.size(); k++) {
      const id = ids.get(k);
      const proxy = api.GetLine(model, id, true);
      const reps = proxy.Representation.Representations;
      expect(reps).toHaveLength(1);
      const items = reps[0].Items;
      expect(items).toHaveLength(1);
      const set = items[0];
      expect(set.type).toBe(WebIFC.IFCPOLYGONALFACESET);
      const points: Vec[] = set.Coordinates.CoordList.map((p: { value: number }[]) => p.map(value) as Vec);
      const faces = set.Faces.map(
        (f: { CoordIndex: { value: number }[]; InnerCoordIndices?: { value: number }[][] }) => ({
          outer: f.CoordIndex.map(value),
          inner: (f.InnerCoordIndices ?? []).map((l) => l.map(value)),
        }),
      );
      elements.push({
        name: value(proxy.Name),
        objectType: value(proxy.ObjectType),
        points,
        faces,
        triangles: meshes.get(id) ?? [],
      });
    }
    const faceEntities = api.GetLineIDsWithType(model, WebIFC.IFCINDEXEDPOLYGONALFACE, true).size();
    const rel = api.GetLineIDsWithType(model, WebIFC.IFCRELCONTAINEDINSPATIALSTRUCTURE);
    const contained = rel.size() === 1 ? api.GetLine(model, rel.get(0)).RelatedElements.length : -1;
    return { schema, elements, faceEntities, contained };
  } finally {
    api.CloseModel(model);
  }
}

/** The mesh grouped as the export documents it: per triangle its group's name. */
function groupOf(piece: MeshPiece | undefined): string {
  if (!piece) return "unowned";
  if (piece.kind === "cap") return "cap";
  if (piece.owner_edge !== null && piece.owner_edge !== undefined) return `edge_${piece.owner_edge}`;
  return piece.kind === "feature_sweep" ? "unowned" : piece.kind;
}

const sub = (a: Vec, b: Vec): Vec => [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
const area = ([a, b, c]: [Vec, Vec, Vec]) => {
  const [u, v] = [sub(b, a), sub(c, a)];
  return 0.5 * Math.hypot(u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]);
};
/** Every point within 1e-5 m of one of `of` (web-ifc's vertices are f32). */
const near = (points: Vec[], of: Vec[]) =>
  points.every((p) => of.some((q) => Math.hypot(p[0] - q[0], p[1] - q[1], p[2] - q[2]) < 1e-5));

/** Checks that hold for any export: faces index their points, use all of them, and
 *  triangulate into exactly as many triangles as web-ifc made of them. No face has a
 *  hole here: web-ifc 0.0.81 drops the collinear boundary points of a face with voids
 *  before it triangulates (a square ring: 8 triangles, not 16, its area right), so
 *  triangle counts would no longer tell; such a face must come with its own check. */
function checkFaces(e: ReadElement): void {
  expect(
    e.faces.every((f) => f.inner.length === 0),
    `${e.name}: a face with voids`,
  ).toBe(true);
  const used = new Set<number>();
  let fromFaces = 0;
  for (const f of e.faces) {
    for (const i of [...f.outer, ...f.inner.flat()]) {
      expect(i >= 1 && i <= e.points.length, `${e.name}: index ${i} of ${e.points.length}`).toBe(true);
      used.add(i);
    }
    // a polygon of n vertices with h holes: n − 2 + 2h triangles
    fromFaces += f.outer.length + f.inner.reduce((s, l) => s + l.length, 0) - 2 + 2 * f.inner.length;
  }
  expect(used.size, `${e.name}: every point on a face`).toBe(e.points.length);
  expect(e.triangles.length, `${e.name}: web-ifc's triangles`).toBe(fromFaces);
}

describe("IFC4 export read back by web-ifc", () => {
  let core: Core;
  beforeAll(async () => {
    core = await loadCoreNode();
    api = new WebIFC.IfcAPI();
    api.SetWasmPath(WEB_IFC_DIR, true);
    await api.Init(undefined, true);
  }, 120_000);

  /** Export a corner configuration and read it back: every check against the mesh. */
  function checkCorner(config: string, name: string): ReturnType<typeof readIfc> {
    const solved = core.solveCorner(config, name);
    const text = core.exportIfc(config, name);
    expect(core.exportIfc(config, name), "deterministic").toBe(text);
    const read = readIfc(text);
    expect(read.schema).toBe("IFC4");
    // the mesh's groups, computed here from its piece table
    const groups = new Map<string, { tris: number; vertices: Set<number>; area: number }>();
    const pos = (i: number): Vec => [
      solved.positions[3 * i] as number,
      solved.positions[3 * i + 1] as number,
      solved.positions[3 * i + 2] as number,
    ];
    for (let t = 0; t < solved.trianglePiece.length; t++) {
      const g = groupOf(solved.pieces[solved.trianglePiece[t] as number]);
      const entry = groups.get(g) ?? { tris: 0, vertices: new Set<number>(), area: 0 };
      const tri = [0, 1, 2].map((k) => solved.triangles[3 * t + k] as number);
      tri.forEach((v) => entry.vertices.add(v));
      entry.tris += 1;
      entry.area += area(tri.map(pos) as [Vec, Vec, Vec]);
      groups.set(g, entry);
    }
    expect(read.elements.map((e) => e.name).sort()).toEqual([...groups.keys()].sort());
    expect(read.contained, "every element in the storey").toBe(groups.size);
    const details = new Set(
      (JSON.parse(config) as { details: string[] }).details.map((d) => d.replace("library:", "")),
    );
    for (const e of read.elements) {
      const g = groups.get(e.name);
      if (!g) throw new Error(`element ${e.name} is no group of the mesh`);
      if (e.name.startsWith("edge_")) expect(details.has(e.objectType), e.objectType).toBe(true);
      expect(e.points.length, `${e.name}: points`).toBe(g.vertices.size);
      expect(e.triangles.length, `${e.name}: triangles`).toBe(g.tris);
      const readArea = e.triangles.reduce((s, t) => s + area(t), 0);
      expect(Math.abs(readArea - g.area), `${e.name}: area`).toBeLessThan(1e-5 * Math.max(1, g.area));
      const meshPoints = [...g.vertices].map(pos);
      expect(near(e.points, meshPoints), `${e.name}: points are the mesh's`).toBe(true);
      expect(near(e.triangles.flat(), meshPoints), `${e.name}: web-ifc's vertices are the mesh's`).toBe(true);
      checkFaces(e);
    }
    const faces = read.elements.reduce((s, e) => s + e.faces.length, 0);
    expect(read.faceEntities, "faces in the file = faces of the face sets").toBe(faces);
    expect(faces).toBe((text.match(/=IFCINDEXEDPOLYGONALFACE(WITHVOIDS)?\(/g) ?? []).length);
    expect(faces).toBeLessThan(solved.trianglePiece.length);
    expect(read.elements.reduce((s, e) => s + e.triangles.length, 0)).toBe(solved.trianglePiece.length);
    return read;
  }

  it("the default corner: one element per detail group, points, faces and triangles as the mesh", () => {
    const read = checkCorner(readFileSync(join(ROOT, "public", "default.corner.json"), "utf8"), "default.corner.json");
    // three edges (parapet, mirrored parapet, insulated wall corner) and the cap
    expect(read.elements.map((e) => e.objectType).sort()).toEqual([
      "cap",
      "insulated-wall-corner",
      "parapet",
      "parapet",
    ]);
  });

  it("a six-edge eave pyramid corner", () => {
    const read = checkCorner(
      readFileSync(join(ROOT, "fuzz", "seeds", "share_payload", "lib-eave-pyr6.corner.json"), "utf8"),
      "pyr6.json",
    );
    expect(read.elements.filter((e) => e.objectType === "eave")).toHaveLength(6);
  });

  it("the box building (default details): the native CLI writes the same file; web-ifc reads back its OBJ groups, triangles and area", () => {
    const model = readFileSync(join(ROOT, "public", "models", "box.obj"));
    const text = core.exportBuildingIfc(new Uint8Array(model), "box.obj", "");
    const dir = mkdtempSync(join(tmpdir(), "cornerfold-ifc-"));
    let obj: string;
    try {
      const args = [
        "run",
        "-q",
        "-p",
        "cornerfold-cli",
        "--",
        "building",
        join(ROOT, "public", "models", "box.obj"),
        "--obj",
        join(dir, "box.obj"),
        "--ifc",
        join(dir, "box.ifc"),
      ];
      const cli = spawnSync("cargo", args, { cwd: ROOT, encoding: "utf8" });
      if (cli.status !== 0) throw new Error(`cornerfold building failed: ${cli.stderr}`);
      obj = readFileSync(join(dir, "box.obj"), "utf8");
      // the same bytes but for the project's name (the CLI names the model by its path)
      const native = readFileSync(join(dir, "box.ifc"), "utf8");
      const unnamed = (t: string) => t.replace(/cornerfold building [^']*'/g, "cornerfold building'");
      expect(unnamed(native)).toBe(unnamed(text));
    } finally {
      rmSync(dir, { recursive: true, force: true });
    }
    // the OBJ export of the same building: its vertices, and per group its triangles
    const vertices: Vec[] = [];
    const groups = new Map<string, [Vec, Vec, Vec][]>();
    let group = "";
    for (const line of obj.split("\n")) {
      const [tag, ...rest] = line.split(" ");
      if (tag === "v") vertices.push(rest.map(Number) as Vec);
      else if (tag === "g") group = rest.join(" ");
      else if (tag === "f") {
        const tri = rest.map((r) => vertices[Number(r.split("/")[0]) - 1] as Vec) as [Vec, Vec, Vec];
        groups.set(group, [...(groups.get(group) ?? []), tri]);
      }
    }
    const read = readIfc(text);
    expect(read.schema).toBe("IFC4");
    expect(read.contained).toBe(read.elements.length);
    // one element per building edge with a detail: the OBJ's edge_N groups
    const edges = [...groups.keys()].filter((g) => g.startsWith("edge_"));
    expect(edges.length).toBeGreaterThan(0);
    const edgeElements = read.elements.filter((e) => e.name.startsWith("edge "));
    expect(edgeElements.map((e) => `edge_${e.name.split(/[ :]/)[1]}`).sort()).toEqual(edges.sort());
    for (const e of edgeElements) {
      const tris = groups.get(`edge_${e.name.split(/[ :]/)[1]}`) ?? [];
      expect(e.triangles.length, e.name).toBe(tris.length);
      expect(e.objectType.length).toBeGreaterThan(0);
    }
    // face interiors are the OBJ's unowned feature sweeps; a corner's pieces of no edge
    // its cap, hole closings and cappings
    const count = (prefix: string) =>
      read.elements.filter((e) => e.name.startsWith(prefix)).reduce((s, e) => s + e.triangles.length, 0);
    const objCount = (...names: string[]) => names.reduce((s, n) => s + (groups.get(n)?.length ?? 0), 0);
    expect(count("face ")).toBe(objCount("unowned"));
    expect(count("corner ")).toBe(objCount("cap", "hole_closing", "capping"));
    const all = [...groups.values()].flat();
    expect(read.elements.reduce((s, e) => s + e.triangles.length, 0)).toBe(all.length);
    const readArea = read.elements.reduce((s, e) => s + e.triangles.reduce((a, t) => a + area(t), 0), 0);
    const objArea = all.reduce((a, t) => a + area(t), 0);
    expect(Math.abs(readArea - objArea)).toBeLessThan(1e-5 * objArea);
    for (const e of read.elements) {
      expect(near(e.points, vertices), `${e.name}: points are the mesh's`).toBe(true);
      expect(near(e.triangles.flat(), vertices), `${e.name}: web-ifc's vertices are the mesh's`).toBe(true);
      checkFaces(e);
    }
  }, 180_000);
});
