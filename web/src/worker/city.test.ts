// A CityJSON model through the worker's calls over the real core in Node: `cityModel`
// lists its buildings, a building request names one as `FILE#ID` and is solved like an OBJ
// model; a reader error names the file, the object and the place; file routing.
import { beforeAll, describe, expect, it } from "vitest";
import type { Core } from "../core/core.js";
import { loadCoreNode } from "../core/load-node.js";
import { solveBuilding } from "./building.js";
import { classify } from "../io/files.js";
import { cityRef } from "../buildingMode.js";

// One 10 × 8 × 6 m box as a CityJSON 2.0 Solid (mm grid), and a Building with no geometry.
const BOX = JSON.stringify({
  type: "CityJSON",
  version: "2.0",
  transform: { scale: [0.001, 0.001, 0.001], translate: [85000, 446000, 0] },
  CityObjects: {
    box: {
      type: "Building",
      geometry: [
        {
          type: "Solid",
          lod: "2",
          boundaries: [
            [[[0, 3, 2, 1]], [[4, 5, 6, 7]], [[0, 1, 5, 4]], [[1, 2, 6, 5]], [[2, 3, 7, 6]], [[3, 0, 4, 7]]],
          ],
        },
      ],
    },
    empty: { type: "Building" },
  },
  vertices: [
    [0, 0, 0],
    [10000, 0, 0],
    [10000, 8000, 0],
    [0, 8000, 0],
    [0, 0, 6000],
    [10000, 0, 6000],
    [10000, 8000, 6000],
    [0, 8000, 6000],
  ],
});

let core: Core;
beforeAll(async () => {
  core = await loadCoreNode();
});

const bytes = (s: string) => new TextEncoder().encode(s);

describe("a CityJSON model", () => {
  it("lists its buildings with their corners", () => {
    const info = core.cityModel(bytes(BOX), "box.city.json");
    expect(info.objects.map((o) => o.id)).toEqual(["box", "empty"]);
    const [box, empty] = info.objects;
    // a box has 8 corners (§9.1: three sharp edges meet at each)
    expect(box!.corners).toBe(8);
    expect(box!.lod).toBe("2");
    expect(box!.model).toBe("box.city.json#box");
    expect(empty!.corners).toBeNull();
    expect(empty!.problem).toMatch(/no surface to build/);
  });

  it("builds one object named FILE#ID like an OBJ model", async () => {
    const solved = await solveBuilding(
      core,
      1,
      { bytes: bytes(BOX), file: "box.city.json#box", config: "" },
      { progress: () => {}, isCurrent: () => true, pause: () => Promise.resolve(), now: () => 0 },
    );
    expect(solved.summary.corners.length).toBe(8);
  });

  it("names the file, the object and the place of a reader error", () => {
    const broken = BOX.replace("[0, 3, 2, 1]".replace(/ /g, ""), "[0,3,2,99]");
    expect(broken).not.toBe(BOX);
    expect(() => core.cityModel(bytes(broken), "box.city.json")).toThrow(
      /box\.city\.json: (line 1: )?object "box", geometry 0, boundary \[0\]\[0\]\[0\]: vertex index 99/,
    );
    expect(() => core.planBuilding(bytes(BOX), "box.city.json#nope", "")).toThrow(/object "nope"/);
    expect(() => core.planBuilding(bytes(BOX), "box.city.json#empty", "")).toThrow(/no surface to build/);
  });

  it("reads a CityJSONSeq (metadata line, then one feature a line) the same way", () => {
    const doc = JSON.parse(BOX) as Record<string, unknown>;
    const header = JSON.stringify({
      type: "CityJSON",
      version: "2.0",
      transform: doc["transform"],
      CityObjects: {},
      vertices: [],
    });
    const feature = JSON.stringify({
      type: "CityJSONFeature",
      id: "box",
      CityObjects: doc["CityObjects"],
      vertices: doc["vertices"],
    });
    const seq = core.cityModel(bytes(`${header}\n${feature}\n`), "box.city.jsonl");
    const file = core.cityModel(bytes(BOX), "box.city.json");
    expect(seq.objects.map((o) => [o.id, o.corners, o.lod])).toEqual(file.objects.map((o) => [o.id, o.corners, o.lod]));
    const session = core.planBuilding(bytes(`${header}\n${feature}\n`), "box.city.jsonl#box", "");
    expect(session.cornerCount).toBe(8);
    session.free();
  });

  it("is routed by name or content", () => {
    expect(classify("a.city.json", "{}").kind).toBe("city");
    expect(classify("a.city.jsonl", "{}").kind).toBe("city");
    expect(classify("a.json", '{"type": "CityJSON", "version": "2.0"}').kind).toBe("city");
    expect(classify("a.json", '{"format": "cornerfold-corner/1"}').kind).toBe("config");
    expect(cityRef("a.city.json#x#y")).toEqual({ file: "a.city.json", id: "x#y" });
    expect(cityRef("a#b.obj")).toBeNull();
  });
});
